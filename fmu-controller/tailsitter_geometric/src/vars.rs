//! The variable table of the `tailsitter_geometric` FMU. Value references are pinned here:
//! they are the interface that scenarios and users rely on. Input names equal the output
//! names of the `tailsitter` and `reference` FMUs, output names equal the `tailsitter` inputs.

use fmu_export::{Variable, vector};
use multirotor::signals::{AXES, FlatVrs, StateVrs, matrix_names, names};

/// Value references (per base type).
pub mod vr {
    // Real parameters
    pub const M: u32 = 0;
    pub const G: u32 = 1;
    pub const J1: u32 = 2;
    pub const J2: u32 = 3;
    pub const R_ARM: u32 = 4;
    pub const K1: u32 = 5;
    pub const K2: u32 = 6;
    pub const A1: u32 = 7;
    pub const B1: u32 = 8;
    pub const A2: u32 = 9;
    pub const B2: u32 = 10;
    pub const T_MIN: u32 = 11;
    pub const T_MAX: u32 = 12;
    pub const W_H: u32 = 13;
    pub const KQ: u32 = 14;
    pub const ALPHA: u32 = 15;
    pub const KOMEGA: u32 = 16;
    pub const DELTA: u32 = 17;
    pub const TOL: u32 = 18;
    pub const K3: u32 = 19;
    pub const K4: u32 = 20;
    pub const THETA0: u32 = 21;
    pub const ACCEL_BOUND: u32 = 22;
    pub const ACCEL_Z_BOUND: u32 = 23;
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
    pub const F: u32 = 200; // 200..=202
    pub const TAU: u32 = 203;
    pub const E_Y: u32 = 204;
    pub const E_Y_NORM: u32 = 207;
    pub const E_V: u32 = 208;
    pub const X_D: u32 = 211;
    pub const E_P_NORM: u32 = 214;
    pub const Y_D: u32 = 215;
    pub const F_HAT: u32 = 218;
    pub const AXIS_D: u32 = 221;
    pub const PSI: u32 = 224;
    pub const E_Q: u32 = 225;
    pub const OMEGA_D: u32 = 228; // 228..=229
    pub const OMEGA_D_DOT: u32 = 230; // 230..=231
    pub const E_OMEGA: u32 = 232; // 232..=233
    pub const U: u32 = 234; // 234..=235
    pub const T_PSEUDO: u32 = 236;
    pub const V_LYAP: u32 = 237;
    // Integer parameters
    pub const REFERENCE_POINT: u32 = 0;
    // Boolean parameters
    pub const CANCEL_GYRO: u32 = 0;
    // Boolean outputs
    pub const ANTIPODAL: u32 = 1;
}

const BODY: [&str; 3] = ["forward (body x)", "right (body y)", "down (body z, the symmetry axis)"];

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

/// The inputs each output depends on (the law is stateless: all direct feedthrough).
pub struct Deps {
    /// p
    pub p: Vec<String>,
    /// v
    pub v: Vec<String>,
    /// R
    pub r: Vec<String>,
    /// omega
    pub omega: Vec<String>,
    /// p_d
    pub p_d: Vec<String>,
    /// v_d
    pub v_d: Vec<String>,
    /// a_d
    pub a_d: Vec<String>,
    /// j_d
    pub j_d: Vec<String>,
    /// s_d
    pub s_d: Vec<String>,
}

