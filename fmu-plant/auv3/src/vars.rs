//! The variables of the `auv3` FMU, one declaration each ([`fmu_export::variables!`]). Value
//! references are pinned. Names are the horizontal-plane subset of the 6-DOF plant `auv6`
//! (`p[1]`, `p[2]`, `euler[3]`, `nu[1]`, `nu[2]`, `nu[6]`, `tau[1]`, `tau[2]`, `tau[6]`), so a
//! horizontal-plane controller written for one connects to the other by name.

use fmu_export::Variable;
use marine::reduced::{FORMATION_D, FORMATION_M};

/// The names of the plant's state outputs that horizontal-plane controllers read:
/// position north/east, heading, surge, sway, yaw rate.
pub const STATE_OUTPUTS: [&str; 6] = ["p[1]", "p[2]", "euler[3]", "nu[1]", "nu[2]", "nu[6]"];

/// The plant's state outputs ([`STATE_OUTPUTS`]) as the inputs of a controller, at the value
/// references `vrs` (in that order); `whose` starts the descriptions (e.g. "Vehicle",
/// "Follower"). Every controller of this plant declares the same block.
pub fn state_inputs(vrs: [u32; 6], whose: &str) -> Vec<Variable> {
    let what = [
        ("position north (world x)", "m"),
        ("position east (world y)", "m"),
        ("heading psi (from north towards east)", "rad"),
        ("surge speed u, body frame", "m/s"),
        ("sway speed v, body frame", "m/s"),
        ("yaw rate r", "rad/s"),
    ];
    vrs.iter()
        .zip(STATE_OUTPUTS)
        .zip(what)
        .map(|((&vr, name), (w, unit))| {
            Variable::input(vr, name, &format!("{whose} {w} (auv3 output {name})"), 0.0).unit(unit)
        })
        .collect()
}

/// The diagonal model data m11, m22, m33, d11, d22, d33 as parameters at the value references
/// `vrs` (in that order) with the formation-paper defaults; `context` ends the descriptions'
/// first clause (e.g. ", data_set 0"). Controllers that invert this model declare the same block.
pub fn diagonal_parameters(vrs: [u32; 6], context: &str) -> Vec<Variable> {
    let m = [("m11", "surge", "kg"), ("m22", "sway", "kg"), ("m33", "yaw", "kg.m2")];
    let d = [
        ("d11", "surge", "N.s/m"),
        ("d22", "sway", "N.s/m"),
        ("d33", "yaw", "N.m.s/rad"),
    ];
    let mut t = Vec::new();
    for (k, (n, dof, unit)) in m.into_iter().enumerate() {
        t.push(
            Variable::parameter(
                vrs[k],
                n,
                &format!("Inertia in {dof} including added mass{context} (default: formation-paper set)"),
                FORMATION_M[k],
            )
            .unit(unit)
            .min(1e-9),
        );
    }
    for (k, (n, dof, unit)) in d.into_iter().enumerate() {
        t.push(
            Variable::parameter(
                vrs[k + 3],
                n,
                &format!("Linear damping in {dof}{context}, >= 0 (default: formation-paper set)"),
                FORMATION_D[k],
            )
            .unit(unit)
            .min(0.0),
        );
    }
    t
}

/// Every input: the accelerations depend on all of them directly.
const ALL_INPUTS: &[&str] = &["tau", "tau_d", "b", "v_c"];

