//! The variables of the `auv5` FMU, one declaration each ([`fmu_export::variables!`]). Value
//! references are pinned. Names follow the 6-DOF plant `auv6` (`p[i]`, `euler[i]`, `q[i]`,
//! `nu[i]`, `tau[i]`), so a controller written for one connects to the other by name; the roll
//! entries are absent (inputs) or 0 (outputs).

use fmu_export::{Variable, vector};
use marine::reduced::Auv5;

/// The current inputs that the body-frame velocity components over ground `R^T v_c` (and their
/// rates) depend on: the sway component does not see the vertical current (no roll).
const CURRENT: [&[&str]; 3] = [
    &["v_c[1]", "v_c[2]", "v_c[3]"],
    &["v_c[1]", "v_c[2]"],
    &["v_c[1]", "v_c[2]", "v_c[3]"],
];

/// The six degrees of freedom of `nu`: component, motion, unit.
const DOF: [(&str, &str, &str); 6] = [
    ("u", "surge", "m/s"),
    ("v", "sway", "m/s"),
    ("w", "heave", "m/s"),
    ("p", "roll rate (always 0)", "rad/s"),
    ("q", "pitch rate", "rad/s"),
    ("r", "yaw rate", "rad/s"),
];

// `nu` and `nu_dot` stay hand-built: besides their units (which `units` could give), their
// elements read different inputs in a pattern that `{i}` in `feeds` does not express (the
// sway entries skip `v_c[3]`, the roll entries read nothing, `nu_dot[4]` has no `tau[4]`).

/// `nu[i]`: per-element units, and feedthrough from the current for the translations only.
fn nu() -> Vec<Variable> {
    vector(vr::NU, "nu", 6, |vr, n, i| {
        Variable::output(
            vr,
            n,
            &format!(
                "Body velocity over ground {} ({}), FRD body frame (with a current: the velocity relative to the \
                 water plus R^T v_c)",
                DOF[i].0, DOF[i].1
            ),
        )
        .unit(DOF[i].2)
        .feedthrough(if i < 3 { CURRENT[i] } else { &[] })
    })
}

/// `nu_dot[i]`: per-element units, and feedthrough from the force or moment of the same
/// degree of freedom (and the current for the translations).
fn nu_dot() -> Vec<Variable> {
    vector(vr::NU_DOT, "nu_dot", 6, |vr, n, i| {
        let deps: Vec<&str> = match i {
            0..=2 => [&[["tau[1]", "tau[2]", "tau[3]"][i]][..], CURRENT[i]].concat(),
            4 => vec!["tau[5]"],
            5 => vec!["tau[6]"],
            _ => vec![],
        };
        Variable::output(
            vr,
            n,
            &format!("Body acceleration d{}/dt ({}) of the output nu", DOF[i].0, DOF[i].1),
        )
        .unit(if i < 3 { "m/s2" } else { "rad/s2" })
        .feedthrough(&deps)
    })
}

fmu_export::variables! {
    use [M11 = 0, M22 = 1, M33 = 2, M55 = 3, M66 = 4, D11 = 5, D22 = 6, D33 = 7, D55 = 8, D66 = 9]
        crate::params::DiagonalParams { base: M11 }.variables();
    K_THETA = 10: parameter Real "k_theta" = Auv5::remus100().k_theta,
        "Pitch restoring coefficient: moment -k_theta sin(theta) (0: seed 003's model; W (z_g - z_b) = 6.09 N m \
         for the REMUS 100)",
        unit "N.m";
    U_C = 11: parameter Real "u_c" = 1.5,
        "Constant surge speed u_c of seed 003 (used when constant_surge; also the initial surge speed then)",
        unit "m/s";
    H_MAX = 12: parameter Real "h_max" = 0.01,
        "Longest internal RK4 step; each communication step is split into equal substeps no longer than this",
        unit "s", min 1e-6;
    P0 = 13: parameter Real "p0"[3] = 0.0, "Initial position, NED, {axis}", unit "m";
    THETA0 = 16: parameter Real "euler0[2]" = 0.0, "Initial pitch theta (ZYX Euler, roll is 0); |theta| < 90 deg",
        unit "rad";
    PSI0 = 17: parameter Real "euler0[3]" = 0.0, "Initial yaw psi (ZYX Euler)", unit "rad";
    NU0_U = 18: parameter Real "nu0[1]" = 0.0, "Initial body velocity: surge u (when not constant_surge)",
        unit "m/s";
    NU0_V = 19: parameter Real "nu0[2]" = 0.0, "Initial body velocity: sway v", unit "m/s";
    NU0_W = 20: parameter Real "nu0[3]" = 0.0, "Initial body velocity: heave w", unit "m/s";
    NU0_Q = 21: parameter Real "nu0[5]" = 0.0, "Initial body velocity: pitch rate q", unit "rad/s";
    NU0_R = 22: parameter Real "nu0[6]" = 0.0, "Initial body velocity: yaw rate r", unit "rad/s";
    CONSTANT_SURGE = 0: parameter Boolean "constant_surge" = true,
        "Hold the surge speed at u_c (seed 003 sec. 3.1); false integrates m11 u' = m22 v r - m33 w q - d11 u + X";

    TAU_X = 100: input Real "tau[1]" = 0.0, "Surge force X (used when constant_surge is false), body frame",
        unit "N";
    TAU_Y = 101: input Real "tau[2]" = 0.0, "Sway force Y (unactuated in seed 003: a disturbance input), body frame",
        unit "N";
    TAU_Z = 102: input Real "tau[3]" = 0.0, "Heave force Z (unactuated in seed 003: a disturbance input), body frame",
        unit "N";
    TAU_M = 103: input Real "tau[5]" = 0.0, "Pitch moment M (seed 003 control input), body frame", unit "N.m";
    TAU_N = 104: input Real "tau[6]" = 0.0, "Yaw moment N (seed 003 control input), body frame", unit "N.m";
    V_C = 105: input Real "v_c"[3] = 0.0,
        "Ocean current velocity, NED, {axis} (constant and irrotational: the equations hold for the velocity \
         relative to the water, the kinematics add v_c)",
        unit "m/s";

    P = 200: output Real "p"[3], "Position, NED, {axis}", unit "m";
    Q = 203: output Real "q"[4],
        "Attitude quaternion world_from_body of (0, theta, psi), scalar first, w >= 0: {label}",
        labels &["w (scalar part)", "x", "y", "z"];
    EULER = 207: output Real "euler"[3], "Euler angle ZYX: {label}",
        labels &["roll phi (always 0)", "pitch theta", "yaw psi, wrapped to [-pi, pi]"], unit "rad";
    use [NU = 210] nu();
    V_WORLD = 216: output Real "v_world"[3], "Velocity over ground, NED, {axis}", unit "m/s", feeds &["v_c[{i}]"];
    U = 219: output Real "U", "Speed over ground |[u, v, w]| of the output nu", unit "m/s", feeds &["v_c"];
    use [NU_DOT = 220] nu_dot();
}
