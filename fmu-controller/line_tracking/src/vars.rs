//! The variable table of the `line_tracking` FMU. Value references are pinned here. Input names
//! are the `auv5` (and `auv6`) output names, output names the `auv5` inputs `tau[5]`, `tau[6]`.

use fmu_export::{Variable, vector};

/// Value references (per base type).
pub mod vr {
    // Real parameters: the auv5 diagonal-model block at 0..=9
    pub const M11: u32 = 0;
    pub const M22: u32 = 1;
    pub const M33: u32 = 2;
    pub const M55: u32 = 3;
    pub const M66: u32 = 4;
    pub const D11: u32 = 5;
    pub const D22: u32 = 6;
    pub const D33: u32 = 7;
    pub const D55: u32 = 8;
    pub const D66: u32 = 9;
    pub const U_C: u32 = 10;
    pub const K_THETA: u32 = 11;
    pub const K_PSI: u32 = 12;
    pub const K_M1: u32 = 13;
    pub const K_M2: u32 = 14;
    pub const K_N1: u32 = 15;
    pub const K_N2: u32 = 16;
    pub const LINE_ORIGIN: u32 = 17; // 17..=19
    pub const LINE_PSI: u32 = 20;
    // Real inputs
    pub const P: u32 = 100; // 100..=102
    pub const THETA: u32 = 103;
    pub const PSI: u32 = 104;
    pub const V: u32 = 105;
    pub const W: u32 = 106;
    pub const Q: u32 = 107;
    pub const R: u32 = 108;
    // Real outputs
    pub const TAU_M: u32 = 200;
    pub const TAU_N: u32 = 201;
    pub const X_E: u32 = 202;
    pub const Y_E: u32 = 203;
    pub const Z_E: u32 = 204;
    pub const THETA_D: u32 = 205;
    pub const PSI_D: u32 = 206;
    pub const THETA_E: u32 = 207;
    pub const Q_E: u32 = 208;
    pub const PSI_E: u32 = 209;
    pub const R_E: u32 = 210;
    pub const Q_D: u32 = 211;
    pub const R_D: u32 = 212;
    pub const V_Z: u32 = 213;
    pub const LAMBDA_Z: u32 = 214;
    pub const C_Z: u32 = 215;
}

const NED: [&str; 3] = ["north (world x)", "east (world y)", "down (world z)"];

/// Default surge speed: the `auv5` default `u_c` (seed 003 does not give one).
pub const U_C_DEFAULT: f64 = 1.5;

