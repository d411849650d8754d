//! The variable table shared by the RPY controllers (`hierarchical`, `passivity`). Value
//! references are pinned here: they are the interface that scenarios and users rely on. Input
//! names equal the output names of the `multirotor`, `reference` and `wrench_estimator` FMUs,
//! output names equal the `multirotor` inputs. Each inner law adds its parameters at value
//! references 40 to 99 and its diagnostics at 243 to 299.

use fmu_export::{Variable, vector};
use multirotor::signals::{FlatVrs, LawBodyVrs, StateVrs, YawVrs, names};
use plant_physics::rotors::MAX_ROTORS;

/// Value references (per base type): those of the shared part ([`var`] has their typed
/// handles) and where the inner law's block starts.
pub mod vr {
    pub use super::shared::vr::*;
    /// First value reference of the inner law's parameters.
    pub const LAW_PARAMS: u32 = 40;
    /// First value reference of the inner law's diagnostics.
    pub const LAW_OUTPUTS: u32 = 243;
}
pub use shared::var;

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

/// Real outputs `name[1..=n]`, `n = labels.len()`, whose elements read different inputs:
/// element `i` is described by `desc` with `{label}` replaced by `labels[i]` and depends on
/// `feeds(&Deps::new(), i)`. For `use [...]` in [`fmu_export::variables!`], whose `feeds`
/// gives every element of an array the same list.
pub fn outputs_each(
    vr: u32,
    name: &str,
    desc: &str,
    labels: &[&str],
    unit: &'static str,
    feeds: impl Fn(&Deps, usize) -> Vec<String>,
) -> Vec<Variable> {
    let d = Deps::new();
    vector(vr, name, labels.len() as u32, |vr, n, i| {
        Variable::output(vr, n, &desc.replace("{label}", labels[i]))
            .unit(unit)
            .feedthrough(&feeds(&d, i))
    })
}

/// [`Deps::thrust`].
const THRUST: &[&str] = &["p", "v", "p_d", "v_d", "a_d", "f_ext_hat"];
/// [`Deps::all`].
const ALL: &[&str] = &[
    "p",
    "v",
    "R[1,2]",
    "R[1,3]",
    "R[2,2]",
    "R[2,3]",
    "R[3,1]",
    "R[3,2]",
    "R[3,3]",
    "omega",
    "p_d",
    "v_d",
    "a_d",
    "psi_d",
    "psi_d_dot",
    "psi_d_ddot",
    "f_ext_hat",
    "tau_ext_hat",
];
/// [`Deps::torque`]: every input but the other components of `tau_ext_hat`.
const TORQUE: &[&str] = &[
    "p",
    "v",
    "R[1,2]",
    "R[1,3]",
    "R[2,2]",
    "R[2,3]",
    "R[3,1]",
    "R[3,2]",
    "R[3,3]",
    "omega",
    "p_d",
    "v_d",
    "a_d",
    "psi_d",
    "psi_d_dot",
    "psi_d_ddot",
    "f_ext_hat",
    "tau_ext_hat[{i}]",
];

mod shared {
    use super::{
        ALL, AXES, BODY, DEFAULT_KD, DEFAULT_KP, DEFAULT_OMEGA_F, DEFAULT_ZETA_F, Deps, EULER, FlatVrs, LawBodyVrs,
        MAX_ROTORS, ROTORS, StateVrs, THRUST, TORQUE, YawVrs, outputs_each,
    };

