//! The variables of the `auv6` FMU, one declaration each ([`fmu_export::variables!`]). Value
//! references are pinned: they are the interface that scenarios, controllers and users rely on.
//!
//! The damping coefficients `d_lin`, `d_quad` are built by hand and enter with `use`: their
//! descriptions name each DOF by symbol and by name, two texts per element where a declaration
//! has one `{label}`.

use fmu_export::{Variable, vector};
use marine::remus::{self, Fins, Propeller};
use marine::thrusters::{self, MAX_THRUSTERS};
use nalgebra::{SMatrix, SVector};

/// Symbol and name of each DOF of nu and tau.
const DOF: [(&str, &str); 6] = [
    ("u", "surge"),
    ("v", "sway"),
    ("w", "heave"),
    ("p", "roll rate"),
    ("q", "pitch rate"),
    ("r", "yaw rate"),
];
/// The generalized forces, for `{label}`.
const FORCE: &[&str] = &[
    "X (surge force)",
    "Y (sway force)",
    "Z (heave force)",
    "K (roll moment)",
    "M (pitch moment)",
    "N (yaw moment)",
];
/// The DOF names, for `{label}`.
const DOF_NAME: &[&str] = &["surge", "sway", "heave", "roll rate", "pitch rate", "yaw rate"];
/// Symbol (name) of each DOF, for `{label}`.
const DOF_SYMBOL: &[&str] = &[
    "u (surge)",
    "v (sway)",
    "w (heave)",
    "p (roll rate)",
    "q (pitch rate)",
    "r (yaw rate)",
];
/// The water-relative velocities, for `{label}`.
const DOF_RELATIVE: &[&str] = &[
    "u_r = u - u_c",
    "v_r = v - v_c",
    "w_r = w - w_c",
    "p_r = p - p_c",
    "q_r = q - q_c",
    "r_r = r - r_c",
];
/// The accelerations, for `{label}`.
const DOF_RATE: &[&str] = &[
    "du/dt (surge)",
    "dv/dt (sway)",
    "dw/dt (heave)",
    "dp/dt (roll rate)",
    "dq/dt (pitch rate)",
    "dr/dt (yaw rate)",
];
/// Units of a velocity over the 6 DOF.
const VELOCITY: &[&str] = &["m/s", "m/s", "m/s", "rad/s", "rad/s", "rad/s"];
/// Units of a generalized force.
const FORCE_UNIT: &[&str] = &["N", "N", "N", "N.m", "N.m", "N.m"];
/// Units of an acceleration over the 6 DOF.
const ACCELERATION: &[&str] = &["m/s2", "m/s2", "m/s2", "rad/s2", "rad/s2", "rad/s2"];
/// Units of a 6x6 inertia-like matrix (`M_A`), row-major.
#[rustfmt::skip]
const INERTIA: &[&str] = &[
    "kg", "kg", "kg", "kg.m", "kg.m", "kg.m",
    "kg", "kg", "kg", "kg.m", "kg.m", "kg.m",
    "kg", "kg", "kg", "kg.m", "kg.m", "kg.m",
    "kg.m", "kg.m", "kg.m", "kg.m2", "kg.m2", "kg.m2",
    "kg.m", "kg.m", "kg.m", "kg.m2", "kg.m2", "kg.m2",
    "kg.m", "kg.m", "kg.m", "kg.m2", "kg.m2", "kg.m2",
];

