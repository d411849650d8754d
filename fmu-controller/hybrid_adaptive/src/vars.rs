//! The variable table of the `hybrid_adaptive` FMU. Value references are pinned here. Input
//! names equal the output names of the `multirotor` and `reference` FMUs, output names
//! equal the `multirotor` inputs (wrench mode: `f`, `tau[i]`).

use crate::law::Params;
use fmu_export::{Variable, matrix3, vector};
use multirotor::signals::{AXES, BODY, FlatVrs, StateVrs, YawVrs, matrix_names, names};

/// Value references (per base type).
pub mod vr {
    // Real parameters
    pub const M: u32 = 0;
    pub const G: u32 = 1;
    pub const J: u32 = 2; // 2..=10, row-major
    pub const K1: u32 = 11;
    pub const K: u32 = 12;
    pub const XI: u32 = 15;
    pub const LAMBDA: u32 = 18;
    pub const K2M: u32 = 21;
    pub const KZ: u32 = 24;
    pub const K2: u32 = 25;
    pub const GAMMA: u32 = 26;
    pub const GAMMA2: u32 = 29;
    pub const B_MIN: u32 = 32;
    pub const B_MAX: u32 = 35;
    pub const TH_MIN: u32 = 38;
    pub const TH_MAX: u32 = 41;
    pub const DELTA: u32 = 44;
    pub const H_MAX: u32 = 45;
    pub const ACCEL_BOUND: u32 = 46;
    pub const B_HAT0: u32 = 47;
    pub const TH_HAT0: u32 = 50;
    pub const B_TRUE: u32 = 53;
    pub const TH_TRUE: u32 = 56;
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
    pub const PSI_D: u32 = 133;
    pub const PSI_D_DOT: u32 = 134;
    pub const PSI_D_DDOT: u32 = 135;
    // Real outputs
    pub const F: u32 = 200;
    pub const TAU: u32 = 201;
    pub const B_HAT: u32 = 204;
    pub const TH_HAT: u32 = 207;
    pub const Q_LOGIC: u32 = 210;
    pub const JUMPS: u32 = 211;
    pub const V_LYAP: u32 = 212;
    pub const E_P: u32 = 213;
    pub const E_P_NORM: u32 = 216;
    pub const E_PSI: u32 = 217;
    pub const PSI_JUMP: u32 = 218;
    pub const ETA: u32 = 219;
    pub const ZETA: u32 = 220;
    // Integer parameters
    pub const Q0: u32 = 0;
}

/// Every input name (each output depends on all of them: the law is direct feedthrough).
fn all_inputs() -> Vec<String> {
    let mut v = Vec::new();
    for b in ["p", "v"] {
        v.extend(names(b, 3));
    }
    v.extend(matrix_names("R"));
    for b in ["omega", "p_d", "v_d", "a_d", "j_d", "s_d"] {
        v.extend(names(b, 3));
    }
    v.extend(["psi_d".into(), "psi_d_dot".into(), "psi_d_ddot".into()]);
    v
}

fn diag3(t: &mut Vec<Variable>, vr: u32, base: &str, what: &str, val: [f64; 3], unit: Option<&'static str>) {
    t.extend(vector(vr, base, 3, |r, n, i| {
        let v = Variable::parameter(r, n, &format!("{what}, entry {}", i + 1), val[i]);
        match unit {
            Some(u) => v.unit(u),
            None => v,
        }
    }));
}

