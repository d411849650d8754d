//! The variable table of the `leader_follower` FMU. Value references are pinned here. Own-plant
//! inputs carry the names of the `auv3` outputs; the leader's state arrives as `leader_p[1]`,
//! `leader_p[2]`, `leader_psi`, `leader_nu[1]`, `leader_nu[2]`, `leader_nu[6]`.

use marine::reduced::{FORMATION_D, FORMATION_M};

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

const CH: &[&str] = &["surge (tau[1])", "yaw (tau[6])"];

fmu_export::variables! {
    D = 0: parameter Real "d" = 3.0,
        "Formation distance d: l = [d cos theta, d sin theta] in the leader's body frame", unit "m", min 0.0;
    THETA = 1: parameter Real "theta" = std::f64::consts::PI,
        "Formation angle theta from the leader's surge axis towards starboard (pi = straight behind)", unit "rad";
    DELTA = 2: parameter Real "delta" = 1.0, "Desired distance delta > 0 between the follower and eta_r",
        unit "m", min 1e-9;
    K4 = 3: tunable Real "k4" = 1.0, "Line-of-sight angle gain k4 > 0 (alpha' = -k4 alpha)", unit "1/s", min 1e-12;
    K5 = 4: parameter Real "k5" = 0.5, "Distance gain k5, 0 < k5 < d22/m11 - U_r_max/delta (checked at init)",
        unit "1/s", min 1e-12;
    K6 = 5: tunable Real "k6" = 5.0, "Surge-error gain k6 (stability needs 2 k6 > 1)", unit "N.s/m", min 1e-12;
    K7 = 6: tunable Real "k7" = 2.0, "Yaw-rate-error gain k7 (stability needs 2 k7 > 1)", unit "N.m.s/rad",
        min 1e-12;
    NN_WIDTH = 11: parameter Real "nn_width" = 1.0, "Width of the Gaussian RBF nodes in normalised input units",
        min 1e-9;
    T_FILTER = 17: parameter Real "t_filter" = 0.2,
        "Time constant of the dirty derivatives of alpha_u, alpha_r (NN inputs alpha_u', alpha_r')",
        unit "s", min 1e-9;
    U_R_MAX = 18: parameter Real "U_r_max" = 1.0, "Bound U_v,max of the reference speed |v_r| (k5 condition)",
        unit "m/s", min 0.0;
    M11 = 19: parameter Real "m11" = FORMATION_M[0],
        "Surge inertia m11 used in the k5 condition (nominal; default: auv3 formation set)", unit "kg", min 1e-9;
    D22 = 20: parameter Real "d22" = FORMATION_D[1],
        "Sway damping d22 used in the k5 condition (nominal; default: auv3 formation set)", unit "N.s/m", min 0.0;
    RHO_MIN = 21: parameter Real "rho_min" = 0.05, "Lower bound of rho in the divisions by rho", unit "m",
        min 1e-9;
    NN_LEVELS = 0: parameter Integer "nn_levels" = 3,
        "RBF centres per input dimension (grid over [-1, 1]^5 of the normalised Z; nodes = levels^5 + 1)",
        min 1.0, max 7.0;
    GAMMA = 7: tunable Real "Gamma"[2] = 5.0, "NN adaptation gain Gamma_{i}, {label} channel (0 = NN off)",
        min 0.0, labels CH;
    SIGMA = 9: tunable Real "sigma"[2] = 0.01, "sigma-modification sigma_{i}, {label} channel", min 0.0,
        labels CH;
    NN_RANGE = 12: parameter Real "nn_range"[5] = [1.0, 0.5, 0.5, 0.5, 0.5],
        "Half-range of NN input Z_{i} = {label} (normalisation)", min 1e-9,
        labels &["u [m/s]", "v [m/s]", "r [rad/s]", "alpha_u' [m/s2]", "alpha_r' [rad/s2]"];

    // inputs
    use [X = 100, Y = 101, PSI = 102, U = 103, V = 104, R = 105] auv3::state_inputs([X, Y, PSI, U, V, R], "Follower");
    LEADER_X = 106: input Real "leader_p[1]" = 0.0, "Leader position north (its auv3 p[1])", unit "m";
    LEADER_Y = 107: input Real "leader_p[2]" = 0.0, "Leader position east (its auv3 p[2])", unit "m";
    LEADER_PSI = 108: input Real "leader_psi" = 0.0, "Leader heading psi_m (its auv3 euler[3])", unit "rad";
    LEADER_U = 109: input Real "leader_nu[1]" = 0.0, "Leader surge speed u_m", unit "m/s";
    LEADER_V = 110: input Real "leader_nu[2]" = 0.0, "Leader sway speed v_m", unit "m/s";
    LEADER_R = 111: input Real "leader_nu[6]" = 0.0, "Leader yaw rate r_m", unit "rad/s";

    // outputs, all direct feedthrough of every input
    TAU_X = 200: output Real "tau[1]", "Surge force tau1 to the follower plant", unit "N", feeds &INPUTS;
    TAU_N = 201: output Real "tau[6]", "Yaw moment tau2 to the follower plant", unit "N.m", feeds &INPUTS;
    RHO = 202: output Real "rho", "Distance rho between the follower and eta_r", unit "m", feeds &INPUTS;
    ALPHA = 203: output Real "alpha", "Line-of-sight angle alpha relative to the follower's heading", unit "rad",
        feeds &INPUTS;
    RHO_BAR = 204: output Real "rho_bar", "rho - delta", unit "m", feeds &INPUTS;
    Z1 = 205: output Real "z1", "Surge error z1 = u - alpha_u", unit "m/s", feeds &INPUTS;
    Z2 = 206: output Real "z2", "Yaw-rate error z2 = r - alpha_r", unit "rad/s", feeds &INPUTS;
    W_HAT_NORM = 207: output Real "W_hat_norm", "|W_hat| (both channels)", feeds &INPUTS;
    CHI = 208: output Real "chi", "Angle chi between the line of sight and the reference's course", unit "rad",
        feeds &INPUTS;
    ALPHA_U = 209: output Real "alpha_u", "Virtual surge control alpha_u", unit "m/s", feeds &INPUTS;
    ALPHA_R = 210: output Real "alpha_r", "Virtual yaw-rate control alpha_r", unit "rad/s", feeds &INPUTS;
}