/// The table.
pub fn table() -> Vec<Variable> {
    use vr::*;
    // the plant's model block (same names, defaults and descriptions as auv5; d11 is not used by the
    // law: the surge speed is constant)
    let mut t = auv5::params::DiagonalParams { base: M11 }.variables();
    t.push(
        Variable::parameter(
            U_C,
            "u_c",
            "Constant surge speed u_c of the plant (seed 003 sec. 3.1), > 0",
            U_C_DEFAULT,
        )
        .unit("m/s"),
    );
    let gains = [
        (
            K_THETA,
            "k_theta",
            "Pitch guidance theta_d = arctan(k_theta z); 0 < k_theta < d33/(3 m11 u_c)",
            0.02,
            Some("1/m"),
        ),
        (
            K_PSI,
            "k_psi",
            "Heading guidance psi_d = -arctan(k_psi y); 0 < k_psi < d22/(3 m11 u_c)",
            0.02,
            Some("1/m"),
        ),
        (
            K_M1,
            "k_M1",
            "Pitch error stiffness: theta_e'' + k_M2 theta_e' + k_M1 theta_e = 0",
            1.0,
            Some("1/s2"),
        ),
        (
            K_M2,
            "k_M2",
            "Pitch error damping: theta_e'' + k_M2 theta_e' + k_M1 theta_e = 0",
            2.0,
            Some("1/s"),
        ),
        (
            K_N1,
            "k_N1",
            "Yaw virtual control alpha = -k_N1 psi_e (seed 003 'Step 1')",
            1.0,
            Some("1/s"),
        ),
        (
            K_N2,
            "k_N2",
            "Yaw gain on r_e - alpha (seed 003 'Step 1'; N per rad/s)",
            20.0,
            Some("N.m.s/rad"),
        ),
    ];
    for (vr, n, what, v, unit) in gains {
        let var = Variable::parameter(vr, n, what, v);
        t.push(match unit {
            Some(u) => var.unit(u),
            None => var,
        });
    }
    t.extend(vector(LINE_ORIGIN, "line_origin", 3, |vr, n, i| {
        Variable::parameter(
            vr,
            n,
            &format!("A point of the (horizontal) line, NED, {}", NED[i]),
            0.0,
        )
        .unit("m")
    }));
    t.push(
        Variable::parameter(
            LINE_PSI,
            "line_psi",
            "Azimuth of the line (direction of travel), from north towards east",
            0.0,
        )
        .unit("rad"),
    );
    let inputs = [
        (THETA, "euler[2]", "Pitch theta (ZYX Euler)", "rad"),
        (PSI, "euler[3]", "Yaw psi (ZYX Euler)", "rad"),
        (V, "nu[2]", "Sway velocity v, body frame", "m/s"),
        (W, "nu[3]", "Heave velocity w, body frame", "m/s"),
        (Q, "nu[5]", "Pitch rate q, body frame", "rad/s"),
        (R, "nu[6]", "Yaw rate r, body frame", "rad/s"),
    ];
    t.extend(vector(P, "p", 3, |vr, n, i| {
        Variable::input(vr, n, &format!("Vehicle position, NED, {}", NED[i]), 0.0).unit("m")
    }));
    for (vr, n, what, unit) in inputs {
        t.push(Variable::input(vr, n, what, 0.0).unit(unit));
    }
    let horiz = [
        "p[1]", "p[2]", "euler[2]", "euler[3]", "nu[2]", "nu[3]", "nu[5]", "nu[6]",
    ];
    let vert = ["p[3]", "euler[2]", "nu[3]", "nu[5]"];
    let outputs: [(u32, &str, &str, &str, &[&str]); 16] = [
        (TAU_M, "tau[5]", "Pitch moment M (seed 003 sec. 3.1)", "N.m", &vert),
        (
            TAU_N,
            "tau[6]",
            "Yaw moment N (seed 003 sec. 3.1, 'Step 1')",
            "N.m",
            &horiz,
        ),
        (
            X_E,
            "x_e",
            "Along-track position in the line frame",
            "m",
            &["p[1]", "p[2]"],
        ),
        (
            Y_E,
            "y_e",
            "Cross-track error y in the line frame (> 0: to the right of the line)",
            "m",
            &["p[1]", "p[2]"],
        ),
        (Z_E, "z_e", "Vertical error z (> 0: below the line)", "m", &["p[3]"]),
        (THETA_D, "theta_d", "Desired pitch arctan(k_theta z)", "rad", &["p[3]"]),
        (
            PSI_D,
            "psi_d",
            "Desired heading in the line frame -arctan(k_psi y)",
            "rad",
            &["p[1]", "p[2]"],
        ),
        (
            THETA_E,
            "theta_e",
            "Pitch error theta - theta_d",
            "rad",
            &["p[3]", "euler[2]"],
        ),
        (Q_E, "q_e", "Pitch-rate error q - q_d", "rad/s", &vert),
        (
            PSI_E,
            "psi_e",
            "Heading error wrap(psi - line_psi - psi_d)",
            "rad",
            &["p[1]", "p[2]", "euler[3]"],
        ),
        (
            R_E,
            "r_e",
            "Yaw-rate error r - r_d",
            "rad/s",
            &["p[1]", "p[2]", "euler[2]", "euler[3]", "nu[2]", "nu[3]", "nu[6]"],
        ),
        (
            Q_D,
            "q_d",
            "Desired pitch rate theta_d'",
            "rad/s",
            &["p[3]", "euler[2]", "nu[3]"],
        ),
        (
            R_D,
            "r_d",
            "Desired yaw rate cos(theta) psi_d'",
            "rad/s",
            &["p[1]", "p[2]", "euler[2]", "euler[3]", "nu[2]", "nu[3]"],
        ),
        (
            V_Z,
            "V_z",
            "Lyapunov function of the proof V_z = lambda_z/2 z^2 + 1/2 w^2",
            "m2/s2",
            &["p[3]", "nu[3]"],
        ),
        (
            LAMBDA_Z,
            "lambda_z",
            "Weight lambda_z of V_z: the middle of the proof's interval",
            "1/s2",
            &[],
        ),
        (
            C_Z,
            "c_z",
            "The proof's rate c of V_z' <= -c V_z with R = sqrt(2 V_z(0)/lambda_z) from the initial inputs",
            "1/s",
            &[],
        ),
    ];
    for (vr, n, what, unit, deps) in outputs {
        t.push(Variable::output(vr, n, what).unit(unit).feedthrough(deps));
    }
    t
}
