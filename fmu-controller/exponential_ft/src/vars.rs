//! The variables of the `exponential_ft` FMU, one declaration each
//! ([`fmu_export::variables!`]). Value references are pinned: they are the interface that
//! scenarios and users rely on. Input names equal the output names of the `multirotor` and
//! `reference` FMUs, output names equal the `multirotor` inputs.

use fmu_export::{Variable, vector};
use multirotor::signals::{BODY, CommandVrs, FlatVrs, LawBodyVrs, StateVrs, matrix_names, names};
use plant_physics::rotors::MAX_ROTORS;

/// The measured state (the plant's outputs).
pub const STATE: StateVrs = StateVrs::new(vr::P, vr::V, vr::R, vr::OMEGA);
/// The reference's flat outputs, to snap.
pub const FLAT: FlatVrs = FlatVrs::new(vr::P_D, vr::V_D, vr::A_D).with_jerk_snap(vr::J_D, vr::S_D);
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

// Direct feedthrough of the outputs.
const W_DEPS: &[&str] = &["p", "v", "R", "p_d", "v_d", "a_d", "j_d"];
const E_OMEGA_DEPS: &[&str] = &["p", "v", "R", "omega", "p_d", "v_d", "a_d", "j_d"];
const ALL: &[&str] = &["p", "v", "R", "omega", "p_d", "v_d", "a_d", "j_d", "s_d"];

/// `Omega_d[3]` and `Omega_d_dot[3]`, built by hand: their third component is identically 0
/// and has no direct feedthrough, while `feeds` of [`fmu_export::variables!`] holds for every
/// element of an array.
fn omega_d() -> Vec<Variable> {
    let deps = |groups: &[&str]| -> Vec<String> {
        groups
            .iter()
            .flat_map(|g| if *g == "R" { matrix_names(g) } else { names(g, 3) })
            .collect()
    };
    let (w, all) = (deps(W_DEPS), deps(ALL));
    let mut t = vector(vr::OMEGA_D, "Omega_d", 3, |vr, n, i| {
        Variable::output(
            vr,
            n,
            &format!(
                "Desired angular velocity Omega^d = (1/f) e3 x R^T W (third component identically 0), body frame, {}",
                BODY[i]
            ),
        )
        .unit("rad/s")
        .feedthrough(if i == 2 { &[][..] } else { &w[..] })
    });
    t.extend(vector(vr::OMEGA_D_DOT, "Omega_d_dot", 3, |vr, n, i| {
        Variable::output(
            vr,
            n,
            &format!(
                "Time derivative of Omega^d (analytic; third component identically 0), body frame, {}",
                BODY[i]
            ),
        )
        .unit("rad/s2")
        .feedthrough(if i == 2 { &[][..] } else { &all[..] })
    }));
    t
}

