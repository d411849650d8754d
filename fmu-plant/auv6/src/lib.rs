//! # auv6: the 6-DOF underwater-vehicle plant of the `auv6` FMU
//!
//! Fossen's model of seed 003, section 2, with the REMUS 100 as default data
//! (NED world, FRD body, origin CO, scalar-first quaternion, ZYX Euler outputs, SI units):
//!
//! ```text
//! p' = R(q) nu1,  q' = 1/2 q (x) [0, nu2]
//! M_RB nu' + C_RB(nu) nu + M_A nu_r' + C_A(nu_r) nu_r + D(nu_r) nu_r + g(q) = tau_c + tau_d
//! nu_r = nu - [R^T v_c; 0]
//! ```
//!
//! Actuation (parameter `actuation`): 0 generalized force `tau[i]`, 1 thrusters `tau = L f_thr`,
//! 2 torpedo (propeller shaft speed, rudder and stern planes through first-order lags with
//! limits). The current is an internal model (constant, Gauss-Markov, sinusoidal) plus the
//! inputs `v_c[i]`. Integrator: RK4 on `(p, q, nu, n, delta_r, delta_s)` with the quaternion
//! renormalised after every substep of at most `h_max`.
//!
//! The physics lives in the FFI-free `marine` crate; the crate its `fmu.rs` (the cdylib example target) exports this model.
#![forbid(unsafe_code)]

mod doc;
mod vars;

use fmu_export::{Ctx, Model, ModelError, ModelInfo, StateReader, StateWriter, Store, Variable, state::StateError};
use marine::actuator::Lag;
use marine::current::{Current, CurrentState, SplitMix64, Variation};
use marine::hydro::Damping;
use marine::nalgebra::{Matrix3, Vector3};
use marine::remus::{Fins, Propeller};
use marine::thrusters::{self, Configuration, MAX_THRUSTERS};
use marine::{Matrix6, Vector6, Vehicle6, rk4};
use plant_physics::linalg::v3;
use plant_physics::{quat, so3};

pub use vars::{THRUSTER_ARM, vr};

/// Number of states: `p (3), q (4), nu (6), n, delta_r, delta_s`.
pub const STATES: usize = 16;
type X = [f64; STATES];

/// Actuation mode.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Actuation {
    /// Generalized force inputs `tau[i]`.
    Tau,
    /// Thruster forces `f_thr[j]` through `L`.
    Thrusters,
    /// Propeller and fins.
    Torpedo,
}

/// Parameters derived at initialization (rebuilt from the store, never serialized).
#[derive(Debug, Clone)]
pub struct Config {
    /// Findings of the parameter checks, logged at initialization (`warning: ` or a note).
    notes: Vec<String>,
    vehicle: Vehicle6,
    actuation: Actuation,
    current: Current,
    seed: u64,
    h_max: f64,
    l: Configuration,
    thruster_count: usize,
    f_thr_max: f64,
    propeller: Propeller,
    fins: Fins,
    shaft: Lag,
    fin: Lag,
}

/// Inputs held over a step.
#[derive(Debug, Clone, Copy)]
struct Inputs {
    tau: Vector6,
    tau_d: Vector6,
    tau_thr: Vector6,
    n_cmd: f64,
    delta_r_cmd: f64,
    delta_s_cmd: f64,
    v_c: Vector3<f64>,
}

/// Everything derived from the state at one instant.
#[derive(Debug, Clone, Copy)]
struct Eval {
    r: Matrix3<f64>,
    nu: Vector6,
    nu_r: Vector6,
    v_current: Vector3<f64>,
    tau_c: Vector6,
    thrust: f64,
    nu_dot: Vector6,
}

/// The 6-DOF AUV plant.
#[derive(Debug, Clone)]
pub struct Auv6 {
    x: X,
    current: CurrentState,
}

fn err(msg: String) -> ModelError {
    ModelError::Error(msg)
}

fn v6(s: &Store, vr: u32) -> Vector6 {
    Vector6::from_column_slice(&s.real[vr as usize..vr as usize + 6])
}

