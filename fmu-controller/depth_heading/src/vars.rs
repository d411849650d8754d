//! The variable table of the `depth_heading` FMU. Value references are pinned here. Input names
//! are `auv6` output names, output names the `auv6` torpedo inputs.

use fmu_export::Variable;
use marine::remus;

/// Value references (per base type).
pub mod vr {
    // Real parameters
    pub const U_D: u32 = 0;
    pub const DEPTH_D: u32 = 1;
    pub const HEADING_D: u32 = 2;
    pub const KP_Z: u32 = 3;
    pub const KI_Z: u32 = 4;
    pub const THETA_MAX: u32 = 5;
    pub const KP_THETA: u32 = 6;
    pub const KI_THETA: u32 = 7;
    pub const KD_THETA: u32 = 8;
    pub const KP_PSI: u32 = 9;
    pub const KI_PSI: u32 = 10;
    pub const KD_PSI: u32 = 11;
    pub const KP_U: u32 = 12;
    pub const KI_U: u32 = 13;
    pub const DELTA_MAX: u32 = 14;
    pub const N_MAX: u32 = 15;
    pub const Z_BAND: u32 = 16;
    pub const PSI_BAND: u32 = 17;
    // Real inputs
    pub const Z: u32 = 100;
    pub const THETA: u32 = 101;
    pub const PSI: u32 = 102;
    pub const U: u32 = 103;
    pub const Q: u32 = 104;
    pub const R: u32 = 105;
    // Real outputs
    pub const N_CMD: u32 = 200;
    pub const DELTA_R_CMD: u32 = 201;
    pub const DELTA_S_CMD: u32 = 202;
    pub const THETA_C: u32 = 203;
    pub const E_Z: u32 = 204;
    pub const E_THETA: u32 = 205;
    pub const E_PSI: u32 = 206;
    pub const E_U: u32 = 207;
    pub const DEPTH_REF: u32 = 208;
    pub const HEADING_REF: u32 = 209;
    pub const N_FF: u32 = 210;
    // String parameters
    pub const SCHEDULE: u32 = 0;
}