fmu_export::variables! {
    use [M11 = 0, M22 = 1, M33 = 2, D11 = 3, D22 = 4, D33 = 5]
        diagonal_parameters([M11, M22, M33, D11, D22, D33], ", data_set 0");
    H_MAX = 6: parameter Real "h_max" = 0.01,
        "Longest internal RK4 step; each communication step is split into equal substeps no longer than this",
        unit "s", min 1e-6;
    X0 = 7: parameter Real "p0[1]" = 0.0, "Initial position north (world x)", unit "m";
    Y0 = 8: parameter Real "p0[2]" = 0.0, "Initial position east (world y)", unit "m";
    PSI0 = 9: parameter Real "euler0[3]" = 0.0, "Initial heading psi (from north towards east)", unit "rad";
    U0 = 10: parameter Real "nu0[1]" = 0.0, "Initial surge speed relative to the water u_r (= u without current)",
        unit "m/s";
    V0 = 11: parameter Real "nu0[2]" = 0.0, "Initial sway speed relative to the water v_r", unit "m/s";
    R0 = 12: parameter Real "nu0[6]" = 0.0, "Initial yaw rate r", unit "rad/s";
    DATA_SET = 0: parameter Integer "data_set" = 0,
        "0: diagonal M = diag(m11, m22, m33), D = diag(d11, d22, d33) from the parameters (default: formation papers \
         1.412, 1.982, 0.354 / 3.436, 12.99, 0.864); 1: CyberShip II (Skjetne, Fossen, Kokotovic 2005) with its \
         nonlinear damping",
        min 0.0, max 1.0;

    TAU_X = 100: input Real "tau[1]" = 0.0, "Control surge force X, body frame", unit "N";
    TAU_Y = 101: input Real "tau[2]" = 0.0,
        "Control sway force Y, body frame (0 for the underactuated vehicle of seed 003)", unit "N";
    TAU_N = 102: input Real "tau[6]" = 0.0, "Control yaw moment N", unit "N.m";
    TAU_D_X = 103: input Real "tau_d[1]" = 0.0,
        "Bounded unknown disturbance surge force w1, body frame (seed 003 sec. 4.1)", unit "N";
    TAU_D_Y = 104: input Real "tau_d[2]" = 0.0, "Bounded unknown disturbance sway force w2, body frame", unit "N";
    TAU_D_N = 105: input Real "tau_d[6]" = 0.0, "Bounded unknown disturbance yaw moment w3", unit "N.m";
    B_N = 106: input Real "b[1]" = 0.0,
        "Disturbance force in the world frame, north (seed 003 sec. 4.2: R^T(psi) b)", unit "N";
    B_E = 107: input Real "b[2]" = 0.0, "Disturbance force in the world frame, east", unit "N";
    V_C_N = 108: input Real "v_c[1]" = 0.0,
        "Ocean current velocity north, world frame (constant irrotational current: the dynamics act on \
         nu_r = nu - R^T v_c)",
        unit "m/s";
    V_C_E = 109: input Real "v_c[2]" = 0.0, "Ocean current velocity east, world frame", unit "m/s";

    X = 200: output Real "p[1]", "Position north (world x)", unit "m";
    Y = 201: output Real "p[2]", "Position east (world y)", unit "m";
    PSI = 202: output Real "euler[3]", "Heading (yaw) psi, wrapped to [-pi, pi]", unit "rad";
    U = 203: output Real "nu[1]", "Surge speed over ground u = u_r + (R^T v_c)_1, body frame", unit "m/s",
        feeds &["v_c"];
    V = 204: output Real "nu[2]", "Sway speed over ground v = v_r + (R^T v_c)_2, body frame", unit "m/s",
        feeds &["v_c"];
    R = 205: output Real "nu[6]", "Yaw rate r", unit "rad/s";
    V_NORTH = 206: output Real "v_world[1]", "Velocity over ground north", unit "m/s", feeds &["v_c[1]"];
    V_EAST = 207: output Real "v_world[2]", "Velocity over ground east", unit "m/s", feeds &["v_c[2]"];
    ENERGY = 208: output Real "energy", "Kinetic energy relative to the water 1/2 nu_r^T M nu_r", unit "J";
    U_R = 212: output Real "nu_r[1]", "Surge speed relative to the water u_r, body frame", unit "m/s";
    V_R = 213: output Real "nu_r[2]", "Sway speed relative to the water v_r, body frame", unit "m/s";
    U_DOT = 209: output Real "nu_dot[1]", "Surge acceleration du/dt (over ground, body frame)", unit "m/s2",
        feeds ALL_INPUTS;
    V_DOT = 210: output Real "nu_dot[2]", "Sway acceleration dv/dt", unit "m/s2", feeds ALL_INPUTS;
    R_DOT = 211: output Real "nu_dot[6]", "Yaw acceleration dr/dt", unit "rad/s2", feeds ALL_INPUTS;
}
