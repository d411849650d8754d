//! Running a [`Model`] in-process, without the C API: for unit tests of models and for
//! closed loops of several models stepped together in Rust tests.
//!
//! It does what the export layer does around a model, through the same code: start values,
//! initialization, the integer-tick substeps of `fmi2DoStep` (equal, no longer than
//! [`Model::max_step`], ending exactly at the communication point), outputs after each step
//! and the refusal of a non-finite output (`ModelError::Discard`, as `fmi2DoStep` answers
//! `fmi2Discard`). It does none of the FMI state checks: tests that need those go through the
//! C functions.

use crate::model_description::Causality;
use crate::{Ctx, Kind, Logger, Model, ModelError, Store, Table};

/// One model with its values, stepped in-process.
#[derive(Debug)]
pub struct Local<M: Model> {
    /// The model.
    pub model: M,
    /// Its configuration ([`Model::configure`] at initialization and after
    /// [`Local::parameters_changed`]).
    pub cfg: M::Config,
    /// Its values, by value reference.
    pub store: Store,
    /// Its variable table.
    pub table: Table,
    /// Its logger (messages are kept in `logger.recent`).
    pub logger: Logger,
    /// Current time [s] (the tick count's value).
    pub time: f64,
    /// Current time in ticks ([`crate::ticks`]).
    ticks: i64,
}

impl<M: Model> Local<M> {
    /// Start values, then `set` (parameters, initial inputs), then initialization.
    pub fn new(set: impl FnOnce(&mut Store)) -> Result<Self, ModelError> {
        let table = Table::new(M::variables()).map_err(ModelError::Error)?;
        let mut store = table.start_store();
        set(&mut store);
        let mut model = M::new(&store);
        let mut logger = Logger::new(None, true);
        let mut ctx = Ctx {
            logger: &mut logger,
            resources: None,
        };
        let cfg = M::configure(&store, &mut ctx)?;
        model.initialize(&cfg, &mut store, &mut ctx)?;
        Ok(Local {
            model,
            cfg,
            store,
            table,
            logger,
            time: 0.0,
            ticks: 0,
        })
    }

    /// Advances by `h` seconds as `fmi2DoStep` does (the same integer-tick substeps, no longer
    /// than the model's maximum step), then computes the outputs and refuses a non-finite one.
    pub fn step(&mut self, h: f64) -> Result<(), ModelError> {
        let start = self.ticks;
        let end = crate::ticks::from_secs(self.time + h).map_err(ModelError::Error)?;
        if end <= start {
            return Err(ModelError::Error(format!("step h = {h} s is shorter than one tick")));
        }
        let n = crate::ticks::substeps(start, end, self.model.max_step(&self.cfg, &self.store));
        let mut ctx = Ctx {
            logger: &mut self.logger,
            resources: None,
        };
        if let Err((reached, e)) =
            crate::instance::substeps(&mut self.model, &self.cfg, &mut self.store, &mut ctx, start, end, n)
        {
            self.ticks = reached;
            self.time = crate::ticks::to_secs(reached);
            return Err(e);
        }
        self.ticks = end;
        self.time = crate::ticks::to_secs(end);
        self.model.outputs(&self.cfg, &mut self.store, self.time);
        match crate::instance::non_finite_output(&self.table, &self.store) {
            None => Ok(()),
            Some((name, x)) => Err(ModelError::Discard(format!(
                "output '{name}' is {x} after the step to t = {} s",
                self.time
            ))),
        }
    }

    /// Tells the model that tunable parameters changed in `store` (as `fmi2SetReal` on a
    /// tunable parameter after initialization does), then recomputes the outputs.
    pub fn parameters_changed(&mut self) -> Result<(), ModelError> {
        let mut ctx = Ctx {
            logger: &mut self.logger,
            resources: None,
        };
        self.cfg = M::configure(&self.store, &mut ctx)?;
        self.model.parameters_changed(&self.cfg, &mut self.store, &mut ctx)?;
        self.refresh();
        Ok(())
    }

    /// Recomputes the outputs after inputs changed (direct feedthrough).
    pub fn refresh(&mut self) {
        self.model.outputs(&self.cfg, &mut self.store, self.time);
    }

    /// Panics, showing the messages kept, unless one of them contains `needle` (for tests
    /// of the warnings and notes a model logs).
    pub fn assert_logged(&self, needle: &str) {
        assert!(
            self.logger.recent.iter().any(|m| m.contains(needle)),
            "{}: no message contains {needle:?}: {:?}",
            M::info().identifier,
            self.logger.recent
        );
    }

    /// A Real value.
    pub fn real(&self, vr: u32) -> f64 {
        self.store.real[vr as usize]
    }

    /// Three consecutive Real values.
    pub fn vec3(&self, vr: u32) -> [f64; 3] {
        self.store.vec3(vr)
    }

    /// A Real value by variable name (panics on an unknown name: for tests).
    pub fn get(&self, name: &str) -> f64 {
        let v = self
            .table
            .by_name(name)
            .unwrap_or_else(|| panic!("{}: no variable {name}", M::info().identifier));
        self.store.real[v.vr as usize]
    }

