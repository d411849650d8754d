//! One FMU instance as safe Rust: the state machine, value access with its checks,
//! stepping in integer ticks, FMU state. [`crate::ffi`] only converts pointers.

use std::any::TypeId;
use std::collections::BTreeMap;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::PathBuf;
use std::sync::{Arc, Mutex, OnceLock};

use model_description::{Causality, Variability};

use crate::fsm::{Call, State};
use crate::log::{Category, Ctx, Logger, Status};
use crate::state::{StateError, StateReader, StateWriter};
use crate::vars::{Kind, Settable, Store, Table, Variable};
use crate::{Model, ModelError, describe, ticks};

/// A failed call: the status to return and the message to log.
#[derive(Debug, Clone, PartialEq)]
pub struct Fault {
    /// `fmi2Discard`, `fmi2Error` or `fmi2Fatal`.
    pub status: Status,
    /// What went wrong, naming the variable or argument.
    pub message: String,
}

impl Fault {
    /// An `fmi2Error`.
    pub fn error(message: impl Into<String>) -> Self {
        Self {
            status: Status::Error,
            message: message.into(),
        }
    }
}

impl From<ModelError> for Fault {
    fn from(e: ModelError) -> Self {
        match e {
            ModelError::Discard(m) => Fault {
                status: Status::Discard,
                message: m,
            },
            ModelError::Error(m) => Fault::error(m),
        }
    }
}

/// The value of `v` in `store`.
fn store_value(store: &Store, v: &Variable) -> crate::Value {
    let i = v.vr as usize;
    match v.start.kind() {
        Kind::Real => crate::Value::Real(store.real[i]),
        Kind::Integer => crate::Value::Integer(store.integer[i]),
        Kind::Boolean => crate::Value::Boolean(store.boolean[i]),
        Kind::String => crate::Value::String(store.string[i].clone()),
    }
}

/// Everything an FMU state snapshot holds.
#[derive(Debug, Clone)]
pub struct Core<M: Model> {
    state: State,
    store: Store,
    model: M,
    /// The model's configuration, built from the store's parameters at initialization (and
    /// rebuilt after a tunable change); `None` before, and in a deserialized state until it is
    /// first used.
    cfg: Option<M::Config>,
    time: i64,
    stop: Option<i64>,
    /// Values were set since outputs were last computed.
    dirty: bool,
    /// The model was initialized since entering initialization mode with current values.
    initialized: bool,
}

/// An FMU instance.
pub struct Instance<M: Model> {
    name: String,
    guid: String,
    table: Arc<Table>,
    core: Core<M>,
    /// The instance's logger.
    pub logger: Logger,
    resources: Option<PathBuf>,
    terminate_requested: bool,
    /// Strings returned by the last `fmi2GetString`, kept alive until the next call.
    pub string_cache: Vec<std::ffi::CString>,
    /// Addresses of the FMU states this instance handed out and has not freed yet: only
    /// these are accepted back, and `fmi2FreeInstance` frees those left.
    pub fmu_states: Vec<usize>,
    /// Integer value reference of the layer's [`describe::MAX_SUBSTEPS`] parameter.
    max_substeps_vr: u32,
}

impl<M: Model> std::fmt::Debug for Instance<M> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Instance")
            .field("name", &self.name)
            .field("state", &self.core.state)
            .finish()
    }
}

/// The panic payload as text.
fn panic_message(p: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = p.downcast_ref::<&str>() {
        (*s).to_owned()
    } else if let Some(s) = p.downcast_ref::<String>() {
        s.clone()
    } else {
        "non-string panic payload".to_owned()
    }
}

/// The checked table and GUID of model `M`, built once per process: a fleet instantiates
/// the same FMU hundreds of times, and describing a model (table checks, XML, hash) costs
/// far more than an instance. Only successful descriptions are kept.
fn described<M: Model>() -> Result<(Arc<Table>, String), String> {
    type Cache = Mutex<BTreeMap<TypeId, (Arc<Table>, String)>>;
    static CACHE: OnceLock<Cache> = OnceLock::new();
    let cache = CACHE.get_or_init(Cache::default);
    let key = TypeId::of::<M>();
    if let Some(hit) = cache.lock().unwrap_or_else(|e| e.into_inner()).get(&key) {
        return Ok(hit.clone());
    }
    let d = describe::describe::<M>()?;
    let entry = (Arc::new(d.table), d.guid);
    cache
        .lock()
        .unwrap_or_else(|e| e.into_inner())
        .insert(key, entry.clone());
    Ok(entry)
}