fmu_export::variables! {
    use [M = 0, G = 1, J = 2] LawBodyVrs::new(M, G, J).parameters();
    ALPHA = 11: tunable Real "alpha" = 2.0,
        "Gain alpha > 0 of the dynamic extension (a~ + alpha v~), root -alpha of eq. (3)", unit "1/s", min 0.0;
    ZETA = 12: tunable Real "zeta" = 4.0, "Gain zeta > 0 of eq. (3): s^2 + zeta s + lambda (zeta^2 != 4 lambda)",
        unit "1/s", min 0.0;
    LAMBDA = 13: tunable Real "lambda" = 5.0, "Gain lambda > 0 of eq. (3): s^2 + zeta s + lambda", unit "1/s2",
        min 0.0;
    L = 14: tunable Real "L"[3, 3] = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        "Finite-time angular-velocity gain L, element ({i},{j}); symmetric positive definite (unit \
         N.m^(2/p).s^(2/p-1), left unitless)";
    P_FT = 23: tunable Real "p_ft" = 1.25,
        "Exponent p of the finite-time angular-velocity law, in the open interval (1, 2)", min 1.0, max 2.0;
    F_EPS = 24: parameter Real "f_eps" = 1e-3 * 4.34 * 9.81,
        "Smallest thrust used as the divisor of Omega^d = e3 x R^T W / f", unit "N", min 0.0;
    F0_AUTO = 1: parameter Boolean "f0_auto" = true,
        "Initial thrust state f(0) = m (g e3 - a_d(0)) . R(0) e3 (minimises |a~(0)|) from the inputs at \
         initialization; off: f(0) = f0";
    F0 = 25: parameter Real "f0" = 4.34 * 9.81, "Initial thrust state when f0_auto is off", unit "N";
    LIMIT_THRUST = 0: parameter Boolean "limit_thrust" = false,
        "Clip the thrust state to [f_min, f_max] (f' = 0 while held at a limit); off: unclipped, as in the paper";
    F_MIN = 29: parameter Real "f_min" = 0.0, "Lowest thrust when limit_thrust is set", unit "N";
    F_MAX = 30: parameter Real "f_max" = 100.0, "Highest thrust when limit_thrust is set", unit "N";
    use [FRAME = 0, ROTOR_COUNT = 1, ROTOR_SPIN = 2, ARM_LENGTH = 26, K_F = 27, K_M = 28, ROTOR_AZIMUTH = 31]
        ROTORS.variables();

    // inputs: the plant's outputs
    use [P = 100, V = 103, R = 106, OMEGA = 115] STATE.inputs();
    // inputs: the reference's outputs
    use [P_D = 118, V_D = 121, A_D = 124, J_D = 127, S_D = 130] FLAT.inputs();

    // outputs, with their exact direct feedthrough
    F = 200: output Real "f",
        "Total thrust along -b3: the state of the dynamic extension, integrated from f' (no direct feedthrough)",
        unit "N";
    TAU = 201: output Real "tau"[3], "Control moment command, body frame, {body}", unit "N.m", feeds ALL;
    W_CMD = 204: output Real "w_cmd"[MAX_ROTORS],
        "Speed command of rotor {i} from the inverse allocation sqrt(max(T_i, 0)/k_f), T = A^+ [f; tau]; 0 beyond \
         the frame's rotors",
        unit "rad/s", feeds ALL;
    F_DOT = 212: output Real "f_dot",
        "Thrust rate f' = -alpha f + (R^T W) . e3 of the dynamic extension (0 while held at a limit)",
        unit "N/s", feeds W_DEPS;
    E_B = 213: output Real "e_b"[3], "Position error b~ = b - b_d, NED, {axis}", unit "m", feeds &["p", "p_d"];
    E_B_NORM = 216: output Real "e_b_norm", "Position error norm |b - b_d|", unit "m", feeds &["p", "p_d"];
    E_V = 217: output Real "e_v"[3], "Velocity error v~ = v - v_d, NED, {axis}", unit "m/s",
        feeds &["v", "v_d"];
    E_A = 220: output Real "e_a"[3],
        "Acceleration error a~ = g e3 - (f/m) R e3 - a_d (model, thrust state), NED, {axis}", unit "m/s2",
        feeds &["R", "a_d"];
    SIGMA = 223: output Real "sigma"[3], "v~ + alpha b~, NED, {axis}", unit "m/s",
        feeds &["p", "v", "p_d", "v_d"];
    SIGMA_DOT = 226: output Real "sigma_dot"[3], "a~ + alpha v~, NED, {axis}", unit "m/s2",
        feeds &["v", "R", "v_d", "a_d"];
    use [OMEGA_D = 229, OMEGA_D_DOT = 232] omega_d();
    E_OMEGA = 235: output Real "e_Omega"[3], "Angular-velocity error Omega - Omega^d, body frame, {body}",
        unit "rad/s", feeds E_OMEGA_DEPS;
    E_OMEGA_NORM = 238: output Real "e_Omega_norm", "Angular-velocity error norm |Omega - Omega^d|",
        unit "rad/s", feeds E_OMEGA_DEPS;
    V_ROT = 239: output Real "V_rot",
        "Lyapunov function V_rot = 1/2 e_Omega^T J e_Omega (seed 001, first talk, eq. 4)", unit "J",
        feeds E_OMEGA_DEPS;
    T_SETTLE = 240: output Real "T_settle",
        "Finite-time bound on the remaining settling time of e_Omega from V_rot: V_rot^(1-1/p) / ((1-1/p) \
         c^(1/p)), c = 2 lambda_min(L)/lambda_max(J)",
        unit "s", feeds E_OMEGA_DEPS;
    THRUST_ANGLE = 241: output Real "thrust_angle",
        "Angle between the body axis R e3 and g e3 - a_d, the direction that a~ = 0 needs (attitude error of the \
         translational loop)",
        unit "rad", feeds &["R", "a_d"];
}
