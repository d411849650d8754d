//! The variable table shared by the RPY controllers (`hierarchical`, `passivity`). Value
//! references are pinned here: they are the interface that scenarios and users rely on. Input
//! names equal the output names of the `multirotor`, `reference` and `wrench_estimator` FMUs,
//! output names equal the `multirotor` inputs. Each inner law adds its parameters at value
//! references 40 to 99 and its diagnostics at 243 to 299.

use fmu_export::{Variable, vector};
use multirotor::signals::{FlatVrs, LawBodyVrs, StateVrs, YawVrs, names};
use plant_physics::rotors::MAX_ROTORS;

/// Value references (per base type) of the shared part.
pub mod vr {
    // Real parameters
    pub const M: u32 = 0;
    pub const G: u32 = 1;
    pub const J: u32 = 2; // 2..=10, row-major
    pub const KP: u32 = 11;
    pub const KD: u32 = 12;
    pub const KI: u32 = 13;
    pub const OMEGA_F: u32 = 14;
    pub const ZETA_F: u32 = 15;
    pub const ARM_LENGTH: u32 = 16;
    pub const K_F: u32 = 17;
    pub const K_M: u32 = 18;
    pub const ROTOR_AZIMUTH: u32 = 19; // 19..=26
    /// First value reference of the inner law's parameters.
    pub const LAW_PARAMS: u32 = 40;
    // Real inputs
    pub const P: u32 = 100;
    pub const V: u32 = 103;
    pub const R: u32 = 106; // 106..=114
    pub const OMEGA: u32 = 115;
    pub const P_D: u32 = 118;
    pub const V_D: u32 = 121;
    pub const A_D: u32 = 124;
    pub const PSI_D: u32 = 127;
    pub const PSI_D_DOT: u32 = 128;
    pub const PSI_D_DDOT: u32 = 129;
    pub const F_EXT_HAT: u32 = 130;
    pub const TAU_EXT_HAT: u32 = 133;
    // Real outputs
    pub const F: u32 = 200;
    pub const TAU: u32 = 201;
    pub const W_CMD: u32 = 204; // 204..=211
    pub const E_P: u32 = 212;
    pub const E_P_NORM: u32 = 215;
    pub const E_V: u32 = 216;
    pub const ETA: u32 = 219;
    pub const ETA_D: u32 = 222;
    pub const ETA_D_DOT: u32 = 225;
    pub const ETA_D_DDOT: u32 = 228;
    pub const E_ETA: u32 = 231;
    pub const E_ETA_DOT: u32 = 234;
    pub const MU: u32 = 237;
    pub const XI: u32 = 240;
    /// First value reference of the inner law's diagnostics.
    pub const LAW_OUTPUTS: u32 = 243;
    // Integer parameters
    pub const FRAME: u32 = 0;
    pub const ROTOR_COUNT: u32 = 1;
    pub const ROTOR_SPIN: u32 = 2; // 2..=9
}

/// World and body axes, for descriptions.
pub use multirotor::signals::{AXES, BODY};
/// Euler angles, for descriptions.
pub const EULER: [&str; 3] = ["roll phi", "pitch theta", "yaw psi"];

/// Lee, Leok, McClamroch 2010 quadrotor inertia diagonal (REFERENCE.md, seed 001).
pub use multirotor::signals::LEE_J;
/// Default position gain: outer poles at 2.5 rad/s, damping 0.8 (`s^2 + 4 s + 6.25`).
pub const DEFAULT_KP: f64 = 6.25;
/// Default velocity gain (see [`DEFAULT_KP`]).
pub const DEFAULT_KD: f64 = 4.0;
/// Default differentiator natural frequency: three times the default attitude poles (20 rad/s).
pub const DEFAULT_OMEGA_F: f64 = 60.0;
/// Default differentiator damping.
pub const DEFAULT_ZETA_F: f64 = 0.7;

