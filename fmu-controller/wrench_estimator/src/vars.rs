//! The variable table of the `wrench_estimator` FMU. Value references are pinned here. Input
//! names equal the `multirotor` outputs (v, R, omega) and inputs (f, tau: connect the
//! controller's outputs to both the plant and the estimator); output names equal the inputs of
//! the `hierarchical` and `passivity` controllers.

use fmu_export::{Variable, matrix3, vector};

use crate::filter::MAX_ORDER;

/// Value references (per base type).
pub mod vr {
    // Real parameters
    pub const M: u32 = 0;
    pub const G: u32 = 1;
    pub const J: u32 = 2; // 2..=10
    pub const BANDWIDTH_FORCE: u32 = 11;
    pub const BANDWIDTH_TORQUE: u32 = 12;
    pub const K_FORCE: u32 = 13; // 13..=18
    pub const K_TORQUE: u32 = 19; // 19..=24
    // Real inputs
    pub const V: u32 = 100;
    pub const R: u32 = 103; // 103..=111
    pub const OMEGA: u32 = 112;
    pub const F: u32 = 115;
    pub const TAU: u32 = 116;
    // Real outputs
    pub const F_EXT_HAT: u32 = 200;
    pub const TAU_EXT_HAT: u32 = 203;
    pub const TAU_E_HAT: u32 = 206;
    // Integer parameters
    pub const ORDER: u32 = 0;
    pub const POLES: u32 = 1;
    pub const FORMULATION: u32 = 2;
}

const AXES: [&str; 3] = ["north (world x)", "east (world y)", "down (world z)"];
const BODY: [&str; 3] = ["forward (body x)", "right (body y)", "down (body z)"];
const EULER: [&str; 3] = ["roll phi", "pitch theta", "yaw psi"];

/// Lee, Leok, McClamroch 2010 quadrotor inertia diagonal (seed 001).
pub const LEE_J: [f64; 3] = [0.0820, 0.0845, 0.1377];
/// Default force-channel bandwidth \[rad/s\]: four times the default 2.5 rad/s position loop
/// of the RPY controllers (seed 004: the estimator must be faster than the closed-loop
/// linear dynamics).
pub const DEFAULT_BANDWIDTH_FORCE: f64 = 10.0;
/// Default torque-channel bandwidth \[rad/s\] (the attitude loops' 20 rad/s).
pub const DEFAULT_BANDWIDTH_TORQUE: f64 = 20.0;

