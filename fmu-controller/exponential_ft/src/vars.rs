//! The variable table of the `exponential_ft` FMU. Value references are pinned here: they
//! are the interface that scenarios and users rely on. Input names equal the output names
//! of the `multirotor` and `reference` FMUs, output names equal the `multirotor` inputs.

use fmu_export::{Variable, matrix3, vector};
use multirotor::signals::{AXES, BODY, FlatVrs, LawBodyVrs, StateVrs, matrix_names, names};
use plant_physics::rotors::MAX_ROTORS;

/// Value references (per base type).
pub mod vr {
    // Real parameters
    pub const M: u32 = 0;
    pub const G: u32 = 1;
    pub const J: u32 = 2; // 2..=10, row-major
    pub const ALPHA: u32 = 11;
    pub const ZETA: u32 = 12;
    pub const LAMBDA: u32 = 13;
    pub const L: u32 = 14; // 14..=22, row-major
    pub const P_FT: u32 = 23;
    pub const F_EPS: u32 = 24;
    pub const F0: u32 = 25;
    pub const ARM_LENGTH: u32 = 26;
    pub const K_F: u32 = 27;
    pub const K_M: u32 = 28;
    pub const F_MIN: u32 = 29;
    pub const F_MAX: u32 = 30;
    pub const ROTOR_AZIMUTH: u32 = 31; // 31..=38
    // Real inputs
    pub const P: u32 = 100;
    pub const V: u32 = 103;
    pub const R: u32 = 106; // 106..=114
    pub const OMEGA: u32 = 115;
    pub const P_D: u32 = 118;
    pub const V_D: u32 = 121;
    pub const A_D: u32 = 124;
    pub const J_D: u32 = 127;
    pub const S_D: u32 = 130;
    // Real outputs
    pub const F: u32 = 200;
    pub const TAU: u32 = 201;
    pub const W_CMD: u32 = 204; // 204..=211
    pub const F_DOT: u32 = 212;
    pub const E_B: u32 = 213;
    pub const E_B_NORM: u32 = 216;
    pub const E_V: u32 = 217;
    pub const E_A: u32 = 220;
    pub const SIGMA: u32 = 223;
    pub const SIGMA_DOT: u32 = 226;
    pub const OMEGA_D: u32 = 229;
    pub const OMEGA_D_DOT: u32 = 232;
    pub const E_OMEGA: u32 = 235;
    pub const E_OMEGA_NORM: u32 = 238;
    pub const V_ROT: u32 = 239;
    pub const T_SETTLE: u32 = 240;
    pub const THRUST_ANGLE: u32 = 241;
    // Integer parameters
    pub const FRAME: u32 = 0;
    pub const ROTOR_COUNT: u32 = 1;
    pub const ROTOR_SPIN: u32 = 2; // 2..=9
    // Boolean parameters
    pub const LIMIT_THRUST: u32 = 0;
    pub const F0_AUTO: u32 = 1;
}

fn of(groups: &[&Vec<String>]) -> Vec<String> {
    groups.iter().flat_map(|g| g.iter().cloned()).collect()
}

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