impl Deps {
    /// All input groups by name.
    pub fn new() -> Self {
        Deps {
            p: names("p", 3),
            v: names("v", 3),
            r: matrix_names("R"),
            omega: names("omega", 3),
            p_d: names("p_d", 3),
            v_d: names("v_d", 3),
            a_d: names("a_d", 3),
            j_d: names("j_d", 3),
            s_d: names("s_d", 3),
        }
    }
    fn of(groups: &[&Vec<String>]) -> Vec<String> {
        groups.iter().flat_map(|g| g.iter().cloned()).collect()
    }
    /// Everything f^ (and so q_d, Psi, T) depends on.
    pub fn force(&self) -> Vec<String> {
        Self::of(&[&self.p, &self.v, &self.r, &self.omega, &self.p_d, &self.v_d, &self.a_d])
    }
    /// Everything Omega_d depends on (f^' needs the jerk).
    pub fn rate(&self) -> Vec<String> {
        Self::of(&[
            &self.p,
            &self.v,
            &self.r,
            &self.omega,
            &self.p_d,
            &self.v_d,
            &self.a_d,
            &self.j_d,
        ])
    }
    /// Every input.
    pub fn all(&self) -> Vec<String> {
        Self::of(&[
            &self.p,
            &self.v,
            &self.r,
            &self.omega,
            &self.p_d,
            &self.v_d,
            &self.a_d,
            &self.j_d,
            &self.s_d,
        ])
    }
}

impl Default for Deps {
    fn default() -> Self {
        Self::new()
    }
}

