//! The variables of the `line_tracking` FMU, one declaration each ([`fmu_export::variables!`]).
//! Value references are pinned. Input names are the `auv5` (and `auv6`) output names, output
//! names the `auv5` inputs `tau[5]`, `tau[6]`.

/// Default surge speed: the `auv5` default `u_c` (seed 003 does not give one).
pub const U_C_DEFAULT: f64 = 1.5;

/// The inputs of the yaw moment (horizontal loop).
const HORIZ: &[&str] = &[
    "p[1]", "p[2]", "euler[2]", "euler[3]", "nu[2]", "nu[3]", "nu[5]", "nu[6]",
];
/// The inputs of the pitch moment (vertical loop).
const VERT: &[&str] = &["p[3]", "euler[2]", "nu[3]", "nu[5]"];

fmu_export::variables! {
    // the plant's model block (same names, defaults and descriptions as auv5; d11 is not used by
    // the law: the surge speed is constant)
    use [M11 = 0, M22 = 1, M33 = 2, M55 = 3, M66 = 4, D11 = 5, D22 = 6, D33 = 7, D55 = 8, D66 = 9]
        auv5::params::DiagonalParams { base: M11 }.variables();
    U_C = 10: parameter Real "u_c" = U_C_DEFAULT, "Constant surge speed u_c of the plant (seed 003 sec. 3.1), > 0",
        unit "m/s";
    K_THETA = 11: parameter Real "k_theta" = 0.02,
        "Pitch guidance theta_d = arctan(k_theta z); 0 < k_theta < d33/(3 m11 u_c)", unit "1/m";
    K_PSI = 12: parameter Real "k_psi" = 0.02,
        "Heading guidance psi_d = -arctan(k_psi y); 0 < k_psi < d22/(3 m11 u_c)", unit "1/m";
    K_M1 = 13: parameter Real "k_M1" = 1.0, "Pitch error stiffness: theta_e'' + k_M2 theta_e' + k_M1 theta_e = 0",
        unit "1/s2";
    K_M2 = 14: parameter Real "k_M2" = 2.0, "Pitch error damping: theta_e'' + k_M2 theta_e' + k_M1 theta_e = 0",
        unit "1/s";
    K_N1 = 15: parameter Real "k_N1" = 1.0, "Yaw virtual control alpha = -k_N1 psi_e (seed 003 'Step 1')",
        unit "1/s";
    K_N2 = 16: parameter Real "k_N2" = 20.0, "Yaw gain on r_e - alpha (seed 003 'Step 1'; N per rad/s)",
        unit "N.m.s/rad";
    LINE_ORIGIN = 17: parameter Real "line_origin"[3] = 0.0, "A point of the (horizontal) line, NED, {axis}",
        unit "m";
    LINE_PSI = 20: parameter Real "line_psi" = 0.0,
        "Azimuth of the line (direction of travel), from north towards east", unit "rad";
    P = 100: input Real "p"[3] = 0.0, "Vehicle position, NED, {axis}", unit "m";
    THETA = 103: input Real "euler[2]" = 0.0, "Pitch theta (ZYX Euler)", unit "rad";
    PSI = 104: input Real "euler[3]" = 0.0, "Yaw psi (ZYX Euler)", unit "rad";
    V = 105: input Real "nu[2]" = 0.0, "Sway velocity v, body frame", unit "m/s";
    W = 106: input Real "nu[3]" = 0.0, "Heave velocity w, body frame", unit "m/s";
    Q = 107: input Real "nu[5]" = 0.0, "Pitch rate q, body frame", unit "rad/s";
    R = 108: input Real "nu[6]" = 0.0, "Yaw rate r, body frame", unit "rad/s";
    TAU_M = 200: output Real "tau[5]", "Pitch moment M (seed 003 sec. 3.1)", unit "N.m", feeds VERT;
    TAU_N = 201: output Real "tau[6]", "Yaw moment N (seed 003 sec. 3.1, 'Step 1')", unit "N.m", feeds HORIZ;
    X_E = 202: output Real "x_e", "Along-track position in the line frame", unit "m", feeds &["p[1]", "p[2]"];
    Y_E = 203: output Real "y_e", "Cross-track error y in the line frame (> 0: to the right of the line)",
        unit "m", feeds &["p[1]", "p[2]"];
    Z_E = 204: output Real "z_e", "Vertical error z (> 0: below the line)", unit "m", feeds &["p[3]"];
    THETA_D = 205: output Real "theta_d", "Desired pitch arctan(k_theta z)", unit "rad", feeds &["p[3]"];
    PSI_D = 206: output Real "psi_d", "Desired heading in the line frame -arctan(k_psi y)", unit "rad",
        feeds &["p[1]", "p[2]"];
    THETA_E = 207: output Real "theta_e", "Pitch error theta - theta_d", unit "rad", feeds &["p[3]", "euler[2]"];
    Q_E = 208: output Real "q_e", "Pitch-rate error q - q_d", unit "rad/s", feeds VERT;
    PSI_E = 209: output Real "psi_e", "Heading error wrap(psi - line_psi - psi_d)", unit "rad",
        feeds &["p[1]", "p[2]", "euler[3]"];
    R_E = 210: output Real "r_e", "Yaw-rate error r - r_d", unit "rad/s",
        feeds &["p[1]", "p[2]", "euler[2]", "euler[3]", "nu[2]", "nu[3]", "nu[6]"];
    Q_D = 211: output Real "q_d", "Desired pitch rate theta_d'", unit "rad/s", feeds &["p[3]", "euler[2]", "nu[3]"];
    R_D = 212: output Real "r_d", "Desired yaw rate cos(theta) psi_d'", unit "rad/s",
        feeds &["p[1]", "p[2]", "euler[2]", "euler[3]", "nu[2]", "nu[3]"];
    V_Z = 213: output Real "V_z", "Lyapunov function of the proof V_z = lambda_z/2 z^2 + 1/2 w^2", unit "m2/s2",
        feeds &["p[3]", "nu[3]"];
    LAMBDA_Z = 214: output Real "lambda_z", "Weight lambda_z of V_z: the middle of the proof's interval",
        unit "1/s2";
    C_Z = 215: output Real "c_z",
        "The proof's rate c of V_z' <= -c V_z with R = sqrt(2 V_z(0)/lambda_z) from the initial inputs",
        unit "1/s";
}