    /// Asserts that every Real output reacts, at the current operating point, to exactly the
    /// inputs its direct feedthrough declares: each Real input in turn is perturbed by 1e-4 on
    /// a copy of the model and its values (outputs may record their sample) and the outputs
    /// are recomputed at the current time. Outputs whose name starts with one of `superset`
    /// may declare inputs that do not move them (a declaration that covers several parameter
    /// settings, or a value cut to a bound). Panics with the offending pair.
    pub fn check_feedthrough(&self, superset: &[&str]) {
        let base = &self.store.real;
        let vars = self.table.variables();
        let real = |v: &&crate::Variable, c: Causality| v.causality == c && v.start.kind() == Kind::Real;
        let outputs: Vec<_> = vars.iter().filter(|v| real(v, Causality::Output)).collect();
        for input in vars.iter().filter(|v| real(v, Causality::Input)) {
            let mut s = self.store.clone();
            s.real[input.vr as usize] += 1e-4;
            self.model.clone().outputs(&self.cfg, &mut s, self.time);
            for out in &outputs {
                let (was, now) = (base[out.vr as usize], s.real[out.vr as usize]);
                let moved = (now - was).abs() > 1e-13 * was.abs().max(1.0);
                let declared = out.depends_on.contains(&input.name);
                let lenient = superset.iter().any(|e| out.name.starts_with(e));
                assert!(
                    moved == declared || (lenient && declared),
                    "{}: output {} {} with input {} but {} it",
                    M::info().identifier,
                    out.name,
                    if moved { "changes" } else { "does not change" },
                    input.name,
                    if declared { "declares" } else { "does not declare" }
                );
            }
        }
    }

    /// The lenient half of [`Local::check_feedthrough`], for models whose outputs declare
    /// whole input vectors (`e_x[2]` declares every `p[i]`): panics when an output changes
    /// with an input it does not declare, and returns, per Real output after fresh outputs
    /// at the current point, how many inputs move it, its value and whether it declares
    /// any input, for the caller's own assertions.
    pub fn feedthrough_reactions(&mut self) -> Vec<Reaction> {
        self.model.outputs(&self.cfg, &mut self.store, self.time);
        let base = &self.store.real;
        let vars = self.table.variables();
        let real = |v: &&crate::Variable, c: Causality| v.causality == c && v.start.kind() == Kind::Real;
        let outputs: Vec<_> = vars.iter().filter(|v| real(v, Causality::Output)).collect();
        let mut reactions: Vec<Reaction> = outputs
            .iter()
            .map(|o| Reaction {
                name: o.name.clone(),
                inputs_moving_it: 0,
                value: base[o.vr as usize],
                declares_any: !o.depends_on.is_empty(),
            })
            .collect();
        for input in vars.iter().filter(|v| real(v, Causality::Input)) {
            let mut s = self.store.clone();
            s.real[input.vr as usize] += 1e-4;
            self.model.clone().outputs(&self.cfg, &mut s, self.time);
            for (out, r) in outputs.iter().zip(reactions.iter_mut()) {
                let (was, now) = (base[out.vr as usize], s.real[out.vr as usize]);
                if (now - was).abs() > 1e-13 * was.abs().max(1.0) {
                    r.inputs_moving_it += 1;
                    assert!(
                        out.depends_on.contains(&input.name),
                        "{}: output {} changes with input {} but does not declare it",
                        M::info().identifier,
                        out.name,
                        input.name
                    );
                }
            }
        }
        reactions
    }

    /// Copies Real values between models: `to.real[dst + i] = self.real[src + i]` for `n`.
    pub fn copy_to<N: Model>(&self, src: u32, to: &mut Local<N>, dst: u32, n: u32) {
        let (s, d) = (src as usize, dst as usize);
        to.store.real[d..d + n as usize].copy_from_slice(&self.store.real[s..s + n as usize]);
    }
}

/// How one output reacts to the inputs (see [`Local::feedthrough_reactions`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Reaction {
    /// The output's name.
    pub name: String,
    /// How many inputs change it when nudged.
    pub inputs_moving_it: usize,
    /// Its value at the operating point.
    pub value: f64,
    /// Whether it declares any direct dependency.
    pub declares_any: bool,
}

/// Connections by name: every Real output of one model that is a Real input of another
/// (as a system file would connect them), as pairs of value references.
#[derive(Debug, Clone, Default)]
pub struct Links(Vec<(usize, usize)>);

impl Links {
    /// Every Real output of `from` whose name is a Real input of `to`.
    pub fn by_name(from: &Table, to: &Table) -> Links {
        let pairs = from
            .variables()
            .iter()
            .filter(|v| v.causality == Causality::Output && v.start.kind() == Kind::Real)
            .filter_map(|v| {
                to.by_name(&v.name)
                    .filter(|w| w.causality == Causality::Input && w.start.kind() == Kind::Real)
                    .map(|w| (v.vr as usize, w.vr as usize))
            })
            .collect();
        Links(pairs)
    }

    /// How many connections.
    pub fn len(&self) -> usize {
        self.0.len()
    }

