//! The variable table of the `leader_follower` FMU. Value references are pinned here. Own-plant
//! inputs carry the names of the `auv3` outputs; the leader's state arrives as `leader_p[1]`,
//! `leader_p[2]`, `leader_psi`, `leader_nu[1]`, `leader_nu[2]`, `leader_nu[6]`.

use fmu_export::{Variable, vector};
use marine::reduced::{FORMATION_D, FORMATION_M};

/// Value references (per base type).
pub mod vr {
    // Real parameters
    pub const D: u32 = 0;
    pub const THETA: u32 = 1;
    pub const DELTA: u32 = 2;
    pub const K4: u32 = 3;
    pub const K5: u32 = 4;
    pub const K6: u32 = 5;
    pub const K7: u32 = 6;
    pub const GAMMA: u32 = 7; // Gamma[1], Gamma[2]
    pub const SIGMA: u32 = 9; // sigma[1], sigma[2]
    pub const NN_WIDTH: u32 = 11;
    pub const NN_RANGE: u32 = 12; // nn_range[1..5]
    pub const T_FILTER: u32 = 17;
    pub const U_R_MAX: u32 = 18;
    pub const M11: u32 = 19;
    pub const D22: u32 = 20;
    pub const RHO_MIN: u32 = 21;
    // Real inputs
    pub const X: u32 = 100;
    pub const Y: u32 = 101;
    pub const PSI: u32 = 102;
    pub const U: u32 = 103;
    pub const V: u32 = 104;
    pub const R: u32 = 105;
    pub const LEADER_X: u32 = 106;
    pub const LEADER_Y: u32 = 107;
    pub const LEADER_PSI: u32 = 108;
    pub const LEADER_U: u32 = 109;
    pub const LEADER_V: u32 = 110;
    pub const LEADER_R: u32 = 111;
    // Real outputs
    pub const TAU_X: u32 = 200;
    pub const TAU_N: u32 = 201;
    pub const RHO: u32 = 202;
    pub const ALPHA: u32 = 203;
    pub const RHO_BAR: u32 = 204;
    pub const Z1: u32 = 205;
    pub const Z2: u32 = 206;
    pub const W_HAT_NORM: u32 = 207;
    pub const CHI: u32 = 208;
    pub const ALPHA_U: u32 = 209;
    pub const ALPHA_R: u32 = 210;
    // Integer parameters
    pub const NN_LEVELS: u32 = 0;
}

/// Every input (all outputs are direct feedthrough of the current measurements).
pub const INPUTS: [&str; 12] = [
    "p[1]",
    "p[2]",
    "euler[3]",
    "nu[1]",
    "nu[2]",
    "nu[6]",
    "leader_p[1]",
    "leader_p[2]",
    "leader_psi",
    "leader_nu[1]",
    "leader_nu[2]",
    "leader_nu[6]",
];