/// `row[i]` for every element (i, j) of the 6 x MAX_THRUSTERS matrix `L`, row-major.
const fn l_rows(row: [&'static str; 6]) -> [&'static str; 6 * MAX_THRUSTERS] {
    let mut out = [""; 6 * MAX_THRUSTERS];
    let mut k = 0;
    while k < out.len() {
        out[k] = row[k / MAX_THRUSTERS];
        k += 1;
    }
    out
}
/// The force of each row of `L`, for `{label}`.
const L_FORCE: &[&str] = &l_rows(["X", "Y", "Z", "K", "M", "N"]);
/// Units of `L`: force per newton (none), moment per newton (m).
const L_UNIT: &[&str] = &l_rows(["", "", "", "m", "m", "m"]);
/// The ZYX Euler angles, for `{label}`.
const EULER_ANGLES: &[&str] = &["roll phi", "pitch theta", "yaw psi"];
/// The quaternion components, for `{label}`.
const QUAT: &[&str] = &["w (scalar part)", "x", "y", "z"];

/// Distance of the thrusters of the default 8-thruster layout from the body axes \[m\].
pub const THRUSTER_ARM: f64 = 0.25;

/// A vector over the 6 DOF, `units[0]` on the linear, `units[1]` on the angular ones.
fn dof(vr: u32, base: &str, units: [&'static str; 2], f: impl Fn(u32, &str, usize) -> Variable) -> Vec<Variable> {
    vector(vr, base, 6, |vr, n, i| f(vr, n, i).unit(units[i / 3]))
}

/// The elements of a vector, as start values.
fn elems<const N: usize>(v: &SVector<f64, N>) -> [f64; N] {
    std::array::from_fn(|i| v[i])
}

/// The rows of a matrix, as start values.
fn row_major<const R: usize, const C: usize>(m: &SMatrix<f64, R, C>) -> [[f64; C]; R] {
    std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)]))
}