/// The table.
pub fn table() -> Vec<Variable> {
    use vr::*;
    let p = Params::paper();
    let mut t = vec![
        Variable::parameter(M, "m", "Vehicle mass used by the law (seed 002 Sec. IV: 1.4 kg)", p.m)
            .unit("kg")
            .min(0.0),
        Variable::parameter(G, "g", "Gravitational acceleration (NED: along +e3)", p.g).unit("m/s2"),
    ];
    t.extend(matrix3(J, "J", |r, n, i, j| {
        Variable::parameter(
            r,
            n,
            &format!(
                "Inertia matrix I used by the law, body frame, row {} column {} (seed 002: diag(0.029, 0.029, 0.052))",
                i + 1,
                j + 1
            ),
            p.inertia[i][j],
        )
        .unit("kg.m2")
    }));
    t.push(Variable::parameter(K1, "k1", "Gain k1 of eq. (14) (paper: 2.2)", p.k1).min(0.0));
    diag3(
        &mut t,
        K,
        "K",
        "Diagonal of K in u (eq. 32, paper 2.9, 2.9, 3.3)",
        p.k,
        None,
    );
    diag3(
        &mut t,
        XI,
        "Xi",
        "Diagonal of Xi in eq. (14) (paper: Xi = K)",
        p.xi,
        None,
    );
    diag3(
        &mut t,
        LAMBDA,
        "Lambda",
        "Diagonal of Lambda in eq. (14) (paper: I)",
        p.lambda,
        None,
    );
    diag3(
        &mut t,
        K2M,
        "K2",
        "Diagonal of K2 in mu (eq. 32, paper 0.08, 0.08, 0.05)",
        p.k2m,
        None,
    );
    t.push(Variable::parameter(KZ, "kz", "Gain kz of eq. (23) (paper: 3.1)", p.kz).min(0.0));
    t.push(Variable::parameter(K2, "k2", "Gain k2 of eq. (23) (paper: 1)", p.k2).min(0.0));
    diag3(
        &mut t,
        GAMMA,
        "Gamma",
        "Diagonal of the adaptation gain Gamma of b-hat (paper 0.25, 0.25, 0.52)",
        p.gamma,
        None,
    );
    diag3(
        &mut t,
        GAMMA2,
        "Gamma2",
        "Diagonal of the adaptation gain Gamma2 of theta-hat (paper 0.05)",
        p.gamma2,
        None,
    );
    diag3(
        &mut t,
        B_MIN,
        "b_min",
        "Lower bound of b (box P, eq. 2), world frame NED",
        p.b_lo,
        Some("N"),
    );
    diag3(
        &mut t,
        B_MAX,
        "b_max",
        "Upper bound of b (box P, eq. 2), world frame NED",
        p.b_hi,
        Some("N"),
    );
    diag3(
        &mut t,
        TH_MIN,
        "theta_min",
        "Lower bound of theta (box Theta, eq. 3), body frame FRD",
        p.th_lo,
        Some("N.m"),
    );
    diag3(
        &mut t,
        TH_MAX,
        "theta_max",
        "Upper bound of theta (box Theta, eq. 3), body frame FRD",
        p.th_hi,
        Some("N.m"),
    );
    t.push(
        Variable::parameter(
            DELTA,
            "delta",
            "Hysteresis half-width delta of the flow/jump sets (eq. 28-29), in (0, 1)",
            p.delta,
        )
        .min(0.0)
        .max(1.0),
    );
    t.push(
        Variable::parameter(
            H_MAX,
            "h_max",
            "Longest internal RK4 step of the controller states (zeta, b-hat, theta-hat)",
            1e-3,
        )
        .unit("s")
        .min(1e-6),
    );
    t.push(
        Variable::parameter(
            ACCEL_BOUND,
            "accel_bound",
            "sup over t of the desired down acceleration a_d3, for c of eq. (10) in the gain check (36); seed 002 \
             trajectory: 0.125",
            0.125,
        )
        .unit("m/s2"),
    );
    diag3(
        &mut t,
        B_HAT0,
        "b_hat0",
        "Initial b-hat, world frame NED",
        [0.0; 3],
        Some("N"),
    );
    diag3(
        &mut t,
        TH_HAT0,
        "theta_hat0",
        "Initial theta-hat, body frame FRD",
        [0.0; 3],
        Some("N.m"),
    );
    diag3(
        &mut t,
        B_TRUE,
        "b_true",
        "True b for the diagnostic V only (never used by the law)",
        [0.0; 3],
        Some("N"),
    );
    diag3(
        &mut t,
        TH_TRUE,
        "theta_true",
        "True theta for the diagnostic V only (never used by the law)",
        [0.0; 3],
        Some("N.m"),
    );
    t.push(
        Variable::parameter(
            Q0,
            "q0",
            "Initial logic variable q in {-1, 1} (the jump rule is applied at initialization)",
            1,
        )
        .min(-1.0)
        .max(1.0),
    );
    t.extend(StateVrs::new(P, V, R, OMEGA).inputs());
    t.extend(FlatVrs::new(P_D, V_D, A_D).with_jerk_snap(J_D, S_D).inputs());
    t.extend(YawVrs::new(PSI_D, PSI_D_DOT, PSI_D_DDOT).inputs());
    let dep = all_inputs();
    let out = |vr: u32, name: &str, what: &str| Variable::output(vr, name, what).feedthrough(&dep);
    t.push(out(F, "f", "Thrust f = |u| along -body z (eq. 32)").unit("N"));
    t.extend(vector(TAU, "tau", 3, |r, n, i| {
        out(r, n, &format!("Torque mu (eq. 32), body frame FRD, {}", BODY[i])).unit("N.m")
    }));
    t.extend(vector(B_HAT, "b_hat", 3, |r, n, i| {
        Variable::output(r, n, &format!("Estimate of b, world frame NED, {} (state)", AXES[i]))
            .unit("N")
            .feedthrough::<&str>(&[])
    }));
    t.extend(vector(TH_HAT, "theta_hat", 3, |r, n, i| {
        Variable::output(r, n, &format!("Estimate of theta, body frame FRD, {} (state)", BODY[i]))
            .unit("N.m")
            .feedthrough::<&str>(&[])
    }));
    t.push(Variable::output(Q_LOGIC, "q_logic", "Logic variable q in {-1, 1} (state)").feedthrough::<&str>(&[]));
    t.push(Variable::output(JUMPS, "jumps", "Number of jumps q+ = -q so far (state)").feedthrough::<&str>(&[]));
    t.push(out(
        V_LYAP,
        "V",
        "Lyapunov function of Theorem 1 (with b_true, theta_true)",
    ));
    t.extend(vector(E_P, "e_p", 3, |r, n, i| {
        out(r, n, &format!("Position error p - p_d, {}", AXES[i])).unit("m")
    }));
    t.push(out(E_P_NORM, "e_p_norm", "|p - p_d|").unit("m"));
    t.push(
        out(
            E_PSI,
            "e_psi",
            "Heading error atan2(R21, R11) - psi_d wrapped to (-pi, pi]",
        )
        .unit("rad"),
    );
    t.push(out(
        PSI_JUMP,
        "Psi",
        "Jump function Psi (eq. 30): jump when q Psi <= -delta",
    ));
    t.push(out(
        ETA,
        "eta",
        "Scalar part of the lifted error quaternion z of R R_d^T",
    ));
    t.extend(vector(ZETA, "zeta", 3, |r, n, i| {
        Variable::output(r, n, &format!("zeta of eq. (14), {} (state)", AXES[i]))
            .unit("m/s")
            .feedthrough::<&str>(&[])
    }));
    t
}