/// Input names of each input group, for the feedthrough declarations.
#[derive(Debug, Clone)]
pub struct Deps {
    /// `p[i]`.
    pub p: Vec<String>,
    /// `v[i]`.
    pub v: Vec<String>,
    /// The entries of `R` that its ZYX angles read (`R[1,1]` and `R[2,1]` are not read:
    /// roll from `R[3,2], R[3,3]`, pitch from the third row, yaw from `R[1,2], R[1,3], R[2,2],
    /// R[2,3]` and the roll).
    pub r: Vec<String>,
    /// `omega[i]`.
    pub omega: Vec<String>,
    /// `p_d[i]`.
    pub p_d: Vec<String>,
    /// `v_d[i]`.
    pub v_d: Vec<String>,
    /// `a_d[i]`.
    pub a_d: Vec<String>,
    /// `psi_d`.
    pub psi_d: Vec<String>,
    /// `psi_d_dot`.
    pub psi_d_dot: Vec<String>,
    /// `psi_d_ddot`.
    pub psi_d_ddot: Vec<String>,
    /// `f_ext_hat[i]`.
    pub f_hat: Vec<String>,
    /// `tau_ext_hat[i]`.
    pub tau_hat: Vec<String>,
}

impl Default for Deps {
    fn default() -> Self {
        Self::new()
    }
}

impl Deps {
    /// Every group.
    pub fn new() -> Self {
        Deps {
            p: names("p", 3),
            v: names("v", 3),
            r: ["R[1,2]", "R[1,3]", "R[2,2]", "R[2,3]", "R[3,1]", "R[3,2]", "R[3,3]"]
                .map(String::from)
                .to_vec(),
            omega: names("omega", 3),
            p_d: names("p_d", 3),
            v_d: names("v_d", 3),
            a_d: names("a_d", 3),
            psi_d: vec!["psi_d".into()],
            psi_d_dot: vec!["psi_d_dot".into()],
            psi_d_ddot: vec!["psi_d_ddot".into()],
            f_hat: names("f_ext_hat", 3),
            tau_hat: names("tau_ext_hat", 3),
        }
    }

    /// The union of `groups`.
    pub fn of(groups: &[&Vec<String>]) -> Vec<String> {
        groups.iter().flat_map(|g| g.iter().cloned()).collect()
    }

    /// Inputs of the thrust (and of `mu` after the estimate).
    pub fn thrust(&self) -> Vec<String> {
        Self::of(&[&self.p, &self.v, &self.p_d, &self.v_d, &self.a_d, &self.f_hat])
    }

    /// Inputs of the desired roll and pitch.
    pub fn tilt(&self) -> Vec<String> {
        Self::of(&[
            &self.p,
            &self.v,
            &self.p_d,
            &self.v_d,
            &self.a_d,
            &self.psi_d,
            &self.f_hat,
        ])
    }

    /// Entries of `R` that ZYX angle `i` (0 roll, 1 pitch, 2 yaw) reads.
    pub fn r_euler(i: usize) -> Vec<String> {
        let e: &[&str] = match i {
            0 => &["R[3,2]", "R[3,3]"],
            1 => &["R[3,1]", "R[3,2]", "R[3,3]"],
            _ => &["R[1,2]", "R[1,3]", "R[2,2]", "R[2,3]", "R[3,2]", "R[3,3]"],
        };
        e.iter().map(|s| s.to_string()).collect()
    }

    /// Inputs of component `i` of `eta' = Q(eta)^-1 omega`: `phi' = w1 + s_phi t_theta w2 +
    /// c_phi t_theta w3`, `theta' = c_phi w2 - s_phi w3`, `psi' = (s_phi w2 + c_phi w3)/c_theta`.
    pub fn eta_dot(&self, i: usize) -> Vec<String> {
        let mut d = Self::r_euler(if i == 1 { 0 } else { 1 });
        d.extend(self.omega[if i == 0 { 0 } else { 1 }..].iter().cloned());
        d
    }

    /// Inputs of component `i` (0 roll, 1 pitch, 2 yaw) of `e_eta`.
    pub fn e_eta(&self, i: usize) -> Vec<String> {
        let mut d = Self::r_euler(i);
        d.extend(if i < 2 { self.tilt() } else { self.psi_d.clone() });
        d
    }