/// The table.
pub fn table() -> Vec<Variable> {
    use vr::*;
    let mut t = vec![
        Variable::parameter(
            M,
            "m",
            "Vehicle mass of the model (default: Lee et al. 2010 quadrotor)",
            4.34,
        )
        .unit("kg")
        .min(1e-9),
        Variable::parameter(G, "g", "Gravitational acceleration along +e3 (down) of the model", 9.81)
            .unit("m/s2")
            .min(0.0),
    ];
    t.extend(matrix3(J, "J", |vr, n, i, j| {
        Variable::parameter(
            vr,
            n,
            &format!(
                "Inertia tensor of the model, body frame, element ({},{}); symmetric positive definite",
                i + 1,
                j + 1
            ),
            if i == j { LEE_J[i] } else { 0.0 },
        )
        .unit("kg.m2")
    }));
    t.push(
        Variable::parameter(
            ORDER,
            "order",
            "Estimator order r: each channel is G(s) = c_0/(s^r + c_{r-1} s^{r-1} + ... + c_0) (seed 004)",
            1,
        )
        .min(1.0)
        .max(MAX_ORDER as f64),
    );
    t.push(
        Variable::parameter(
            POLES,
            "poles",
            "Gains: 0 every pole at -bandwidth, (s + w)^r; 1 Butterworth with cutoff bandwidth; 2 the seed's K_1..K_r \
             from k_force[i], k_torque[i]",
            0,
        )
        .min(0.0)
        .max(2.0),
    );
    t.push(
        Variable::parameter(
            FORMULATION,
            "formulation",
            "Momentum: 0 RPY model q = [m v; M(eta) eta'] (seed 004), 1 coordinate-free q = [m v; J omega] (seed 004: \
             the same estimator from the coordinate-free model)",
            0,
        )
        .min(0.0)
        .max(1.0),
    );
    t.push(
        Variable::parameter(
            BANDWIDTH_FORCE,
            "bandwidth_force",
            "Pole magnitude of the force channels (poles = 0 or 1); order 1: G(s) = w/(s + w), time constant 1/w",
            DEFAULT_BANDWIDTH_FORCE,
        )
        .unit("rad/s")
        .min(0.0),
    );
    t.push(
        Variable::parameter(
            BANDWIDTH_TORQUE,
            "bandwidth_torque",
            "Pole magnitude of the torque channels (poles = 0 or 1)",
            DEFAULT_BANDWIDTH_TORQUE,
        )
        .unit("rad/s")
        .min(0.0),
    );
    t.extend(vector(K_FORCE, "k_force", MAX_ORDER as u32, |vr, n, i| {
        Variable::parameter(
            vr,
            n,
            &format!(
                "Seed 004 gain K_{} of the force channels (poles = 2; the first r are used; default w 2^(i-1), \
                 Hurwitz for every order)",
                i + 1
            ),
            DEFAULT_BANDWIDTH_FORCE * f64::powi(2.0, i as i32),
        )
        .unit("1/s")
        .min(0.0)
    }));
    t.extend(vector(K_TORQUE, "k_torque", MAX_ORDER as u32, |vr, n, i| {
        Variable::parameter(
            vr,
            n,
            &format!(
                "Seed 004 gain K_{} of the torque channels (poles = 2; the first r are used; default w 2^(i-1), \
                 Hurwitz for every order)",
                i + 1
            ),
            DEFAULT_BANDWIDTH_TORQUE * f64::powi(2.0, i as i32),
        )
        .unit("1/s")
        .min(0.0)
    }));

    // inputs
    t.extend(vector(V, "v", 3, |vr, n, i| {
        Variable::input(vr, n, &format!("Measured velocity, NED, {}", AXES[i]), 0.0).unit("m/s")
    }));
    t.extend(matrix3(R, "R", |vr, n, i, j| {
        Variable::input(
            vr,
            n,
            &format!("Measured attitude world_from_body, element ({},{})", i + 1, j + 1),
            if i == j { 1.0 } else { 0.0 },
        )
    }));
    t.extend(vector(OMEGA, "omega", 3, |vr, n, i| {
        Variable::input(
            vr,
            n,
            &format!("Measured angular velocity, body frame, {}", BODY[i]),
            0.0,
        )
        .unit("rad/s")
    }));
    t.push(
        Variable::input(
            F,
            "f",
            "Applied total thrust along -b3 (the command sent to the plant over the coming step)",
            0.0,
        )
        .unit("N"),
    );
    t.extend(vector(TAU, "tau", 3, |vr, n, i| {
        Variable::input(vr, n, &format!("Applied control torque, body frame, {}", BODY[i]), 0.0).unit("N.m")
    }));

    // outputs; direct feedthrough: the momentum and the model rate at the current sample. In
    // the RPY formulation the roll components read omega only (column 1 of Q is e1 and Q' e1 =
    // 0), the others also the third row of R (roll and pitch); the coordinate-free
    // formulation's body torque reads omega only (a subset of the declaration).
    let omega: Vec<String> = (1..=3).map(|i| format!("omega[{i}]")).collect();
    let ang = |i: usize| -> Vec<String> {
        let mut d: Vec<String> = if i == 0 {
            Vec::new()
        } else {
            ["R[3,1]", "R[3,2]", "R[3,3]"].map(String::from).to_vec()
        };
        d.extend(omega.iter().cloned());
        d
    };
    t.extend(vector(F_EXT_HAT, "f_ext_hat", 3, |vr, n, i| {
        Variable::output(vr, n, &format!("Estimated external force, world frame, {}", AXES[i]))
            .unit("N")
            .feedthrough(&[format!("v[{}]", i + 1), format!("R[{},3]", i + 1)])
    }));
    t.extend(vector(TAU_EXT_HAT, "tau_ext_hat", 3, |vr, n, i| {
        Variable::output(vr, n, &format!("Estimated external torque, body frame, {}", BODY[i]))
            .unit("N.m")
            .feedthrough(&ang(i))
    }));
    t.extend(vector(TAU_E_HAT, "tau_e_hat", 3, |vr, n, i| {
        Variable::output(
            vr,
            n,
            &format!(
                "Estimated external generalised torque of the RPY model, Q(eta)^T tau_ext, {} component",
                EULER[i]
            ),
        )
        .unit("N.m")
        .feedthrough(&ang(i))
    }));
    t
}