/// The `n` equal integer-tick substeps from tick `start` to tick `end` (see [`ticks`]), as
/// `fmi2DoStep` takes them; [`crate::local::Local`] steps models in tests through the same
/// function. On a failure, the tick reached (the failed substep's start) and the error.
pub(crate) fn substeps<M: Model>(
    model: &mut M,
    cfg: &M::Config,
    store: &mut Store,
    ctx: &mut Ctx<'_>,
    start: i64,
    end: i64,
    n: u64,
) -> Result<(), (i64, ModelError)> {
    let mut b0 = start;
    for k in 1..=n {
        let b1 = ticks::substep_boundary(start, end, k, n);
        model
            .step(cfg, store, ticks::to_secs(b0), ticks::to_secs(b1 - b0), ctx)
            .map_err(|e| (b0, e))?;
        b0 = b1;
    }
    Ok(())
}

/// The first Real output (name and value) that is not finite, if any: the check after every
/// step and feedthrough refresh, a run of consecutive value references at a time.
pub(crate) fn non_finite_output<'t>(table: &'t Table, store: &Store) -> Option<(&'t str, f64)> {
    let real = &store.real;
    if table
        .real_output_runs()
        .iter()
        .all(|r| real[r.clone()].iter().all(|x| x.is_finite()))
    {
        return None;
    }
    table
        .real_outputs()
        .iter()
        .find(|&&(vr, _)| !real[vr as usize].is_finite())
        .map(|&(vr, i)| (table.variables()[i].name.as_str(), real[vr as usize]))
}

impl<M: Model> Instance<M> {
    /// `fmi2Instantiate` after the pointer checks: checks the GUID and builds the instance.
    pub fn new(name: &str, guid: &str, resources: Option<PathBuf>, logger: Logger) -> Result<Self, (Logger, String)> {
        let mut logger = logger;
        if name.is_empty() {
            return Err((logger, "fmi2Instantiate: instanceName is empty".into()));
        }
        let built = catch_unwind(described::<M>);
        let (table, expected) = match built {
            Ok(Ok(d)) => d,
            Ok(Err(e)) => return Err((logger, format!("fmi2Instantiate: invalid model: {e}"))),
            Err(p) => {
                return Err((
                    logger,
                    format!("fmi2Instantiate: model panicked: {}", panic_message(&*p)),
                ));
            }
        };
        if guid != expected {
            return Err((
                logger,
                format!(
                    "fmi2Instantiate: GUID {guid} does not match this binary's {expected} \
                     (modelDescription.xml and binary are from different builds)"
                ),
            ));
        }
        let max_substeps_vr = match table.by_name(describe::MAX_SUBSTEPS) {
            Some(v) => v.vr,
            None => {
                return Err((
                    logger,
                    "fmi2Instantiate: the layer's max_substeps parameter is missing".into(),
                ));
            }
        };
        let store = table.start_store();
        let model = match catch_unwind(AssertUnwindSafe(|| M::new(&store))) {
            Ok(m) => m,
            Err(p) => {
                return Err((
                    logger,
                    format!("fmi2Instantiate: model panicked: {}", panic_message(&*p)),
                ));
            }
        };
        if resources.is_none() {
            logger.log_in(
                Category::Events,
                Status::Ok,
                "fmi2Instantiate: no resource location given",
            );
        }
        Ok(Self {
            name: name.to_owned(),
            guid: expected,
            core: Core {
                state: State::Instantiated,
                store,
                model,
                cfg: None,
                time: 0,
                stop: None,
                dirty: true,
                initialized: false,
            },
            table,
            logger,
            resources,
            terminate_requested: false,
            string_cache: Vec::new(),
            fmu_states: Vec::new(),
            max_substeps_vr,
        })
    }

    /// The instance name.
    pub fn name(&self) -> &str {
        &self.name
    }
    /// The GUID of this binary.
    pub fn guid(&self) -> &str {
        &self.guid
    }
    /// The current state of the state machine.
    pub fn state(&self) -> State {
        self.core.state
    }
    /// The current time [s].
    pub fn time(&self) -> f64 {
        ticks::to_secs(self.core.time)
    }
    /// The variable table.
    pub fn table(&self) -> &Table {
        &self.table
    }
    /// The model (for white-box tests).
    pub fn model(&self) -> &M {
        &self.core.model
    }

