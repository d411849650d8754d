//! The variable table of the `nn_path3d` FMU. Value references are pinned here: they are the
//! interface that scenarios and users rely on. Input names equal the output names of the `auv6`
//! plant (`p`, `euler`, `nu`, `nu_dot`, `U`) and of the `path` FMU (`p_d`, `t`, `n`, `b`, `kappa`,
//! `torsion`, `varpi`); output names equal the inputs they drive (`U_p` of the path FMU, `n_cmd`,
//! `delta_r_cmd`, `delta_s_cmd` of the plant). Channel index 1 = pitch (stern planes), 2 = yaw
//! (rudder).

use fmu_export::{Variable, vector};
use marine::remus::{self, Fins, Propeller};

/// Value references (per base type).
pub mod vr {
    // Real parameters
    pub const DELTA: u32 = 0;
    pub const K_S: u32 = 1;
    pub const MIN_DEN: u32 = 2;
    pub const K1: u32 = 3; // 3..=4
    pub const K2: u32 = 5; // 5..=6
    pub const Q1: u32 = 7;
    pub const Q2: u32 = 8;
    pub const ETA: u32 = 9; // 9..=10
    pub const MU1: u32 = 11; // 11..=12
    pub const MU2: u32 = 13; // 13..=14
    pub const F_MAX: u32 = 15; // 15..=16
    pub const G_MIN: u32 = 17; // 17..=18
    pub const G_MAX: u32 = 19; // 19..=20
    pub const G0: u32 = 21; // 21..=22
    pub const RBF_SPAN: u32 = 23; // 23..=24
    pub const RBF_WIDTH: u32 = 25;
    pub const DELTA_MAX: u32 = 26;
    pub const U_D: u32 = 27;
    pub const KP_U: u32 = 28;
    pub const KI_U: u32 = 29;
    pub const N_MAX: u32 = 30;
    pub const RHO: u32 = 31;
    pub const D_PROP: u32 = 32;
    pub const KT_0: u32 = 33;
    pub const KT_MAX: u32 = 34;
    pub const J_MAX: u32 = 35;
    pub const T_PROP: u32 = 36;
    pub const WAKE: u32 = 37;
    pub const D_LIN_U: u32 = 38;
    pub const D_DECAY_U: u32 = 39;
    pub const D_QUAD_U: u32 = 40;
    // Real inputs
    pub const P: u32 = 100; // 100..=102
    pub const EULER: u32 = 103; // 103..=105
    pub const NU: u32 = 106; // 106..=111
    pub const NU_DOT: u32 = 112; // 112..=117
    pub const U: u32 = 118;
    pub const P_D: u32 = 119; // 119..=121
    pub const T: u32 = 122; // 122..=124
    pub const N: u32 = 125; // 125..=127
    pub const B: u32 = 128; // 128..=130
    pub const KAPPA: u32 = 131;
    pub const TORSION: u32 = 132;
    pub const VARPI: u32 = 133;
    // Real outputs
    pub const U_P: u32 = 200;
    pub const N_CMD: u32 = 201;
    pub const DELTA_R_CMD: u32 = 202;
    pub const DELTA_S_CMD: u32 = 203;
    pub const L_N: u32 = 204;
    pub const L_B: u32 = 205;
    pub const S_1: u32 = 206;
    pub const THETA_E: u32 = 207;
    pub const PSI_E: u32 = 208;
    pub const THETA_E_D: u32 = 209;
    pub const PSI_E_D: u32 = 210;
    pub const E_U: u32 = 211;
    pub const F_HAT: u32 = 212; // 212..=213
    pub const G_HAT: u32 = 214; // 214..=215
    pub const W_F_NORM: u32 = 216; // 216..=217
    pub const W_G_NORM: u32 = 218; // 218..=219
    pub const E_ATT: u32 = 220; // 220..=221
    pub const N_FF: u32 = 222;
    // Integer parameters
    pub const RBF_NODES: u32 = 0;
}

const NED: [&str; 3] = ["north (world x)", "east (world y)", "down (world z)"];
const CH: [&str; 2] = [
    "pitch channel (sigma theta_e, stern planes)",
    "yaw channel (sigma psi_e, rudder)",
];
const DOF: [(&str, &str, &str); 6] = [
    ("u", "surge", "m/s"),
    ("v", "sway", "m/s"),
    ("w", "heave", "m/s"),
    ("p", "roll rate", "rad/s"),
    ("q", "pitch rate", "rad/s"),
    ("r", "yaw rate", "rad/s"),
];

