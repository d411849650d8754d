//! The variable table of the `finite_time` FMU. Value references are pinned here: they are
//! the interface that scenarios and users rely on. Input names equal the output names of
//! the `multirotor` and `reference` FMUs, output names equal the `multirotor` inputs.

use fmu_export::{Variable, matrix3, vector};
use multirotor::signals::{AXES, BODY, FlatVrs, HeadingVrs, LawBodyVrs, StateVrs, matrix_names, names};
use plant_physics::rotors::MAX_ROTORS;

/// Value references (per base type).
pub mod vr {
    // Real parameters
    pub const M: u32 = 0;
    pub const G: u32 = 1;
    pub const J: u32 = 2; // 2..=10, row-major
    pub const K: u32 = 11;
    pub const P_TR: u32 = 12;
    pub const PM: u32 = 13; // 13..=21, row-major
    pub const KAPPA: u32 = 22;
    pub const KP: u32 = 23;
    pub const KK: u32 = 24; // 24..=26
    pub const L: u32 = 27; // 27..=35, row-major
    pub const P_ATT: u32 = 36;
    pub const EPS_B: u32 = 37;
    pub const EPS_SIGMA: u32 = 38;
    pub const EPS_S: u32 = 39;
    pub const ARM_LENGTH: u32 = 40;
    pub const K_F: u32 = 41;
    pub const K_M: u32 = 42;
    pub const F_MIN: u32 = 43;
    pub const F_MAX: u32 = 44;
    pub const ROTOR_AZIMUTH: u32 = 45; // 45..=52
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
    pub const B1D: u32 = 133;
    pub const B1D_DOT: u32 = 136;
    pub const B1D_DDOT: u32 = 139;
    // Real outputs
    pub const F: u32 = 200;
    pub const TAU: u32 = 201;
    pub const W_CMD: u32 = 204; // 204..=211
    pub const E_B: u32 = 212;
    pub const E_B_NORM: u32 = 215;
    pub const E_V: u32 = 216;
    pub const SIGMA: u32 = 219;
    pub const U: u32 = 222;
    pub const R_D: u32 = 225; // 225..=233
    pub const OMEGA_D: u32 = 234;
    pub const OMEGA_D_DOT: u32 = 237;
    pub const E_OMEGA: u32 = 240;
    pub const PSI: u32 = 243;
    pub const S_K: u32 = 246;
    pub const ATT_ERR: u32 = 249;
    pub const PHI: u32 = 250;
    pub const V_TR: u32 = 251;
    pub const V_ROT: u32 = 252;
    pub const E_OMEGA_NORM: u32 = 253;
    pub const F_DOT: u32 = 254;
    // Integer parameters
    pub const FRAME: u32 = 0;
    pub const ROTOR_COUNT: u32 = 1;
    pub const ROTOR_SPIN: u32 = 2; // 2..=9
    pub const HEADING: u32 = 10;
    // Boolean parameters
    pub const LIMIT_THRUST: u32 = 0;
    pub const THRUST_PROJECTION: u32 = 1;
}

fn of(groups: &[&Vec<String>]) -> Vec<String> {
    groups.iter().flat_map(|g| g.iter().cloned()).collect()
}

