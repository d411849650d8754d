//! The variable table of the `wrench_estimator` FMU. Value references are pinned here. Input
//! names equal the `multirotor` outputs (v, R, omega) and inputs (f, tau: connect the
//! controller's outputs to both the plant and the estimator); output names equal the inputs of
//! the `hierarchical` and `passivity` controllers.

use fmu_export::{BODY, Variable, vector};

use crate::filter::MAX_ORDER;

const EULER: [&str; 3] = ["roll phi", "pitch theta", "yaw psi"];

/// Lee, Leok, McClamroch 2010 quadrotor inertia diagonal (seed 001).
pub const LEE_J: [f64; 3] = [0.0820, 0.0845, 0.1377];
/// Default force-channel bandwidth \[rad/s\]: four times the default 2.5 rad/s position loop
/// of the RPY controllers (seed 004: the estimator must be faster than the closed-loop
/// linear dynamics).
pub const DEFAULT_BANDWIDTH_FORCE: f64 = 10.0;
/// Default torque-channel bandwidth \[rad/s\] (the attitude loops' 20 rad/s).
pub const DEFAULT_BANDWIDTH_TORQUE: f64 = 20.0;

/// The default seed 004 gains K_1..K_r of a channel of bandwidth `w`: w 2^(i-1).
fn doubling(w: f64) -> [f64; MAX_ORDER] {
    std::array::from_fn(|i| w * f64::powi(2.0, i as i32))
}

/// Outputs `name[1..=3]` whose elements depend on different inputs, `feeds[i]` (the macro's
/// `feeds` gives every element of an array the same list).
fn outputs_each(
    vr: u32,
    name: &str,
    unit: &'static str,
    desc: impl Fn(usize) -> String,
    feeds: [&[&str]; 3],
) -> Vec<Variable> {
    vector(vr, name, 3, |vr, n, i| {
        Variable::output(vr, n, &desc(i)).unit(unit).feedthrough(feeds[i])
    })
}

// Direct feedthrough: the momentum and the model rate at the current sample. The force reads
// v[i] and R[i,3]. In the RPY formulation the roll components read omega only (column 1 of Q is
// e1 and Q' e1 = 0), the others also the third row of R (roll and pitch); the coordinate-free
// formulation's body torque reads omega only (a subset of the declaration).
const ANG: &[&str] = &["R[3,1]", "R[3,2]", "R[3,3]", "omega[1]", "omega[2]", "omega[3]"];
const ANG_FEEDS: [&[&str]; 3] = [&["omega[1]", "omega[2]", "omega[3]"], ANG, ANG];

fmu_export::variables! {
    M = 0: parameter Real "m" = 4.34, "Vehicle mass of the model (default: Lee et al. 2010 quadrotor)",
        unit "kg", min 1e-9;
    G = 1: parameter Real "g" = 9.81, "Gravitational acceleration along +e3 (down) of the model",
        unit "m/s2", min 0.0;
    J = 2: parameter Real "J"[3, 3] = [[LEE_J[0], 0.0, 0.0], [0.0, LEE_J[1], 0.0], [0.0, 0.0, LEE_J[2]]],
        "Inertia tensor of the model, body frame, element ({i},{j}); symmetric positive definite", unit "kg.m2";
    ORDER = 0: parameter Integer "order" = 1,
        "Estimator order r: each channel is G(s) = c_0/(s^r + c_{r-1} s^{r-1} + ... + c_0) (seed 004)",
        min 1.0, max MAX_ORDER as f64;
    POLES = 1: parameter Integer "poles" = 0,
        "Gains: 0 every pole at -bandwidth, (s + w)^r; 1 Butterworth with cutoff bandwidth; 2 the seed's K_1..K_r \
         from k_force[i], k_torque[i]",
        min 0.0, max 2.0;
    FORMULATION = 2: parameter Integer "formulation" = 0,
        "Momentum: 0 RPY model q = [m v; M(eta) eta'] (seed 004), 1 coordinate-free q = [m v; J omega] (seed 004: \
         the same estimator from the coordinate-free model)",
        min 0.0, max 1.0;
    BANDWIDTH_FORCE = 11: parameter Real "bandwidth_force" = DEFAULT_BANDWIDTH_FORCE,
        "Pole magnitude of the force channels (poles = 0 or 1); order 1: G(s) = w/(s + w), time constant 1/w",
        unit "rad/s", min 0.0;
    BANDWIDTH_TORQUE = 12: parameter Real "bandwidth_torque" = DEFAULT_BANDWIDTH_TORQUE,
        "Pole magnitude of the torque channels (poles = 0 or 1)", unit "rad/s", min 0.0;
    K_FORCE = 13: parameter Real "k_force"[MAX_ORDER] = doubling(DEFAULT_BANDWIDTH_FORCE),
        "Seed 004 gain K_{i} of the force channels (poles = 2; the first r are used; default w 2^(i-1), \
         Hurwitz for every order)",
        unit "1/s", min 0.0;
    K_TORQUE = 19: parameter Real "k_torque"[MAX_ORDER] = doubling(DEFAULT_BANDWIDTH_TORQUE),
        "Seed 004 gain K_{i} of the torque channels (poles = 2; the first r are used; default w 2^(i-1), \
         Hurwitz for every order)",
        unit "1/s", min 0.0;

    V = 100: input Real "v"[3] = 0.0, "Measured velocity, NED, {axis}", unit "m/s";
    R = 103: input Real "R"[3, 3] = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
        "Measured attitude world_from_body, element ({i},{j})";
    OMEGA = 112: input Real "omega"[3] = 0.0, "Measured angular velocity, body frame, {body}", unit "rad/s";
    F = 115: input Real "f" = 0.0, "Applied total thrust along -b3 (the command sent to the plant over the coming step)",
        unit "N";
    TAU = 116: input Real "tau"[3] = 0.0, "Applied control torque, body frame, {body}", unit "N.m";

    F_EXT_HAT = 200: output Real "f_ext_hat"[3], "Estimated external force, world frame, {axis}", unit "N",
        feeds &["v[{i}]", "R[{i},3]"];
    use [TAU_EXT_HAT = 203] outputs_each(TAU_EXT_HAT, "tau_ext_hat", "N.m",
        |i| format!("Estimated external torque, body frame, {}", BODY[i]), ANG_FEEDS);
    use [TAU_E_HAT = 206] outputs_each(TAU_E_HAT, "tau_e_hat", "N.m",
        |i| format!("Estimated external generalised torque of the RPY model, Q(eta)^T tau_ext, {} component", EULER[i]),
        ANG_FEEDS);
}
