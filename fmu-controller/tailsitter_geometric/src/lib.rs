//! # tailsitter-geometric: geometric tracking control of an axis-symmetric thrust-vectored
//! rigid body on SE(3), the `tailsitter_geometric` FMU
//!
//! Seed 000 (EECS 2017 poster and slides), in the project's NED/FRD conventions with the
//! thrust axis `q = -R e3` and the thrust point at `+r b3` (the `tailsitter` plant): input
//! decoupling through the Huygens centre of oscillation (eq. 3-4), reduced-attitude
//! tracking on S^2 (eq. 8-21, [`s2`]), nested smooth linear saturations for the position
//! ([`sat`], eq. 23-26), commanded thrust axis and pseudo-thrust (eq. 27-28), the axial
//! torque law (eq. 29), and the map back to the thrust vector `f` and the axial torque
//! `tau`. See [`law`] for the equations, [`gains`] for the initialization checks (eq. 22,
//! 23, 31) and the documentation fragment for the derivation in NED.
//!
//! Inputs are the `tailsitter` outputs (`p`, `v`, `R`, `omega`) and the `reference` outputs
//! (`p_d`, `v_d`, `a_d`, `j_d`, `s_d`); outputs are the plant's inputs `f[i]`, `tau`, plus
//! diagnostics. Stateless: every output is direct feedthrough.
//!
//! FFI-free (`#![forbid(unsafe_code)]`); its `fmu.rs` (the cdylib example target) exports it.
#![forbid(unsafe_code)]

mod doc;
pub mod gains;
pub mod law;
pub mod s2;
pub mod sat;
mod vars;

use fmu_export::{Ctx, Model, ModelError, ModelInfo, Store, Variable};
use nalgebra::Vector3;
use plant_physics::linalg::{mat3, v3};

use sat::{Saturation, SmoothClip};
pub use vars::{defaults, vr};

/// The configuration of the [`TailsitterGeometric`] controller: the law's parameters checked
/// and the offset of the reference point (rebuilt from the store, never serialized).
#[derive(Debug, Clone)]
pub struct Config {
    params: law::Params,
    /// Offset added to p_d to get y_d \[m\].
    offset: Vector3<f64>,
}

impl Config {
    fn from_store(s: &Store) -> Result<Self, String> {
        use vr::*;
        let get = |vr: u32| s.real[vr as usize];
        let pos = |vr: u32, name: &str| {
            let x = get(vr);
            if x > 0.0 && x.is_finite() {
                Ok(x)
            } else {
                Err(format!("parameter {name} = {x} must be positive and finite"))
            }
        };
        let nonneg = |vr: u32, name: &str| {
            let x = get(vr);
            if x >= 0.0 && x.is_finite() {
                Ok(x)
            } else {
                Err(format!("parameter {name} = {x} must be >= 0 and finite"))
            }
        };
        let (m, j1, j2, r) = (pos(M, "m")?, pos(J1, "J1")?, pos(J2, "J2")?, pos(R_ARM, "r")?);
        let g = nonneg(G, "g")?;
        let sigma1 = Saturation::new(get(A1), get(B1)).map_err(|e| format!("sigma_1 (a1, b1): {e}"))?;
        let sigma2 = Saturation::new(get(A2), get(B2)).map_err(|e| format!("sigma_2 (a2, b2): {e}"))?;
        let t_min = nonneg(T_MIN, "T_min")?;
        let h = SmoothClip::new(t_min, get(T_MAX), nonneg(W_H, "w_H")?)
            .map_err(|e| format!("thrust law H (T_min, T_max, w_H): {e}"))?;
        let params = law::Params {
            m,
            g,
            j1,
            j2,
            r,
            k1: pos(K1, "k1")?,
            k2: pos(K2, "k2")?,
            sigma1,
            sigma2,
            h,
            kq: pos(KQ, "k_q")?,
            alpha: pos(ALPHA, "alpha")?,
            komega: pos(KOMEGA, "k_Omega")?,
            delta: nonneg(DELTA, "Delta")?,
            tol: pos(TOL, "tol")?,
            k3: nonneg(K3, "k3")?,
            k4: nonneg(K4, "k4")?,
            cancel_gyro: s.boolean[CANCEL_GYRO as usize],
        };
        let offset = match s.integer[REFERENCE_POINT as usize] {
            0 => Vector3::zeros(),
            1 => -Vector3::z() * params.huygens_distance(),
            k => {
                return Err(format!(
                    "parameter reference_point = {k}: 0 Huygens point, 1 centre of mass"
                ));
            }
        };
        Ok(Config { params, offset })
    }
}

/// The tail-sitter geometric controller (stateless: everything it derives from its parameters
/// is its [`Config`]).
#[derive(Debug, Clone)]
pub struct TailsitterGeometric;

impl TailsitterGeometric {
    /// The measured state from the inputs.
    pub fn state(s: &Store) -> law::State {
        use vr::*;
        law::State {
            p: v3(s.vec3(P)),
            v: v3(s.vec3(V)),
            r: mat3(s.mat3(R)),
            omega: v3(s.vec3(OMEGA)),
        }
    }

