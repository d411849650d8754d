//! The variables of the `hybrid_adaptive` FMU, one declaration each
//! ([`fmu_export::variables!`]). Value references are pinned. Input names equal the output
//! names of the `multirotor` and `reference` FMUs, output names equal the `multirotor`
//! inputs (wrench mode: `f`, `tau[i]`).

use crate::law::Params;
use multirotor::signals::{FlatVrs, StateVrs, YawVrs};

/// The reference's yaw.
pub const YAW: YawVrs = YawVrs::new(vr::PSI_D, vr::PSI_D_DOT, vr::PSI_D_DDOT);

/// Every input: the law is direct feedthrough, each output but the states depends on all.
const ALL: &[&str] = &[
    "p",
    "v",
    "R",
    "omega",
    "p_d",
    "v_d",
    "a_d",
    "j_d",
    "s_d",
    "psi_d",
    "psi_d_dot",
    "psi_d_ddot",
];

// Parameter defaults: seed 002 Sec. IV (`Params::paper`).
fmu_export::variables! {
    M = 0: parameter Real "m" = Params::paper().m, "Vehicle mass used by the law (seed 002 Sec. IV: 1.4 kg)",
        unit "kg", min 0.0;
    G = 1: parameter Real "g" = Params::paper().g, "Gravitational acceleration (NED: along +e3)", unit "m/s2";
    J = 2: parameter Real "J"[3, 3] = Params::paper().inertia,
        "Inertia matrix I used by the law, body frame, row {i} column {j} (seed 002: diag(0.029, 0.029, 0.052))",
        unit "kg.m2";
    K1 = 11: parameter Real "k1" = Params::paper().k1, "Gain k1 of eq. (14) (paper: 2.2)", min 0.0;
    K = 12: parameter Real "K"[3] = Params::paper().k, "Diagonal of K in u (eq. 32, paper 2.9, 2.9, 3.3), entry {i}";
    XI = 15: parameter Real "Xi"[3] = Params::paper().xi, "Diagonal of Xi in eq. (14) (paper: Xi = K), entry {i}";
    LAMBDA = 18: parameter Real "Lambda"[3] = Params::paper().lambda,
        "Diagonal of Lambda in eq. (14) (paper: I), entry {i}";
    K2M = 21: parameter Real "K2"[3] = Params::paper().k2m,
        "Diagonal of K2 in mu (eq. 32, paper 0.08, 0.08, 0.05), entry {i}";
    KZ = 24: parameter Real "kz" = Params::paper().kz, "Gain kz of eq. (23) (paper: 3.1)", min 0.0;
    K2 = 25: parameter Real "k2" = Params::paper().k2, "Gain k2 of eq. (23) (paper: 1)", min 0.0;
    GAMMA = 26: parameter Real "Gamma"[3] = Params::paper().gamma,
        "Diagonal of the adaptation gain Gamma of b-hat (paper 0.25, 0.25, 0.52), entry {i}";
    GAMMA2 = 29: parameter Real "Gamma2"[3] = Params::paper().gamma2,
        "Diagonal of the adaptation gain Gamma2 of theta-hat (paper 0.05), entry {i}";
    B_MIN = 32: parameter Real "b_min"[3] = Params::paper().b_lo,
        "Lower bound of b (box P, eq. 2), world frame NED, entry {i}", unit "N";
    B_MAX = 35: parameter Real "b_max"[3] = Params::paper().b_hi,
        "Upper bound of b (box P, eq. 2), world frame NED, entry {i}", unit "N";
    TH_MIN = 38: parameter Real "theta_min"[3] = Params::paper().th_lo,
        "Lower bound of theta (box Theta, eq. 3), body frame FRD, entry {i}", unit "N.m";
    TH_MAX = 41: parameter Real "theta_max"[3] = Params::paper().th_hi,
        "Upper bound of theta (box Theta, eq. 3), body frame FRD, entry {i}", unit "N.m";
    DELTA = 44: parameter Real "delta" = Params::paper().delta,
        "Hysteresis half-width delta of the flow/jump sets (eq. 28-29), in (0, 1)", min 0.0, max 1.0;
    H_MAX = 45: parameter Real "h_max" = 1e-3,
        "Longest internal RK4 step of the controller states (zeta, b-hat, theta-hat)", unit "s", min 1e-6;
    ACCEL_BOUND = 46: parameter Real "accel_bound" = 0.125,
        "sup over t of the desired down acceleration a_d3, for c of eq. (10) in the gain check (36); seed 002 \
         trajectory: 0.125",
        unit "m/s2";
    B_HAT0 = 47: parameter Real "b_hat0"[3] = 0.0, "Initial b-hat, world frame NED, entry {i}", unit "N";
    TH_HAT0 = 50: parameter Real "theta_hat0"[3] = 0.0, "Initial theta-hat, body frame FRD, entry {i}",
        unit "N.m";
    B_TRUE = 53: parameter Real "b_true"[3] = 0.0,
        "True b for the diagnostic V only (never used by the law), entry {i}", unit "N";
    TH_TRUE = 56: parameter Real "theta_true"[3] = 0.0,
        "True theta for the diagnostic V only (never used by the law), entry {i}", unit "N.m";
    Q0 = 0: parameter Integer "q0" = 1,
        "Initial logic variable q in {-1, 1} (the jump rule is applied at initialization)", min -1.0, max 1.0;

    use [P = 100, V = 103, R = 106, OMEGA = 115] StateVrs::new(P, V, R, OMEGA).inputs();
    use [P_D = 118, V_D = 121, A_D = 124, J_D = 127, S_D = 130]
        FlatVrs::new(P_D, V_D, A_D).with_jerk_snap(J_D, S_D).inputs();
    use [PSI_D = 133, PSI_D_DOT = 134, PSI_D_DDOT = 135] YAW.inputs();

    F = 200: output Real "f", "Thrust f = |u| along -body z (eq. 32)", unit "N", feeds ALL;
    TAU = 201: output Real "tau"[3], "Torque mu (eq. 32), body frame FRD, {body}", unit "N.m", feeds ALL;
    B_HAT = 204: output Real "b_hat"[3], "Estimate of b, world frame NED, {axis} (state)", unit "N";
    TH_HAT = 207: output Real "theta_hat"[3], "Estimate of theta, body frame FRD, {body} (state)", unit "N.m";
    Q_LOGIC = 210: output Real "q_logic", "Logic variable q in {-1, 1} (state)";
    JUMPS = 211: output Real "jumps", "Number of jumps q+ = -q so far (state)";
    V_LYAP = 212: output Real "V", "Lyapunov function of Theorem 1 (with b_true, theta_true)", feeds ALL;
    E_P = 213: output Real "e_p"[3], "Position error p - p_d, {axis}", unit "m", feeds ALL;
    E_P_NORM = 216: output Real "e_p_norm", "|p - p_d|", unit "m", feeds ALL;
    E_PSI = 217: output Real "e_psi", "Heading error atan2(R21, R11) - psi_d wrapped to (-pi, pi]", unit "rad",
        feeds ALL;
    PSI_JUMP = 218: output Real "Psi", "Jump function Psi (eq. 30): jump when q Psi <= -delta", feeds ALL;
    ETA = 219: output Real "eta", "Scalar part of the lifted error quaternion z of R R_d^T", feeds ALL;
    ZETA = 220: output Real "zeta"[3], "zeta of eq. (14), {axis} (state)", unit "m/s";
}