impl Config {
    fn from_store(s: &Store) -> Result<(Self, Vec<String>), String> {
        use vr::*;
        let mut notes = Vec::new();
        let r = |vr: u32| s.real[vr as usize];
        let i_g = Matrix3::from_row_slice(&s.real[I_G as usize..I_G as usize + 9]);
        let m_a = Matrix6::from_row_slice(&s.real[M_A as usize..M_A as usize + 36]);
        let damping = Damping {
            linear: v6(s, D_LIN),
            quadratic: v6(s, D_QUAD),
            decay: v6(s, D_DECAY),
        };
        let vehicle = Vehicle6::new(r(M), v3(s.vec3(R_G)), v3(s.vec3(R_B)), i_g, m_a, r(W), r(B), damping)
            .map_err(|e| format!("vehicle parameters: {e}"))?
            .with_munk_moment(s.boolean[MUNK_MOMENT as usize]);
        let h_max = r(H_MAX);
        if !(h_max > 0.0 && h_max.is_finite()) {
            return Err(format!("parameter h_max = {h_max} s must be positive"));
        }
        let actuation = match s.integer[ACTUATION as usize] {
            0 => Actuation::Tau,
            1 => Actuation::Thrusters,
            2 => Actuation::Torpedo,
            a => return Err(format!("parameter actuation = {a}: 0 tau, 1 thrusters, 2 torpedo")),
        };
        let variation = match s.integer[CURRENT_MODE as usize] {
            0 => Variation::Constant,
            1 => Variation::GaussMarkov {
                mu: r(GM_MU),
                sigma: r(GM_SIGMA),
                v_max: r(V_C_MAX),
            },
            2 => Variation::Sinusoidal {
                amp_speed: r(V_C_AMP),
                period_speed: r(V_C_PERIOD),
                amp_direction: r(BETA_C_AMP),
                period_direction: r(BETA_C_PERIOD),
            },
            c => {
                return Err(format!(
                    "parameter current_mode = {c}: 0 constant, 1 Gauss-Markov, 2 sinusoidal"
                ));
            }
        };
        let current = Current::new(r(V_C), r(BETA_C), variation)?;
        // the seed is an i32 in the interface: spread it over 64 bits
        let seed = (s.integer[CURRENT_SEED as usize] as u32 as u64) ^ 0x5EED_0000_0000_0000;
        let l = Configuration::from_row_slice(&s.real[L as usize..L as usize + 48]);
        if l.iter().any(|x| !x.is_finite()) {
            return Err("thruster configuration matrix L has non-finite entries".into());
        }
        let n_thr = s.integer[THRUSTER_COUNT as usize];
        if !(1..=MAX_THRUSTERS as i32).contains(&n_thr) {
            return Err(format!(
                "parameter thruster_count = {n_thr} must be 1..={MAX_THRUSTERS}"
            ));
        }
        let thruster_count = n_thr as usize;
        let f_thr_max = r(F_THR_MAX);
        if f_thr_max.is_nan() || f_thr_max < 0.0 {
            return Err(format!("parameter f_thr_max = {f_thr_max} N must be >= 0"));
        }
        if actuation == Actuation::Thrusters {
            let rank = thrusters::rank(&l, thruster_count);
            notes.push(format!(
                "thruster configuration: {thruster_count} thrusters, rank of L {rank}"
            ));
            if rank < 6 {
                notes.push(format!(
                    "warning: rank of L is {rank} < 6: the vehicle is underactuated in thruster mode"
                ));
            }
        }
        let propeller = Propeller {
            rho: r(RHO),
            diameter: r(D_PROP),
            kt_0: r(KT_0),
            kt_max: r(KT_MAX),
            kq_0: r(KQ_0),
            kq_max: r(KQ_MAX),
            j_max: r(J_MAX),
            thrust_deduction: r(T_PROP),
            wake: r(WAKE),
        };
        if !(propeller.diameter > 0.0 && propeller.j_max > 0.0 && propeller.rho > 0.0) {
            return Err(format!(
                "propeller: D_prop = {} m, J_max = {} and rho = {} kg/m3 must be positive",
                propeller.diameter, propeller.j_max, propeller.rho
            ));
        }
        let fins = Fins {
            rho: r(RHO),
            area: r(FIN_AREA),
            cl_rudder: r(CL_RUDDER),
            cl_stern: r(CL_STERN),
            x: r(X_FIN),
        };
        let n_max = r(N_MAX);
        let shaft = Lag::new(r(T_N), -n_max, n_max, f64::INFINITY).map_err(|e| format!("shaft (T_n, n_max): {e}"))?;
        let dm = r(DELTA_MAX);
        let fin = Lag::new(r(T_DELTA), -dm, dm, r(DELTA_RATE_MAX))
            .map_err(|e| format!("fins (T_delta, delta_max, delta_rate_max): {e}"))?;
        Ok((
            Config {
                notes: Vec::new(),
                vehicle,
                actuation,
                current,
                seed,
                h_max,
                l,
                thruster_count,
                f_thr_max,
                propeller,
                fins,
                shaft,
                fin,
            },
            notes,
        ))
    }