    fn reference(cfg: &Config, s: &Store) -> law::Reference {
        use vr::*;
        let mut y = [P_D, V_D, A_D, J_D, S_D].map(|b| v3(s.vec3(b)));
        y[0] += cfg.offset;
        law::Reference { y }
    }

    fn compute(cfg: &Config, s: &mut Store) -> law::Output {
        use vr::*;
        let x = Self::state(s);
        let refr = Self::reference(cfg, s);
        let out = law::control(&cfg.params, &x, &refr);
        s.set_vec3(F, out.f.into());
        s.real[TAU as usize] = out.tau;
        s.set_vec3(E_Y, out.e_x.into());
        s.real[E_Y_NORM as usize] = out.e_x.norm();
        s.set_vec3(E_V, out.e_v.into());
        s.set_vec3(X_D, out.x_d.into());
        s.real[E_P_NORM as usize] = (x.p - out.x_d).norm();
        s.set_vec3(Y_D, refr.y[0].into());
        s.set_vec3(F_HAT, out.f_hat[0].into());
        s.set_vec3(AXIS_D, out.q_d[0].into());
        s.real[PSI as usize] = out.psi;
        s.set_vec3(E_Q, out.e_q.into());
        s.real[OMEGA_D as usize..OMEGA_D as usize + 2].copy_from_slice(&out.omega_d[0]);
        s.real[OMEGA_D_DOT as usize..OMEGA_D_DOT as usize + 2].copy_from_slice(&out.omega_d[1]);
        s.real[E_OMEGA as usize..E_OMEGA as usize + 2].copy_from_slice(&out.e_omega);
        s.real[U as usize..U as usize + 2].copy_from_slice(&out.u);
        s.real[T_PSEUDO as usize] = out.t;
        let eo = out.e_omega;
        s.real[V_LYAP as usize] = cfg.params.alpha * out.psi + 0.5 * (eo[0] * eo[0] + eo[1] * eo[1]);
        s.boolean[ANTIPODAL as usize] = out.antipodal;
        out
    }
}

impl Model for TailsitterGeometric {
    type Config = Config;

    fn info() -> ModelInfo {
        ModelInfo {
            identifier: "tailsitter_geometric",
            name: "Tern geometric tracking controller for thrust-vectored axis-symmetric bodies (tail-sitter)",
            description: "Seed 000 (geometric tracking control of axis-symmetric thrust-vectored rigid bodies on SE(3)) in \
                          NED: input decoupling through the Huygens centre of oscillation, reduced attitude on S^2 with \
                          transport map and robust term, nested smooth saturations with a bounded positive thrust, \
                          axial-spin damping; thrust vector and axial torque commands.",
            start_time: 0.0,
            stop_time: 10.0,
            step_size: 1e-3,
            documentation: doc::HTML,
        }
    }

    fn variables() -> Vec<Variable> {
        vars::table()
    }

    fn configure(s: &Store, _ctx: &mut Ctx<'_>) -> Result<Config, ModelError> {
        Config::from_store(s).map_err(ModelError::Error)
    }

    fn new(_store: &Store) -> Self {
        TailsitterGeometric
    }

    /// Computes the outputs and checks the theorem's conditions at the initial state.
    fn initialize(&mut self, cfg: &Config, s: &mut Store, ctx: &mut Ctx<'_>) -> Result<(), ModelError> {
        let out = Self::compute(cfg, s);
        let p = &cfg.params;
        let cond = gains::Conditions {
            m: p.m,
            g: p.g,
            j1: p.j1,
            j2: p.j2,
            k1: p.k1,
            k2: p.k2,
            a1: p.sigma1.a,
            b1: p.sigma1.b,
            a2: p.sigma2.a,
            b2: p.sigma2.b,
            kq: p.kq,
            alpha: p.alpha,
            komega: p.komega,
            delta: p.delta,
            cancel_gyro: p.cancel_gyro,
            theta0: s.real[vr::THETA0 as usize],
            accel_bound: s.real[vr::ACCEL_BOUND as usize],
            accel_z_bound: s.real[vr::ACCEL_Z_BOUND as usize],
            psi0: out.psi,
            e_omega0: out.e_omega[0].hypot(out.e_omega[1]),
            f_d_inf0: out.f_d.amax(),
        };
        for (level, msg) in cond.findings() {
            match level {
                gains::Level::Warning => ctx.warn(&msg),
                gains::Level::Info => ctx.info(&msg),
            }
        }
        if out.antipodal {
            ctx.warn("initial thrust axis is exactly antipodal to q_d: e_q has no direction (a fixed tangent is used)");
        }
        if out.degenerate {
            ctx.warn("initial commanded thrust vector f^ vanishes: q_d is undefined (the current axis is kept)");
        }
        Ok(())
    }

    fn step(&mut self, _: &Config, _s: &mut Store, _t: f64, _dt: f64, _ctx: &mut Ctx<'_>) -> Result<(), ModelError> {
        Ok(())
    }

    /// The tunable gains are read from the configuration, which the layer rebuilds after a
    /// change, so the default `parameters_changed` (nothing to rebuild) is right.
    fn outputs(&mut self, cfg: &Config, s: &mut Store, _t: f64) {
        Self::compute(cfg, s);
    }
}

#[cfg(test)]
mod tests;