/// Default design speed \[m/s\].
pub const U_D_DEFAULT: f64 = 1.5;

/// Nominal control effectiveness `g = -x_fin rho A CL U^2 / M_jj` of the REMUS 100 fin pairs at
/// speed `u`, on `theta''` (stern planes, M_55) and `psi''` (rudder, M_66) \[1/s^2\]: the moment of
/// the fin pair `-x_fin (1/2 rho u^2 2 A CL) delta` over the pitch or yaw inertia with added mass.
pub fn nominal_g(u: f64) -> [f64; 2] {
    let f = Fins::REMUS100;
    let m = remus::vehicle().m_total;
    let k = -f.x * f.rho * f.area * u * u;
    [k * f.cl_stern / m[(4, 4)], k * f.cl_rudder / m[(5, 5)]]
}

fn names(base: &str, n: usize) -> Vec<String> {
    (1..=n).map(|i| format!("{base}[{i}]")).collect()
}

fn cat(groups: &[Vec<String>]) -> Vec<String> {
    groups.concat()
}

fn per_channel(
    vr: u32,
    base: &str,
    what: &str,
    unit: Option<&'static str>,
    start: [f64; 2],
    min: f64,
) -> Vec<Variable> {
    vector(vr, base, 2, |vr, n, i| {
        let v = Variable::parameter(vr, n, &format!("{what}, {}", CH[i]), start[i]).min(min);
        match unit {
            Some(u) => v.unit(u),
            None => v,
        }
    })
}