/// The table.
pub fn table() -> Vec<Variable> {
    use vr::*;
    let mut t = vec![
        Variable::parameter(
            D,
            "d",
            "Formation distance d: l = [d cos theta, d sin theta] in the leader's body frame",
            3.0,
        )
        .unit("m")
        .min(0.0),
        Variable::parameter(
            THETA,
            "theta",
            "Formation angle theta from the leader's surge axis towards starboard (pi = straight behind)",
            std::f64::consts::PI,
        )
        .unit("rad"),
        Variable::parameter(
            DELTA,
            "delta",
            "Desired distance delta > 0 between the follower and eta_r",
            1.0,
        )
        .unit("m")
        .min(1e-9),
        Variable::tunable(K4, "k4", "Line-of-sight angle gain k4 > 0 (alpha' = -k4 alpha)", 1.0)
            .unit("1/s")
            .min(1e-12),
        Variable::parameter(
            K5,
            "k5",
            "Distance gain k5, 0 < k5 < d22/m11 - U_r_max/delta (checked at init)",
            0.5,
        )
        .unit("1/s")
        .min(1e-12),
        Variable::tunable(K6, "k6", "Surge-error gain k6 (stability needs 2 k6 > 1)", 5.0)
            .unit("N.s/m")
            .min(1e-12),
        Variable::tunable(K7, "k7", "Yaw-rate-error gain k7 (stability needs 2 k7 > 1)", 2.0)
            .unit("N.m.s/rad")
            .min(1e-12),
        Variable::parameter(
            NN_WIDTH,
            "nn_width",
            "Width of the Gaussian RBF nodes in normalised input units",
            1.0,
        )
        .min(1e-9),
        Variable::parameter(
            T_FILTER,
            "t_filter",
            "Time constant of the dirty derivatives of alpha_u, alpha_r (NN inputs alpha_u', alpha_r')",
            0.2,
        )
        .unit("s")
        .min(1e-9),
        Variable::parameter(
            U_R_MAX,
            "U_r_max",
            "Bound U_v,max of the reference speed |v_r| (k5 condition)",
            1.0,
        )
        .unit("m/s")
        .min(0.0),
        Variable::parameter(
            M11,
            "m11",
            "Surge inertia m11 used in the k5 condition (nominal; default: auv3 formation set)",
            FORMATION_M[0],
        )
        .unit("kg")
        .min(1e-9),
        Variable::parameter(
            D22,
            "d22",
            "Sway damping d22 used in the k5 condition (nominal; default: auv3 formation set)",
            FORMATION_D[1],
        )
        .unit("N.s/m")
        .min(0.0),
        Variable::parameter(RHO_MIN, "rho_min", "Lower bound of rho in the divisions by rho", 0.05)
            .unit("m")
            .min(1e-9),
        Variable::parameter(
            NN_LEVELS,
            "nn_levels",
            "RBF centres per input dimension (grid over [-1, 1]^5 of the normalised Z; nodes = levels^5 + 1)",
            3,
        )
        .min(1.0)
        .max(7.0),
    ];
    let ch = ["surge (tau[1])", "yaw (tau[6])"];
    t.extend(vector(GAMMA, "Gamma", 2, |vr, n, i| {
        Variable::tunable(
            vr,
            n,
            &format!("NN adaptation gain Gamma_{}, {} channel (0 = NN off)", i + 1, ch[i]),
            5.0,
        )
        .min(0.0)
    }));
    t.extend(vector(SIGMA, "sigma", 2, |vr, n, i| {
        Variable::tunable(
            vr,
            n,
            &format!("sigma-modification sigma_{}, {} channel", i + 1, ch[i]),
            0.01,
        )
        .min(0.0)
    }));
    let z = [
        "u [m/s]",
        "v [m/s]",
        "r [rad/s]",
        "alpha_u' [m/s2]",
        "alpha_r' [rad/s2]",
    ];
    let zr = [1.0, 0.5, 0.5, 0.5, 0.5];
    t.extend(vector(NN_RANGE, "nn_range", 5, |vr, n, i| {
        Variable::parameter(
            vr,
            n,
            &format!("Half-range of NN input Z_{} = {} (normalisation)", i + 1, z[i]),
            zr[i],
        )
        .min(1e-9)
    }));
    t.extend(auv3::state_inputs([X, Y, PSI, U, V, R], "Follower"));
    for (vr, n, what, unit) in [
        (LEADER_X, "leader_p[1]", "Leader position north (its auv3 p[1])", "m"),
        (LEADER_Y, "leader_p[2]", "Leader position east (its auv3 p[2])", "m"),
        (
            LEADER_PSI,
            "leader_psi",
            "Leader heading psi_m (its auv3 euler[3])",
            "rad",
        ),
        (LEADER_U, "leader_nu[1]", "Leader surge speed u_m", "m/s"),
        (LEADER_V, "leader_nu[2]", "Leader sway speed v_m", "m/s"),
        (LEADER_R, "leader_nu[6]", "Leader yaw rate r_m", "rad/s"),
    ] {
        t.push(Variable::input(vr, n, what, 0.0).unit(unit));
    }
    for (vr, n, what, unit) in [
        (TAU_X, "tau[1]", "Surge force tau1 to the follower plant", "N"),
        (TAU_N, "tau[6]", "Yaw moment tau2 to the follower plant", "N.m"),
        (RHO, "rho", "Distance rho between the follower and eta_r", "m"),
        (
            ALPHA,
            "alpha",
            "Line-of-sight angle alpha relative to the follower's heading",
            "rad",
        ),
        (RHO_BAR, "rho_bar", "rho - delta", "m"),
        (Z1, "z1", "Surge error z1 = u - alpha_u", "m/s"),
        (Z2, "z2", "Yaw-rate error z2 = r - alpha_r", "rad/s"),
        (W_HAT_NORM, "W_hat_norm", "|W_hat| (both channels)", ""),
        (
            CHI,
            "chi",
            "Angle chi between the line of sight and the reference's course",
            "rad",
        ),
        (ALPHA_U, "alpha_u", "Virtual surge control alpha_u", "m/s"),
        (ALPHA_R, "alpha_r", "Virtual yaw-rate control alpha_r", "rad/s"),
    ] {
        let v = Variable::output(vr, n, what).feedthrough(&INPUTS);
        t.push(if unit.is_empty() { v } else { v.unit(unit) });
    }
    t
}
