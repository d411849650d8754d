//! # sf-path: the 2-D Serret-Frenet path-following controller of the `sf_path` FMU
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

use fmu_export::{Ctx, Model, ModelError, ModelInfo, Store, Variable};
use law::{Inputs, Params};

/// Every input, in table order (the yaw moment depends on all of them).
const ALL_DEPS: &[&str] = &[
    "p[1]", "p[2]", "euler[3]", "nu[1]", "nu[2]", "nu[6]", "p_d[1]", "p_d[2]", "psi_p", "kappa_h", "dkappa_h",
];
/// The inputs of the Serret-Frenet position errors.
const POS_DEPS: &[&str] = &["p[1]", "p[2]", "p_d[1]", "p_d[2]", "psi_p"];

fmu_export::variables! {
    U_D = 0: parameter Real "u_d" = 0.5, "Desired surge speed u_d > 0 (constant)", unit "m/s", min 1e-12;
    K_TAU = 1: parameter Real "k_tau" = 1.0,
        "Along-track gain of U_p = U_d + k_tau tau_e; must satisfy k_tau > U_d k_n", unit "1/s", min 1e-12;
    K_N = 2: parameter Real "k_n" = 0.5, "Cross-track gain of Psi_d = -atan(k_n n_e)", unit "1/m", min 1e-12;
    K_U = 3: parameter Real "k_u" = 1.0, "Surge-speed error gain: u_e' = -k_u u_e", unit "1/s", min 1e-12;
    K_R = 4: parameter Real "k_R" = 3.0, "Heading-rate gain: Psi_e'' + k_R Psi_e' + k_Psi Psi_e = 0", unit "1/s",
        min 1e-12;
    K_PSI = 5: parameter Real "k_Psi" = 2.0, "Heading gain: Psi_e'' + k_R Psi_e' + k_Psi Psi_e = 0", unit "1/s2",
        min 1e-12;
    use [M11 = 6, M22 = 7, M33 = 8, D11 = 9, D22 = 10, D33 = 11]
        auv3::diagonal_parameters([M11, M22, M33, D11, D22, D33], " of the law's model");

    // inputs
    use [X = 100, Y = 101, PSI = 102, U = 103, V = 104, R = 105] auv3::state_inputs([X, Y, PSI, U, V, R], "Vehicle");
    XD = 106: input Real "p_d[1]" = 0.0, "Path point north (path FMU output)", unit "m";
    YD = 107: input Real "p_d[2]" = 0.0, "Path point east (path FMU output)", unit "m";
    PSI_P = 108: input Real "psi_p" = 0.0, "Path tangent azimuth (path FMU output)", unit "rad";
    KAPPA_H = 109: input Real "kappa_h" = 0.0, "Signed horizontal path curvature d psi_p / ds (path FMU output)",
        unit "1/m";
    DKAPPA_H = 110: input Real "dkappa_h" = 0.0, "d kappa_h / ds (path FMU output)", unit "1/m2";

    // outputs
    U_P = 200: output Real "U_p", "Path speed U_p = U_d + k_tau tau_e (to the path FMU)", unit "m/s",
        feeds POS_DEPS, feeds &["nu[2]"];
    TAU_X = 201: output Real "tau[1]", "Surge force X = m11(-k_u u_e + u_d') - m22 v r + d11 u", unit "N",
        feeds &["nu[1]", "nu[2]", "nu[6]"];
    TAU_N = 202: output Real "tau[6]", "Yaw moment N (seed 003 sec. 3.2, analytic derivatives)", unit "N.m",
        feeds ALL_DEPS;
    TAU_E = 203: output Real "tau_e", "Along-track error (Serret-Frenet frame)", unit "m", feeds POS_DEPS;
    N_E = 204: output Real "n_e", "Cross-track error, > 0 to the right of the path", unit "m", feeds POS_DEPS;
    PSI_ERR = 205: output Real "Psi_e", "Heading error Psi_e = Psi - Psi_d, wrapped to [-pi, pi]", unit "rad",
        feeds POS_DEPS, feeds &["euler[3]", "nu[2]"];
    U_E = 206: output Real "u_e", "Surge-speed error u_e = u - u_d", unit "m/s", feeds &["nu[1]"];
    OMEGA_E = 207: output Real "Omega_e", "Omega_e = r - r_p + beta_d' - Psi_d' (= Psi_e')", unit "rad/s",
        feeds &ALL_DEPS[..10];
    PSI_D = 208: output Real "Psi_d", "Desired Psi_d = -atan(k_n n_e)", unit "rad", feeds POS_DEPS;
    BETA_D = 209: output Real "beta_d", "beta_d = atan(v / u_d)", unit "rad", feeds &["nu[2]"];
    U_DD = 210: output Real "U_d", "U_d = sqrt(u_d^2 + v^2)", unit "m/s", feeds &["nu[2]"];
    R_P = 211: output Real "r_p", "Path yaw rate r_p = kappa_h U_p", unit "rad/s", feeds POS_DEPS,
        feeds &["nu[2]", "kappa_h"];
    PSI_E = 212: output Real "psi_e", "psi - psi_p, wrapped to [-pi, pi]", unit "rad", feeds &["euler[3]", "psi_p"];
    PSI_BIG = 213: output Real "Psi", "Psi = psi - psi_p + beta_d, wrapped", unit "rad",
        feeds &["euler[3]", "psi_p", "nu[2]"];
}

/// The controller (stateless: everything is computed from the inputs; its configuration is
/// the checked [`Params`]).
#[derive(Debug, Clone)]
pub struct SfPath;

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
    type Config = Params;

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
        table()
    }

    fn configure(s: &Store, _ctx: &mut Ctx<'_>) -> Result<Params, ModelError> {
        let p = params(s);
        p.check().map_err(ModelError::Error)?;
        Ok(p)
    }

    fn new(_store: &Store) -> Self {
        SfPath
    }

    /// Checks the gain condition at the initial sway speed (an initial input).
    fn initialize(&mut self, p: &Params, s: &mut Store, _ctx: &mut Ctx<'_>) -> Result<(), ModelError> {
        p.check_gain(s.real[vr::V as usize]).map_err(ModelError::Error)?;
        self.outputs(p, s, 0.0);
        Ok(())
    }

    fn step(&mut self, p: &Params, s: &mut Store, t: f64, _dt: f64, ctx: &mut Ctx<'_>) -> Result<(), ModelError> {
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

    fn outputs(&mut self, p: &Params, s: &mut Store, _t: f64) {
        use vr::*;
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
}

#[cfg(test)]
mod tests;