fmu_export::variables! {
    M = 0: parameter Real "m" = remus::vehicle().m, "Vehicle mass (default: REMUS 100, 4/3 pi rho a b^2)",
        unit "kg", min 1e-9;
    W = 1: parameter Real "W" = remus::vehicle().w,
        "Weight W = m g, acting down at the centre of gravity (default: REMUS 100, m g with g = 9.81)", unit "N";
    B = 2: parameter Real "B" = remus::vehicle().b,
        "Buoyancy, acting up at the centre of buoyancy (default: REMUS 100, neutral B = W)", unit "N";
    R_G = 3: parameter Real "r_g"[3] = elems(&remus::vehicle().r_g),
        "Centre of gravity from the body origin CO, body frame, {body} (default: REMUS 100, 0.02 m below CO)",
        unit "m";
    R_B = 6: parameter Real "r_b"[3] = elems(&remus::vehicle().r_b),
        "Centre of buoyancy from CO, body frame, {body} (default: at CO)", unit "m";
    I_G = 9: parameter Real "I_g"[3, 3] = row_major(&remus::inertia_cg()),
        "Inertia tensor about the centre of gravity, body axes, element ({i},{j}); symmetric positive definite; \
         the model transfers it to CO (default: REMUS 100 spheroid)",
        unit "kg.m2";
    M_A = 18: parameter Real "M_A"[6, 6] = row_major(&remus::added_mass()),
        "Added-mass matrix M_A = -[X_u' ...] (seed 003), element ({i},{j}); symmetric (default: REMUS 100 diagonal)",
        units INERTIA;
    use [D_LIN = 54] dof(D_LIN, "d_lin", ["N.s/m", "N.m.s/rad"], |vr, n, i| {
        let (s, name) = DOF[i];
        let d = format!(
            "Linear damping coefficient of {name} ({s}), >= 0: acts as -d_lin exp(-d_decay U_r) {s}_r (default: \
             REMUS 100 low-speed damping)"
        );
        Variable::parameter(vr, n, &d, remus::vehicle().damping.linear[i]).min(0.0)
    });
    use [D_QUAD = 60] dof(D_QUAD, "d_quad", ["N.s2/m2", "N.m.s2/rad2"], |vr, n, i| {
        let (s, name) = DOF[i];
        let d = format!(
            "Quadratic damping coefficient of {name} ({s}), >= 0: acts as -d_quad |{s}_r| {s}_r (default: REMUS 100 \
             surge drag 1/2 rho S CD0, crossflow drag)"
        );
        Variable::parameter(vr, n, &d, remus::vehicle().damping.quadratic[i]).min(0.0)
    });
    D_DECAY = 66: parameter Real "d_decay"[6] = elems(&remus::vehicle().damping.decay),
        "Speed decay rate k of the linear {label} damping, d_lin exp(-k U_r), >= 0; 0 keeps it constant (default: \
         REMUS 100, 3 s/m on surge, sway, yaw)",
        unit "s/m", min 0.0, labels DOF_NAME;
    H_MAX = 72: parameter Real "h_max" = 0.005,
        "Longest internal RK4 step; each communication step is split into equal substeps no longer than this",
        unit "s", min 1e-6;
    P0 = 73: parameter Real "p0"[3] = 0.0, "Initial position of CO, NED, {axis}", unit "m";
    EULER0 = 76: parameter Real "euler0"[3] = 0.0,
        "Initial attitude, ZYX Euler angle R = Rz(psi) Ry(theta) Rx(phi): {label}", unit "rad", labels EULER_ANGLES;
    NU0 = 79: parameter Real "nu0"[6] = 0.0, "Initial body velocity {label}, FRD body frame",
        units VELOCITY, labels DOF_SYMBOL;
    // current
    V_C = 90: parameter Real "V_c" = 0.0, "Mean ocean current speed (horizontal), >= 0", unit "m/s", min 0.0;
    BETA_C = 91: parameter Real "beta_c" = 0.0,
        "Mean direction the current flows TOWARDS, from north towards east (0: current flows north)", unit "rad";
    GM_MU = 92: parameter Real "gm_mu" = 0.01,
        "Gauss-Markov current (current_mode = 1): inverse correlation time mu of V' + mu V = w, > 0",
        unit "1/s", min 0.0;
    GM_SIGMA = 93: parameter Real "gm_sigma" = 0.05,
        "Gauss-Markov current: stationary standard deviation of the speed about V_c", unit "m/s", min 0.0;
    V_C_MAX = 94: parameter Real "V_c_max" = 2.0, "Gauss-Markov current: the speed is clamped to [0, V_c_max]",
        unit "m/s", min 0.0;
    V_C_AMP = 95: parameter Real "V_c_amp" = 0.0,
        "Sinusoidal current (current_mode = 2): speed amplitude, V_c(t) = V_c + V_c_amp sin(2 pi t/V_c_period)",
        unit "m/s";
    V_C_PERIOD = 96: parameter Real "V_c_period" = 600.0, "Sinusoidal current: period of the speed variation, > 0",
        unit "s", min 1e-9;
    BETA_C_AMP = 97: parameter Real "beta_c_amp" = 0.0,
        "Sinusoidal current: direction amplitude, beta_c(t) = beta_c + beta_c_amp sin(2 pi t/beta_c_period)",
        unit "rad";
    BETA_C_PERIOD = 98: parameter Real "beta_c_period" = 600.0,
        "Sinusoidal current: period of the direction variation, > 0", unit "s", min 1e-9;
    // torpedo actuation
    RHO = 100: parameter Real "rho" = Propeller::REMUS100.rho,
        "Water density for the propeller and fin forces (default: sea water, REMUS 100)", unit "kg/m3", min 1e-9;
    D_PROP = 101: parameter Real "D_prop" = Propeller::REMUS100.diameter,
        "Propeller diameter (torpedo mode; default: REMUS 100)", unit "m", min 1e-9;
    KT_0 = 102: parameter Real "kt_0" = Propeller::REMUS100.kt_0,
        "Thrust coefficient K_T at advance number J = 0 (Wageningen fit, REMUS 100)";
    KT_MAX = 103: parameter Real "kt_max" = Propeller::REMUS100.kt_max,
        "Thrust coefficient K_T at J = J_max; K_T is linear in J between";
    KQ_0 = 104: parameter Real "kq_0" = Propeller::REMUS100.kq_0,
        "Torque coefficient K_Q at J = 0 (roll moment rho D^5 K_Q n|n|; 0 removes the propeller roll moment)";
    KQ_MAX = 105: parameter Real "kq_max" = Propeller::REMUS100.kq_max, "Torque coefficient K_Q at J = J_max";
    J_MAX = 106: parameter Real "J_max" = Propeller::REMUS100.j_max,
        "Advance number of the second point of the K_T, K_Q fits, > 0", min 1e-9;
    T_PROP = 107: parameter Real "t_prop" = Propeller::REMUS100.thrust_deduction,
        "Thrust deduction t: surge force (1 - t) T";
    WAKE = 108: parameter Real "wake" = Propeller::REMUS100.wake,
        "Wake fraction w: advance speed V_a = (1 - w) u_r (0.056: V_a = 0.944 u_r)";
    N_MAX = 109: parameter Real "n_max" = remus::N_MAX,
        "Largest shaft speed magnitude (1525 rpm); n_cmd is clamped to [-n_max, n_max]", unit "rad/s", min 0.0;
    T_N = 110: parameter Real "T_n" = remus::T_N, "Shaft speed time constant, n' = (n_cmd - n)/T_n",
        unit "s", min 1e-9;
    N0 = 111: parameter Real "n0" = 0.0, "Initial shaft speed (torpedo mode)", unit "rad/s";
    FIN_AREA = 112: parameter Real "fin_area" = Fins::REMUS100.area,
        "Area of ONE tail fin; the rudder and the stern planes are pairs of fins", unit "m2", min 0.0;
    CL_RUDDER = 113: parameter Real "cl_rudder" = Fins::REMUS100.cl_rudder,
        "Rudder lift coefficient per rad of deflection";
    CL_STERN = 114: parameter Real "cl_stern" = Fins::REMUS100.cl_stern,
        "Stern-plane lift coefficient per rad of deflection";
    X_FIN = 115: parameter Real "x_fin" = Fins::REMUS100.x,
        "Longitudinal position of the fins from CO (negative: aft)", unit "m";
    DELTA_MAX = 116: parameter Real "delta_max" = remus::DELTA_MAX,
        "Fin angle limit (15 deg); commands are clamped to [-delta_max, delta_max]", unit "rad", min 0.0;
    T_DELTA = 117: parameter Real "T_delta" = remus::T_DELTA,
        "Fin time constant, delta' = (delta_cmd - delta)/T_delta before the rate limit", unit "s", min 1e-9;
    DELTA_RATE_MAX = 118: parameter Real "delta_rate_max" = remus::DELTA_RATE_MAX,
        "Fin rate limit |delta'| (60 deg/s, an assumption)", unit "rad/s", min 1e-9;
    // thrusters
    F_THR_MAX = 120: parameter Real "f_thr_max" = 100.0,
        "Thruster mode: each thrust f_thr[j] is clamped to [-f_thr_max, f_thr_max]", unit "N", min 0.0;
    L = 121: parameter Real "L"[6, MAX_THRUSTERS] = row_major(&thrusters::eight_thruster_layout(THRUSTER_ARM)),
        format!(
            "Thruster configuration matrix T = L U (seed 003): {{label}} per newton of thruster {{j}} (default: \
             8-thruster layout, arm {THRUSTER_ARM} m)"
        ),
        units L_UNIT, labels L_FORCE;
    ACTUATION = 0: parameter Integer "actuation" = 2,
        "Actuation: 0 generalized force (inputs tau[i]), 1 thrusters (inputs f_thr[j], tau = L f_thr), \
         2 torpedo (inputs n_cmd, delta_r_cmd, delta_s_cmd; REMUS 100 propeller and fins)",
        min 0.0, max 2.0;
    CURRENT_MODE = 1: parameter Integer "current_mode" = 0,
        "Internal current: 0 constant (V_c, beta_c), 1 first-order Gauss-Markov speed (seeded), 2 sinusoidal",
        min 0.0, max 2.0;
    CURRENT_SEED = 2: parameter Integer "current_seed" = 1,
        "Seed of the Gauss-Markov current's random numbers (same seed and steps: same run)";
    THRUSTER_COUNT = 3: parameter Integer "thruster_count" = 8,
        "Number of thrusters used in thruster mode: columns 1..thruster_count of L", min 1.0, max 8.0;
    MUNK_MOMENT = 0: parameter Boolean "munk_moment" = false,
        "Keep the Munk-moment entries of C_A (full seed-003 matrix). false (default, as Fossen's remus100.py): they \
         and their skew partners are removed, which keeps the hull without lifting fins open-loop stable in pitch \
         and yaw";

    // inputs
    TAU = 200: input Real "tau"[6] = 0.0, "Generalized control force {label}, body frame about CO (actuation = 0)",
        units FORCE_UNIT, labels FORCE;
    TAU_D = 206: input Real "tau_d"[6] = 0.0,
        "Disturbance generalized force {label}, body frame about CO (every actuation mode)",
        units FORCE_UNIT, labels FORCE;
    F_THR = 212: input Real "f_thr"[8] = 0.0, "Thrust of thruster {i} along its direction (actuation = 1)", unit "N";
    N_CMD = 220: input Real "n_cmd" = 0.0, "Propeller shaft speed command (actuation = 2); 1525 rpm = 159.7 rad/s",
        unit "rad/s";
    DELTA_R_CMD = 221: input Real "delta_r_cmd" = 0.0,
        "Rudder angle command (actuation = 2); > 0 turns the bow to starboard (yaw moment N > 0)", unit "rad";
    DELTA_S_CMD = 222: input Real "delta_s_cmd" = 0.0,
        "Stern-plane angle command (actuation = 2); > 0 pitches the bow up (pitch moment M > 0)", unit "rad";
    V_C_IN = 223: input Real "v_c"[3] = 0.0,
        "Additional ocean current velocity, NED, {axis} (added to the internal current; rate taken as 0)", unit "m/s";

    // outputs
    P = 300: output Real "p"[3], "Position of the body origin CO, NED, {axis}", unit "m";
    Q = 303: output Real "q"[4],
        "Attitude quaternion world_from_body (NED from FRD), scalar first (w, x, y, z), w >= 0: {label}",
        labels QUAT;
    EULER = 307: output Real "euler"[3],
        "Euler angle ZYX, R = Rz(psi) Ry(theta) Rx(phi), from the quaternion (roll, yaw in [-pi, pi]): {label}",
        unit "rad", labels EULER_ANGLES;
    NU = 310: output Real "nu"[6], "Body velocity {label} relative to the earth, FRD body frame",
        units VELOCITY, labels DOF_SYMBOL;
    NU_R = 316: output Real "nu_r"[6], "Velocity relative to the water {label}, body frame",
        units VELOCITY, labels DOF_RELATIVE, feeds &["v_c"];
    V_WORLD = 322: output Real "v_world"[3], "Velocity of CO over ground, NED (R nu1), {axis}", unit "m/s";
    V_CURRENT = 325: output Real "v_current"[3], "Total ocean current acting (internal model + input v_c), NED, {axis}",
        unit "m/s", feeds &["v_c[{i}]"];
    NU_DOT = 328: output Real "nu_dot"[6], "Body acceleration {label}, body frame",
        units ACCELERATION, labels DOF_RATE, feeds &["tau", "tau_d", "f_thr", "v_c"];
    TAU_C = 334: output Real "tau_c"[6], "Actuator generalized force {label} acting (tau, L f_thr, or propeller + fins)",
        units FORCE_UNIT, labels FORCE, feeds &["tau[{i}]", "f_thr", "v_c"];
    U = 340: output Real "U", "Speed over ground |nu1|", unit "m/s";
    U_R = 341: output Real "U_r", "Speed through the water |nu1_r|", unit "m/s", feeds &["v_c"];
    N = 342: output Real "n", "Propeller shaft speed (torpedo mode; 0 otherwise)", unit "rad/s";
    DELTA_R = 343: output Real "delta_r", "Rudder angle (torpedo mode; 0 otherwise)", unit "rad";
    DELTA_S = 344: output Real "delta_s", "Stern-plane angle (torpedo mode; 0 otherwise)", unit "rad";
    THRUST = 345: output Real "thrust", "Propeller thrust T before thrust deduction (torpedo mode; 0 otherwise)",
        unit "N", feeds &["v_c"];
    ENERGY = 346: output Real "energy",
        "Mechanical energy 1/2 nu^T M nu + (B - W) p_down + e3^T R (B r_b - W r_g) (kinetic with added mass, plus \
         potential)",
        unit "J";
}