    fmu_export::variables! {
        use [M = 0, G = 1, J = 2] LawBodyVrs::new(M, G, J).parameters();
        KP = 11: tunable Real "kp" = DEFAULT_KP,
            "Position gain of mu_d = a_d - kp e_p - kd e_p' - ki xi (default: outer poles at 2.5 rad/s, damping 0.8)",
            unit "1/s2", min 0.0;
        KD = 12: tunable Real "kd" = DEFAULT_KD, "Velocity gain of mu_d (default 4: damping 0.8 with kp = 6.25)",
            unit "1/s", min 0.0;
        KI = 13: tunable Real "ki" = 0.0, "Integral gain of mu_d (0: no integral action); needs kd kp > ki (Hurwitz)",
            unit "1/s3", min 0.0;
        OMEGA_F = 14: parameter Real "omega_f" = DEFAULT_OMEGA_F,
            "Natural frequency of the second-order low-pass differentiator of the desired roll and pitch (must \
             exceed the attitude poles)",
            unit "rad/s", min 0.0;
        ZETA_F = 15: parameter Real "zeta_f" = DEFAULT_ZETA_F, "Damping ratio of the differentiator", min 0.0;
        use [FRAME = 0, ROTOR_COUNT = 1, ROTOR_SPIN = 2, ARM_LENGTH = 16, K_F = 17, K_M = 18, ROTOR_AZIMUTH = 19]
            ROTORS.variables();

        // inputs: the plant's outputs
        use [P = 100, V = 103, R = 106, OMEGA = 115] StateVrs::new(P, V, R, OMEGA).inputs();
        // inputs: the reference's outputs
        use [P_D = 118, V_D = 121, A_D = 124] FlatVrs::new(P_D, V_D, A_D).inputs();
        use [PSI_D = 127, PSI_D_DOT = 128, PSI_D_DDOT = 129] YawVrs::new(PSI_D, PSI_D_DOT, PSI_D_DDOT).inputs();
        // inputs: the wrench estimator's outputs
        F_EXT_HAT = 130: input Real "f_ext_hat"[3] = 0.0,
            "Estimated external force, world frame (0 without estimator), {axis}", unit "N";
        TAU_EXT_HAT = 133: input Real "tau_ext_hat"[3] = 0.0,
            "Estimated external torque, body frame (0 without estimator), {body}", unit "N.m";

        // outputs, with their exact direct feedthrough
        F = 200: output Real "f", "Total thrust command u_T along -b3 (>= 0)", unit "N", feeds THRUST;
        TAU = 201: output Real "tau"[3], "Control torque command, body frame, {label}", labels &BODY, unit "N.m",
            feeds TORQUE;
        W_CMD = 204: output Real "w_cmd"[MAX_ROTORS],
            "Speed command of rotor {i} from the inverse allocation sqrt(max(T_i, 0)/k_f), T = A^+ [f; tau]; 0 beyond \
             the frame's rotors",
            unit "rad/s", feeds ALL;
        E_P = 212: output Real "e_p"[3], "Position error p - p_d, NED, {label}", labels &AXES, unit "m",
            feeds &["p[{i}]", "p_d[{i}]"];
        E_P_NORM = 215: output Real "e_p_norm", "Position error norm |p - p_d|", unit "m", feeds &["p", "p_d"];
        E_V = 216: output Real "e_v"[3], "Velocity error v - v_d, NED, {label}", labels &AXES, unit "m/s",
            feeds &["v[{i}]", "v_d[{i}]"];
        use [ETA = 219] outputs_each(ETA, "eta", "Measured ZYX Euler angle, {label}", &EULER, "rad",
            |_, i| Deps::r_euler(i));
        use [ETA_D = 222] outputs_each(ETA_D, "eta_d",
            "Desired Euler angle (roll, pitch from the thrust direction; yaw = psi_d), {label}", &EULER, "rad",
            |d, i| if i < 2 { d.tilt() } else { d.psi_d.clone() });
        use [ETA_D_DOT = 225] outputs_each(ETA_D_DOT, "eta_d_dot",
            "Desired Euler rate (roll, pitch: differentiator state; yaw: psi_d_dot), {label}", &EULER, "rad/s",
            |d, i| if i < 2 { Vec::new() } else { d.psi_d_dot.clone() });
        use [ETA_D_DDOT = 228] outputs_each(ETA_D_DDOT, "eta_d_ddot",
            "Desired Euler acceleration (roll, pitch: differentiator; yaw: psi_d_ddot), {label}", &EULER, "rad/s2",
            |d, i| if i < 2 { d.tilt() } else { d.psi_d_ddot.clone() });
        use [E_ETA = 231] outputs_each(E_ETA, "e_eta", "Attitude error eta - eta_d wrapped to (-pi, pi], {label}",
            &EULER, "rad", |d, i| d.e_eta(i));
        use [E_ETA_DOT = 234] outputs_each(E_ETA_DOT, "e_eta_dot",
            "Attitude rate error eta' - eta_d', eta' = Q(eta)^-1 omega, {label}", &EULER, "rad/s",
            |d, i| d.e_eta_dot(i));
        MU = 237: output Real "mu_d"[3], "Virtual acceleration mu_d = a_d - kp e_p - kd e_p' - ki xi, NED, {label}",
            labels &AXES, unit "m/s2", feeds &["p[{i}]", "v[{i}]", "p_d[{i}]", "v_d[{i}]", "a_d[{i}]"];
        XI = 240: output Real "xi"[3], "Integral of the position error (state), NED, {axis}", unit "m.s";
    }
}

/// The shared table followed by the inner law's `law` variables.
pub fn table(law: Vec<Variable>) -> Vec<Variable> {
    let mut t = shared::table();
    t.extend(law);
    t
}