/// The table.
pub fn table() -> Vec<Variable> {
    use vr::*;
    let mut t = Vec::new();
    let reals: [(u32, &str, &str, f64, &'static str); 18] = [
        (
            U_D,
            "u_d",
            "Surge speed set-point (speed through the water)",
            1.5,
            "m/s",
        ),
        (
            DEPTH_D,
            "depth_d",
            "Depth set-point (down positive) until the first schedule entry",
            0.0,
            "m",
        ),
        (
            HEADING_D,
            "heading_d",
            "Heading set-point until the first schedule entry",
            0.0,
            "rad",
        ),
        (
            KP_Z,
            "kp_z",
            "Depth loop proportional gain: pitch command per metre too deep",
            0.2,
            "rad/m",
        ),
        (KI_Z, "ki_z", "Depth loop integral gain", 0.015, "rad/(m.s)"),
        (
            Z_BAND,
            "z_band",
            "Integral zone of the depth loop: int e_z grows only while |e_z| < z_band",
            1.0,
            "m",
        ),
        (
            PSI_BAND,
            "psi_band",
            "Integral zone of the heading loop: int e_psi grows only while |e_psi| < psi_band",
            10f64.to_radians(),
            "rad",
        ),
        (
            THETA_MAX,
            "theta_max",
            "Limit of the pitch command of the depth loop, (0, 90 deg)",
            15f64.to_radians(),
            "rad",
        ),
        (
            KP_THETA,
            "kp_theta",
            "Pitch loop proportional gain: stern-plane angle per rad of pitch error",
            4.0,
            "",
        ),
        (KI_THETA, "ki_theta", "Pitch loop integral gain", 1.0, "1/s"),
        (
            KD_THETA,
            "kd_theta",
            "Pitch loop derivative gain on the pitch rate q",
            2.4,
            "s",
        ),
        (
            KP_PSI,
            "kp_psi",
            "Heading loop proportional gain: rudder angle per rad of heading error",
            0.6,
            "",
        ),
        (KI_PSI, "ki_psi", "Heading loop integral gain", 0.02, "1/s"),
        (
            KD_PSI,
            "kd_psi",
            "Heading loop derivative gain on the yaw rate r",
            1.5,
            "s",
        ),
        (
            KP_U,
            "kp_u",
            "Speed loop proportional gain: shaft speed per m/s of speed error",
            30.0,
            "rad/m",
        ),
        (KI_U, "ki_u", "Speed loop integral gain", 3.0, "rad/(m.s)"),
        (
            DELTA_MAX,
            "delta_max",
            "Fin angle limit of the commands (auv6 default: 15 deg)",
            remus::DELTA_MAX,
            "rad",
        ),
        (
            N_MAX,
            "n_max",
            "Shaft speed limit of the command (auv6 default: 1525 rpm)",
            remus::N_MAX,
            "rad/s",
        ),
    ];
    for (vr, n, what, v, unit) in reals {
        let var = Variable::parameter(vr, n, what, v).min(0.0);
        t.push(if unit.is_empty() { var } else { var.unit(unit) });
    }
    t.push(Variable::parameter(
        SCHEDULE,
        "schedule",
        "Set-point schedule 't,depth,heading_deg; ...': from time t [s] on, depth [m] and heading [deg]; times increasing; \
         empty: depth_d, heading_d throughout",
        "",
    ));
    let inputs = [
        (Z, "p[3]", "Depth of CO, NED down", "m"),
        (THETA, "euler[2]", "Pitch theta (ZYX Euler)", "rad"),
        (PSI, "euler[3]", "Yaw psi (ZYX Euler)", "rad"),
        (U, "nu[1]", "Surge velocity u, body frame", "m/s"),
        (Q, "nu[5]", "Pitch rate q, body frame", "rad/s"),
        (R, "nu[6]", "Yaw rate r, body frame", "rad/s"),
    ];
    for (vr, n, what, unit) in inputs {
        t.push(Variable::input(vr, n, what, 0.0).unit(unit));
    }
    let pitch: &[&str] = &["p[3]", "euler[2]", "nu[5]"];
    let outputs: [(u32, &str, &str, &'static str, &[&str]); 11] = [
        (
            N_CMD,
            "n_cmd",
            "Propeller shaft speed command: feed-forward n_ff(u_d) + PI on the surge speed, in [0, n_max]",
            "rad/s",
            &["nu[1]"],
        ),
        (
            DELTA_R_CMD,
            "delta_r_cmd",
            "Rudder command: heading PID with wrap-around, in [-delta_max, delta_max]",
            "rad",
            &["euler[3]", "nu[6]"],
        ),
        (
            DELTA_S_CMD,
            "delta_s_cmd",
            "Stern-plane command: pitch PID on the depth loop's pitch command, in [-delta_max, delta_max]",
            "rad",
            pitch,
        ),
        (THETA_C, "theta_c", "Pitch command of the depth loop", "rad", &["p[3]"]),
        (E_Z, "e_z", "Depth error z - depth_ref (> 0: too deep)", "m", &["p[3]"]),
        (
            E_THETA,
            "e_theta",
            "Pitch error theta_c - theta",
            "rad",
            &["p[3]", "euler[2]"],
        ),
        (
            E_PSI,
            "e_psi",
            "Heading error wrap(heading_ref - psi)",
            "rad",
            &["euler[3]"],
        ),
        (E_U, "e_u", "Speed error u_d - u", "m/s", &["nu[1]"]),
        (DEPTH_REF, "depth_ref", "Depth set-point in force (schedule)", "m", &[]),
        (
            HEADING_REF,
            "heading_ref",
            "Heading set-point in force (schedule)",
            "rad",
            &[],
        ),
        (
            N_FF,
            "n_ff",
            "Shaft speed of the thrust-drag balance at u_d (REMUS 100 data)",
            "rad/s",
            &[],
        ),
    ];
    for (vr, n, what, unit, deps) in outputs {
        t.push(Variable::output(vr, n, what).unit(unit).feedthrough(deps));
    }
    t
}
