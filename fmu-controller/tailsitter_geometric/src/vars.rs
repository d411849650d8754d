//! The variable table of the `tailsitter_geometric` FMU. Value references are pinned here:
//! they are the interface that scenarios and users rely on. Input names equal the output
//! names of the `tailsitter` and `reference` FMUs, output names equal the `tailsitter` inputs.

use fmu_export::{Variable, vector};
use multirotor::signals::{FlatVrs, StateVrs, matrix_names, names};

/// Default parameters (see the documentation for the reasoning).
pub mod defaults {
    /// Mass \[kg\] (as the plant's default).
    pub const M: f64 = 1.5;
    /// Transverse inertia \[kg m^2\].
    pub const J1: f64 = 0.02;
    /// Axial inertia \[kg m^2\].
    pub const J2: f64 = 0.01;
    /// Thrust-point distance \[m\].
    pub const R: f64 = 0.1;
    /// k1 \[N/m\]: with k2, linear-region poles -k2 and -k1/(m k2).
    pub const K1: f64 = 9.0;
    /// k2 \[1/s\].
    pub const K2: f64 = 3.0;
    /// sigma_1 limits \[N\].
    pub const A1: f64 = 1.5;
    /// sigma_1 bound \[N\].
    pub const B1: f64 = 3.5;
    /// sigma_2 linear limit \[N\] (b1 < a2/2).
    pub const A2: f64 = 8.0;
    /// sigma_2 bound \[N\] (b2 < m g).
    pub const B2: f64 = 10.0;
    /// Smallest pseudo-thrust \[N\].
    pub const T_MIN: f64 = 2.0;
    /// Largest pseudo-thrust \[N\].
    pub const T_MAX: f64 = 30.0;
    /// Width of H's transitions \[N\].
    pub const W_H: f64 = 4.0;
    /// k_q \[1/s\].
    pub const KQ: f64 = 3.0;
    /// alpha \[rad/s^2\].
    pub const ALPHA: f64 = 50.0;
    /// k_Omega \[1/s\].
    pub const KOMEGA: f64 = 12.0;
    /// Delta (covers the gyroscopic coupling |1 - J2/J1|/2 = 0.25).
    pub const DELTA: f64 = 0.25;
    /// Boundary layer of U_Delta \[rad/s\].
    pub const TOL: f64 = 0.1;
    /// k3 \[N m s/rad\] (Omega3 decays at k3/J2 = 5/s).
    pub const K3: f64 = 0.05;
    /// k4.
    pub const K4: f64 = 1e-6;
}

// The inputs each output depends on (the law is stateless: all direct feedthrough).
/// Everything f^ (and so q_d, Psi, T) depends on.
const FORCE: &[&str] = &["p", "v", "R", "omega", "p_d", "v_d", "a_d"];
/// Everything Omega_d depends on (f^' needs the jerk).
const RATE: &[&str] = &["p", "v", "R", "omega", "p_d", "v_d", "a_d", "j_d"];
/// Every input.
const ALL: &[&str] = &["p", "v", "R", "omega", "p_d", "v_d", "a_d", "j_d", "s_d"];
const E_Y_DEPS: &[&str] = &["p", "R", "p_d"];

/// The thrust vector `f[1..=3]`: its third component reads no jerk and no snap (the macro's
/// `feeds` gives every element of an array the same list, so this block is built by hand).
fn thrust(vr: u32) -> Vec<Variable> {
    const BODY: [&str; 3] = ["forward (body x)", "right (body y)", "down (body z, the symmetry axis)"];
    let expand = |groups: &[&str]| -> Vec<String> {
        groups
            .iter()
            .flat_map(|g| if *g == "R" { matrix_names(g) } else { names(g, 3) })
            .collect()
    };
    vector(vr, "f", 3, |vr, n, i| {
        Variable::output(
            vr,
            n,
            &format!(
                "Thrust vector command, body frame FRD, {} (hovering (0, 0, -m g))",
                BODY[i]
            ),
        )
        .unit("N")
        .feedthrough(&expand(if i == 2 { FORCE } else { ALL }))
    })
}