    /// No connection at all.
    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }

    /// Copies the connected values from one store into another.
    pub fn copy(&self, from: &Store, to: &mut Store) {
        for &(a, b) in &self.0 {
            to.real[b] = from.real[a];
        }
    }
}

/// A plant, a reference and a controller wired by name and stepped together the way a
/// Jacobi master does: every model steps with the inputs of the step's start, then the
/// outputs are exchanged (controller outputs recomputed after its new inputs, for its
/// direct feedthrough).
#[derive(Debug)]
pub struct ClosedLoop<P: Model, R: Model, C: Model> {
    /// The plant.
    pub plant: Local<P>,
    /// The reference (trajectory or path generator).
    pub reference: Local<R>,
    /// The controller.
    pub ctrl: Local<C>,
    /// Plant outputs to controller inputs.
    pub plant_to_ctrl: Links,
    /// Reference outputs to controller inputs.
    pub ref_to_ctrl: Links,
    /// Controller outputs to plant inputs.
    pub ctrl_to_plant: Links,
}

impl<P: Model, R: Model, C: Model> ClosedLoop<P, R, C> {
    /// Initializes plant and reference, gives their outputs to the controller's inputs, then
    /// initializes the controller (as a master does) and gives its outputs, evaluated at t = 0,
    /// to the plant.
    pub fn new(
        plant: impl FnOnce(&mut Store),
        reference: impl FnOnce(&mut Store),
        ctrl: impl FnOnce(&mut Store),
    ) -> Result<Self, ModelError> {
        let plant = Local::<P>::new(plant)?;
        let reference = Local::<R>::new(reference)?;
        let ctrl_table = Table::new(C::variables()).map_err(ModelError::Error)?;
        let plant_to_ctrl = Links::by_name(&plant.table, &ctrl_table);
        let ref_to_ctrl = Links::by_name(&reference.table, &ctrl_table);
        let ctrl = Local::<C>::new(|s| {
            ctrl(s);
            plant_to_ctrl.copy(&plant.store, s);
            ref_to_ctrl.copy(&reference.store, s);
        })?;
        let ctrl_to_plant = Links::by_name(&ctrl.table, &plant.table);
        let mut l = ClosedLoop {
            plant,
            reference,
            ctrl,
            plant_to_ctrl,
            ref_to_ctrl,
            ctrl_to_plant,
        };
        // the master's exchange after initialization evaluates the controller's outputs at t = 0
        l.ctrl.refresh();
        l.ctrl_to_plant.copy(&l.ctrl.store, &mut l.plant.store);
        l.plant.refresh();
        Ok(l)
    }

    /// One communication step of `h` seconds.
    pub fn step(&mut self, h: f64) -> Result<(), ModelError> {
        self.step_with(h, |_, _| Ok(()))
    }

    /// One communication step of `h` seconds with `extra` run after the plant's and the
    /// reference's new outputs reached the controller and before the controller's outputs are
    /// recomputed: the place of a further model between plant and controller (an estimator
    /// that reads the plant and feeds the controller, stepped there from the inputs it had at
    /// the start of the step). The plant's outputs are recomputed after its new inputs (its
    /// direct feedthrough), as a master's next read would.
    pub fn step_with(
        &mut self,
        h: f64,
        extra: impl FnOnce(&Local<P>, &mut Local<C>) -> Result<(), ModelError>,
    ) -> Result<(), ModelError> {
        self.plant.step(h)?;
        self.reference.step(h)?;
        self.ctrl.step(h)?;
        self.plant_to_ctrl.copy(&self.plant.store, &mut self.ctrl.store);
        self.ref_to_ctrl.copy(&self.reference.store, &mut self.ctrl.store);
        extra(&self.plant, &mut self.ctrl)?;
        self.ctrl.refresh();
        self.ctrl_to_plant.copy(&self.ctrl.store, &mut self.plant.store);
        self.plant.refresh();
        Ok(())
    }

    /// One communication step of `h` seconds as a Gauss-Seidel sweep with the plant first:
    /// plant and reference step, their new outputs reach the controller, which then steps
    /// (seeing the values of the step's end), and its outputs reach the plant.
    pub fn step_gauss_seidel(&mut self, h: f64) -> Result<(), ModelError> {
        self.plant.step(h)?;
        self.reference.step(h)?;
        self.plant_to_ctrl.copy(&self.plant.store, &mut self.ctrl.store);
        self.ref_to_ctrl.copy(&self.reference.store, &mut self.ctrl.store);
        self.ctrl.step(h)?;
        self.ctrl_to_plant.copy(&self.ctrl.store, &mut self.plant.store);
        self.plant.refresh();
        Ok(())
    }

    /// The current time [s].
    pub fn time(&self) -> f64 {
        self.plant.time
    }

    /// How many connections: plant to controller, reference to controller, controller to
    /// plant.
    pub fn link_counts(&self) -> [usize; 3] {
        [
            self.plant_to_ctrl.len(),
            self.ref_to_ctrl.len(),
            self.ctrl_to_plant.len(),
        ]
    }
}
