//! # sf-path-following: the 2-D Serret-Frenet path-following controller of the `sf_path` FMU
//!
//! Seed 003 sec. 3.2 (backstepping in a Serret-Frenet frame for the underactuated 3-DOF
//! vehicle, Y = 0): it reads the plant (`p[1]`, `p[2]`, `euler[3]`, `nu[1]`, `nu[2]`, `nu[6]`)
//! and the path FMU (`p_d[1]`, `p_d[2]`, `psi_p`, `kappa_h`, `dkappa_h`) and outputs the path
//! speed `U_p` (to the path FMU), the surge force `tau[1]` and the yaw moment `tau[6]`.
//! NED horizontal plane, FRD body frame, SI units. The law is stateless; all time
//! derivatives are analytic (see [`law`] and the documentation fragment).
#![forbid(unsafe_code)]

mod doc;
pub mod law;

use fmu_export::{Ctx, Model, ModelError, ModelInfo, StateReader, StateWriter, Store, Variable, state::StateError};
use law::{Inputs, Params};

/// Value references (per base type).
pub mod vr {
    // Real parameters
    pub const U_D: u32 = 0;
    pub const K_TAU: u32 = 1;
    pub const K_N: u32 = 2;
    pub const K_U: u32 = 3;
    pub const K_R: u32 = 4;
    pub const K_PSI: u32 = 5;
    pub const M11: u32 = 6;
    pub const M22: u32 = 7;
    pub const M33: u32 = 8;
    pub const D11: u32 = 9;
    pub const D22: u32 = 10;
    pub const D33: u32 = 11;
    // Real inputs
    pub const X: u32 = 100;
    pub const Y: u32 = 101;
    pub const PSI: u32 = 102;
    pub const U: u32 = 103;
    pub const V: u32 = 104;
    pub const R: u32 = 105;
    pub const XD: u32 = 106;
    pub const YD: u32 = 107;
    pub const PSI_P: u32 = 108;
    pub const KAPPA_H: u32 = 109;
    pub const DKAPPA_H: u32 = 110;
    // Real outputs
    pub const U_P: u32 = 200;
    pub const TAU_X: u32 = 201;
    pub const TAU_N: u32 = 202;
    pub const TAU_E: u32 = 203;
    pub const N_E: u32 = 204;
    pub const PSI_ERR: u32 = 205;
    pub const U_E: u32 = 206;
    pub const OMEGA_E: u32 = 207;
    pub const PSI_D: u32 = 208;
    pub const BETA_D: u32 = 209;
    pub const U_DD: u32 = 210;
    pub const R_P: u32 = 211;
    pub const PSI_E: u32 = 212;
    pub const PSI_BIG: u32 = 213;
}

/// The controller (stateless: everything is computed from the inputs).
#[derive(Debug, Clone)]
pub struct SfPath {
    params: Option<Params>,
}

fn params(s: &Store) -> Params {
    use vr::*;
    let r = |v: u32| s.real[v as usize];
    Params {
        u_d: r(U_D),
        k_tau: r(K_TAU),
        k_n: r(K_N),
        k_u: r(K_U),
        k_r: r(K_R),
        k_psi: r(K_PSI),
        m: [r(M11), r(M22), r(M33)],
        d: [r(D11), r(D22), r(D33)],
    }
}

fn inputs(s: &Store) -> Inputs {
    use vr::*;
    let r = |v: u32| s.real[v as usize];
    Inputs {
        p: [r(X), r(Y)],
        psi: r(PSI),
        nu: [r(U), r(V), r(R)],
        p_d: [r(XD), r(YD)],
        psi_p: r(PSI_P),
        kappa_h: r(KAPPA_H),
        dkappa_h: r(DKAPPA_H),
    }
}

