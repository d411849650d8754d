//! The variables of the `depth_heading` FMU, one declaration each ([`fmu_export::variables!`]).
//! Value references are pinned. Input names are `auv6` output names, output names the `auv6`
//! torpedo inputs.

use marine::remus;

/// The inputs of the pitch loop (depth, pitch, pitch rate).
const PITCH: &[&str] = &["p[3]", "euler[2]", "nu[5]"];

fmu_export::variables! {
    U_D = 0: parameter Real "u_d" = 1.5, "Surge speed set-point (speed through the water)", unit "m/s", min 0.0;
    DEPTH_D = 1: parameter Real "depth_d" = 0.0, "Depth set-point (down positive) until the first schedule entry",
        unit "m", min 0.0;
    HEADING_D = 2: parameter Real "heading_d" = 0.0, "Heading set-point until the first schedule entry",
        unit "rad", min 0.0;
    KP_Z = 3: parameter Real "kp_z" = 0.2, "Depth loop proportional gain: pitch command per metre too deep",
        unit "rad/m", min 0.0;
    KI_Z = 4: parameter Real "ki_z" = 0.015, "Depth loop integral gain", unit "rad/(m.s)", min 0.0;
    Z_BAND = 16: parameter Real "z_band" = 1.0,
        "Integral zone of the depth loop: int e_z grows only while |e_z| < z_band", unit "m", min 0.0;
    PSI_BAND = 17: parameter Real "psi_band" = 10f64.to_radians(),
        "Integral zone of the heading loop: int e_psi grows only while |e_psi| < psi_band", unit "rad", min 0.0;
    THETA_MAX = 5: parameter Real "theta_max" = 15f64.to_radians(),
        "Limit of the pitch command of the depth loop, (0, 90 deg)", unit "rad", min 0.0;
    KP_THETA = 6: parameter Real "kp_theta" = 4.0,
        "Pitch loop proportional gain: stern-plane angle per rad of pitch error", min 0.0;
    KI_THETA = 7: parameter Real "ki_theta" = 1.0, "Pitch loop integral gain", unit "1/s", min 0.0;
    KD_THETA = 8: parameter Real "kd_theta" = 2.4, "Pitch loop derivative gain on the pitch rate q", unit "s", min 0.0;
    KP_PSI = 9: parameter Real "kp_psi" = 0.6,
        "Heading loop proportional gain: rudder angle per rad of heading error", min 0.0;
    KI_PSI = 10: parameter Real "ki_psi" = 0.02, "Heading loop integral gain", unit "1/s", min 0.0;
    KD_PSI = 11: parameter Real "kd_psi" = 1.5, "Heading loop derivative gain on the yaw rate r", unit "s", min 0.0;
    KP_U = 12: parameter Real "kp_u" = 30.0, "Speed loop proportional gain: shaft speed per m/s of speed error",
        unit "rad/m", min 0.0;
    KI_U = 13: parameter Real "ki_u" = 3.0, "Speed loop integral gain", unit "rad/(m.s)", min 0.0;
    DELTA_MAX = 14: parameter Real "delta_max" = remus::DELTA_MAX,
        "Fin angle limit of the commands (auv6 default: 15 deg)", unit "rad", min 0.0;
    N_MAX = 15: parameter Real "n_max" = remus::N_MAX, "Shaft speed limit of the command (auv6 default: 1525 rpm)",
        unit "rad/s", min 0.0;
    SCHEDULE = 0: parameter String "schedule" = "",
        "Set-point schedule 't,depth,heading_deg; ...': from time t [s] on, depth [m] and heading [deg]; times \
         increasing; empty: depth_d, heading_d throughout";
    Z = 100: input Real "p[3]" = 0.0, "Depth of CO, NED down", unit "m";
    THETA = 101: input Real "euler[2]" = 0.0, "Pitch theta (ZYX Euler)", unit "rad";
    PSI = 102: input Real "euler[3]" = 0.0, "Yaw psi (ZYX Euler)", unit "rad";
    U = 103: input Real "nu[1]" = 0.0, "Surge velocity u, body frame", unit "m/s";
    Q = 104: input Real "nu[5]" = 0.0, "Pitch rate q, body frame", unit "rad/s";
    R = 105: input Real "nu[6]" = 0.0, "Yaw rate r, body frame", unit "rad/s";
    N_CMD = 200: output Real "n_cmd",
        "Propeller shaft speed command: feed-forward n_ff(u_d) + PI on the surge speed, in [0, n_max]",
        unit "rad/s", feeds &["nu[1]"];
    DELTA_R_CMD = 201: output Real "delta_r_cmd",
        "Rudder command: heading PID with wrap-around, in [-delta_max, delta_max]",
        unit "rad", feeds &["euler[3]", "nu[6]"];
    DELTA_S_CMD = 202: output Real "delta_s_cmd",
        "Stern-plane command: pitch PID on the depth loop's pitch command, in [-delta_max, delta_max]",
        unit "rad", feeds PITCH;
    THETA_C = 203: output Real "theta_c", "Pitch command of the depth loop", unit "rad", feeds &["p[3]"];
    E_Z = 204: output Real "e_z", "Depth error z - depth_ref (> 0: too deep)", unit "m", feeds &["p[3]"];
    E_THETA = 205: output Real "e_theta", "Pitch error theta_c - theta", unit "rad", feeds &["p[3]", "euler[2]"];
    E_PSI = 206: output Real "e_psi", "Heading error wrap(heading_ref - psi)", unit "rad", feeds &["euler[3]"];
    E_U = 207: output Real "e_u", "Speed error u_d - u", unit "m/s", feeds &["nu[1]"];
    DEPTH_REF = 208: output Real "depth_ref", "Depth set-point in force (schedule)", unit "m";
    HEADING_REF = 209: output Real "heading_ref", "Heading set-point in force (schedule)", unit "rad";
    N_FF = 210: output Real "n_ff", "Shaft speed of the thrust-drag balance at u_d (REMUS 100 data)", unit "rad/s";
}
