//! The variable table of the `nn_path3d` FMU. Value references are pinned here: they are the
//! interface that scenarios and users rely on. Input names equal the output names of the `auv6`
//! plant (`p`, `euler`, `nu`, `nu_dot`, `U`) and of the `path` FMU (`p_d`, `t`, `n`, `b`, `kappa`,
//! `torsion`, `varpi`); output names equal the inputs they drive (`U_p` of the path FMU, `n_cmd`,
//! `delta_r_cmd`, `delta_s_cmd` of the plant). Channel index 1 = pitch (stern planes), 2 = yaw
//! (rudder).

use marine::remus::{self, Fins, Propeller};

const CH: &[&str] = &[
    "pitch channel (sigma theta_e, stern planes)",
    "yaw channel (sigma psi_e, rudder)",
];
/// Symbol (name) of each DOF of `nu`, for `{label}`.
const DOF: &[&str] = &[
    "u (surge)",
    "v (sway)",
    "w (heave)",
    "p (roll rate)",
    "q (pitch rate)",
    "r (yaw rate)",
];
/// The accelerations of `nu_dot`, for `{label}`.
const DOF_RATE: &[&str] = &["du/dt", "dv/dt", "dw/dt", "dp/dt", "dq/dt", "dr/dt"];
/// The network inputs of `rbf_span`, for `{label}`.
const RBF_INPUT: &[&str] = &["error e (rad)", "error rate e' (rad/s)"];

/// Default design speed \[m/s\].
pub const U_D_DEFAULT: f64 = 1.5;

/// Nominal control effectiveness `g = -x_fin rho A CL U^2 / M_jj` of the REMUS 100 fin pairs at
/// speed `u`, on `theta''` (stern planes, M_55) and `psi''` (rudder, M_66) \[1/s^2\]: the moment of
/// the fin pair `-x_fin (1/2 rho u^2 2 A CL) delta` over the pitch or yaw inertia with added mass.
pub fn nominal_g(u: f64) -> [f64; 2] {
    let f = Fins::REMUS100;
    let m = remus::vehicle().m_total;
    let k = -f.x * f.rho * f.area * u * u;
    [k * f.cl_stern / m[(4, 4)], k * f.cl_rudder / m[(5, 5)]]
}

/// Feedthrough of the fin commands and the inner-loop outputs: every input but `U`, `varpi`
/// and `nu_dot[4..6]`.
const ALL: &[&str] = &[
    "p",
    "euler",
    "nu",
    "nu_dot[1]",
    "nu_dot[2]",
    "nu_dot[3]",
    "p_d",
    "t",
    "n",
    "b",
    "kappa",
    "torsion",
];