    /// Runs one API call: checks the state, runs `f` catching panics, logs and maps
    /// failures, and moves to the Error/Fatal state as the standard says. Returns the
    /// value of `f` and the status to report (`fmi2OK` or `fmi2Warning`).
    pub fn call<R>(
        &mut self,
        call: Call,
        func: &str,
        f: impl FnOnce(&mut Self) -> Result<R, Fault>,
    ) -> Result<(R, Status), Status> {
        self.logger.worst = Status::Ok;
        if self.logger.is_enabled(Category::Calls) {
            let msg = format!("{func} (state {})", self.core.state.name());
            self.logger.log_in(Category::Calls, Status::Ok, &msg);
        }
        if !call.allowed_in(self.core.state) {
            let msg = format!("{func}: not allowed in state {}", self.core.state.name());
            return Err(self.fail(Fault::error(msg), call));
        }
        match catch_unwind(AssertUnwindSafe(|| f(self))) {
            Ok(Ok(r)) => Ok((r, self.logger.worst.min(Status::Warning))),
            Ok(Err(fault)) => Err(self.fail(fault, call)),
            Err(p) => {
                let msg = format!("{func}: the model panicked: {}", panic_message(&*p));
                Err(self.fail(Fault::error(msg), call))
            }
        }
    }

    fn fail(&mut self, fault: Fault, call: Call) -> Status {
        self.logger.log(fault.status, &fault.message);
        match fault.status {
            Status::Discard if call == Call::DoStep => self.core.state = State::StepFailed,
            Status::Discard => {}
            Status::Fatal => self.core.state = State::Fatal,
            _ => {
                if self.core.state != State::Fatal {
                    self.core.state = State::Error;
                }
            }
        }
        fault.status
    }

    fn ctx(&mut self) -> (Ctx<'_>, &mut M, &mut Store) {
        (
            Ctx {
                logger: &mut self.logger,
                resources: self.resources.as_deref(),
            },
            &mut self.core.model,
            &mut self.core.store,
        )
    }

    /// The configuration, built now if the state was restored from bytes since.
    fn configured(&mut self) -> Result<(), Fault> {
        if self.core.cfg.is_none() {
            let mut ctx = Ctx {
                logger: &mut self.logger,
                resources: self.resources.as_deref(),
            };
            self.core.cfg = Some(M::configure(&self.core.store, &mut ctx)?);
        }
        Ok(())
    }

    /// The model, its configuration, its values and a context, for one call into the model.
    fn parts(&mut self) -> Result<(Ctx<'_>, &mut M, &M::Config, &mut Store), Fault> {
        self.configured()?;
        let cfg = self.core.cfg.as_ref().expect("configured");
        Ok((
            Ctx {
                logger: &mut self.logger,
                resources: self.resources.as_deref(),
            },
            &mut self.core.model,
            cfg,
            &mut self.core.store,
        ))
    }

    /// `fmi2SetupExperiment`.
    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<(), Fault> {
        let s = ticks::from_secs(start).map_err(|e| Fault::error(format!("fmi2SetupExperiment: startTime: {e}")))?;
        let e = match stop {
            Some(t) => {
                let e = ticks::from_secs(t).map_err(|e| Fault::error(format!("fmi2SetupExperiment: stopTime: {e}")))?;
                if e < s {
                    return Err(Fault::error(format!(
                        "fmi2SetupExperiment: stopTime {t} is before startTime {start}"
                    )));
                }
                Some(e)
            }
            None => None,
        };
        self.core.time = s;
        self.core.stop = e;
        Ok(())
    }

    /// `fmi2EnterInitializationMode`.
    pub fn enter_initialization(&mut self) -> Result<(), Fault> {
        self.core.state = State::InitializationMode;
        self.core.dirty = true;
        self.core.initialized = false;
        Ok(())
    }

    fn initialize_if_needed(&mut self) -> Result<(), Fault> {
        if !self.core.initialized || self.core.dirty {
            let (mut ctx, model, store) = self.ctx();
            let cfg = M::configure(store, &mut ctx)?;
            model.initialize(&cfg, store, &mut ctx)?;
            self.core.cfg = Some(cfg);
            // Initialized only with finite outputs: otherwise the next get and
            // fmi2ExitInitializationMode initialize again and refuse again.
            self.check_outputs_finite("initialization")?;
            self.core.initialized = true;
            self.core.dirty = false;
        }
        Ok(())
    }