    fn inputs(&self, s: &Store) -> Inputs {
        use vr::*;
        let mut tau_thr = Vector6::zeros();
        if self.actuation == Actuation::Thrusters {
            for j in 0..self.thruster_count {
                let f = s.real[F_THR as usize + j].clamp(-self.f_thr_max, self.f_thr_max);
                tau_thr += self.l.column(j) * f;
            }
        }
        Inputs {
            tau: v6(s, TAU),
            tau_d: v6(s, TAU_D),
            tau_thr,
            n_cmd: s.real[N_CMD as usize],
            delta_r_cmd: s.real[DELTA_R_CMD as usize],
            delta_s_cmd: s.real[DELTA_S_CMD as usize],
            v_c: v3(s.vec3(V_C_IN)),
        }
    }

    /// The forces, relative velocity and acceleration at time `t` in state `x`.
    fn eval(&self, inp: &Inputs, t: f64, cs: &CurrentState, x: &X) -> Eval {
        let q = [x[3], x[4], x[5], x[6]];
        let r = so3::rotation_from_quat(&q);
        let nu = Vector6::from_column_slice(&x[7..13]);
        let (v_int, v_int_dot) = self.current.velocity(t, cs);
        let v_current = v_int + inp.v_c;
        let (nu_c, nu_c_dot) = Vehicle6::current_body(&r, &nu, &v_current, &v_int_dot);
        let nu_r = nu - nu_c;
        let (tau_c, thrust) = match self.actuation {
            Actuation::Tau => (inp.tau, 0.0),
            Actuation::Thrusters => (inp.tau_thr, 0.0),
            Actuation::Torpedo => {
                let (fp, thrust) = self.propeller.force(x[13], nu_r[0]);
                (fp + self.fins.force(x[14], x[15], &nu_r), thrust)
            }
        };
        let nu_dot = self.vehicle.nu_dot(&nu, &nu_c, &nu_c_dot, &r, &(tau_c + inp.tau_d));
        Eval {
            r,
            nu,
            nu_r,
            v_current,
            tau_c,
            thrust,
            nu_dot,
        }
    }

    fn derivative(&self, inp: &Inputs, t: f64, cs: &CurrentState, x: &X) -> X {
        let e = self.eval(inp, t, cs, x);
        let q = [x[3], x[4], x[5], x[6]];
        let p_dot = e.r * Vector3::new(e.nu[0], e.nu[1], e.nu[2]);
        let q_dot = quat::derivative(&q, &Vector3::new(e.nu[3], e.nu[4], e.nu[5]));
        let mut d = [0.0; STATES];
        d[0..3].copy_from_slice(p_dot.as_slice());
        d[3..7].copy_from_slice(&q_dot);
        d[7..13].copy_from_slice(e.nu_dot.as_slice());
        if self.actuation == Actuation::Torpedo {
            d[13] = self.shaft.derivative(x[13], inp.n_cmd);
            d[14] = self.fin.derivative(x[14], inp.delta_r_cmd);
            d[15] = self.fin.derivative(x[15], inp.delta_s_cmd);
        }
        d
    }
}

impl Auv6 {
    fn state_from_store(s: &Store, cfg: &Config) -> X {
        use vr::*;
        let mut x = [0.0; STATES];
        x[0..3].copy_from_slice(&s.vec3(P0));
        let e = s.vec3(EULER0);
        x[3..7].copy_from_slice(&quat::from_euler_zyx(e[0], e[1], e[2]));
        x[7..13].copy_from_slice(&s.real[NU0 as usize..NU0 as usize + 6]);
        if cfg.actuation == Actuation::Torpedo {
            x[13] = cfg.shaft.clamp_command(s.real[N0 as usize]);
        }
        x
    }
}

impl Model for Auv6 {
    type Config = Config;

    fn info() -> ModelInfo {
        ModelInfo {
            identifier: "auv6",
            name: "Tern 6-DOF underwater vehicle (Fossen model, REMUS 100 default)",
            description: "Six-degree-of-freedom AUV in NED/FRD (seed 003 sec. 2): rigid body with CG offset plus added mass, \
                          skew Coriolis matrices, linear and quadratic damping in the water-relative velocity, restoring forces, \
                          quaternion kinematics with Euler outputs; generalized-force, 8-thruster or torpedo (REMUS 100 propeller, \
                          rudder and stern planes) actuation; constant, Gauss-Markov or sinusoidal ocean current plus current inputs.",
            start_time: 0.0,
            stop_time: 60.0,
            step_size: 0.05,
            documentation: doc::HTML,
        }
    }

