//! The variables of the `geometric` FMU, one declaration each ([`fmu_export::variables!`]).
//! Value references are pinned: they are the interface that scenarios and users rely on.
//! Input names equal the output names of the `multirotor` and `reference` FMUs, output
//! names equal the `multirotor` inputs.

use multirotor::signals::{CommandVrs, FlatVrs, HeadingVrs, LawBodyVrs, StateVrs};
use plant_physics::rotors::MAX_ROTORS;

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

/// The measured state (the plant's outputs).
pub const STATE: StateVrs = StateVrs::new(vr::P, vr::V, vr::R, vr::OMEGA);
/// The reference's flat outputs, to snap.
pub const FLAT: FlatVrs = FlatVrs::new(vr::P_D, vr::V_D, vr::A_D).with_jerk_snap(vr::J_D, vr::S_D);
/// The reference's heading.
pub const HEADING: HeadingVrs = HeadingVrs::new(vr::B1D, vr::B1D_DOT, vr::B1D_DDOT);
/// The commands to the plant.
pub const COMMAND: CommandVrs = CommandVrs::new(vr::F, vr::TAU, vr::W_CMD);

/// Lee, Leok, McClamroch 2010: the quadrotor's mass \[kg\]; their gains are kx = 16*m, kv = 5.6*m.
pub const LEE_MASS: f64 = 4.34;
/// `kx = 16*m` for [`LEE_MASS`]: 69.44 N/m.
pub const LEE_KX: f64 = 16.0 * LEE_MASS;
/// `kv = 5.6*m` for [`LEE_MASS`]: 24.304 N s/m.
pub const LEE_KV: f64 = 5.6 * LEE_MASS;

/// Direct feedthrough of the thrust.
const F_DEPS: &[&str] = &["p", "v", "R", "p_d", "v_d", "a_d"];
/// Direct feedthrough of the commanded attitude and what is computed from it.
const RC_DEPS: &[&str] = &["p", "v", "p_d", "v_d", "a_d", "b1d", "R"];
/// Direct feedthrough of the commanded angular velocity and the angular-velocity error.
const OMEGA_C_DEPS: &[&str] = &["p", "v", "R", "omega", "p_d", "v_d", "a_d", "j_d", "b1d", "b1d_dot"];
/// Every input.
const ALL: &[&str] = &[
    "p", "v", "R", "omega", "p_d", "v_d", "a_d", "j_d", "s_d", "b1d", "b1d_dot", "b1d_ddot",
];

fmu_export::variables! {
    use [M = 0, G = 1, J = 2] LawBodyVrs::new(M, G, J).parameters();
    KX = 11: tunable Real "kx" = LEE_KX,
        "Position gain kx. Default: Lee, Leok, McClamroch 2010, kx = 16*m with m the vehicle mass, written out \
         for their m = 4.34 kg: 16 x 4.34 = 69.44 N/m (a fixed number, not re-evaluated from m: for another \
         mass set kx = 16*m)",
        unit "N/m", min 0.0;
    KV = 12: tunable Real "kv" = LEE_KV,
        "Velocity gain kv. Default: Lee, Leok, McClamroch 2010, kv = 5.6*m with m the vehicle mass, written out \
         for their m = 4.34 kg: 5.6 x 4.34 = 24.304 N.s/m (a fixed number, not re-evaluated from m: for another \
         mass set kv = 5.6*m)",
        unit "N.s/m", min 0.0;
    KR = 13: tunable Real "kR" = 8.81, "Attitude gain kR (Lee et al. 2010: 8.81)", unit "N.m", min 0.0;
    KOMEGA = 14: tunable Real "kOmega" = 2.54, "Angular-velocity gain kOmega (Lee et al. 2010: 2.54)",
        unit "N.m.s/rad", min 0.0;
    ACCEL_BOUND = 28: parameter Real "accel_bound" = 6.0,
        "Bound on |a_d| over the trajectory for the initialization-time gain check, B = m (g + accel_bound) \
         (default covers the Lee helix, 0.6 pi^2)",
        unit "m/s2", min 0.0;
    LIMIT_THRUST = 0: parameter Boolean "limit_thrust" = false,
        "Clip the thrust to [f_min, f_max]; off gives the signed thrust of the paper (negative in a flip)";
    F_MIN = 18: parameter Real "f_min" = 0.0, "Lowest thrust when limit_thrust is set", unit "N";
    F_MAX = 19: parameter Real "f_max" = 100.0, "Highest thrust when limit_thrust is set", unit "N";
    use [FRAME = 0, ROTOR_COUNT = 1, ROTOR_SPIN = 2, ARM_LENGTH = 15, K_F = 16, K_M = 17, ROTOR_AZIMUTH = 20]
        ROTORS.variables();

    // inputs: the plant's outputs
    use [P = 100, V = 103, R = 106, OMEGA = 115] STATE.inputs();
    // inputs: the reference's outputs
    use [P_D = 118, V_D = 121, A_D = 124, J_D = 127, S_D = 130] FLAT.inputs();
    use [B1D = 133, B1D_DOT = 136, B1D_DDOT = 139] HEADING.inputs();

    // outputs, with their exact direct feedthrough
    F = 200: output Real "f", "Total thrust command along -b3 (signed unless limit_thrust)", unit "N",
        feeds F_DEPS;
    TAU = 201: output Real "tau"[3], "Control moment command, body frame, {body}", unit "N.m", feeds ALL;
    W_CMD = 204: output Real "w_cmd"[MAX_ROTORS],
        "Speed command of rotor {i} from the inverse allocation sqrt(max(T_i, 0)/k_f), T = A^+ [f; tau]; 0 beyond \
         the frame's rotors",
        unit "rad/s", feeds ALL;
    E_X = 212: output Real "e_x"[3], "Position error x - x_d, NED, {axis}", unit "m", feeds &["p", "p_d"];
    E_X_NORM = 240: output Real "e_x_norm", "Position error norm |x - x_d|", unit "m", feeds &["p", "p_d"];
    E_V = 215: output Real "e_v"[3], "Velocity error v - v_d, NED, {axis}", unit "m/s", feeds &["v", "v_d"];
    E_R = 218: output Real "e_R"[3], "Attitude error 1/2 (R_c^T R - R^T R_c)^vee, body frame, {body}",
        feeds RC_DEPS;
    E_OMEGA = 221: output Real "e_Omega"[3],
        "Angular-velocity error Omega - R^T R_c Omega_c, body frame, {body}", unit "rad/s", feeds OMEGA_C_DEPS;
    PSI = 224: output Real "Psi", "Attitude error function 1/2 tr(I - R_c^T R), 0 aligned, 2 upside down",
        feeds RC_DEPS;
    R_C = 225: output Real "R_c"[3, 3], "Commanded attitude world_from_body [b1c, b2c, b3c], element ({i},{j})",
        feeds RC_DEPS;
    OMEGA_C = 234: output Real "Omega_c"[3],
        "Commanded angular velocity (R_c^T R_c')^vee, commanded body frame, {body}", unit "rad/s",
        feeds OMEGA_C_DEPS;
    OMEGA_C_DOT = 237: output Real "Omega_c_dot"[3], "Commanded angular acceleration, commanded body frame, {body}",
        unit "rad/s2", feeds ALL;
}