    /// `fmi2ExitInitializationMode`.
    pub fn exit_initialization(&mut self) -> Result<(), Fault> {
        self.initialize_if_needed()?;
        self.core.state = State::StepComplete;
        Ok(())
    }

    /// `fmi2Terminate`.
    pub fn terminate(&mut self) -> Result<(), Fault> {
        self.core.state = State::Terminated;
        Ok(())
    }

    /// `fmi2Reset`: back to the instantiated state with start values.
    pub fn reset(&mut self) -> Result<(), Fault> {
        let store = self.table.start_store();
        self.core = Core {
            state: State::Instantiated,
            model: M::new(&store),
            cfg: None,
            store,
            time: 0,
            stop: None,
            dirty: true,
            initialized: false,
        };
        self.terminate_requested = false;
        Ok(())
    }

    fn lookup(&self, kind: Kind, vr: u32, func: &str) -> Result<&Variable, Fault> {
        self.table
            .get(kind, vr)
            .ok_or_else(|| Fault::error(format!("{func}: unknown {} value reference {vr}", kind.name())))
    }

    /// The variable `vr` of type `kind`, when it may be set in the current state.
    fn settable(&self, kind: Kind, vr: u32, func: &str) -> Result<&Variable, Fault> {
        let (v, settable) = self
            .table
            .get_settable(kind, vr)
            .ok_or_else(|| Fault::error(format!("{func}: unknown {} value reference {vr}", kind.name())))?;
        let state = match self.core.state {
            State::Instantiated => Settable::INSTANTIATED,
            State::InitializationMode => Settable::INITIALIZATION_MODE,
            State::StepComplete => Settable::STEP_COMPLETE,
            _ => 0,
        };
        if settable.contains(state) {
            return Ok(v);
        }
        self.not_settable(v, func)
    }

