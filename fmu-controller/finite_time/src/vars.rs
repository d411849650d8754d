//! The variables of the `finite_time` FMU, one declaration each ([`fmu_export::variables!`]).
//! Value references are pinned: they are the interface that scenarios and users rely on.
//! Input names equal the output names of the `multirotor` and `reference` FMUs, output
//! names equal the `multirotor` inputs.

use multirotor::signals::{CommandVrs, FlatVrs, HeadingVrs, LawBodyVrs, StateVrs};
use plant_physics::rotors::MAX_ROTORS;

/// `d` times the identity: the start of a symmetric positive definite gain matrix.
const fn diag(d: f64) -> [[f64; 3]; 3] {
    [[d, 0.0, 0.0], [0.0, d, 0.0], [0.0, 0.0, d]]
}

/// The measured state (the plant's outputs).
pub const STATE: StateVrs = StateVrs::new(vr::P, vr::V, vr::R, vr::OMEGA);
/// The reference's flat outputs, to snap.
pub const FLAT: FlatVrs = FlatVrs::new(vr::P_D, vr::V_D, vr::A_D).with_jerk_snap(vr::J_D, vr::S_D);
/// The reference's heading.
pub const B1D_HEADING: HeadingVrs = HeadingVrs::new(vr::B1D, vr::B1D_DOT, vr::B1D_DDOT);
/// The commands to the plant.
pub const COMMAND: CommandVrs = CommandVrs::new(vr::F, vr::TAU, vr::W_CMD);

/// The rotor-frame parameter block, shared by the plant and the controllers that command its
/// rotors ([`multirotor::rotor_params`]).
pub const ROTORS: multirotor::rotor_params::RotorVrs = multirotor::rotor_params::RotorVrs {
    frame: vr::FRAME,
    rotor_count: vr::ROTOR_COUNT,
    rotor_spin: vr::ROTOR_SPIN,
    arm_length: vr::ARM_LENGTH,
    k_f: vr::K_F,
    k_m: vr::K_M,
    rotor_azimuth: vr::ROTOR_AZIMUTH,
};

// Direct feedthrough of the outputs: the union over the heading and thrust modes.
const U_DEPS: &[&str] = &["p", "v", "p_d", "v_d", "a_d"];
const F_DEPS: &[&str] = &["p", "v", "R", "p_d", "v_d", "a_d"];
const RD_DEPS: &[&str] = &["p", "v", "R", "p_d", "v_d", "a_d", "b1d"];
const WD_DEPS: &[&str] = &["p", "v", "R", "p_d", "v_d", "a_d", "j_d", "b1d", "b1d_dot"];
const ERR_DEPS: &[&str] = &["p", "v", "R", "omega", "p_d", "v_d", "a_d", "j_d", "b1d", "b1d_dot"];
const FDOT_DEPS: &[&str] = &["p", "v", "R", "omega", "p_d", "v_d", "a_d", "j_d"];
const ALL: &[&str] = &[
    "p", "v", "R", "omega", "p_d", "v_d", "a_d", "j_d", "s_d", "b1d", "b1d_dot", "b1d_ddot",
];