fmu_export::variables! {
    M = 0: parameter Real "m" = defaults::M, "Vehicle mass used by the law", unit "kg", min 0.0;
    G = 1: parameter Real "g" = 9.81, "Gravitational acceleration along +e3 (down) used by the law",
        unit "m/s2", min 0.0;
    J1 = 2: parameter Real "J1" = defaults::J1,
        "Transverse moment of inertia used by the law (J = diag(J1, J1, J2))", unit "kg.m2", min 0.0;
    J2 = 3: parameter Real "J2" = defaults::J2, "Axial moment of inertia used by the law", unit "kg.m2", min 0.0;
    R_ARM = 4: parameter Real "r" = defaults::R,
        "Distance from the centre of mass to the thrust point +r b3, used by the law", unit "m", min 0.0;
    K1 = 5: tunable Real "k1" = defaults::K1,
        "Position gain k1 of eq. (26): linear-region error dynamics m e'' + (k1/k2 + m k2) e' + k1 e = 0",
        unit "N/m", min 0.0;
    K2 = 6: tunable Real "k2" = defaults::K2, "Gain k2 of eq. (26): linear-region poles -k2 and -k1/(m k2)",
        unit "1/s", min 0.0;
    A1 = 7: parameter Real "a1" = defaults::A1, "Linear limit of the inner saturation sigma_1 (eq. 26)",
        unit "N", min 0.0;
    B1 = 8: parameter Real "b1" = defaults::B1, "Bound of sigma_1; eq. (23) asks b1 < a2/2", unit "N", min 0.0;
    A2 = 9: parameter Real "a2" = defaults::A2, "Linear limit of the outer saturation sigma_2", unit "N", min 0.0;
    B2 = 10: parameter Real "b2" = defaults::B2, "Bound of sigma_2; the seed asks b2 < inf ||f_d||_inf (about m g)",
        unit "N", min 0.0;
    T_MIN = 11: parameter Real "T_min" = defaults::T_MIN, "Lower bound of the pseudo-thrust T = H(<f^, q>) (eq. 28)",
        unit "N", min 0.0;
    T_MAX = 12: parameter Real "T_max" = defaults::T_MAX, "Upper bound of the pseudo-thrust", unit "N", min 0.0;
    W_H = 13: parameter Real "w_H" = defaults::W_H,
        "Width of H's smooth transitions: H(s) = s on [T_min + w_H/2, T_max - w_H/2]", unit "N", min 0.0;
    KQ = 14: tunable Real "k_q" = defaults::KQ, "Reduced-attitude gain k_q of eq. (17)-(19)", unit "1/s", min 0.0;
    ALPHA = 15: tunable Real "alpha" = defaults::ALPHA, "Gain alpha on the configuration error in eq. (21)",
        unit "1/s2", min 0.0;
    KOMEGA = 16: tunable Real "k_Omega" = defaults::KOMEGA, "Angular-velocity error gain of eq. (21)",
        unit "1/s", min 0.0;
    DELTA = 17: tunable Real "Delta" = defaults::DELTA,
        "Uncertainty bound of eq. (7): |d| <= (|Omega| + |Omega|^2) Delta (Omega~ = Omega); the gyroscopic coupling \
         needs Delta >= |1 - J2/J1|/2",
        min 0.0;
    TOL = 18: tunable Real "tol" = defaults::TOL, "Boundary layer of the robust term U_Delta (eq. 20)",
        unit "rad/s", min 0.0;
    K3 = 19: tunable Real "k3" = defaults::K3, "Axial gain k3 of eq. (29)", unit "N.m.s/rad", min 0.0;
    K4 = 20: tunable Real "k4" = defaults::K4,
        "Axial gain of eq. (29) on (|U|^2 + Delta) (the seed's k2 there; SI values)", min 0.0;
    THETA0 = 21: parameter Real "theta0" = 30f64.to_radians(),
        "Attitude-error angle bound theta_0 < pi/2 of the theorem's conditions (31), for the initialization check",
        unit "rad", min 0.0;
    ACCEL_BOUND = 22: parameter Real "accel_bound" = 5.0,
        "Bound on |y_d''| over the trajectory for the eq. (31) check: ||f_d|| <= m (g + accel_bound)",
        unit "m/s2", min 0.0;
    ACCEL_Z_BOUND = 23: parameter Real "accel_z_bound" = 3.0,
        "Bound on the vertical |y_d3''| for the check b2 < inf ||f_d||_inf >= m (g - accel_z_bound)",
        unit "m/s2", min 0.0;
    REFERENCE_POINT = 0: parameter Integer "reference_point" = 1,
        "Meaning of p_d: 0 the trajectory of the Huygens centre of oscillation y_d = p_d; 1 the centre of mass, \
         y_d = p_d - (J1/(r m)) e3 (exact when hovering)",
        min 0.0, max 1.0;
    CANCEL_GYRO = 0: parameter Boolean "cancel_gyro" = false,
        "Cancel the gyroscopic coupling (J1 - J2)/J1 Omega3 (Omega2, -Omega1) in f1, f2 (off: it is the disturbance d \
         of eq. 6 handled by the robust term, as in the seed)";

    // inputs: the plant's outputs
    use [P = 100, V = 103, R = 106, OMEGA = 115] StateVrs::new(P, V, R, OMEGA).inputs();
    use [P_D = 118, V_D = 121, A_D = 124, J_D = 127, S_D = 130]
        FlatVrs::new(P_D, V_D, A_D).with_jerk_snap(J_D, S_D).inputs();

    // outputs
    use [F = 200] thrust(F);
    TAU = 203: output Real "tau", "Axial torque command, eq. (29)", unit "N.m", feeds ALL;
    E_Y = 204: output Real "e_y"[3], "Error of the Huygens point y - y_d, NED, {axis}", unit "m", feeds E_Y_DEPS;
    E_Y_NORM = 207: output Real "e_y_norm", "|y - y_d|", unit "m", feeds E_Y_DEPS;
    E_V = 208: output Real "e_v"[3], "Velocity error of the Huygens point, NED, {axis}", unit "m/s",
        feeds &["v", "R", "omega", "v_d"];
    X_D = 211: output Real "x_d"[3], "Centre of mass that goes with y_d by flatness, y_d - (J1/(r m)) f_d/|f_d|, NED, {axis}",
        unit "m", feeds &["p_d", "a_d"];
    E_P_NORM = 214: output Real "e_p_norm", "Centre-of-mass error |p - x_d|", unit "m", feeds &["p", "p_d", "a_d"];
    Y_D = 215: output Real "y_d"[3], "Desired Huygens point y_d, NED, {axis}", unit "m", feeds &["p_d"];
    F_HAT = 218: output Real "f_hat"[3], "Commanded thrust vector f^ of eq. (24), NED, {axis}", unit "N", feeds FORCE;
    AXIS_D = 221: output Real "axis_d"[3], "Desired thrust axis q_d = f^/|f^| (eq. 27), NED, {axis}", feeds FORCE;
    PSI = 224: output Real "psi", "Configuration error Psi(q, q_d) on S^2, eq. (8), in [0, 2]", feeds FORCE;
    E_Q = 225: output Real "e_q"[3], "Attitude error vector e_q = d1 Psi (eq. 10), NED, {axis}", feeds FORCE;
    OMEGA_D = 228: output Real "omega_d"[2], "Desired angular velocity Omega_d{i} of eq. (19), body", unit "rad/s",
        feeds RATE;
    OMEGA_D_DOT = 230: output Real "omega_d_dot"[2], "Time derivative of Omega_d{i}, body", unit "rad/s2", feeds ALL;
    E_OMEGA = 232: output Real "e_omega"[2], "Angular-velocity error e_Omega{i} of eq. (19)", unit "rad/s",
        feeds RATE;
    U = 234: output Real "u"[2], "Commanded transverse angular acceleration U{i} of eq. (21)", unit "rad/s2",
        feeds ALL;
    T_PSEUDO = 236: output Real "T", "Pseudo-thrust T = H(<f^, q>) along the thrust axis, eq. (28)", unit "N",
        feeds FORCE;
    V_LYAP = 237: output Real "V_att",
        "Attitude Lyapunov function alpha Psi + |e_Omega|^2/2 (non-increasing up to the boundary layer)",
        unit "1/s2", feeds RATE;
    ANTIPODAL = 1: output Boolean "antipodal",
        "q = -q_d exactly: e_q has no direction (outside the open-dense set Psi^-1[0, 2))", feeds FORCE;
}