    /// The refusal of a set the state machine does not allow, naming the kind of variable.
    #[cold]
    fn not_settable<'t>(&self, v: &'t Variable, func: &str) -> Result<&'t Variable, Fault> {
        let what = match (v.causality, v.variability) {
            (Causality::Parameter, Variability::Fixed) => "fixed parameter",
            (Causality::Parameter, _) => "parameter",
            (Causality::Output, _) => "output",
            (Causality::CalculatedParameter, _) => "calculated parameter",
            _ => "variable",
        };
        Err(Fault::error(format!(
            "{func}: {what} '{}' cannot be set in state {}",
            v.name,
            self.core.state.name()
        )))
    }

    fn after_set(&mut self, tunable_changed: bool) -> Result<(), Fault> {
        self.core.dirty = true;
        if tunable_changed && self.core.state == State::StepComplete {
            let (mut ctx, model, store) = self.ctx();
            let cfg = M::configure(store, &mut ctx)?;
            model.parameters_changed(&cfg, store, &mut ctx)?;
            self.core.cfg = Some(cfg);
        }
        Ok(())
    }

    /// `fmi2SetReal`: every value must be finite, parameters within their min/max.
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), Fault> {
        let mut tunable = false;
        for (&vr, &x) in vrs.iter().zip(values) {
            let v = self.settable(Kind::Real, vr, "fmi2SetReal")?;
            if !x.is_finite() {
                return Err(Fault::error(format!(
                    "fmi2SetReal: value {x} for '{}' is not a finite number",
                    v.name
                )));
            }
            if v.causality == Causality::Parameter {
                if let Some(min) = v.min
                    && x < min
                {
                    return Err(Fault::error(format!(
                        "fmi2SetReal: '{}' = {x} is below its minimum {min}",
                        v.name
                    )));
                }
                if let Some(max) = v.max
                    && x > max
                {
                    return Err(Fault::error(format!(
                        "fmi2SetReal: '{}' = {x} is above its maximum {max}",
                        v.name
                    )));
                }
                tunable = true;
            }
            self.core.store.real[vr as usize] = x;
        }
        self.after_set(tunable)
    }

    /// `fmi2SetInteger`.
    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), Fault> {
        let mut tunable = false;
        for (&vr, &x) in vrs.iter().zip(values) {
            let v = self.settable(Kind::Integer, vr, "fmi2SetInteger")?;
            let xf = x as f64;
            if v.min.is_some_and(|m| xf < m) || v.max.is_some_and(|m| xf > m) {
                return Err(Fault::error(format!(
                    "fmi2SetInteger: '{}' = {x} is outside [{}, {}]",
                    v.name,
                    v.min.unwrap_or(f64::NEG_INFINITY),
                    v.max.unwrap_or(f64::INFINITY)
                )));
            }
            tunable |= v.causality == Causality::Parameter;
            self.core.store.integer[vr as usize] = x;
        }
        self.after_set(tunable)
    }

    /// `fmi2SetBoolean`.
    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Result<(), Fault> {
        let mut tunable = false;
        for (&vr, &x) in vrs.iter().zip(values) {
            let v = self.settable(Kind::Boolean, vr, "fmi2SetBoolean")?;
            tunable |= v.causality == Causality::Parameter;
            self.core.store.boolean[vr as usize] = x;
        }
        self.after_set(tunable)
    }

    /// `fmi2SetString`.
    pub fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> Result<(), Fault> {
        let mut tunable = false;
        for (&vr, &x) in vrs.iter().zip(values) {
            let v = self.settable(Kind::String, vr, "fmi2SetString")?;
            tunable |= v.causality == Causality::Parameter;
            self.core.store.string[vr as usize] = x.to_owned();
        }
        self.after_set(tunable)
    }

    /// Brings outputs up to date with the inputs before a get.
    fn refresh(&mut self) -> Result<(), Fault> {
        match self.core.state {
            State::InitializationMode => self.initialize_if_needed(),
            State::StepComplete if self.core.dirty => {
                let t = ticks::to_secs(self.core.time);
                let (_, model, cfg, store) = self.parts()?;
                model.outputs(cfg, store, t);
                // New inputs reach outputs through direct feedthrough: refuse to hand out a
                // non-finite result as if it were a value, and stay dirty so that the next
                // get refuses again instead of answering fmi2OK with the same value.
                self.check_outputs_finite("setting inputs")?;
                self.core.dirty = false;
                Ok(())
            }
            _ => Ok(()),
        }
    }

    /// `fmi2GetReal`. A non-finite value is never returned with `fmi2OK`: it is handed
    /// out (for debugging, as after a discarded step) with `fmi2Discard`.
    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), Fault> {
        self.refresh()?;
        let mut bad = None;
        for (&vr, o) in vrs.iter().zip(out.iter_mut()) {
            let v = self.lookup(Kind::Real, vr, "fmi2GetReal")?;
            *o = self.core.store.real[vr as usize];
            if bad.is_none() && !o.is_finite() {
                bad = Some(format!(
                    "fmi2GetReal: '{}' is {} at t = {} s (state {})",
                    v.name,
                    *o,
                    self.time(),
                    self.core.state.name()
                ));
            }
        }
        match bad {
            Some(message) => Err(Fault {
                status: Status::Discard,
                message,
            }),
            None => Ok(()),
        }
    }

    /// `fmi2GetInteger`.
    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<(), Fault> {
        self.refresh()?;
        for (&vr, o) in vrs.iter().zip(out.iter_mut()) {
            self.lookup(Kind::Integer, vr, "fmi2GetInteger")?;
            *o = self.core.store.integer[vr as usize];
        }
        Ok(())
    }

    /// `fmi2GetBoolean`.
    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [bool]) -> Result<(), Fault> {
        self.refresh()?;
        for (&vr, o) in vrs.iter().zip(out.iter_mut()) {
            self.lookup(Kind::Boolean, vr, "fmi2GetBoolean")?;
            *o = self.core.store.boolean[vr as usize];
        }
        Ok(())
    }

    /// `fmi2GetString`: the strings, in value-reference order.
    pub fn get_string(&mut self, vrs: &[u32]) -> Result<Vec<&str>, Fault> {
        self.refresh()?;
        for &vr in vrs {
            self.lookup(Kind::String, vr, "fmi2GetString")?;
        }
        Ok(vrs
            .iter()
            .map(|&vr| self.core.store.string[vr as usize].as_str())
            .collect())
    }

    fn check_outputs_finite(&self, when: &str) -> Result<(), Fault> {
        match non_finite_output(&self.table, &self.core.store) {
            None => Ok(()),
            Some((name, x)) => Err(Fault {
                status: Status::Discard,
                message: format!("output '{name}' is {x} after {when} at t = {} s", self.time()),
            }),
        }
    }

    /// `fmi2DoStep`: from the FMU's time, which must equal `t` to the tick, to exactly
    /// `t + h`, in equal integer-tick substeps no longer than [`Model::max_step`].
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<(), Fault> {
        if !(h.is_finite() && h > 0.0) {
            return Err(Fault::error(format!(
                "fmi2DoStep: communicationStepSize {h} must be positive and finite"
            )));
        }
        let start =
            ticks::from_secs(t).map_err(|e| Fault::error(format!("fmi2DoStep: currentCommunicationPoint: {e}")))?;
        if (start - self.core.time).abs() > 1 {
            return Err(Fault::error(format!(
                "fmi2DoStep: currentCommunicationPoint {t} s differs from the FMU's time {} s \
                 (steps must be contiguous; restore an FMU state to go back)",
                self.time()
            )));
        }
        let start = self.core.time;
        let end = ticks::from_secs(t + h).map_err(|e| Fault::error(format!("fmi2DoStep: end time: {e}")))?;
        if end <= start {
            return Err(Fault::error(format!(
                "fmi2DoStep: communicationStepSize {h} s is shorter than one tick (1 ns)"
            )));
        }
        if let Some(stop) = self.core.stop
            && end > stop + 1
        {
            return Err(Fault::error(format!(
                "fmi2DoStep: step to {} s goes past the stop time {} s given to fmi2SetupExperiment",
                ticks::to_secs(end),
                ticks::to_secs(stop)
            )));
        }
        self.configured()?;
        let max_step = {
            let cfg = self.core.cfg.as_ref().expect("configured");
            self.core.model.max_step(cfg, &self.core.store)
        };
        let n = ticks::substeps(start, end, max_step);
        let limit = self.core.store.integer[self.max_substeps_vr as usize].max(1) as u64;
        if n > limit {
            return Err(Fault::error(format!(
                "fmi2DoStep: communicationStepSize h = {h} s needs {n} substeps of at most h_max = {max_step} s, \
                 more than {} = {limit} allows (shorten the step, lengthen h_max or raise {})",
                describe::MAX_SUBSTEPS,
                describe::MAX_SUBSTEPS
            )));
        }
        let (mut ctx, model, cfg, store) = self.parts()?;
        if let Err((reached, e)) = substeps(model, cfg, store, &mut ctx, start, end, n) {
            self.core.time = reached;
            return Err(e.into());
        }
        let (_, model, cfg, store) = self.parts()?;
        model.outputs(cfg, store, ticks::to_secs(end));
        self.core.time = end;
        self.core.dirty = false;
        self.check_outputs_finite("fmi2DoStep")
    }

    /// `fmi2GetRealStatus(fmi2LastSuccessfulTime)`.
    pub fn last_successful_time(&self) -> f64 {
        self.time()
    }

    /// `fmi2GetBooleanStatus(fmi2Terminated)`.
    pub fn terminate_requested(&self) -> bool {
        self.terminate_requested
    }

    /// `fmi2GetFMUstate`: a snapshot of everything.
    pub fn snapshot(&self) -> Core<M> {
        self.core.clone()
    }

    /// Overwrites `into` with the current state, reusing its allocations.
    pub fn snapshot_into(&self, into: &mut Core<M>) {
        into.clone_from(&self.core);
    }

    /// `fmi2SetFMUstate`.
    pub fn restore(&mut self, s: &Core<M>) {
        self.core.clone_from(s);
    }

    /// `fmi2SerializeFMUstate`: the versioned, checksummed bytes of a snapshot.
    pub fn serialize(&self, s: &Core<M>) -> Vec<u8> {
        let mut w = StateWriter::new();
        w.u8(s.state as u8);
        w.i64(s.time);
        w.bool(s.stop.is_some());
        w.i64(s.stop.unwrap_or(0));
        w.bool(s.dirty);
        w.bool(s.initialized);
        w.f64s(&s.store.real);
        w.u64(s.store.integer.len() as u64);
        for &i in &s.store.integer {
            w.u32(i as u32);
        }
        w.u64(s.store.boolean.len() as u64);
        for &b in &s.store.boolean {
            w.bool(b);
        }
        w.u64(s.store.string.len() as u64);
        for x in &s.store.string {
            w.str(x);
        }
        let mut m = StateWriter::new();
        s.model.save(&mut m);
        w.bytes(&m.into_bytes());
        crate::state::seal(&self.guid, &w.into_bytes())
    }

    /// The decoded content of a serialized state, checked as strictly as the setters check
    /// values: the checksum only catches accidents (truncated or corrupted bytes), anyone
    /// can edit a state and seal it again, so nothing in it is trusted.
    fn check_decoded(&self, state: State, time: i64, stop: Option<i64>, store: &Store) -> Result<(), StateError> {
        let bad = |m: String| Err(StateError(format!("serialized state: {m}")));
        if matches!(state, State::Error | State::Fatal) {
            return bad(format!(
                "instance state {} cannot be restored (only Instantiated, InitializationMode, \
                 StepComplete, StepFailed or Terminated)",
                state.name()
            ));
        }
        let limit = (ticks::MAX_SECONDS * ticks::PER_SECOND as f64) as i64;
        if time.abs() > limit {
            return bad(format!(
                "time {} s is outside +-{} s",
                ticks::to_secs(time),
                ticks::MAX_SECONDS
            ));
        }
        if let Some(e) = stop
            && (e.abs() > limit || e < time)
        {
            return bad(format!(
                "stop time {} s is outside +-{} s or before the time {} s",
                ticks::to_secs(e),
                ticks::MAX_SECONDS,
                ticks::to_secs(time)
            ));
        }
        for v in self.table.variables() {
            if v.variability == Variability::Constant && store_value(store, v) != v.start {
                return bad(format!("constant '{}' differs from its value", v.name));
            }
            let i = v.vr as usize;
            let (x, what) = match v.start.kind() {
                Kind::Real => (store.real[i], format!("{}", store.real[i])),
                Kind::Integer => (store.integer[i] as f64, format!("{}", store.integer[i])),
                _ => continue,
            };
            // Outputs may be non-finite (a state taken after a discarded step); gets refuse
            // to hand such values out with fmi2OK.
            if v.causality == Causality::Output {
                continue;
            }
            if !x.is_finite() {
                return bad(format!("'{}' = {what} is not a finite number", v.name));
            }
            let ranged = v.causality == Causality::Parameter || v.start.kind() == Kind::Integer;
            if ranged && (v.min.is_some_and(|m| x < m) || v.max.is_some_and(|m| x > m)) {
                return bad(format!(
                    "'{}' = {what} is outside [{}, {}]",
                    v.name,
                    v.min.unwrap_or(f64::NEG_INFINITY),
                    v.max.unwrap_or(f64::INFINITY)
                ));
            }
        }
        Ok(())
    }

    /// `fmi2DeSerializeFMUstate`: checks everything and rebuilds a snapshot.
    pub fn deserialize(&self, bytes: &[u8]) -> Result<Core<M>, StateError> {
        let payload = crate::state::unseal(&self.guid, bytes)?;
        let mut r = StateReader::new(payload);
        let state = State::from_u8(r.u8()?).ok_or_else(|| StateError("serialized state: unknown FSM state".into()))?;
        let time = r.i64()?;
        let has_stop = r.bool()?;
        let stop = r.i64()?;
        let dirty = r.bool()?;
        let initialized = r.bool()?;
        let mut store = self.table.start_store();
        r.f64s_into(&mut store.real)?;
        let n = r.u64()?;
        if n != store.integer.len() as u64 {
            return Err(StateError("serialized state: wrong number of integers".into()));
        }
        for i in store.integer.iter_mut() {
            *i = r.u32()? as i32;
        }
        let n = r.u64()?;
        if n != store.boolean.len() as u64 {
            return Err(StateError("serialized state: wrong number of booleans".into()));
        }
        for b in store.boolean.iter_mut() {
            *b = r.bool()?;
        }
        let n = r.u64()?;
        if n != store.string.len() as u64 {
            return Err(StateError("serialized state: wrong number of strings".into()));
        }
        for s in store.string.iter_mut() {
            *s = r.str()?;
        }
        self.check_decoded(state, time, has_stop.then_some(stop), &store)?;
        let model_bytes = r.bytes()?;
        let mut model = M::new(&store);
        let mut mr = StateReader::new(model_bytes);
        model.load(&mut mr)?;
        if mr.remaining() != 0 || r.remaining() != 0 {
            return Err(StateError("serialized state has trailing bytes".into()));
        }
        Ok(Core {
            state,
            store,
            model,
            cfg: None,
            time,
            stop: has_stop.then_some(stop),
            dirty,
            initialized,
        })
    }
}