fmu_export::variables! {
    use [M = 0, G = 1, J = 2] LawBodyVrs::new(M, G, J).parameters();
    K = 11: tunable Real "k" = 1.0, "Translational gain k > 0 of eq. (6) (unitless as printed)", min 0.0;
    P_TR = 12: tunable Real "p_tr" = 1.25,
        "Exponent p of the finite-time translational law, eq. (5)-(6), in the open interval (1, 2)",
        min 1.0, max 2.0;
    PM = 13: tunable Real "P"[3, 3] = diag(1.5),
        "Translational gain matrix P of eq. (6), element ({i},{j}); symmetric positive definite";
    KAPPA = 22: tunable Real "kappa" = 2.0, "Attitude gain kappa > 0 of eq. (9)-(10)", min 0.0;
    KP = 23: tunable Real "k_p" = 2.0, "Attitude gain k_p > 0 of eq. (9) (multiplies s_K)", min 0.0;
    KK = 24: tunable Real "K"[3] = [0.9, 1.0, 1.1],
        "Diagonal entry {i} of K in the Morse function <K, I - Q> (positive, pairwise distinct)", min 0.0;
    L = 27: tunable Real "L"[3, 3] = diag(0.5),
        "Attitude gain matrix L of eq. (9), element ({i},{j}); symmetric positive definite";
    P_ATT = 36: tunable Real "p_att" = 1.25,
        "Exponent p of the finite-time attitude law, eq. (9)-(10), in the open interval (1, 2)",
        min 1.0, max 2.0;
    EPS_B = 37: parameter Real "eps_b" = 1e-3,
        "Regularisation of |b~| in z = b~ / (b~^T b~ + eps_b^2)^(1-1/p) (0: the paper's eq. 5)",
        unit "m", min 0.0;
    EPS_SIGMA = 38: parameter Real "eps_sigma" = 1e-3,
        "Regularisation of sigma^T P sigma + eps_sigma^2 in eq. (6), sigma = v~ + k z (0: the paper's law)",
        min 0.0;
    EPS_S = 39: parameter Real "eps_s" = 1e-3,
        "Regularisation of s_K^T s_K + eps_s^2 in z_K of eq. (9)-(10) (0: the paper's law)", min 0.0;
    HEADING = 10: parameter Integer "heading" = 0,
        "Desired heading: 0 eq. (8) s_d = r3d x (1, -1, 1) (the paper's), 1 the reference heading b1d",
        min 0.0, max 1.0;
    THRUST_PROJECTION = 1: parameter Boolean "thrust_projection" = true,
        "Thrust f = m u . R e3 (projection on the body axis); off: f = m |u|";
    LIMIT_THRUST = 0: parameter Boolean "limit_thrust" = false,
        "Clip the thrust to [f_min, f_max]; off: unclipped, as in the paper";
    F_MIN = 43: parameter Real "f_min" = 0.0, "Lowest thrust when limit_thrust is set", unit "N";
    F_MAX = 44: parameter Real "f_max" = 100.0, "Highest thrust when limit_thrust is set", unit "N";
    use [FRAME = 0, ROTOR_COUNT = 1, ROTOR_SPIN = 2, ARM_LENGTH = 40, K_F = 41, K_M = 42, ROTOR_AZIMUTH = 45]
        ROTORS.variables();

    // inputs: the plant's outputs
    use [P = 100, V = 103, R = 106, OMEGA = 115] STATE.inputs();
    // inputs: the reference's outputs
    use [P_D = 118, V_D = 121, A_D = 124, J_D = 127, S_D = 130] FLAT.inputs();
    use [B1D = 133, B1D_DOT = 136, B1D_DDOT = 139] B1D_HEADING.inputs();

    // outputs
    F = 200: output Real "f", "Total thrust along -b3: m u . R e3 (or m |u|), u of eq. (6)", unit "N",
        feeds F_DEPS;
    TAU = 201: output Real "tau"[3], "Control moment command tau_c of eq. (9), body frame, {body}",
        unit "N.m", feeds ALL;
    W_CMD = 204: output Real "w_cmd"[MAX_ROTORS],
        "Speed command of rotor {i} from the inverse allocation sqrt(max(T_i, 0)/k_f), T = A^+ [f; tau]; 0 beyond \
         the frame's rotors",
        unit "rad/s", feeds ALL;
    F_DOT = 254: output Real "f_dot", "Time derivative of the thrust (from u')", unit "N/s", feeds FDOT_DEPS;
    E_B = 212: output Real "e_b"[3], "Position error b~ = b - b_d, NED, {axis}", unit "m", feeds &["p", "p_d"];
    E_B_NORM = 215: output Real "e_b_norm", "Position error norm |b - b_d|", unit "m", feeds &["p", "p_d"];
    E_V = 216: output Real "e_v"[3], "Velocity error v~ = v - v_d, NED, {axis}", unit "m/s",
        feeds &["v", "v_d"];
    SIGMA = 219: output Real "sigma"[3], "sigma = v~ + k z of eq. (6), NED, {axis}",
        feeds &["p", "v", "p_d", "v_d"];
    U = 222: output Real "u"[3], "Control u of eq. (6), m u = f R_d e3, NED, {axis}", unit "m/s2",
        feeds U_DEPS;
    R_D = 225: output Real "R_d"[3, 3],
        "Desired attitude world_from_body [r1d, r2d, r3d] of eq. (7)-(8), element ({i},{j})", feeds RD_DEPS;
    OMEGA_D = 234: output Real "Omega_d"[3],
        "Desired angular velocity (R_d^T R_d')^vee, desired body frame, {body}", unit "rad/s", feeds WD_DEPS;
    OMEGA_D_DOT = 237: output Real "Omega_d_dot"[3], "Desired angular acceleration, desired body frame, {body}",
        unit "rad/s2", feeds ALL;
    E_OMEGA = 240: output Real "e_Omega"[3],
        "Angular-velocity error omega = Omega - Q^T Omega_d, body frame, {body}", unit "rad/s", feeds ERR_DEPS;
    E_OMEGA_NORM = 253: output Real "e_Omega_norm", "Angular-velocity error norm |Omega - Q^T Omega_d|",
        unit "rad/s", feeds ERR_DEPS;
    PSI = 243: output Real "Psi"[3], "Psi = omega + kappa z_K of eq. (10), body frame, {body}", unit "rad/s",
        feeds ERR_DEPS;
    S_K = 246: output Real "s_K"[3], "s_K(Q) = sum_j K_j (Q^T e_j) x e_j, Q = R_d^T R, component {i}",
        feeds RD_DEPS;
    ATT_ERR = 249: output Real "att_err", "Attitude error: rotation angle of Q = R_d^T R, in [0, pi]",
        unit "rad", feeds RD_DEPS;
    PHI = 250: output Real "Phi", "Morse function <K, I - Q> = sum_i K_i (1 - Q_ii)", feeds RD_DEPS;
    V_TR = 251: output Real "V_tr",
        "Translational Lyapunov function 1/2 (k b~^T b~ + sigma^T sigma) of eq. (11)",
        feeds &["p", "v", "p_d", "v_d"];
    V_ROT = 252: output Real "V_rot",
        "Rotational Lyapunov function k_p <K, I - Q> + 1/2 Psi^T J Psi of eq. (12) (with the 1/2, see the \
         documentation)",
        feeds ERR_DEPS;
}
