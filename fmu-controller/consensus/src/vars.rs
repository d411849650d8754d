//! The variable table of the `consensus` FMU.
//! Value references are pinned here. Own-plant inputs carry the names of the `auv3` outputs,
//! `tau[1]`, `tau[6]` the names of its inputs.

use fmu_export::{Variable, vector};
use guidance_path::params::PathVrs;

/// Number of neighbour slots.
pub const K: usize = 8;

/// Value references (per base type).
pub mod vr {
    // Real parameters
    pub const M11: u32 = 0; // m11..d33: 0..5
    pub const D11: u32 = 3;
    pub const L: u32 = 6; // l[1], l[2]
    pub const A: u32 = 8; // a[1..8]: 8..15
    pub const A0: u32 = 16;
    pub const ALPHA: u32 = 17;
    pub const BETA: u32 = 18;
    pub const V_L_MAX: u32 = 19;
    pub const SIGN_EPS: u32 = 20;
    pub const K_E: u32 = 21;
    pub const K_MU: u32 = 22;
    pub const K_Z2: u32 = 23;
    pub const LAMBDA: u32 = 24;
    pub const SIGMA: u32 = 25;
    pub const VARPI0: u32 = 26;
    pub const DELTA: u32 = 27; // delta[1], delta[2]
    pub const T_FILTER: u32 = 29;
    pub const GAMMA2_MIN: u32 = 30;
    pub const T_SPEED: u32 = 31;
    pub const R_MAX: u32 = 32;
    pub const B_MAX: u32 = 33;
    pub const W3_MAX: u32 = 34;
    pub const PATH_ORIGIN: u32 = 40;
    pub const PATH_DIRECTION: u32 = 43;
    pub const PATH_RADIUS: u32 = 46;
    pub const PATH_CLIMB: u32 = 47;
    pub const PATH_PHASE0: u32 = 48;
    // Real inputs
    pub const X: u32 = 100;
    pub const Y: u32 = 101;
    pub const PSI: u32 = 102;
    pub const U: u32 = 103;
    pub const V: u32 = 104;
    pub const R: u32 = 105;
    pub const NBR_VARPI: u32 = 110; // 110..117
    pub const NBR_VARPI_DOT: u32 = 120; // 120..127
    pub const NBR_OK: u32 = 130; // 130..137
    pub const LEADER_VARPI: u32 = 140;
    pub const LEADER_VARPI_DOT: u32 = 141;
    pub const LEADER_OK: u32 = 142;
    // Real outputs
    pub const TAU_X: u32 = 200;
    pub const TAU_N: u32 = 201;
    pub const VARPI: u32 = 202;
    pub const VARPI_DOT: u32 = 203;
    pub const E: u32 = 204; // e[1], e[2]
    pub const B_HAT: u32 = 206; // b_hat[1], b_hat[2]
    pub const W3_HAT: u32 = 208;
    pub const FORMATION_ERROR: u32 = 209;
    pub const MU: u32 = 210; // mu[1], mu[2]
    pub const Z2: u32 = 212;
    pub const R_D: u32 = 213;
    pub const CONSENSUS_S: u32 = 214;
    pub const V_R: u32 = 215;
    // Integer parameters
    pub const LAW: u32 = 0;
    pub const PATH_SHAPE: u32 = 1;
    // Boolean parameters
    pub const PATH_CLOCKWISE: u32 = 0;
    // String parameters
    pub const PATH_WAYPOINTS: u32 = 0;
}

/// The path block at this model's value references.
pub const PATH: PathVrs = PathVrs {
    shape: vr::PATH_SHAPE,
    origin: vr::PATH_ORIGIN,
    direction: vr::PATH_DIRECTION,
    radius: vr::PATH_RADIUS,
    climb: vr::PATH_CLIMB,
    phase0: vr::PATH_PHASE0,
    clockwise: vr::PATH_CLOCKWISE,
    waypoints: vr::PATH_WAYPOINTS,
};

/// Inputs every control output depends on directly (the own plant's measurements).
pub const OWN: [&str; 6] = auv3::STATE_OUTPUTS;

