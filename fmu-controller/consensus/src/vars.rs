//! The variable table of the `consensus` FMU.
//! Value references are pinned here. Own-plant inputs carry the names of the `auv3` outputs,
//! `tau[1]`, `tau[6]` the names of its inputs.

use path::params::PathVrs;

/// Number of neighbour slots.
pub const K: usize = 8;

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

const SURGE_SWAY: &[&str] = &["surge", "sway"];

fmu_export::variables! {
    use [M11 = 0, D11 = 3] auv3::diagonal_parameters(
        [M11, M11 + 1, M11 + 2, D11, D11 + 1, D11 + 2],
        " of the controller's model (seed 003 sec. 4.2)",
    );
    use [
        PATH_SHAPE = 1, PATH_ORIGIN = 40, PATH_DIRECTION = 43, PATH_RADIUS = 46, PATH_CLIMB = 47,
        PATH_PHASE0 = 48, PATH_CLOCKWISE = 0, PATH_WAYPOINTS = 0,
    ] PATH.variables();
    L = 6: parameter Real "l"[2] = 0.0,
        "Formation offset l_i in the path frame, {label}: eta_id = eta_d(w) + R(psi_d(w)) l", unit "m",
        labels &["along the path tangent", "to the right of the tangent (NED)"];
    A = 8: tunable Real "a"[K] = 0.0,
        "Edge weight a_ij to neighbour slot {i} (0 = no edge; multiplied by nbr_ok[{i}])", min 0.0;
    A0 = 16: tunable Real "a0" = 0.0, "Edge weight a_i0 to the virtual leader (0 = none; multiplied by leader_ok)",
        min 0.0;
    ALPHA = 17: tunable Real "alpha" = 1.0,
        "Linear consensus gain alpha (law 0); gain gamma of the delayed law (law 1; 1 = the seed's law)",
        unit "1/s", min 0.0;
    BETA = 18: tunable Real "beta" = 1.0, "Sign-term gain beta of law 0; must exceed v_l_max (checked at init)",
        unit "1/s", min 0.0;
    V_L_MAX = 19: parameter Real "v_l_max" = 0.5,
        "Bound on the virtual leader's path-parameter rate |w_0'| (path units per second)", unit "1/s", min 0.0;
    SIGN_EPS = 20: tunable Real "sign_eps" = 0.0,
        "Boundary layer of the sign term: sgn(s) -> sat(s / sign_eps); 0 = the seed's discontinuous sgn (default)",
        min 0.0;
    K_E = 21: tunable Real "k_e" = 2.0, "Path-following gain k_e (z1 = nu - v_r R^T eta_d^w + k_e M^-1 e)",
        unit "N.s/m", min 1e-12;
    K_MU = 22: tunable Real "k_mu" = 2.0, "Gain k_mu of the velocity error mu", unit "1/s", min 1e-12;
    K_Z2 = 23: tunable Real "k_z2" = 1.0, "Yaw-rate error gain k_z2", unit "N.m.s/rad", min 1e-12;
    LAMBDA = 24: tunable Real "Lambda" = 1.0, "Current-estimate adaptation: b_hat' = Lambda^-1 R M mu [s2]",
        min 1e-12;
    SIGMA = 25: tunable Real "sigma" = 1.0, "Yaw-disturbance adaptation: w3_hat' = z2 / sigma [rad/(N.m)]",
        min 1e-12;
    VARPI0 = 26: parameter Real "varpi0" = 0.0, "Initial path parameter w_i(0)";
    DELTA = 27: parameter Real "delta"[2] = 0.0,
        "Constant design vector delta (z1 = mu + delta), {label} component: delta1 < 0 keeps gamma2 away from 0 at low \
         speed at the price of a steady error e = M delta / k_e and a bias -R delta / k_e of b_hat (default 0)",
        unit "m/s", labels SURGE_SWAY;
    T_FILTER = 29: parameter Real "t_filter" = 0.2, "Time constant of the dirty derivative of r_d (r_d' estimate)",
        unit "s", min 1e-9;
    GAMMA2_MIN = 30: parameter Real "gamma2_min" = 0.02,
        "Smallest |gamma2| [N.s] divided by when solving for r_d (regularisation near the singularity)", min 1e-12;
    T_SPEED = 31: parameter Real "t_speed" = 1.0,
        "Time constant of the low-pass filter of w_i' whose output v_r the path follower uses (the rest, \
         w_i' - v_r, is the seed's perturbation xi~; filters the chattering of the sampled sign law)",
        unit "s", min 1e-9;
    R_MAX = 32: parameter Real "r_max" = 0.6, "Saturation |r_d| <= r_max of the desired yaw rate (large initial errors)",
        unit "rad/s", min 1e-9;
    B_MAX = 33: parameter Real "b_max" = 5.0,
        "Projection bound |b_hat| <= b_max of the current-force estimate (robust adaptation: keeps the \
         estimate bounded when the path follower cannot keep up, e.g. under a chattering reference)",
        unit "N", min 1e-9;
    W3_MAX = 34: parameter Real "w3_max" = 2.0, "Projection bound |w3_hat| <= w3_max of the yaw-disturbance estimate",
        unit "N.m", min 1e-9;
    LAW = 0: parameter Integer "law" = 0,
        "Consensus law: 0 sign consensus (fixed/switching topology), 1 delayed law (sign-corrected)",
        min 0.0, max 1.0;

    // inputs
    use [X = 100, Y = 101, PSI = 102, U = 103, V = 104, R = 105] auv3::state_inputs([X, Y, PSI, U, V, R], "Own");
    NBR_VARPI = 110: input Real "nbr_varpi"[K] = 0.0, "Path parameter w_j of the neighbour in slot {i}";
    NBR_VARPI_DOT = 120: input Real "nbr_varpi_dot"[K] = 0.0, "Path parameter rate w_j' of the neighbour in slot {i}",
        unit "1/s";
    NBR_OK = 130: input Real "nbr_ok"[K] = 1.0, "Link status of slot {i} (1 = up and data present, 0 = down)";
    LEADER_VARPI = 140: input Real "leader_varpi" = 0.0, "Path parameter w_0 of the virtual leader";
    LEADER_VARPI_DOT = 141: input Real "leader_varpi_dot" = 0.0, "Path parameter rate w_0' of the virtual leader",
        unit "1/s";
    LEADER_OK = 142: input Real "leader_ok" = 1.0, "Link status to the virtual leader (1 up, 0 down)";

    // outputs
    TAU_X = 200: output Real "tau[1]", "Surge force tau_u to the plant", unit "N", feeds &OWN;
    TAU_N = 201: output Real "tau[6]", "Yaw moment tau_r to the plant", unit "N.m", feeds &OWN;
    VARPI = 202: output Real "varpi", "Own path parameter w_i (state)";
    VARPI_DOT = 203: output Real "varpi_dot",
        "Own path parameter rate w_i' applied over the coming step (sampled law, state: no feedthrough)", unit "1/s";
    E = 204: output Real "e"[2], "Path-following error e = R^T(psi)(eta - eta_id), body {label}", unit "m",
        feeds &OWN[..3], labels SURGE_SWAY;
    B_HAT = 206: output Real "b_hat"[2], "Estimate of the world-frame current force b, {label}", unit "N",
        labels &["north", "east"];
    W3_HAT = 208: output Real "w3_hat", "Estimate of the yaw disturbance w3", unit "N.m";
    FORMATION_ERROR = 209: output Real "formation_error", "|eta_i - eta_id(w_i)|", unit "m", feeds &OWN[..2];
    MU = 210: output Real "mu"[2], "Velocity error mu = z1 - delta, {label}", unit "m/s", feeds &OWN,
        labels SURGE_SWAY;
    Z2 = 212: output Real "z2", "Yaw-rate error z2 = r - r_d", unit "rad/s", feeds &OWN;
    R_D = 213: output Real "r_d", "Desired yaw rate r_d", unit "rad/s", feeds &OWN;
    V_R = 215: output Real "v_r", "Filtered path-parameter rate v_r used by the path follower (state)", unit "1/s";
    CONSENSUS_S = 214: output Real "consensus_s",
        "Local disagreement s_i = sum a_ij (w_i - w_j) used for the coming step (state)";
}
