//! The variables of the `multirotor` FMU, one declaration each ([`fmu_export::variables!`]).
//! Value references are pinned: they are the interface that scenarios and users rely on.

use plant_physics::rotors::{IRIS_ARM_LENGTH, IRIS_ROTORS};

/// Lee, Leok, McClamroch 2010 quadrotor (REFERENCE.md).
const LEE_J: [f64; 3] = [0.0820, 0.0845, 0.1377];

/// The rotor-frame parameter block, shared by the plant and the controllers that command its
/// rotors ([`crate::rotor_params`]).
pub const ROTORS: crate::rotor_params::RotorVrs = crate::rotor_params::RotorVrs {
    frame: vr::FRAME,
    rotor_count: vr::ROTOR_COUNT,
    rotor_spin: vr::ROTOR_SPIN,
    arm_length: vr::ARM_LENGTH,
    k_f: vr::K_F,
    k_m: vr::K_M,
    rotor_azimuth: vr::ROTOR_AZIMUTH,
};

/// The wrench inputs the accelerations depend on directly.
const WRENCH_DEPS: &[&str] = &["f", "f_ext"];

fmu_export::variables! {
    M = 0: parameter Real "m" = 4.34, "Vehicle mass (default: Lee et al. 2010 quadrotor)", unit "kg", min 1e-9;
    G = 1: parameter Real "g" = 9.81, "Gravitational acceleration along +e3 (down); zero allowed",
        unit "m/s2", min 0.0;
    J = 2: parameter Real "J"[3, 3] = [[LEE_J[0], 0.0, 0.0], [0.0, LEE_J[1], 0.0], [0.0, 0.0, LEE_J[2]]],
        "Inertia tensor about the centre of mass, body frame, element ({i},{j}); symmetric positive definite",
        unit "kg.m2";
    P0 = 11: parameter Real "p0"[3] = 0.0, "Initial position, NED, {axis}", unit "m";
    V0 = 14: parameter Real "v0"[3] = 0.0, "Initial velocity, NED, {axis}", unit "m/s";
    R0 = 17: parameter Real "R0"[3, 3] = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        "Initial attitude world_from_body, element ({i},{j}); orthonormal within 1e-9 with det +1";
    OMEGA0 = 26: parameter Real "omega0"[3] = 0.0, "Initial angular velocity, body frame, {body}", unit "rad/s";
    B = 29: tunable Real "b"[3] = 0.0, "Constant disturbance force, world frame, {axis} (seed 002 eq. 1)", unit "N";
    THETA = 32: tunable Real "theta"[3] = 0.0, "Constant disturbance torque, body frame, {body} (seed 002 eq. 1)",
        unit "N.m";
    H_MAX = 35: parameter Real "h_max" = 1e-3,
        "Longest internal integration step; each communication step is split into equal substeps no longer than this",
        unit "s", min 1e-6;
    ACTUATION = 0: parameter Integer "actuation" = 0,
        "Actuation mode: 0 wrench (inputs f, tau), 1 rotors (inputs w_cmd[i] through motors and the allocation matrix)",
        min 0.0, max 1.0;
    use [FRAME = 1, ROTOR_COUNT = 2, ROTOR_SPIN = 3, ARM_LENGTH = 36, K_F = 37, K_M = 38, ROTOR_AZIMUTH = 43]
        ROTORS.variables();
    W_MIN = 39: parameter Real "w_min" = 0.0, "Lowest rotor speed (commands are clamped)", unit "rad/s", min 0.0;
    W_MAX = 40: parameter Real "w_max" = IRIS_ROTORS.w_max,
        "Highest rotor speed (commands are clamped; default: iris, RotorS)", unit "rad/s", min 0.0;
    TAU_UP = 41: parameter Real "tau_up" = IRIS_ROTORS.tau_up, "Motor time constant while speeding up",
        unit "s", min 1e-9;
    TAU_DOWN = 42: parameter Real "tau_down" = IRIS_ROTORS.tau_down, "Motor time constant while slowing down",
        unit "s", min 1e-9;
    LIMIT_THRUST = 0: parameter Boolean "limit_thrust" = false,
        "Wrench mode: clamp the thrust input to [f_min, f_max]; off applies f as given, negative too";
    F_MIN = 51: parameter Real "f_min" = 0.0, "Lowest thrust when limit_thrust is set", unit "N";
    F_MAX = 52: parameter Real "f_max" = 100.0, "Highest thrust when limit_thrust is set", unit "N";
    GROUND_EFFECT = 1: parameter Boolean "ground_effect" = false, "Scale the thrust by the ground-effect ratio";
    GROUND_MODEL = 11: parameter Integer "ground_model" = 0,
        "Ground-effect model: 0 single rotor (Cheeseman-Bennett), 1 multirotor (Sanchez-Cuevas, Heredia, Ollero 2017)",
        min 0.0, max 1.0;
    ROTOR_RADIUS = 53: parameter Real "rotor_radius" = 0.12, "Rotor radius R for ground and ceiling effect",
        unit "m", min 1e-9;
    GROUND_Z = 54: parameter Real "ground_z" = 0.0,
        "Down coordinate of the ground plane (height above ground is ground_z - p[3])", unit "m";
    GE_D = 55: parameter Real "ge_d" = std::f64::consts::SQRT_2 * IRIS_ARM_LENGTH,
        "Multirotor ground effect: distance between adjacent rotor centres d", unit "m", min 0.0;
    GE_B = 56: parameter Real "ge_b" = IRIS_ARM_LENGTH,
        "Multirotor ground effect: distance b from a rotor centre to the body centre", unit "m", min 0.0;
    GE_KB = 57: parameter Real "ge_kb" = 0.0, "Multirotor ground effect: body-lift coefficient K_b (0: seed 004 form)",
        min 0.0;
    CEILING_EFFECT = 2: parameter Boolean "ceiling_effect" = false, "Scale the thrust by the ceiling-effect ratio";
    CEILING_Z = 58: parameter Real "ceiling_z" = -3.0,
        "Down coordinate of the ceiling plane (distance below it is p[3] - ceiling_z)", unit "m";
    CE_K1 = 59: parameter Real "ce_k1" = 3.0, "Ceiling effect k1 (seed 004; to be tuned, no published default)",
        min 1e-9;
    CE_K2 = 60: parameter Real "ce_k2" = 0.0, "Ceiling effect k2 (seed 004; to be tuned, no published default)",
        unit "m";
    EFFECT_MAX_RATIO = 61: parameter Real "effect_max_ratio" = 2.0,
        "Cap of the ground/ceiling thrust ratio near the formulas' singularity", min 1.0;

    F = 100: input Real "f" = 0.0, "Total thrust along -b3 (wrench mode)", unit "N";
    TAU = 101: input Real "tau"[3] = 0.0, "Control torque, body frame, {body} (wrench mode)", unit "N.m";
    F_EXT = 104: input Real "f_ext"[3] = 0.0, "External force, world frame, {axis}", unit "N";
    TAU_EXT = 107: input Real "tau_ext"[3] = 0.0, "External torque, body frame, {body}", unit "N.m";
    W_CMD = 110: input Real "w_cmd"[8] = 0.0, "Speed command of rotor {i} (rotor mode)", unit "rad/s";

    P = 200: output Real "p"[3], "Position of the centre of mass, NED, {axis}", unit "m";
    V = 203: output Real "v"[3], "Velocity, NED, {axis}", unit "m/s";
    R = 206: output Real "R"[3, 3], "Attitude world_from_body, element ({i},{j})";
    Q = 215: output Real "q"[4], "Attitude quaternion, scalar first (w, x, y, z), w >= 0: {label}",
        labels &["w (scalar part)", "x", "y", "z"];
    EULER = 219: output Real "euler"[3], "Euler angle ZYX, R = Rz(psi) Ry(theta) Rx(phi): {label}",
        labels &["roll phi", "pitch theta", "yaw psi"], unit "rad";
    OMEGA = 222: output Real "omega"[3], "Angular velocity, body frame, {body}", unit "rad/s";
    A = 225: output Real "a"[3], "Acceleration, NED, {axis}", unit "m/s2", feeds WRENCH_DEPS;
    F_SPECIFIC = 228: output Real "f_specific"[3],
        "Specific force (accelerometer reading R^T (a - g e3)), body frame, {body}", unit "m/s2", feeds WRENCH_DEPS;
    F_APPLIED = 231: output Real "f_applied", "Thrust acting on the body after limits and ground/ceiling effect",
        unit "N", feeds &["f"];
    TAU_APPLIED = 232: output Real "tau_applied"[3], "Actuator torque acting on the body (input or rotors), {body}",
        unit "N.m", feeds &["tau[{i}]"];
    THRUST_RATIO = 235: output Real "thrust_ratio", "Ground/ceiling-effect thrust ratio in effect (1 when off)";
    W_ROTOR = 236: output Real "w_rotor"[8], "Speed of rotor {i} (rotor mode; 0 otherwise)", unit "rad/s";
}