    /// Inputs of component `i` of `e_eta'`.
    pub fn e_eta_dot(&self, i: usize) -> Vec<String> {
        let mut d = self.eta_dot(i);
        if i == 2 {
            d.extend(self.psi_d_dot.clone());
        }
        d
    }

    /// Inputs of component `i` of the attitude law's virtual controls (`e_eta`, `e_eta'` and
    /// `eta_d''` of that axis).
    pub fn attitude_axis(&self, i: usize) -> Vec<String> {
        let mut d = self.e_eta(i);
        for n in self.e_eta_dot(i) {
            if !d.contains(&n) {
                d.push(n);
            }
        }
        if i == 2 {
            d.extend(self.psi_d_ddot.clone());
        }
        d
    }

    /// Inputs of torque component `i`: every input but the other components of `tau_ext_hat`
    /// (the estimate is subtracted component-wise).
    pub fn torque(&self, i: usize) -> Vec<String> {
        let mut d = self.all();
        d.retain(|n| !n.starts_with("tau_ext_hat") || *n == self.tau_hat[i]);
        d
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
            &self.psi_d,
            &self.psi_d_dot,
            &self.psi_d_ddot,
            &self.f_hat,
            &self.tau_hat,
        ])
    }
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

/// The shared table followed by the inner law's `law` variables.
pub fn table(law: Vec<Variable>) -> Vec<Variable> {
    use vr::*;
    let mut t = LawBodyVrs::new(M, G, J).parameters();
    t.push(
        Variable::tunable(
            KP,
            "kp",
            "Position gain of mu_d = a_d - kp e_p - kd e_p' - ki xi (default: outer poles at 2.5 rad/s, damping 0.8)",
            DEFAULT_KP,
        )
        .unit("1/s2")
        .min(0.0),
    );
    t.push(
        Variable::tunable(
            KD,
            "kd",
            "Velocity gain of mu_d (default 4: damping 0.8 with kp = 6.25)",
            DEFAULT_KD,
        )
        .unit("1/s")
        .min(0.0),
    );
    t.push(
        Variable::tunable(
            KI,
            "ki",
            "Integral gain of mu_d (0: no integral action); needs kd kp > ki (Hurwitz)",
            0.0,
        )
        .unit("1/s3")
        .min(0.0),
    );
    t.push(
        Variable::parameter(
            OMEGA_F,
            "omega_f",
            "Natural frequency of the second-order low-pass differentiator of the desired roll and pitch (must \
             exceed the attitude poles)",
            DEFAULT_OMEGA_F,
        )
        .unit("rad/s")
        .min(0.0),
    );
    t.push(Variable::parameter(ZETA_F, "zeta_f", "Damping ratio of the differentiator", DEFAULT_ZETA_F).min(0.0));
    t.extend(ROTORS.variables());

    // inputs: the plant's outputs
    t.extend(StateVrs::new(P, V, R, OMEGA).inputs());
    // inputs: the reference's outputs
    t.extend(FlatVrs::new(P_D, V_D, A_D).inputs());
    t.extend(YawVrs::new(PSI_D, PSI_D_DOT, PSI_D_DDOT).inputs());
    // inputs: the wrench estimator's outputs
    t.extend(vector(F_EXT_HAT, "f_ext_hat", 3, |vr, n, i| {
        Variable::input(
            vr,
            n,
            &format!(
                "Estimated external force, world frame (0 without estimator), {}",
                AXES[i]
            ),
            0.0,
        )
        .unit("N")
    }));
    t.extend(vector(TAU_EXT_HAT, "tau_ext_hat", 3, |vr, n, i| {
        Variable::input(
            vr,
            n,
            &format!(
                "Estimated external torque, body frame (0 without estimator), {}",
                BODY[i]
            ),
            0.0,
        )
        .unit("N.m")
    }));

    // outputs, with their exact direct feedthrough
    let d = Deps::new();
    let all = d.all();
    t.push(
        Variable::output(F, "f", "Total thrust command u_T along -b3 (>= 0)")
            .unit("N")
            .feedthrough(&d.thrust()),
    );
    t.extend(vector(TAU, "tau", 3, |vr, n, i| {
        Variable::output(vr, n, &format!("Control torque command, body frame, {}", BODY[i]))
            .unit("N.m")
            .feedthrough(&d.torque(i))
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
    t.extend(vector(E_P, "e_p", 3, |vr, n, i| {
        Variable::output(vr, n, &format!("Position error p - p_d, NED, {}", AXES[i]))
            .unit("m")
            .feedthrough(&[d.p[i].clone(), d.p_d[i].clone()])
    }));
    t.push(
        Variable::output(E_P_NORM, "e_p_norm", "Position error norm |p - p_d|")
            .unit("m")
            .feedthrough(&Deps::of(&[&d.p, &d.p_d])),
    );
    t.extend(vector(E_V, "e_v", 3, |vr, n, i| {
        Variable::output(vr, n, &format!("Velocity error v - v_d, NED, {}", AXES[i]))
            .unit("m/s")
            .feedthrough(&[d.v[i].clone(), d.v_d[i].clone()])
    }));
    t.extend(vector(ETA, "eta", 3, |vr, n, i| {
        Variable::output(vr, n, &format!("Measured ZYX Euler angle, {}", EULER[i]))
            .unit("rad")
            .feedthrough(&Deps::r_euler(i))
    }));
    t.extend(vector(ETA_D, "eta_d", 3, |vr, n, i| {
        Variable::output(
            vr,
            n,
            &format!(
                "Desired Euler angle (roll, pitch from the thrust direction; yaw = psi_d), {}",
                EULER[i]
            ),
        )
        .unit("rad")
        .feedthrough(&if i < 2 { d.tilt() } else { d.psi_d.clone() })
    }));
    t.extend(vector(ETA_D_DOT, "eta_d_dot", 3, |vr, n, i| {
        Variable::output(
            vr,
            n,
            &format!(
                "Desired Euler rate (roll, pitch: differentiator state; yaw: psi_d_dot), {}",
                EULER[i]
            ),
        )
        .unit("rad/s")
        .feedthrough(&if i < 2 { Vec::new() } else { d.psi_d_dot.clone() })
    }));
    t.extend(vector(ETA_D_DDOT, "eta_d_ddot", 3, |vr, n, i| {
        Variable::output(
            vr,
            n,
            &format!(
                "Desired Euler acceleration (roll, pitch: differentiator; yaw: psi_d_ddot), {}",
                EULER[i]
            ),
        )
        .unit("rad/s2")
        .feedthrough(&if i < 2 { d.tilt() } else { d.psi_d_ddot.clone() })
    }));
    t.extend(vector(E_ETA, "e_eta", 3, |vr, n, i| {
        Variable::output(
            vr,
            n,
            &format!("Attitude error eta - eta_d wrapped to (-pi, pi], {}", EULER[i]),
        )
        .unit("rad")
        .feedthrough(&d.e_eta(i))
    }));
    t.extend(vector(E_ETA_DOT, "e_eta_dot", 3, |vr, n, i| {
        Variable::output(
            vr,
            n,
            &format!(
                "Attitude rate error eta' - eta_d', eta' = Q(eta)^-1 omega, {}",
                EULER[i]
            ),
        )
        .unit("rad/s")
        .feedthrough(&d.e_eta_dot(i))
    }));
    t.extend(vector(MU, "mu_d", 3, |vr, n, i| {
        Variable::output(
            vr,
            n,
            &format!(
                "Virtual acceleration mu_d = a_d - kp e_p - kd e_p' - ki xi, NED, {}",
                AXES[i]
            ),
        )
        .unit("m/s2")
        .feedthrough(&[
            d.p[i].clone(),
            d.v[i].clone(),
            d.p_d[i].clone(),
            d.v_d[i].clone(),
            d.a_d[i].clone(),
        ])
    }));
    t.extend(vector(XI, "xi", 3, |vr, n, i| {
        Variable::output(
            vr,
            n,
            &format!("Integral of the position error (state), NED, {}", AXES[i]),
        )
        .unit("m.s")
        .feedthrough::<String>(&[])
    }));
    t.extend(law);
    t
}