fmu_export::variables! {
    DELTA = 0: parameter Real "Delta" = 8.0,
        "Line-of-sight look-ahead distance: psi_e_d = -atan(l_n/Delta), theta_e_d = atan(l_b/Delta)",
        unit "m", min 1e-6;
    K_S = 1: parameter Real "k_s" = 0.5,
        "Along-track gain of the path-parameter law U_p = (V_t cos(theta_e) cos(psi_e) + k_s s_1)/(1 - kappa l_n)",
        unit "1/s", min 0.0;
    MIN_DEN = 2: parameter Real "min_denominator" = 0.2,
        "Lower bound of 1 - kappa l_n in the path-parameter law (keeps U_p finite far inside a tight turn)",
        min 1e-6;
    K1 = 3: parameter Real "k1"[2] = 1.0,
        "Error feedback gain k1 of K_c = [k1, k2] (e'' + k2 e' + k1 e = 0), {label}", unit "1/s2", min 0.0, labels CH;
    K2 = 5: parameter Real "k2"[2] = 1.8, "Error feedback gain k2 of K_c = [k1, k2], {label}", unit "1/s", min 0.0,
        labels CH;
    Q1 = 7: parameter Real "q1" = 1.0, "Q = diag(q1, q2) of the Lyapunov equation A^T P + P A = -Q (both channels)",
        min 0.0;
    Q2 = 8: parameter Real "q2" = 1.0, "Q = diag(q1, q2), second entry", min 0.0;
    ETA = 9: parameter Real "eta"[2] = 4.0, "Robust term gain: u_r = -B^T P e/eta, {label}", min 1e-9, labels CH;
    MU1 = 11: parameter Real "mu1"[2] = 3.0,
        "Adaptation rate of the f weights, w_f' = -mu1 phi B^T P e (0: frozen), {label}", min 0.0, labels CH;
    MU2 = 13: parameter Real "mu2"[2] = 0.5,
        "Adaptation rate of the g weights, w_g' = -mu2 phi B^T P e u (0: frozen), {label}", min 0.0, labels CH;
    F_MAX = 15: parameter Real "f_max"[2] = 2.0, "Projection bound of the f weights, |w_f,i| <= f_max, {label}",
        unit "rad/s2", min 0.0, labels CH;
    G_MIN = 17: parameter Real "g_min"[2] = 0.2, "Projection lower bound of the g weights (g_hat >= g_min > 0), {label}",
        unit "1/s2", min 1e-9, labels CH;
    G_MAX = 19: parameter Real "g_max"[2] = 4.0, "Projection upper bound of the g weights, {label}", unit "1/s2",
        min 1e-9, labels CH;
    G0 = 21: parameter Real "g0"[2] = nominal_g(U_D_DEFAULT),
        "Initial g weights (all nodes): default the REMUS 100 fin effectiveness -x_fin rho A CL U^2/M_jj at U = 1.5 m/s, {label}",
        unit "1/s2", min 1e-9, labels CH;
    RBF_SPAN = 23: parameter Real "rbf_span"[2] = 0.5,
        "Half-span of the RBF centre grid along the network input {label}", units &["rad", "rad/s"], min 1e-9,
        labels RBF_INPUT;
    RBF_WIDTH = 25: parameter Real "rbf_width" = 1.0, "Gaussian width of the RBF nodes in grid spacings", min 1e-9;
    DELTA_MAX = 26: parameter Real "delta_max" = remus::DELTA_MAX, "Fin command limit (REMUS 100: 15 deg)",
        unit "rad", min 0.0;
    U_D = 27: tunable Real "U_d" = U_D_DEFAULT, "Speed set-point (speed over ground U)", unit "m/s", min 0.0;
    KP_U = 28: parameter Real "kp_U" = 80.0,
        "Proportional gain of the speed loop, n_cmd = n_ff(U_d) + kp_U e_U + ki_U int e_U [rad/s per m/s]", min 0.0;
    KI_U = 29: parameter Real "ki_U" = 20.0, "Integral gain of the speed loop [rad/s per m]", min 0.0;
    N_MAX = 30: parameter Real "n_max" = remus::N_MAX, "Shaft speed limit of n_cmd (REMUS 100: 1525 rpm)",
        unit "rad/s", min 0.0;
    RHO = 31: parameter Real "rho" = Propeller::REMUS100.rho, "Water density of the speed feed-forward",
        unit "kg/m3", min 1e-9;
    D_PROP = 32: parameter Real "D_prop" = Propeller::REMUS100.diameter, "Propeller diameter (feed-forward model)",
        unit "m", min 1e-9;
    KT_0 = 33: parameter Real "kt_0" = Propeller::REMUS100.kt_0, "Thrust coefficient K_T at J = 0 (feed-forward model)",
        min 1e-9;
    KT_MAX = 34: parameter Real "kt_max" = Propeller::REMUS100.kt_max,
        "Thrust coefficient K_T at J = J_max (feed-forward model)";
    J_MAX = 35: parameter Real "J_max" = Propeller::REMUS100.j_max,
        "Advance number of the second K_T point (feed-forward model)", min 1e-9;
    T_PROP = 36: parameter Real "t_prop" = Propeller::REMUS100.thrust_deduction,
        "Thrust deduction t (feed-forward model)", max 0.99;
    WAKE = 37: parameter Real "wake" = Propeller::REMUS100.wake,
        "Wake fraction w, V_a = (1 - w) u (feed-forward model)";
    D_LIN_U = 38: parameter Real "d_lin_u" = remus::damping().linear[0],
        "Linear surge damping of the feed-forward model (REMUS 100)", unit "N.s/m", min 0.0;
    D_DECAY_U = 39: parameter Real "d_decay_u" = remus::damping().decay[0],
        "Speed decay of the linear surge damping (feed-forward model)", unit "s/m", min 0.0;
    D_QUAD_U = 40: parameter Real "d_quad_u" = remus::damping().quadratic[0],
        "Quadratic surge damping 1/2 rho S CD0 (feed-forward model)", unit "N.s2/m2", min 0.0;
    RBF_NODES = 0: parameter Integer "rbf_nodes" = 5,
        "RBF nodes per axis of the 2-D grid over the network input z = [e, e'] (1..7; nodes = rbf_nodes^2)",
        min 1.0, max 7.0;

    // inputs
    P = 100: input Real "p"[3] = 0.0, "Vehicle position (auv6 output p), NED, {axis}", unit "m";
    EULER = 103: input Real "euler"[3] = 0.0, "Vehicle ZYX Euler angle (auv6 output euler): {label}", unit "rad",
        labels &["roll phi", "pitch theta", "yaw psi"];
    NU = 106: input Real "nu"[6] = [U_D_DEFAULT, 0.0, 0.0, 0.0, 0.0, 0.0],
        "Body velocity over ground {label}, FRD (auv6 output nu)",
        units &["m/s", "m/s", "m/s", "rad/s", "rad/s", "rad/s"], labels DOF;
    NU_DOT = 112: input Real "nu_dot"[6] = 0.0, "Body acceleration {label} (auv6 output nu_dot); entries 1-3 are used",
        units &["m/s2", "m/s2", "m/s2", "rad/s2", "rad/s2", "rad/s2"], labels DOF_RATE;
    U = 118: input Real "U" = U_D_DEFAULT, "Speed over ground |nu1| (auv6 output U)", unit "m/s";
    P_D = 119: input Real "p_d"[3] = 0.0, "Path point p_d(varpi) (path output), NED, {axis}", unit "m";
    T = 122: input Real "t"[3] = [1.0, 0.0, 0.0], "Serret-Frenet unit tangent of the path (path output), NED, {axis}";
    N = 125: input Real "n"[3] = [0.0, 1.0, 0.0],
        "Serret-Frenet unit principal normal of the path (path output), NED, {axis}";
    B = 128: input Real "b"[3] = [0.0, 0.0, 1.0], "Serret-Frenet unit binormal t x n of the path (path output), NED, {axis}";
    KAPPA = 131: input Real "kappa" = 0.0, "Path curvature (path output), >= 0", unit "1/m";
    TORSION = 132: input Real "torsion" = 0.0, "Path torsion (path output)", unit "1/m";
    VARPI = 133: input Real "varpi" = 0.0, "Path parameter (path output; informational, not used by the law)";

    // outputs and their direct feedthrough
    U_P = 200: output Real "U_p",
        "Path speed U_p = varpi' (arc length) = (V_t cos(theta_e) cos(psi_e) + k_s s_1)/(1 - kappa l_n), to the path FMU input U_p",
        unit "m/s", feeds &["p", "euler", "nu[1]", "nu[2]", "nu[3]", "p_d", "t", "n", "kappa"];
    N_CMD = 201: output Real "n_cmd", "Propeller shaft speed command, clamped to [0, n_max] (to auv6 n_cmd)",
        unit "rad/s", feeds &["U"];
    DELTA_R_CMD = 202: output Real "delta_r_cmd",
        "Rudder command, clamped to delta_max; > 0 turns the bow to starboard (to auv6 delta_r_cmd)",
        unit "rad", feeds ALL;
    DELTA_S_CMD = 203: output Real "delta_s_cmd",
        "Stern-plane command, clamped to delta_max; > 0 pitches the bow up (to auv6 delta_s_cmd)",
        unit "rad", feeds ALL;
    L_N = 204: output Real "l_n", "Cross-track error along the normal, n . (p - p_d)", unit "m",
        feeds &["p", "p_d", "n"];
    L_B = 205: output Real "l_b", "Cross-track error along the binormal, b . (p - p_d)", unit "m",
        feeds &["p", "p_d", "b"];
    S_1 = 206: output Real "s_1", "Along-track error t . (p - p_d) (the path-parameter law drives it to 0)",
        unit "m", feeds &["p", "p_d", "t"];
    THETA_E = 207: output Real "theta_e", "Elevation of the velocity over ground relative to SF, -asin(b . v/V_t)",
        unit "rad", feeds &["euler", "nu[1]", "nu[2]", "nu[3]", "b"];
    PSI_E = 208: output Real "psi_e", "Azimuth of the velocity over ground relative to SF, atan2(n . v, t . v)",
        unit "rad", feeds &["euler", "nu[1]", "nu[2]", "nu[3]", "t", "n"];
    THETA_E_D = 209: output Real "theta_e_d", "Line-of-sight reference atan(l_b/Delta)", unit "rad",
        feeds &["p", "p_d", "b"];
    PSI_E_D = 210: output Real "psi_e_d", "Line-of-sight reference -atan(l_n/Delta)", unit "rad",
        feeds &["p", "p_d", "n"];
    E_U = 211: output Real "e_U", "Speed error U_d - U", unit "m/s", feeds &["U"];
    F_HAT = 212: output Real "f_hat"[2], "NN estimate f_hat = w_f^T phi(z), {label}", unit "rad/s2", feeds ALL,
        labels CH;
    G_HAT = 214: output Real "g_hat"[2], "NN estimate g_hat = w_g^T phi(z), {label}", unit "1/s2", feeds ALL,
        labels CH;
    W_F_NORM = 216: output Real "w_f_norm"[2], "Euclidean norm of the f weights, {label}", unit "rad/s2", labels CH;
    W_G_NORM = 218: output Real "w_g_norm"[2], "Euclidean norm of the g weights, {label}", unit "1/s2", labels CH;
    E_ATT = 220: output Real "e_att"[2], "Inner-loop tracking error y_r - y, {label}", unit "rad", feeds ALL,
        labels CH;
    N_FF = 222: output Real "n_ff", "Feed-forward shaft speed of the thrust-drag balance at U_d", unit "rad/s";
}