impl Model for SfPath {
    fn info() -> ModelInfo {
        ModelInfo {
            identifier: "sf_path",
            name: "Tern 2-D Serret-Frenet path-following controller (seed 003 sec. 3.2)",
            description: "Backstepping path following for the underactuated 3-DOF vehicle (surge force X and yaw moment N, \
                          no sway force) in a Serret-Frenet frame (seed 003 sec. 3.2): path speed U_p = U_d + k_tau tau_e, \
                          line-of-sight-like heading Psi_d = -atan(k_n n_e), surge and heading laws with analytic \
                          derivatives. No ocean-current compensation.",
            start_time: 0.0,
            stop_time: 60.0,
            step_size: 0.05,
            documentation: doc::HTML,
        }
    }

    fn variables() -> Vec<Variable> {
        use vr::*;
        let mut t = Vec::new();
        for (v, n, what, start, unit) in [
            (U_D, "u_d", "Desired surge speed u_d > 0 (constant)", 0.5, "m/s"),
            (
                K_TAU,
                "k_tau",
                "Along-track gain of U_p = U_d + k_tau tau_e; must satisfy k_tau > U_d k_n",
                1.0,
                "1/s",
            ),
            (K_N, "k_n", "Cross-track gain of Psi_d = -atan(k_n n_e)", 0.5, "1/m"),
            (K_U, "k_u", "Surge-speed error gain: u_e' = -k_u u_e", 1.0, "1/s"),
            (
                K_R,
                "k_R",
                "Heading-rate gain: Psi_e'' + k_R Psi_e' + k_Psi Psi_e = 0",
                3.0,
                "1/s",
            ),
            (
                K_PSI,
                "k_Psi",
                "Heading gain: Psi_e'' + k_R Psi_e' + k_Psi Psi_e = 0",
                2.0,
                "1/s2",
            ),
        ] {
            t.push(Variable::parameter(v, n, what, start).unit(unit).min(1e-12));
        }
        t.extend(auv3::diagonal_parameters(
            [M11, M22, M33, D11, D22, D33],
            " of the law's model",
        ));
        t.extend(auv3::state_inputs([X, Y, PSI, U, V, R], "Vehicle"));
        for (v, n, what, unit) in [
            (XD, "p_d[1]", "Path point north (path FMU output)", "m"),
            (YD, "p_d[2]", "Path point east (path FMU output)", "m"),
            (PSI_P, "psi_p", "Path tangent azimuth (path FMU output)", "rad"),
            (
                KAPPA_H,
                "kappa_h",
                "Signed horizontal path curvature d psi_p / ds (path FMU output)",
                "1/m",
            ),
            (DKAPPA_H, "dkappa_h", "d kappa_h / ds (path FMU output)", "1/m2"),
        ] {
            t.push(Variable::input(v, n, what, 0.0).unit(unit));
        }
        let pos: &[&str] = &["p[1]", "p[2]", "p_d[1]", "p_d[2]", "psi_p"];
        let with = |extra: &[&'static str]| -> Vec<&'static str> {
            let mut d: Vec<&'static str> = vec!["p[1]", "p[2]", "p_d[1]", "p_d[2]", "psi_p"];
            d.extend_from_slice(extra);
            d
        };
        let all: Vec<&str> = vec![
            "p[1]", "p[2]", "euler[3]", "nu[1]", "nu[2]", "nu[6]", "p_d[1]", "p_d[2]", "psi_p", "kappa_h", "dkappa_h",
        ];
        let outs: Vec<(u32, &str, &str, &str, Vec<&str>)> = vec![
            (
                U_P,
                "U_p",
                "Path speed U_p = U_d + k_tau tau_e (to the path FMU)",
                "m/s",
                with(&["nu[2]"]),
            ),
            (
                TAU_X,
                "tau[1]",
                "Surge force X = m11(-k_u u_e + u_d') - m22 v r + d11 u",
                "N",
                vec!["nu[1]", "nu[2]", "nu[6]"],
            ),
            (
                TAU_N,
                "tau[6]",
                "Yaw moment N (seed 003 sec. 3.2, analytic derivatives)",
                "N.m",
                all.clone(),
            ),
            (
                TAU_E,
                "tau_e",
                "Along-track error (Serret-Frenet frame)",
                "m",
                pos.to_vec(),
            ),
            (
                N_E,
                "n_e",
                "Cross-track error, > 0 to the right of the path",
                "m",
                pos.to_vec(),
            ),
            (
                PSI_ERR,
                "Psi_e",
                "Heading error Psi_e = Psi - Psi_d, wrapped to [-pi, pi]",
                "rad",
                with(&["euler[3]", "nu[2]"]),
            ),
            (U_E, "u_e", "Surge-speed error u_e = u - u_d", "m/s", vec!["nu[1]"]),
            (
                OMEGA_E,
                "Omega_e",
                "Omega_e = r - r_p + beta_d' - Psi_d' (= Psi_e')",
                "rad/s",
                all[..10].to_vec(),
            ),
            (PSI_D, "Psi_d", "Desired Psi_d = -atan(k_n n_e)", "rad", pos.to_vec()),
            (BETA_D, "beta_d", "beta_d = atan(v / u_d)", "rad", vec!["nu[2]"]),
            (U_DD, "U_d", "U_d = sqrt(u_d^2 + v^2)", "m/s", vec!["nu[2]"]),
            (
                R_P,
                "r_p",
                "Path yaw rate r_p = kappa_h U_p",
                "rad/s",
                with(&["nu[2]", "kappa_h"]),
            ),
            (
                PSI_E,
                "psi_e",
                "psi - psi_p, wrapped to [-pi, pi]",
                "rad",
                vec!["euler[3]", "psi_p"],
            ),
            (
                PSI_BIG,
                "Psi",
                "Psi = psi - psi_p + beta_d, wrapped",
                "rad",
                vec!["euler[3]", "psi_p", "nu[2]"],
            ),
        ];
        for (v, n, what, unit, dep) in outs {
            t.push(Variable::output(v, n, what).unit(unit).feedthrough(&dep));
        }
        t
    }

    fn new(store: &Store) -> Self {
        let p = params(store);
        SfPath {
            params: p.check().ok().map(|_| p),
        }
    }

    fn initialize(&mut self, s: &mut Store, _ctx: &mut Ctx<'_>) -> Result<(), ModelError> {
        let p = params(s);
        p.check().map_err(ModelError::Error)?;
        p.check_gain(s.real[vr::V as usize]).map_err(ModelError::Error)?;
        self.params = Some(p);
        self.outputs(s, 0.0);
        Ok(())
    }

    fn step(&mut self, s: &mut Store, t: f64, _dt: f64, ctx: &mut Ctx<'_>) -> Result<(), ModelError> {
        let Some(p) = self.params.as_ref() else {
            return Err(ModelError::Error("model used before initialization".into()));
        };
        let o = law::law(p, &inputs(s));
        if o.den.abs() < law::DEN_MIN {
            ctx.warn(&format!(
                "t = {t} s: 1 + b = {} (u = {}) near the singular surge speed of the exact beta_d'' solve; floored to {}",
                o.den,
                s.real[vr::U as usize],
                law::DEN_MIN
            ));
        }
        Ok(())
    }

    fn outputs(&mut self, s: &mut Store, _t: f64) {
        use vr::*;
        let Some(p) = self.params.as_ref() else { return };
        let o = law::law(p, &inputs(s));
        for (v, x) in [
            (U_P, o.u_p),
            (TAU_X, o.x),
            (TAU_N, o.n),
            (TAU_E, o.tau_e),
            (N_E, o.n_e),
            (PSI_ERR, o.psi_err),
            (U_E, o.u_e),
            (OMEGA_E, o.omega_e),
            (PSI_D, o.psi_d),
            (BETA_D, o.beta_d),
            (U_DD, o.u_dd),
            (R_P, o.r_p),
            (PSI_E, o.psi_e),
            (PSI_BIG, o.psi_big),
        ] {
            s.real[v as usize] = x;
        }
    }

    fn save(&self, _w: &mut StateWriter) {}

    fn load(&mut self, _r: &mut StateReader<'_>) -> Result<(), StateError> {
        Ok(())
    }
}

#[cfg(test)]
mod tests;