/// The table.
pub fn table() -> Vec<Variable> {
    use vr::*;
    let mut t = LawBodyVrs::new(M, G, J).parameters();
    t.push(
        Variable::tunable(
            ALPHA,
            "alpha",
            "Gain alpha > 0 of the dynamic extension (a~ + alpha v~), root -alpha of eq. (3)",
            2.0,
        )
        .unit("1/s")
        .min(0.0),
    );
    t.push(
        Variable::tunable(
            ZETA,
            "zeta",
            "Gain zeta > 0 of eq. (3): s^2 + zeta s + lambda (zeta^2 != 4 lambda)",
            4.0,
        )
        .unit("1/s")
        .min(0.0),
    );
    t.push(
        Variable::tunable(
            LAMBDA,
            "lambda",
            "Gain lambda > 0 of eq. (3): s^2 + zeta s + lambda",
            5.0,
        )
        .unit("1/s2")
        .min(0.0),
    );
    t.extend(matrix3(L, "L", |vr, n, i, j| {
        Variable::tunable(
            vr,
            n,
            &format!(
                "Finite-time angular-velocity gain L, element ({},{}); symmetric positive definite (unit \
                 N.m^(2/p).s^(2/p-1), left unitless)",
                i + 1,
                j + 1
            ),
            if i == j { 1.0 } else { 0.0 },
        )
    }));
    t.push(
        Variable::tunable(
            P_FT,
            "p_ft",
            "Exponent p of the finite-time angular-velocity law, in the open interval (1, 2)",
            1.25,
        )
        .min(1.0)
        .max(2.0),
    );
    t.push(
        Variable::parameter(
            F_EPS,
            "f_eps",
            "Smallest thrust used as the divisor of Omega^d = e3 x R^T W / f",
            1e-3 * 4.34 * 9.81,
        )
        .unit("N")
        .min(0.0),
    );
    t.push(Variable::parameter(
        F0_AUTO,
        "f0_auto",
        "Initial thrust state f(0) = m (g e3 - a_d(0)) . R(0) e3 (minimises |a~(0)|) from the inputs at \
         initialization; off: f(0) = f0",
        true,
    ));
    t.push(Variable::parameter(F0, "f0", "Initial thrust state when f0_auto is off", 4.34 * 9.81).unit("N"));
    t.push(Variable::parameter(
        LIMIT_THRUST,
        "limit_thrust",
        "Clip the thrust state to [f_min, f_max] (f' = 0 while held at a limit); off: unclipped, as in the paper",
        false,
    ));
    t.push(Variable::parameter(F_MIN, "f_min", "Lowest thrust when limit_thrust is set", 0.0).unit("N"));
    t.push(Variable::parameter(F_MAX, "f_max", "Highest thrust when limit_thrust is set", 100.0).unit("N"));
    t.extend(ROTORS.variables());

    // inputs: the plant's outputs
    t.extend(StateVrs::new(P, V, R, OMEGA).inputs());
    // inputs: the reference's outputs
    t.extend(FlatVrs::new(P_D, V_D, A_D).with_jerk_snap(J_D, S_D).inputs());

    // outputs, with their exact direct feedthrough
    let (p, v, r, omega) = (names("p", 3), names("v", 3), matrix_names("R"), names("omega", 3));
    let (p_d, v_d, a_d, j_d, s_d) = (
        names("p_d", 3),
        names("v_d", 3),
        names("a_d", 3),
        names("j_d", 3),
        names("s_d", 3),
    );
    let w_deps = of(&[&p, &v, &r, &p_d, &v_d, &a_d, &j_d]);
    let e_omega_deps = of(&[&p, &v, &r, &omega, &p_d, &v_d, &a_d, &j_d]);
    let all = of(&[&p, &v, &r, &omega, &p_d, &v_d, &a_d, &j_d, &s_d]);
    let none: [&str; 0] = [];
    let none_s: Vec<String> = Vec::new();
    t.push(
        Variable::output(
            F,
            "f",
            "Total thrust along -b3: the state of the dynamic extension, integrated from f' (no direct feedthrough)",
        )
        .unit("N")
        .feedthrough(&none),
    );
    t.extend(vector(TAU, "tau", 3, |vr, n, i| {
        Variable::output(vr, n, &format!("Control moment command, body frame, {}", BODY[i]))
            .unit("N.m")
            .feedthrough(&all)
    }));
    t.extend(vector(W_CMD, "w_cmd", MAX_ROTORS as u32, |vr, n, i| {
        Variable::output(
            vr,
            n,
            &format!(
                "Speed command of rotor {} from the inverse allocation sqrt(max(T_i, 0)/k_f), T = A^+ [f; tau]; 0 beyond \
                 the frame's rotors",
                i + 1
            ),
        )
        .unit("rad/s")
        .feedthrough(&all)
    }));
    t.push(
        Variable::output(
            F_DOT,
            "f_dot",
            "Thrust rate f' = -alpha f + (R^T W) . e3 of the dynamic extension (0 while held at a limit)",
        )
        .unit("N/s")
        .feedthrough(&w_deps),
    );
    t.extend(vector(E_B, "e_b", 3, |vr, n, i| {
        Variable::output(vr, n, &format!("Position error b~ = b - b_d, NED, {}", AXES[i]))
            .unit("m")
            .feedthrough(&of(&[&p, &p_d]))
    }));
    t.push(
        Variable::output(E_B_NORM, "e_b_norm", "Position error norm |b - b_d|")
            .unit("m")
            .feedthrough(&of(&[&p, &p_d])),
    );
    t.extend(vector(E_V, "e_v", 3, |vr, n, i| {
        Variable::output(vr, n, &format!("Velocity error v~ = v - v_d, NED, {}", AXES[i]))
            .unit("m/s")
            .feedthrough(&of(&[&v, &v_d]))
    }));
    t.extend(vector(E_A, "e_a", 3, |vr, n, i| {
        Variable::output(
            vr,
            n,
            &format!(
                "Acceleration error a~ = g e3 - (f/m) R e3 - a_d (model, thrust state), NED, {}",
                AXES[i]
            ),
        )
        .unit("m/s2")
        .feedthrough(&of(&[&r, &a_d]))
    }));
    t.extend(vector(SIGMA, "sigma", 3, |vr, n, i| {
        Variable::output(vr, n, &format!("v~ + alpha b~, NED, {}", AXES[i]))
            .unit("m/s")
            .feedthrough(&of(&[&p, &v, &p_d, &v_d]))
    }));
    t.extend(vector(SIGMA_DOT, "sigma_dot", 3, |vr, n, i| {
        Variable::output(vr, n, &format!("a~ + alpha v~, NED, {}", AXES[i]))
            .unit("m/s2")
            .feedthrough(&of(&[&v, &r, &v_d, &a_d]))
    }));
    t.extend(vector(OMEGA_D, "Omega_d", 3, |vr, n, i| {
        Variable::output(
            vr,
            n,
            &format!(
                "Desired angular velocity Omega^d = (1/f) e3 x R^T W (third component identically 0), body frame, {}",
                BODY[i]
            ),
        )
        .unit("rad/s")
        .feedthrough(if i == 2 { &none_s[..] } else { &w_deps[..] })
    }));
    t.extend(vector(OMEGA_D_DOT, "Omega_d_dot", 3, |vr, n, i| {
        Variable::output(
            vr,
            n,
            &format!(
                "Time derivative of Omega^d (analytic; third component identically 0), body frame, {}",
                BODY[i]
            ),
        )
        .unit("rad/s2")
        .feedthrough(if i == 2 { &none_s[..] } else { &all[..] })
    }));
    t.extend(vector(E_OMEGA, "e_Omega", 3, |vr, n, i| {
        Variable::output(
            vr,
            n,
            &format!("Angular-velocity error Omega - Omega^d, body frame, {}", BODY[i]),
        )
        .unit("rad/s")
        .feedthrough(&e_omega_deps)
    }));
    t.push(
        Variable::output(
            E_OMEGA_NORM,
            "e_Omega_norm",
            "Angular-velocity error norm |Omega - Omega^d|",
        )
        .unit("rad/s")
        .feedthrough(&e_omega_deps),
    );
    t.push(
        Variable::output(
            V_ROT,
            "V_rot",
            "Lyapunov function V_rot = 1/2 e_Omega^T J e_Omega (seed 001, first talk, eq. 4)",
        )
        .unit("J")
        .feedthrough(&e_omega_deps),
    );
    t.push(
        Variable::output(
            T_SETTLE,
            "T_settle",
            "Finite-time bound on the remaining settling time of e_Omega from V_rot: V_rot^(1-1/p) / ((1-1/p) \
             c^(1/p)), c = 2 lambda_min(L)/lambda_max(J)",
        )
        .unit("s")
        .feedthrough(&e_omega_deps),
    );
    t.push(
        Variable::output(
            THRUST_ANGLE,
            "thrust_angle",
            "Angle between the body axis R e3 and g e3 - a_d, the direction that a~ = 0 needs (attitude error of the \
             translational loop)",
        )
        .unit("rad")
        .feedthrough(&of(&[&r, &a_d])),
    );
    t
}