    fn variables() -> Vec<Variable> {
        vars::table()
    }

    fn configure(s: &Store, _ctx: &mut Ctx<'_>) -> Result<Config, ModelError> {
        let (mut cfg, notes) = Config::from_store(s).map_err(err)?;
        cfg.notes = notes;
        Ok(cfg)
    }

    /// The state of the start values; [`Model::initialize`] (or a loaded state) sets it.
    fn new(store: &Store) -> Self {
        let current = CurrentState {
            speed: store.real[vr::V_C as usize],
            rng: SplitMix64(0),
        };
        Auv6 {
            x: [0.0; STATES],
            current,
        }
    }

    fn initialize(&mut self, cfg: &Config, s: &mut Store, ctx: &mut Ctx<'_>) -> Result<(), ModelError> {
        for n in &cfg.notes {
            match n.strip_prefix("warning: ") {
                Some(w) => ctx.warn(w),
                None => ctx.info(n),
            }
        }
        self.x = Self::state_from_store(s, cfg);
        self.current = cfg.current.start(cfg.seed);
        self.outputs(cfg, s, 0.0);
        Ok(())
    }

    fn max_step(&self, cfg: &Config, _s: &Store) -> f64 {
        cfg.h_max
    }

    fn step(&mut self, cfg: &Config, s: &mut Store, t: f64, dt: f64, _ctx: &mut Ctx<'_>) -> Result<(), ModelError> {
        let inp = cfg.inputs(s);
        let cs = self.current;
        let mut y = rk4::step(&self.x, t, dt, |tt, x| cfg.derivative(&inp, tt, &cs, x));
        let q = quat::normalize(&[y[3], y[4], y[5], y[6]]);
        y[3..7].copy_from_slice(&q);
        if cfg.actuation == Actuation::Torpedo {
            y[13] = y[13].clamp(cfg.shaft.min, cfg.shaft.max);
            y[14] = y[14].clamp(cfg.fin.min, cfg.fin.max);
            y[15] = y[15].clamp(cfg.fin.min, cfg.fin.max);
        }
        if y.iter().any(|v| !v.is_finite()) {
            return Err(ModelError::Discard(format!(
                "state is not finite after a step of {dt} s at t = {t} s"
            )));
        }
        self.x = y;
        cfg.current.advance(&mut self.current, dt);
        Ok(())
    }

    fn outputs(&mut self, cfg: &Config, s: &mut Store, t: f64) {
        use vr::*;
        let inp = cfg.inputs(s);
        let x = &self.x;
        let e = cfg.eval(&inp, t, &self.current, x);
        let q = quat::canonical(&[x[3], x[4], x[5], x[6]]);
        s.set_vec3(P, [x[0], x[1], x[2]]);
        s.real[Q as usize..Q as usize + 4].copy_from_slice(&q);
        s.set_vec3(EULER, so3::euler_zyx_from_rotation(&e.r).into());
        s.real[NU as usize..NU as usize + 6].copy_from_slice(e.nu.as_slice());
        s.real[NU_R as usize..NU_R as usize + 6].copy_from_slice(e.nu_r.as_slice());
        let nu1 = Vector3::new(e.nu[0], e.nu[1], e.nu[2]);
        s.set_vec3(V_WORLD, (e.r * nu1).into());
        s.set_vec3(V_CURRENT, e.v_current.into());
        s.real[NU_DOT as usize..NU_DOT as usize + 6].copy_from_slice(e.nu_dot.as_slice());
        s.real[TAU_C as usize..TAU_C as usize + 6].copy_from_slice(e.tau_c.as_slice());
        s.real[U as usize] = nu1.norm();
        s.real[U_R as usize] = e.nu_r.fixed_rows::<3>(0).norm();
        s.real[N as usize] = x[13];
        s.real[DELTA_R as usize] = x[14];
        s.real[DELTA_S as usize] = x[15];
        s.real[THRUST as usize] = e.thrust;
        s.real[ENERGY as usize] = cfg.vehicle.kinetic_energy(&e.nu) + cfg.vehicle.potential_energy(x[2], &e.r);
    }

    fn save(&self, w: &mut StateWriter) {
        w.f64s(&self.x);
        w.f64(self.current.speed);
        w.u64(self.current.rng.0);
    }

    fn load(&mut self, r: &mut StateReader<'_>) -> Result<(), StateError> {
        r.f64s_into(&mut self.x)?;
        self.current.speed = r.f64()?;
        self.current.rng = SplitMix64(r.u64()?);
        Ok(())
    }
}

#[cfg(test)]
mod tests;