/// The table.
pub fn table() -> Vec<Variable> {
    use vr::*;
    let prop = Propeller::REMUS100;
    let damp = remus::damping();
    let g0 = nominal_g(U_D_DEFAULT);
    let mut t = vec![
        Variable::parameter(
            DELTA,
            "Delta",
            "Line-of-sight look-ahead distance: psi_e_d = -atan(l_n/Delta), theta_e_d = atan(l_b/Delta)",
            8.0,
        )
        .unit("m")
        .min(1e-6),
        Variable::parameter(
            K_S,
            "k_s",
            "Along-track gain of the path-parameter law U_p = (V_t cos(theta_e) cos(psi_e) + k_s s_1)/(1 - kappa l_n)",
            0.5,
        )
        .unit("1/s")
        .min(0.0),
        Variable::parameter(
            MIN_DEN,
            "min_denominator",
            "Lower bound of 1 - kappa l_n in the path-parameter law (keeps U_p finite far inside a tight turn)",
            0.2,
        )
        .min(1e-6),
    ];
    t.extend(per_channel(
        K1,
        "k1",
        "Error feedback gain k1 of K_c = [k1, k2] (e'' + k2 e' + k1 e = 0)",
        Some("1/s2"),
        [1.0, 1.0],
        0.0,
    ));
    t.extend(per_channel(
        K2,
        "k2",
        "Error feedback gain k2 of K_c = [k1, k2]",
        Some("1/s"),
        [1.8, 1.8],
        0.0,
    ));
    t.push(
        Variable::parameter(
            Q1,
            "q1",
            "Q = diag(q1, q2) of the Lyapunov equation A^T P + P A = -Q (both channels)",
            1.0,
        )
        .min(0.0),
    );
    t.push(Variable::parameter(Q2, "q2", "Q = diag(q1, q2), second entry", 1.0).min(0.0));
    t.extend(per_channel(
        ETA,
        "eta",
        "Robust term gain: u_r = -B^T P e/eta",
        None,
        [4.0, 4.0],
        1e-9,
    ));
    t.extend(per_channel(
        MU1,
        "mu1",
        "Adaptation rate of the f weights, w_f' = -mu1 phi B^T P e (0: frozen)",
        None,
        [3.0, 3.0],
        0.0,
    ));
    t.extend(per_channel(
        MU2,
        "mu2",
        "Adaptation rate of the g weights, w_g' = -mu2 phi B^T P e u (0: frozen)",
        None,
        [0.5, 0.5],
        0.0,
    ));
    t.extend(per_channel(
        F_MAX,
        "f_max",
        "Projection bound of the f weights, |w_f,i| <= f_max",
        Some("rad/s2"),
        [2.0, 2.0],
        0.0,
    ));
    t.extend(per_channel(
        G_MIN,
        "g_min",
        "Projection lower bound of the g weights (g_hat >= g_min > 0)",
        Some("1/s2"),
        [0.2, 0.2],
        1e-9,
    ));
    t.extend(per_channel(
        G_MAX,
        "g_max",
        "Projection upper bound of the g weights",
        Some("1/s2"),
        [4.0, 4.0],
        1e-9,
    ));
    t.extend(per_channel(
        G0,
        "g0",
        "Initial g weights (all nodes): default the REMUS 100 fin effectiveness -x_fin rho A CL U^2/M_jj at U = 1.5 m/s",
        Some("1/s2"),
        g0,
        1e-9,
    ));
    t.extend(vector(RBF_SPAN, "rbf_span", 2, |vr, n, i| {
        let (what, unit) = [("error e (rad)", "rad"), ("error rate e' (rad/s)", "rad/s")][i];
        Variable::parameter(
            vr,
            n,
            &format!("Half-span of the RBF centre grid along the network input {what}"),
            [0.5, 0.5][i],
        )
        .unit(unit)
        .min(1e-9)
    }));
    t.push(
        Variable::parameter(
            RBF_WIDTH,
            "rbf_width",
            "Gaussian width of the RBF nodes in grid spacings",
            1.0,
        )
        .min(1e-9),
    );
    t.push(
        Variable::parameter(
            DELTA_MAX,
            "delta_max",
            "Fin command limit (REMUS 100: 15 deg)",
            remus::DELTA_MAX,
        )
        .unit("rad")
        .min(0.0),
    );
    t.push(
        Variable::tunable(U_D, "U_d", "Speed set-point (speed over ground U)", U_D_DEFAULT)
            .unit("m/s")
            .min(0.0),
    );
    t.push(
        Variable::parameter(
            KP_U,
            "kp_U",
            "Proportional gain of the speed loop, n_cmd = n_ff(U_d) + kp_U e_U + ki_U int e_U [rad/s per m/s]",
            80.0,
        )
        .min(0.0),
    );
    t.push(Variable::parameter(KI_U, "ki_U", "Integral gain of the speed loop [rad/s per m]", 20.0).min(0.0));
    t.push(
        Variable::parameter(
            N_MAX,
            "n_max",
            "Shaft speed limit of n_cmd (REMUS 100: 1525 rpm)",
            remus::N_MAX,
        )
        .unit("rad/s")
        .min(0.0),
    );
    t.push(
        Variable::parameter(RHO, "rho", "Water density of the speed feed-forward", prop.rho)
            .unit("kg/m3")
            .min(1e-9),
    );
    t.push(
        Variable::parameter(
            D_PROP,
            "D_prop",
            "Propeller diameter (feed-forward model)",
            prop.diameter,
        )
        .unit("m")
        .min(1e-9),
    );
    t.push(
        Variable::parameter(
            KT_0,
            "kt_0",
            "Thrust coefficient K_T at J = 0 (feed-forward model)",
            prop.kt_0,
        )
        .min(1e-9),
    );
    t.push(Variable::parameter(
        KT_MAX,
        "kt_max",
        "Thrust coefficient K_T at J = J_max (feed-forward model)",
        prop.kt_max,
    ));
    t.push(
        Variable::parameter(
            J_MAX,
            "J_max",
            "Advance number of the second K_T point (feed-forward model)",
            prop.j_max,
        )
        .min(1e-9),
    );
    t.push(
        Variable::parameter(
            T_PROP,
            "t_prop",
            "Thrust deduction t (feed-forward model)",
            prop.thrust_deduction,
        )
        .max(0.99),
    );
    t.push(Variable::parameter(
        WAKE,
        "wake",
        "Wake fraction w, V_a = (1 - w) u (feed-forward model)",
        prop.wake,
    ));
    t.push(
        Variable::parameter(
            D_LIN_U,
            "d_lin_u",
            "Linear surge damping of the feed-forward model (REMUS 100)",
            damp.linear[0],
        )
        .unit("N.s/m")
        .min(0.0),
    );
    t.push(
        Variable::parameter(
            D_DECAY_U,
            "d_decay_u",
            "Speed decay of the linear surge damping (feed-forward model)",
            damp.decay[0],
        )
        .unit("s/m")
        .min(0.0),
    );
    t.push(
        Variable::parameter(
            D_QUAD_U,
            "d_quad_u",
            "Quadratic surge damping 1/2 rho S CD0 (feed-forward model)",
            damp.quadratic[0],
        )
        .unit("N.s2/m2")
        .min(0.0),
    );
    t.push(
        Variable::parameter(
            RBF_NODES,
            "rbf_nodes",
            "RBF nodes per axis of the 2-D grid over the network input z = [e, e'] (1..7; nodes = rbf_nodes^2)",
            5,
        )
        .min(1.0)
        .max(7.0),
    );

    // inputs
    t.extend(vector(P, "p", 3, |vr, n, i| {
        Variable::input(
            vr,
            n,
            &format!("Vehicle position (auv6 output p), NED, {}", NED[i]),
            0.0,
        )
        .unit("m")
    }));
    let en = ["roll phi", "pitch theta", "yaw psi"];
    t.extend(vector(EULER, "euler", 3, |vr, n, i| {
        Variable::input(
            vr,
            n,
            &format!("Vehicle ZYX Euler angle (auv6 output euler): {}", en[i]),
            0.0,
        )
        .unit("rad")
    }));
    t.extend(vector(NU, "nu", 6, |vr, n, i| {
        Variable::input(
            vr,
            n,
            &format!(
                "Body velocity over ground {} ({}), FRD (auv6 output nu)",
                DOF[i].0, DOF[i].1
            ),
            if i == 0 { U_D_DEFAULT } else { 0.0 },
        )
        .unit(DOF[i].2)
    }));
    t.extend(vector(NU_DOT, "nu_dot", 6, |vr, n, i| {
        Variable::input(
            vr,
            n,
            &format!(
                "Body acceleration d{}/dt (auv6 output nu_dot); entries 1-3 are used",
                DOF[i].0
            ),
            0.0,
        )
        .unit(if i < 3 { "m/s2" } else { "rad/s2" })
    }));
    t.push(Variable::input(U, "U", "Speed over ground |nu1| (auv6 output U)", U_D_DEFAULT).unit("m/s"));
    t.extend(vector(P_D, "p_d", 3, |vr, n, i| {
        Variable::input(
            vr,
            n,
            &format!("Path point p_d(varpi) (path output), NED, {}", NED[i]),
            0.0,
        )
        .unit("m")
    }));
    let frame_in = |vr: u32, base: &str, what: &str, start: [f64; 3]| {
        vector(vr, base, 3, |vr, n, i| {
            Variable::input(
                vr,
                n,
                &format!("Serret-Frenet {what} of the path (path output), NED, {}", NED[i]),
                start[i],
            )
        })
    };
    t.extend(frame_in(T, "t", "unit tangent", [1.0, 0.0, 0.0]));
    t.extend(frame_in(N, "n", "unit principal normal", [0.0, 1.0, 0.0]));
    t.extend(frame_in(B, "b", "unit binormal t x n", [0.0, 0.0, 1.0]));
    t.push(Variable::input(KAPPA, "kappa", "Path curvature (path output), >= 0", 0.0).unit("1/m"));
    t.push(Variable::input(TORSION, "torsion", "Path torsion (path output)", 0.0).unit("1/m"));
    t.push(Variable::input(
        VARPI,
        "varpi",
        "Path parameter (path output; informational, not used by the law)",
        0.0,
    ));

    // outputs and their direct feedthrough
    let p = names("p", 3);
    let eu = names("euler", 3);
    let nu: Vec<String> = names("nu", 6);
    let nu1 = nu[..3].to_vec();
    let nud = names("nu_dot", 3);
    let pd = names("p_d", 3);
    let tt = names("t", 3);
    let nn = names("n", 3);
    let bb = names("b", 3);
    let k = vec!["kappa".to_string()];
    let tor = vec!["torsion".to_string()];
    let all = cat(&[
        p.clone(),
        eu.clone(),
        nu,
        nud,
        pd.clone(),
        tt.clone(),
        nn.clone(),
        bb.clone(),
        k.clone(),
        tor,
    ]);
    let u_in = vec!["U".to_string()];
    t.push(
        Variable::output(
            U_P,
            "U_p",
            "Path speed U_p = varpi' (arc length) = (V_t cos(theta_e) cos(psi_e) + k_s s_1)/(1 - kappa l_n), to the path FMU input U_p",
        )
        .unit("m/s")
        .feedthrough(&cat(&[p.clone(), eu.clone(), nu1.clone(), pd.clone(), tt.clone(), nn.clone(), k])),
    );
    t.push(
        Variable::output(
            N_CMD,
            "n_cmd",
            "Propeller shaft speed command, clamped to [0, n_max] (to auv6 n_cmd)",
        )
        .unit("rad/s")
        .feedthrough(&u_in),
    );
    t.push(
        Variable::output(
            DELTA_R_CMD,
            "delta_r_cmd",
            "Rudder command, clamped to delta_max; > 0 turns the bow to starboard (to auv6 delta_r_cmd)",
        )
        .unit("rad")
        .feedthrough(&all),
    );
    t.push(
        Variable::output(
            DELTA_S_CMD,
            "delta_s_cmd",
            "Stern-plane command, clamped to delta_max; > 0 pitches the bow up (to auv6 delta_s_cmd)",
        )
        .unit("rad")
        .feedthrough(&all),
    );
    let pos_dep = |f: &Vec<String>| cat(&[p.clone(), pd.clone(), f.clone()]);
    t.push(
        Variable::output(L_N, "l_n", "Cross-track error along the normal, n . (p - p_d)")
            .unit("m")
            .feedthrough(&pos_dep(&nn)),
    );
    t.push(
        Variable::output(L_B, "l_b", "Cross-track error along the binormal, b . (p - p_d)")
            .unit("m")
            .feedthrough(&pos_dep(&bb)),
    );
    t.push(
        Variable::output(
            S_1,
            "s_1",
            "Along-track error t . (p - p_d) (the path-parameter law drives it to 0)",
        )
        .unit("m")
        .feedthrough(&pos_dep(&tt)),
    );
    let vel_dep = |f: &[Vec<String>]| {
        let mut g = vec![eu.clone(), nu1.clone()];
        g.extend_from_slice(f);
        cat(&g)
    };
    t.push(
        Variable::output(
            THETA_E,
            "theta_e",
            "Elevation of the velocity over ground relative to SF, -asin(b . v/V_t)",
        )
        .unit("rad")
        .feedthrough(&vel_dep(std::slice::from_ref(&bb))),
    );
    t.push(
        Variable::output(
            PSI_E,
            "psi_e",
            "Azimuth of the velocity over ground relative to SF, atan2(n . v, t . v)",
        )
        .unit("rad")
        .feedthrough(&vel_dep(&[tt.clone(), nn.clone()])),
    );
    t.push(
        Variable::output(THETA_E_D, "theta_e_d", "Line-of-sight reference atan(l_b/Delta)")
            .unit("rad")
            .feedthrough(&pos_dep(&bb)),
    );
    t.push(
        Variable::output(PSI_E_D, "psi_e_d", "Line-of-sight reference -atan(l_n/Delta)")
            .unit("rad")
            .feedthrough(&pos_dep(&nn)),
    );
    t.push(
        Variable::output(E_U, "e_U", "Speed error U_d - U")
            .unit("m/s")
            .feedthrough(&u_in),
    );
    t.extend(vector(F_HAT, "f_hat", 2, |vr, n, i| {
        Variable::output(vr, n, &format!("NN estimate f_hat = w_f^T phi(z), {}", CH[i]))
            .unit("rad/s2")
            .feedthrough(&all)
    }));
    t.extend(vector(G_HAT, "g_hat", 2, |vr, n, i| {
        Variable::output(vr, n, &format!("NN estimate g_hat = w_g^T phi(z), {}", CH[i]))
            .unit("1/s2")
            .feedthrough(&all)
    }));
    t.extend(vector(W_F_NORM, "w_f_norm", 2, |vr, n, i| {
        Variable::output(vr, n, &format!("Euclidean norm of the f weights, {}", CH[i])).unit("rad/s2")
    }));
    t.extend(vector(W_G_NORM, "w_g_norm", 2, |vr, n, i| {
        Variable::output(vr, n, &format!("Euclidean norm of the g weights, {}", CH[i])).unit("1/s2")
    }));
    t.extend(vector(E_ATT, "e_att", 2, |vr, n, i| {
        Variable::output(vr, n, &format!("Inner-loop tracking error y_r - y, {}", CH[i]))
            .unit("rad")
            .feedthrough(&all)
    }));
    t.push(
        Variable::output(
            N_FF,
            "n_ff",
            "Feed-forward shaft speed of the thrust-drag balance at U_d",
        )
        .unit("rad/s"),
    );
    t
}