/// The table.
pub fn table() -> Vec<Variable> {
    use vr::*;
    let mut t = Vec::new();
    t.extend(auv3::diagonal_parameters(
        [M11, M11 + 1, M11 + 2, D11, D11 + 1, D11 + 2],
        " of the controller's model (seed 003 sec. 4.2)",
    ));
    t.extend(PATH.variables());
    let l_what = ["along the path tangent", "to the right of the tangent (NED)"];
    t.extend(vector(L, "l", 2, |vr, n, i| {
        Variable::parameter(
            vr,
            n,
            &format!(
                "Formation offset l_i in the path frame, {}: eta_id = eta_d(w) + R(psi_d(w)) l",
                l_what[i]
            ),
            0.0,
        )
        .unit("m")
    }));
    t.extend(vector(A, "a", K as u32, |vr, n, i| {
        Variable::tunable(
            vr,
            n,
            &format!(
                "Edge weight a_ij to neighbour slot {} (0 = no edge; multiplied by nbr_ok[{}])",
                i + 1,
                i + 1
            ),
            0.0,
        )
        .min(0.0)
    }));
    t.push(
        Variable::tunable(
            A0,
            "a0",
            "Edge weight a_i0 to the virtual leader (0 = none; multiplied by leader_ok)",
            0.0,
        )
        .min(0.0),
    );
    t.push(
        Variable::tunable(
            ALPHA,
            "alpha",
            "Linear consensus gain alpha (law 0); gain gamma of the delayed law (law 1; 1 = the seed's law)",
            1.0,
        )
        .unit("1/s")
        .min(0.0),
    );
    t.push(
        Variable::tunable(
            BETA,
            "beta",
            "Sign-term gain beta of law 0; must exceed v_l_max (checked at init)",
            1.0,
        )
        .unit("1/s")
        .min(0.0),
    );
    t.push(
        Variable::parameter(
            V_L_MAX,
            "v_l_max",
            "Bound on the virtual leader's path-parameter rate |w_0'| (path units per second)",
            0.5,
        )
        .unit("1/s")
        .min(0.0),
    );
    t.push(
        Variable::tunable(
            SIGN_EPS,
            "sign_eps",
            "Boundary layer of the sign term: sgn(s) -> sat(s / sign_eps); 0 = the seed's discontinuous sgn (default)",
            0.0,
        )
        .min(0.0),
    );
    for (vr, n, what, start, unit) in [
        (
            K_E,
            "k_e",
            "Path-following gain k_e (z1 = nu - v_r R^T eta_d^w + k_e M^-1 e)",
            2.0,
            "N.s/m",
        ),
        (K_MU, "k_mu", "Gain k_mu of the velocity error mu", 2.0, "1/s"),
        (K_Z2, "k_z2", "Yaw-rate error gain k_z2", 1.0, "N.m.s/rad"),
        (
            LAMBDA,
            "Lambda",
            "Current-estimate adaptation: b_hat' = Lambda^-1 R M mu [s2]",
            1.0,
            "",
        ),
        (
            SIGMA,
            "sigma",
            "Yaw-disturbance adaptation: w3_hat' = z2 / sigma [rad/(N.m)]",
            1.0,
            "",
        ),
    ] {
        let v = Variable::tunable(vr, n, what, start).min(1e-12);
        t.push(if unit.is_empty() { v } else { v.unit(unit) });
    }
    t.push(Variable::parameter(
        VARPI0,
        "varpi0",
        "Initial path parameter w_i(0)",
        0.0,
    ));
    t.extend(vector(DELTA, "delta", 2, |vr, n, i| {
        Variable::parameter(
            vr,
            n,
            &format!(
                "Constant design vector delta (z1 = mu + delta), {} component: delta1 < 0 keeps gamma2 away from 0 at low \
                 speed at the price of a steady error e = M delta / k_e and a bias -R delta / k_e of b_hat (default 0)",
                ["surge", "sway"][i]
            ),
            0.0,
        )
        .unit("m/s")
    }));
    t.push(
        Variable::parameter(
            T_FILTER,
            "t_filter",
            "Time constant of the dirty derivative of r_d (r_d' estimate)",
            0.2,
        )
        .unit("s")
        .min(1e-9),
    );
    t.push(
        Variable::parameter(
            GAMMA2_MIN,
            "gamma2_min",
            "Smallest |gamma2| [N.s] divided by when solving for r_d (regularisation near the singularity)",
            0.02,
        )
        .min(1e-12),
    );
    t.push(
        Variable::parameter(
            T_SPEED,
            "t_speed",
            "Time constant of the low-pass filter of w_i' whose output v_r the path follower uses (the rest, \
             w_i' - v_r, is the seed's perturbation xi~; filters the chattering of the sampled sign law)",
            1.0,
        )
        .unit("s")
        .min(1e-9),
    );
    t.push(
        Variable::parameter(
            R_MAX,
            "r_max",
            "Saturation |r_d| <= r_max of the desired yaw rate (large initial errors)",
            0.6,
        )
        .unit("rad/s")
        .min(1e-9),
    );
    t.push(
        Variable::parameter(
            B_MAX,
            "b_max",
            "Projection bound |b_hat| <= b_max of the current-force estimate (robust adaptation: keeps the \
             estimate bounded when the path follower cannot keep up, e.g. under a chattering reference)",
            5.0,
        )
        .unit("N")
        .min(1e-9),
    );
    t.push(
        Variable::parameter(
            W3_MAX,
            "w3_max",
            "Projection bound |w3_hat| <= w3_max of the yaw-disturbance estimate",
            2.0,
        )
        .unit("N.m")
        .min(1e-9),
    );
    t.push(
        Variable::parameter(
            LAW,
            "law",
            "Consensus law: 0 sign consensus (fixed/switching topology), 1 delayed law (sign-corrected)",
            0,
        )
        .min(0.0)
        .max(1.0),
    );
    t.extend(auv3::state_inputs([X, Y, PSI, U, V, R], "Own"));
    t.extend(vector(NBR_VARPI, "nbr_varpi", K as u32, |vr, n, i| {
        Variable::input(
            vr,
            n,
            &format!("Path parameter w_j of the neighbour in slot {}", i + 1),
            0.0,
        )
    }));
    t.extend(vector(NBR_VARPI_DOT, "nbr_varpi_dot", K as u32, |vr, n, i| {
        Variable::input(
            vr,
            n,
            &format!("Path parameter rate w_j' of the neighbour in slot {}", i + 1),
            0.0,
        )
        .unit("1/s")
    }));
    t.extend(vector(NBR_OK, "nbr_ok", K as u32, |vr, n, i| {
        Variable::input(
            vr,
            n,
            &format!("Link status of slot {} (1 = up and data present, 0 = down)", i + 1),
            1.0,
        )
    }));
    t.push(Variable::input(
        LEADER_VARPI,
        "leader_varpi",
        "Path parameter w_0 of the virtual leader",
        0.0,
    ));
    t.push(
        Variable::input(
            LEADER_VARPI_DOT,
            "leader_varpi_dot",
            "Path parameter rate w_0' of the virtual leader",
            0.0,
        )
        .unit("1/s"),
    );
    t.push(Variable::input(
        LEADER_OK,
        "leader_ok",
        "Link status to the virtual leader (1 up, 0 down)",
        1.0,
    ));
    for (vr, n, what, unit) in [
        (TAU_X, "tau[1]", "Surge force tau_u to the plant", "N"),
        (TAU_N, "tau[6]", "Yaw moment tau_r to the plant", "N.m"),
    ] {
        t.push(Variable::output(vr, n, what).unit(unit).feedthrough(&OWN));
    }
    t.push(Variable::output(VARPI, "varpi", "Own path parameter w_i (state)"));
    t.push(
        Variable::output(
            VARPI_DOT,
            "varpi_dot",
            "Own path parameter rate w_i' applied over the coming step (sampled law, state: no feedthrough)",
        )
        .unit("1/s"),
    );
    t.extend(vector(E, "e", 2, |vr, n, i| {
        Variable::output(
            vr,
            n,
            &format!(
                "Path-following error e = R^T(psi)(eta - eta_id), body {}",
                ["surge", "sway"][i]
            ),
        )
        .unit("m")
        .feedthrough(&OWN[..3])
    }));
    t.extend(vector(B_HAT, "b_hat", 2, |vr, n, i| {
        Variable::output(
            vr,
            n,
            &format!("Estimate of the world-frame current force b, {}", ["north", "east"][i]),
        )
        .unit("N")
    }));
    t.push(Variable::output(W3_HAT, "w3_hat", "Estimate of the yaw disturbance w3").unit("N.m"));
    t.push(
        Variable::output(FORMATION_ERROR, "formation_error", "|eta_i - eta_id(w_i)|")
            .unit("m")
            .feedthrough(&OWN[..2]),
    );
    t.extend(vector(MU, "mu", 2, |vr, n, i| {
        Variable::output(
            vr,
            n,
            &format!("Velocity error mu = z1 - delta, {}", ["surge", "sway"][i]),
        )
        .unit("m/s")
        .feedthrough(&OWN)
    }));
    t.push(
        Variable::output(Z2, "z2", "Yaw-rate error z2 = r - r_d")
            .unit("rad/s")
            .feedthrough(&OWN),
    );
    t.push(
        Variable::output(R_D, "r_d", "Desired yaw rate r_d")
            .unit("rad/s")
            .feedthrough(&OWN),
    );
    t.push(
        Variable::output(
            V_R,
            "v_r",
            "Filtered path-parameter rate v_r used by the path follower (state)",
        )
        .unit("1/s"),
    );
    t.push(Variable::output(
        CONSENSUS_S,
        "consensus_s",
        "Local disagreement s_i = sum a_ij (w_i - w_j) used for the coming step (state)",
    ));
    t
}