/// The table.
pub fn table() -> Vec<Variable> {
    use defaults as d;
    use vr::*;
    let par = |vr: u32, name: &str, desc: &str, v: f64, unit: &'static str| {
        Variable::parameter(vr, name, desc, v).unit(unit).min(0.0)
    };
    let tun = |vr: u32, name: &str, desc: &str, v: f64, unit: Option<&'static str>| {
        let x = Variable::tunable(vr, name, desc, v).min(0.0);
        match unit {
            Some(u) => x.unit(u),
            None => x,
        }
    };
    let mut t = Vec::new();
    t.extend([
        par(M, "m", "Vehicle mass used by the law", d::M, "kg"),
        par(G, "g", "Gravitational acceleration along +e3 (down) used by the law", 9.81, "m/s2"),
        par(J1, "J1", "Transverse moment of inertia used by the law (J = diag(J1, J1, J2))", d::J1, "kg.m2"),
        par(J2, "J2", "Axial moment of inertia used by the law", d::J2, "kg.m2"),
        par(
            R_ARM,
            "r",
            "Distance from the centre of mass to the thrust point +r b3, used by the law",
            d::R,
            "m",
        ),
        tun(
            K1,
            "k1",
            "Position gain k1 of eq. (26): linear-region error dynamics m e'' + (k1/k2 + m k2) e' + k1 e = 0",
            d::K1,
            Some("N/m"),
        ),
        tun(K2, "k2", "Gain k2 of eq. (26): linear-region poles -k2 and -k1/(m k2)", d::K2, Some("1/s")),
        par(A1, "a1", "Linear limit of the inner saturation sigma_1 (eq. 26)", d::A1, "N"),
        par(B1, "b1", "Bound of sigma_1; eq. (23) asks b1 < a2/2", d::B1, "N"),
        par(A2, "a2", "Linear limit of the outer saturation sigma_2", d::A2, "N"),
        par(B2, "b2", "Bound of sigma_2; the seed asks b2 < inf ||f_d||_inf (about m g)", d::B2, "N"),
        par(T_MIN, "T_min", "Lower bound of the pseudo-thrust T = H(<f^, q>) (eq. 28)", d::T_MIN, "N"),
        par(T_MAX, "T_max", "Upper bound of the pseudo-thrust", d::T_MAX, "N"),
        par(
            W_H,
            "w_H",
            "Width of H's smooth transitions: H(s) = s on [T_min + w_H/2, T_max - w_H/2]",
            d::W_H,
            "N",
        ),
        tun(KQ, "k_q", "Reduced-attitude gain k_q of eq. (17)-(19)", d::KQ, Some("1/s")),
        tun(ALPHA, "alpha", "Gain alpha on the configuration error in eq. (21)", d::ALPHA, Some("1/s2")),
        tun(KOMEGA, "k_Omega", "Angular-velocity error gain of eq. (21)", d::KOMEGA, Some("1/s")),
        tun(
            DELTA,
            "Delta",
            "Uncertainty bound of eq. (7): |d| <= (|Omega| + |Omega|^2) Delta (Omega~ = Omega); the gyroscopic coupling \
             needs Delta >= |1 - J2/J1|/2",
            d::DELTA,
            None,
        ),
        tun(TOL, "tol", "Boundary layer of the robust term U_Delta (eq. 20)", d::TOL, Some("rad/s")),
        tun(K3, "k3", "Axial gain k3 of eq. (29)", d::K3, Some("N.m.s/rad")),
        tun(K4, "k4", "Axial gain of eq. (29) on (|U|^2 + Delta) (the seed's k2 there; SI values)", d::K4, None),
        par(
            THETA0,
            "theta0",
            "Attitude-error angle bound theta_0 < pi/2 of the theorem's conditions (31), for the initialization check",
            30f64.to_radians(),
            "rad",
        ),
        par(
            ACCEL_BOUND,
            "accel_bound",
            "Bound on |y_d''| over the trajectory for the eq. (31) check: ||f_d|| <= m (g + accel_bound)",
            5.0,
            "m/s2",
        ),
        par(
            ACCEL_Z_BOUND,
            "accel_z_bound",
            "Bound on the vertical |y_d3''| for the check b2 < inf ||f_d||_inf >= m (g - accel_z_bound)",
            3.0,
            "m/s2",
        ),
    ]);
    t.push(
        Variable::parameter(
            REFERENCE_POINT,
            "reference_point",
            "Meaning of p_d: 0 the trajectory of the Huygens centre of oscillation y_d = p_d; 1 the centre of mass, \
             y_d = p_d - (J1/(r m)) e3 (exact when hovering)",
            1,
        )
        .min(0.0)
        .max(1.0),
    );
    t.push(Variable::parameter(
        CANCEL_GYRO,
        "cancel_gyro",
        "Cancel the gyroscopic coupling (J1 - J2)/J1 Omega3 (Omega2, -Omega1) in f1, f2 (off: it is the disturbance d \
         of eq. 6 handled by the robust term, as in the seed)",
        false,
    ));

    // inputs: the plant's outputs
    t.extend(StateVrs::new(P, V, R, OMEGA).inputs());
    t.extend(FlatVrs::new(P_D, V_D, A_D).with_jerk_snap(J_D, S_D).inputs());

    // outputs
    let dp = Deps::new();
    let (force, rate, all) = (dp.force(), dp.rate(), dp.all());
    t.extend(vector(F, "f", 3, |vr, n, i| {
        Variable::output(
            vr,
            n,
            &format!(
                "Thrust vector command, body frame FRD, {} (hovering (0, 0, -m g))",
                BODY[i]
            ),
        )
        .unit("N")
        .feedthrough(if i == 2 { &force } else { &all })
    }));
    t.push(
        Variable::output(TAU, "tau", "Axial torque command, eq. (29)")
            .unit("N.m")
            .feedthrough(&all),
    );
    let e_y_deps = Deps::of(&[&dp.p, &dp.r, &dp.p_d]);
    t.extend(vector(E_Y, "e_y", 3, |vr, n, i| {
        Variable::output(vr, n, &format!("Error of the Huygens point y - y_d, NED, {}", AXES[i]))
            .unit("m")
            .feedthrough(&e_y_deps)
    }));
    t.push(
        Variable::output(E_Y_NORM, "e_y_norm", "|y - y_d|")
            .unit("m")
            .feedthrough(&e_y_deps),
    );
    let e_v_deps = Deps::of(&[&dp.v, &dp.r, &dp.omega, &dp.v_d]);
    t.extend(vector(E_V, "e_v", 3, |vr, n, i| {
        Variable::output(vr, n, &format!("Velocity error of the Huygens point, NED, {}", AXES[i]))
            .unit("m/s")
            .feedthrough(&e_v_deps)
    }));
    let x_d_deps = Deps::of(&[&dp.p_d, &dp.a_d]);
    t.extend(vector(X_D, "x_d", 3, |vr, n, i| {
        Variable::output(
            vr,
            n,
            &format!(
                "Centre of mass that goes with y_d by flatness, y_d - (J1/(r m)) f_d/|f_d|, NED, {}",
                AXES[i]
            ),
        )
        .unit("m")
        .feedthrough(&x_d_deps)
    }));
    let e_p_deps = Deps::of(&[&dp.p, &dp.p_d, &dp.a_d]);
    t.push(
        Variable::output(E_P_NORM, "e_p_norm", "Centre-of-mass error |p - x_d|")
            .unit("m")
            .feedthrough(&e_p_deps),
    );
    t.extend(vector(Y_D, "y_d", 3, |vr, n, i| {
        Variable::output(vr, n, &format!("Desired Huygens point y_d, NED, {}", AXES[i]))
            .unit("m")
            .feedthrough(&dp.p_d)
    }));
    t.extend(vector(F_HAT, "f_hat", 3, |vr, n, i| {
        Variable::output(
            vr,
            n,
            &format!("Commanded thrust vector f^ of eq. (24), NED, {}", AXES[i]),
        )
        .unit("N")
        .feedthrough(&force)
    }));
    t.extend(vector(AXIS_D, "axis_d", 3, |vr, n, i| {
        Variable::output(
            vr,
            n,
            &format!("Desired thrust axis q_d = f^/|f^| (eq. 27), NED, {}", AXES[i]),
        )
        .feedthrough(&force)
    }));
    t.push(
        Variable::output(PSI, "psi", "Configuration error Psi(q, q_d) on S^2, eq. (8), in [0, 2]").feedthrough(&force),
    );
    t.extend(vector(E_Q, "e_q", 3, |vr, n, i| {
        Variable::output(
            vr,
            n,
            &format!("Attitude error vector e_q = d1 Psi (eq. 10), NED, {}", AXES[i]),
        )
        .feedthrough(&force)
    }));
    let two = ["1", "2"];
    t.extend(vector(OMEGA_D, "omega_d", 2, |vr, n, i| {
        Variable::output(
            vr,
            n,
            &format!("Desired angular velocity Omega_d{} of eq. (19), body", two[i]),
        )
        .unit("rad/s")
        .feedthrough(&rate)
    }));
    t.extend(vector(OMEGA_D_DOT, "omega_d_dot", 2, |vr, n, i| {
        Variable::output(vr, n, &format!("Time derivative of Omega_d{}, body", two[i]))
            .unit("rad/s2")
            .feedthrough(&all)
    }));
    t.extend(vector(E_OMEGA, "e_omega", 2, |vr, n, i| {
        Variable::output(vr, n, &format!("Angular-velocity error e_Omega{} of eq. (19)", two[i]))
            .unit("rad/s")
            .feedthrough(&rate)
    }));
    t.extend(vector(U, "u", 2, |vr, n, i| {
        Variable::output(
            vr,
            n,
            &format!("Commanded transverse angular acceleration U{} of eq. (21)", two[i]),
        )
        .unit("rad/s2")
        .feedthrough(&all)
    }));
    t.push(
        Variable::output(
            T_PSEUDO,
            "T",
            "Pseudo-thrust T = H(<f^, q>) along the thrust axis, eq. (28)",
        )
        .unit("N")
        .feedthrough(&force),
    );
    t.push(
        Variable::output(
            V_LYAP,
            "V_att",
            "Attitude Lyapunov function alpha Psi + |e_Omega|^2/2 (non-increasing up to the boundary layer)",
        )
        .unit("1/s2")
        .feedthrough(&rate),
    );
    t.push(
        Variable::output_of(
            ANTIPODAL,
            "antipodal",
            "q = -q_d exactly: e_q has no direction (outside the open-dense set Psi^-1[0, 2))",
            false,
        )
        .feedthrough(&force),
    );
    t
}