fn spd(vr: u32, name: &'static str, what: &'static str, diag: f64) -> Vec<Variable> {
    matrix3(vr, name, move |vr, n, i, j| {
        Variable::tunable(
            vr,
            n,
            &format!("{what}, element ({},{}); symmetric positive definite", i + 1, j + 1),
            if i == j { diag } else { 0.0 },
        )
    })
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
    t.push(Variable::tunable(K, "k", "Translational gain k > 0 of eq. (6) (unitless as printed)", 1.0).min(0.0));
    t.push(
        Variable::tunable(
            P_TR,
            "p_tr",
            "Exponent p of the finite-time translational law, eq. (5)-(6), in the open interval (1, 2)",
            1.25,
        )
        .min(1.0)
        .max(2.0),
    );
    t.extend(spd(PM, "P", "Translational gain matrix P of eq. (6)", 1.5));
    t.push(Variable::tunable(KAPPA, "kappa", "Attitude gain kappa > 0 of eq. (9)-(10)", 2.0).min(0.0));
    t.push(Variable::tunable(KP, "k_p", "Attitude gain k_p > 0 of eq. (9) (multiplies s_K)", 2.0).min(0.0));
    let kk = [0.9, 1.0, 1.1];
    t.extend(vector(KK, "K", 3, |vr, n, i| {
        Variable::tunable(
            vr,
            n,
            &format!(
                "Diagonal entry {} of K in the Morse function <K, I - Q> (positive, pairwise distinct)",
                i + 1
            ),
            kk[i],
        )
        .min(0.0)
    }));
    t.extend(spd(L, "L", "Attitude gain matrix L of eq. (9)", 0.5));
    t.push(
        Variable::tunable(
            P_ATT,
            "p_att",
            "Exponent p of the finite-time attitude law, eq. (9)-(10), in the open interval (1, 2)",
            1.25,
        )
        .min(1.0)
        .max(2.0),
    );
    t.push(
        Variable::parameter(
            EPS_B,
            "eps_b",
            "Regularisation of |b~| in z = b~ / (b~^T b~ + eps_b^2)^(1-1/p) (0: the paper's eq. 5)",
            1e-3,
        )
        .unit("m")
        .min(0.0),
    );
    t.push(
        Variable::parameter(
            EPS_SIGMA,
            "eps_sigma",
            "Regularisation of sigma^T P sigma + eps_sigma^2 in eq. (6), sigma = v~ + k z (0: the paper's law)",
            1e-3,
        )
        .min(0.0),
    );
    t.push(
        Variable::parameter(
            EPS_S,
            "eps_s",
            "Regularisation of s_K^T s_K + eps_s^2 in z_K of eq. (9)-(10) (0: the paper's law)",
            1e-3,
        )
        .min(0.0),
    );
    t.push(
        Variable::parameter(
            HEADING,
            "heading",
            "Desired heading: 0 eq. (8) s_d = r3d x (1, -1, 1) (the paper's), 1 the reference heading b1d",
            0,
        )
        .min(0.0)
        .max(1.0),
    );
    t.push(Variable::parameter(
        THRUST_PROJECTION,
        "thrust_projection",
        "Thrust f = m u . R e3 (projection on the body axis); off: f = m |u|",
        true,
    ));
    t.push(Variable::parameter(
        LIMIT_THRUST,
        "limit_thrust",
        "Clip the thrust to [f_min, f_max]; off: unclipped, as in the paper",
        false,
    ));
    t.push(Variable::parameter(F_MIN, "f_min", "Lowest thrust when limit_thrust is set", 0.0).unit("N"));
    t.push(Variable::parameter(F_MAX, "f_max", "Highest thrust when limit_thrust is set", 100.0).unit("N"));
    t.extend(ROTORS.variables());

    // inputs: the plant's outputs
    t.extend(StateVrs::new(P, V, R, OMEGA).inputs());
    // inputs: the reference's outputs
    t.extend(FlatVrs::new(P_D, V_D, A_D).with_jerk_snap(J_D, S_D).inputs());
    t.extend(HeadingVrs::new(B1D, B1D_DOT, B1D_DDOT).inputs());

    // outputs, with their direct feedthrough (the union over the heading and thrust modes)
    let (p, v, r, omega) = (names("p", 3), names("v", 3), matrix_names("R"), names("omega", 3));
    let (p_d, v_d, a_d, j_d, s_d) = (
        names("p_d", 3),
        names("v_d", 3),
        names("a_d", 3),
        names("j_d", 3),
        names("s_d", 3),
    );
    let (b1d, b1d_dot, b1d_ddot) = (names("b1d", 3), names("b1d_dot", 3), names("b1d_ddot", 3));
    let u_deps = of(&[&p, &v, &p_d, &v_d, &a_d]);
    let f_deps = of(&[&p, &v, &r, &p_d, &v_d, &a_d]);
    let rd_deps = of(&[&p, &v, &r, &p_d, &v_d, &a_d, &b1d]);
    let wd_deps = of(&[&p, &v, &r, &p_d, &v_d, &a_d, &j_d, &b1d, &b1d_dot]);
    let err_deps = of(&[&p, &v, &r, &omega, &p_d, &v_d, &a_d, &j_d, &b1d, &b1d_dot]);
    let fdot_deps = of(&[&p, &v, &r, &omega, &p_d, &v_d, &a_d, &j_d]);
    let all = of(&[
        &p, &v, &r, &omega, &p_d, &v_d, &a_d, &j_d, &s_d, &b1d, &b1d_dot, &b1d_ddot,
    ]);
    t.push(
        Variable::output(F, "f", "Total thrust along -b3: m u . R e3 (or m |u|), u of eq. (6)")
            .unit("N")
            .feedthrough(&f_deps),
    );
    t.extend(vector(TAU, "tau", 3, |vr, n, i| {
        Variable::output(
            vr,
            n,
            &format!("Control moment command tau_c of eq. (9), body frame, {}", BODY[i]),
        )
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
        Variable::output(F_DOT, "f_dot", "Time derivative of the thrust (from u')")
            .unit("N/s")
            .feedthrough(&fdot_deps),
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
    t.extend(vector(SIGMA, "sigma", 3, |vr, n, i| {
        Variable::output(vr, n, &format!("sigma = v~ + k z of eq. (6), NED, {}", AXES[i]))
            .feedthrough(&of(&[&p, &v, &p_d, &v_d]))
    }));
    t.extend(vector(U, "u", 3, |vr, n, i| {
        Variable::output(
            vr,
            n,
            &format!("Control u of eq. (6), m u = f R_d e3, NED, {}", AXES[i]),
        )
        .unit("m/s2")
        .feedthrough(&u_deps)
    }));
    t.extend(matrix3(R_D, "R_d", |vr, n, i, j| {
        Variable::output(
            vr,
            n,
            &format!(
                "Desired attitude world_from_body [r1d, r2d, r3d] of eq. (7)-(8), element ({},{})",
                i + 1,
                j + 1
            ),
        )
        .feedthrough(&rd_deps)
    }));
    t.extend(vector(OMEGA_D, "Omega_d", 3, |vr, n, i| {
        Variable::output(
            vr,
            n,
            &format!(
                "Desired angular velocity (R_d^T R_d')^vee, desired body frame, {}",
                BODY[i]
            ),
        )
        .unit("rad/s")
        .feedthrough(&wd_deps)
    }));
    t.extend(vector(OMEGA_D_DOT, "Omega_d_dot", 3, |vr, n, i| {
        Variable::output(
            vr,
            n,
            &format!("Desired angular acceleration, desired body frame, {}", BODY[i]),
        )
        .unit("rad/s2")
        .feedthrough(&all)
    }));
    t.extend(vector(E_OMEGA, "e_Omega", 3, |vr, n, i| {
        Variable::output(
            vr,
            n,
            &format!(
                "Angular-velocity error omega = Omega - Q^T Omega_d, body frame, {}",
                BODY[i]
            ),
        )
        .unit("rad/s")
        .feedthrough(&err_deps)
    }));
    t.push(
        Variable::output(
            E_OMEGA_NORM,
            "e_Omega_norm",
            "Angular-velocity error norm |Omega - Q^T Omega_d|",
        )
        .unit("rad/s")
        .feedthrough(&err_deps),
    );
    t.extend(vector(PSI, "Psi", 3, |vr, n, i| {
        Variable::output(
            vr,
            n,
            &format!("Psi = omega + kappa z_K of eq. (10), body frame, {}", BODY[i]),
        )
        .unit("rad/s")
        .feedthrough(&err_deps)
    }));
    t.extend(vector(S_K, "s_K", 3, |vr, n, i| {
        Variable::output(
            vr,
            n,
            &format!("s_K(Q) = sum_j K_j (Q^T e_j) x e_j, Q = R_d^T R, component {}", i + 1),
        )
        .feedthrough(&rd_deps)
    }));
    t.push(
        Variable::output(
            ATT_ERR,
            "att_err",
            "Attitude error: rotation angle of Q = R_d^T R, in [0, pi]",
        )
        .unit("rad")
        .feedthrough(&rd_deps),
    );
    t.push(Variable::output(PHI, "Phi", "Morse function <K, I - Q> = sum_i K_i (1 - Q_ii)").feedthrough(&rd_deps));
    t.push(
        Variable::output(
            V_TR,
            "V_tr",
            "Translational Lyapunov function 1/2 (k b~^T b~ + sigma^T sigma) of eq. (11)",
        )
        .feedthrough(&of(&[&p, &v, &p_d, &v_d])),
    );
    t.push(
        Variable::output(
            V_ROT,
            "V_rot",
            "Rotational Lyapunov function k_p <K, I - Q> + 1/2 Psi^T J Psi of eq. (12) (with the 1/2, see the \
             documentation)",
        )
        .feedthrough(&err_deps),
    );
    t
}
