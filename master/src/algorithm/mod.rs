//! Co-simulation algorithms: Gauss-Seidel and Jacobi fixed step, multi-rate, algebraic loops,
//! input extrapolation, variable step with step doubling, initialization.
//!
//! # One communication step
//!
//! Time is a grid of integer ticks (see [`crate::time`]); the last step is shortened so that the
//! run ends exactly at the stop time.
//!
//! - **Gauss-Seidel**: the components are stepped one after the other in the order of
//!   [`DependencyGraph::component_order`]; before its step a component's inputs are set from
//!   the latest values (for components already stepped, their values at the END of this step),
//!   after its step its connected outputs are read.
//! - **Jacobi**: every component steps from the values of the previous exchange, in parallel on
//!   worker threads that are created once per run (each worker instantiates its own slaves:
//!   FMU instances are not `Send`). Components are spread over the threads in contiguous blocks
//!   of the declaration order; results
//!   are bit-identical for any number of threads, because the control flow and every value do
//!   not depend on which thread owns which component.
//!
//! Then comes the **exchange** at the new communication point: outputs are read and inputs set
//! level by level along the dependency graph, so that values pass straight through chains of
//! direct feedthrough within the instant, and every algebraic loop is solved by fixed-point
//! iteration ([`LoopSolver`]). The recorded row is taken after the exchange.
//!
//! # Multi-rate
//!
//! A component with step multiple `m` is at a communication point every `m` base steps (and at
//! the stop time): it steps over `m` base steps at once, and only then are its outputs read and
//! its inputs set. In between, its outputs on the bus keep their last values; with
//! [`Extrapolation::Linear`] the faster components see them extrapolated linearly from its last
//! two communication points.
//!
//! # Input extrapolation
//!
//! FMI 2.0 slaves hold an input constant over a step. [`Extrapolation::Constant`] (order 0,
//! default) sets the latest value of the source. [`Extrapolation::Linear`] (order 1): when the
//! source's latest value is older than the receiver's current time (a slower multi-rate source),
//! the value set is the linear extrapolation from the source's last two communication points to
//! that time; and a receiver that declares `canInterpolateInputs` also gets the slope through
//! [`Slave::set_real_input_derivatives`](crate::slave::Slave::set_real_input_derivatives), so it
//! can follow the input inside its step (this is what order 1 changes for single-rate Jacobi).
//!
//! # Variable step
//!
//! [`Stepping::Variable`]: step doubling. From a saved state (every slave must be able to save
//! its state, else the run is refused naming the component), one step of size `h` and, after a
//! rollback, two steps of `h/2` are taken; the difference of every connected Real output,
//! scaled by `abs_tol + rel_tol * |y|`, is the error estimate. Accepted (the two half steps are
//! kept) when its maximum is at most 1, else rolled back and retried with a smaller step. Steps
//! are clipped to land exactly on every output point and on the stop time.
//!
//! # Initialization
//!
//! Start values and parameters are set after instantiation and `setup`, before
//! `enter_initialization`. In initialization mode the exchange is repeated (in dependency order,
//! loops solved) until no connected value changes by more than the loop tolerance between two
//! passes; then `exit_initialization`, one more exchange, and the first row.

mod barrier;
mod exec;
mod plan;

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};

use thiserror::Error;

use crate::graph::{AlgebraicLoop, DependencyGraph};
use crate::observer::{Column, Observer, ObserverError, RecordFilter};
use crate::slave::SlaveError;
use crate::system::{ResolvedSystem, System, SystemError};
use crate::time::{Ticks, TimeError, TimeGrid};

use barrier::SpinBarrier;
use exec::{Command, Ctx, Leader, Local, Member, Mode, StepAt, execute};
use plan::Plan;

/// Order of input extrapolation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Extrapolation {
    /// Order 0: hold the latest value.
    #[default]
    Constant,
    /// Order 1: linear extrapolation (see the module documentation).
    Linear,
}

/// How the components are stepped within a communication step.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Scheme {
    /// Sequential, in dependency order.
    GaussSeidel,
    /// All from the previous exchange, on `threads` worker threads (1: on the calling thread).
    Jacobi {
        /// Number of worker threads (at least 1; more than the components is clamped).
        threads: usize,
    },
}

/// Fixed-point iteration settings for algebraic loops (also the tolerance of the
/// initialization fixed point).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoopSolver {
    /// Iterations before giving up with an error.
    pub max_iterations: u32,
    /// Absolute tolerance on the change of a loop output between iterations.
    pub abs_tol: f64,
    /// Relative tolerance.
    pub rel_tol: f64,
    /// Relaxation factor `w` in `y <- y + w (y_new - y)`, in (0, 2); 1 is plain iteration.
    pub relaxation: f64,
}

impl Default for LoopSolver {
    fn default() -> Self {
        LoopSolver {
            max_iterations: 100,
            abs_tol: 1e-10,
            rel_tol: 1e-8,
            relaxation: 1.0,
        }
    }
}

/// Variable-step settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VariableStep {
    /// First step tried.
    pub initial: Ticks,
    /// Smallest step; if the error is still too large at this step, the run fails.
    pub min: Ticks,
    /// Largest step.
    pub max: Ticks,
    /// Absolute tolerance on connected Real outputs.
    pub abs_tol: f64,
    /// Relative tolerance on connected Real outputs.
    pub rel_tol: f64,
}

/// Fixed or variable communication step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Stepping {
    /// A fixed base step.
    Fixed(Ticks),
    /// Step doubling with rollback.
    Variable(VariableStep),
}

/// Everything that defines a run besides the system.
#[derive(Debug, Clone, PartialEq)]
pub struct SimulationConfig {
    /// Start time.
    pub start: Ticks,
    /// Stop time; the run ends exactly here.
    pub stop: Ticks,
    /// Communication step.
    pub stepping: Stepping,
    /// Stepping scheme.
    pub scheme: Scheme,
    /// Time between rows; `None`: every base step (fixed step) or the initial step (variable
    /// step). For a fixed step it must be a multiple of the step.
    pub output_interval: Option<Ticks>,
    /// Input extrapolation.
    pub extrapolation: Extrapolation,
    /// Algebraic loops.
    pub loop_solver: LoopSolver,
    /// Passes of the initialization fixed point before giving up.
    pub init_max_iterations: u32,
    /// Recorded variables.
    pub record: RecordFilter,
}

impl SimulationConfig {
    /// A Gauss-Seidel fixed-step run from `start` to `stop` (seconds) with step `step`.
    pub fn fixed_step(start: f64, stop: f64, step: f64) -> Result<Self, TimeError> {
        Ok(SimulationConfig {
            start: Ticks::from_secs_f64("start time", start)?,
            stop: Ticks::from_secs_f64("stop time", stop)?,
            stepping: Stepping::Fixed(Ticks::positive_from_secs_f64("step", step)?),
            scheme: Scheme::GaussSeidel,
            output_interval: None,
            extrapolation: Extrapolation::Constant,
            loop_solver: LoopSolver::default(),
            init_max_iterations: 100,
            record: RecordFilter::default(),
        })
    }

    /// A variable-step run from `start` to `stop` (seconds); rows every `vs.initial` unless
    /// `output_interval` is set.
    pub fn variable_step(start: f64, stop: f64, vs: VariableStep) -> Result<Self, TimeError> {
        let mut c = Self::fixed_step(start, stop, 1.0)?;
        c.stepping = Stepping::Variable(vs);
        Ok(c)
    }

    /// Uses the given scheme.
    pub fn with_scheme(mut self, scheme: Scheme) -> Self {
        self.scheme = scheme;
        self
    }

    /// Uses the given extrapolation.
    pub fn with_extrapolation(mut self, e: Extrapolation) -> Self {
        self.extrapolation = e;
        self
    }

    /// Records the given variables.
    pub fn with_record(mut self, record: RecordFilter) -> Self {
        self.record = record;
        self
    }
}

/// Why a run could not be set up or did not complete.
#[derive(Debug, Error)]
pub enum RunError {
    /// The system structure is invalid.
    #[error("invalid system: {0}")]
    System(#[from] SystemError),
    /// A time could not be represented.
    #[error("invalid time: {0}")]
    Time(#[from] TimeError),
    /// The configuration is inconsistent.
    #[error("invalid configuration: {0}")]
    Config(String),
    /// Variable step needs rollback, and this component cannot save its state.
    #[error(
        "variable step needs rollback, but component '{component}' cannot save and restore its \
         state (canGetAndSetFMUstate is false); use a fixed step"
    )]
    CannotSaveState {
        /// The component.
        component: String,
    },
    /// A slave call failed.
    #[error("{0}")]
    Slave(Box<SlaveError>),
    /// An algebraic loop did not converge.
    #[error(
        "algebraic loop {description} did not converge at t = {} s after {iterations} \
         iterations: {variable} still changed by {change:e} (tolerance {abs_tol:e} + \
         {rel_tol:e} * |value|)", time.as_secs_f64()
    )]
    LoopNotConverged {
        /// The loop, `a.y -> b.u -> b.y -> a.u -> a.y`.
        description: String,
        /// Communication point.
        time: Ticks,
        /// Iterations done.
        iterations: u32,
        /// The loop output with the largest scaled change.
        variable: String,
        /// Its change in the last iteration (the residual).
        change: f64,
        /// Absolute tolerance.
        abs_tol: f64,
        /// Relative tolerance.
        rel_tol: f64,
    },
    /// The initialization fixed point was not reached.
    #[error(
        "initialization did not reach a fixed point after {iterations} passes: {variable} still \
         changed by {change:e}"
    )]
    InitializationNotConverged {
        /// Passes done.
        iterations: u32,
        /// The connected output that changed most in the last pass.
        variable: String,
        /// Its change.
        change: f64,
    },
    /// The variable-step error could not be met.
    #[error(
        "variable step: the error estimate is {error:.3} times the tolerance at t = {} s even \
         with the minimum step {} s (largest error on {variable})",
        time.as_secs_f64(), min_step.as_secs_f64()
    )]
    StepTooSmall {
        /// Where.
        time: Ticks,
        /// The minimum step.
        min_step: Ticks,
        /// Scaled error estimate (> 1).
        error: f64,
        /// Connected output with the largest scaled error.
        variable: String,
    },
    /// An observer failed.
    #[error("{0}")]
    Observer(#[from] ObserverError),
    /// The interrupt flag ([`Simulation::with_interrupt`]) was set, e.g. by Ctrl-C; every row
    /// up to `time` was recorded (at the output interval).
    #[error("interrupted at t = {} s", time.as_secs_f64())]
    Interrupted {
        /// The last communication point reached.
        time: Ticks,
    },
    /// The master itself panicked (a bug of ours, or in an observer); the observers were
    /// finished with this message, so the rows before it are on disk.
    #[error("internal error (panic in the master): {0}")]
    Panicked(String),
}

/// Per-component statistics of a run.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ComponentSummary {
    /// Component name.
    pub name: String,
    /// `do_step` calls that succeeded (including rejected variable steps).
    pub steps: u64,
    /// Steps that returned Warning.
    pub warnings: u64,
}

/// What a completed run did.
#[derive(Debug, Clone, PartialEq)]
pub struct RunSummary {
    /// The time reached (the stop time).
    pub end: Ticks,
    /// Accepted communication steps (base steps for a fixed step).
    pub steps: u64,
    /// Rejected variable steps.
    pub rejected_steps: u64,
    /// Smallest and largest accepted variable step (the base step for a fixed step).
    pub step_range: (Ticks, Ticks),
    /// Rows written.
    pub rows: u64,
    /// Per component, in declaration order.
    pub components: Vec<ComponentSummary>,
    /// The algebraic loops that were solved, as in [`AlgebraicLoop::description`].
    pub loops: Vec<String>,
    /// The most iterations any loop solve needed.
    pub max_loop_iterations: u64,
}

/// A validated, planned simulation, ready to run (any number of times).
#[derive(Debug)]
pub struct Simulation {
    system: ResolvedSystem,
    graph: DependencyGraph,
    order: Vec<usize>,
    plan: Plan,
    config: SimulationConfig,
    grid: TimeGrid,
    output_every: u64,
    threads: usize,
    interrupt: Option<Arc<AtomicBool>>,
}

fn check_tolerance(what: &str, v: f64) -> Result<(), RunError> {
    if v.is_finite() && v >= 0.0 {
        Ok(())
    } else {
        Err(RunError::Config(format!(
            "{what} = {v} must be finite and not negative"
        )))
    }
}

impl Simulation {
    /// Validates the system and the configuration and builds the execution plan.
    pub fn new(system: &System, config: SimulationConfig) -> Result<Simulation, RunError> {
        let resolved = system.resolve()?;
        let graph = DependencyGraph::new(&resolved);
        let order = graph.component_order(&resolved);
        let mut plan = Plan::new(&resolved, &graph, &config.record);

        let ls = config.loop_solver;
        if ls.max_iterations == 0 {
            return Err(RunError::Config(
                "loop solver: max_iterations must be at least 1".into(),
            ));
        }
        check_tolerance("loop solver abs_tol", ls.abs_tol)?;
        check_tolerance("loop solver rel_tol", ls.rel_tol)?;
        if ls.abs_tol == 0.0 && ls.rel_tol == 0.0 {
            return Err(RunError::Config(
                "loop solver: abs_tol and rel_tol cannot both be zero".into(),
            ));
        }
        if !(ls.relaxation > 0.0 && ls.relaxation < 2.0) {
            return Err(RunError::Config(format!(
                "loop solver: relaxation {} must be in (0, 2)",
                ls.relaxation
            )));
        }
        if config.init_max_iterations < 2 {
            return Err(RunError::Config(
                "init_max_iterations must be at least 2 (one pass, one check)".into(),
            ));
        }

        let n = resolved.components.len();
        let threads = match config.scheme {
            Scheme::GaussSeidel => 1,
            Scheme::Jacobi { threads: 0 } => {
                return Err(RunError::Config("Jacobi needs at least 1 thread".into()));
            }
            Scheme::Jacobi { threads } => threads.min(n),
        };

        let (grid, output_every) = match config.stepping {
            Stepping::Fixed(step) => {
                let grid = TimeGrid::new(config.start, config.stop, step)?;
                let interval = config.output_interval.unwrap_or(step);
                if interval.0 <= 0 || interval.0 % step.0 != 0 {
                    return Err(RunError::Config(format!(
                        "output interval {} s is not a positive multiple of the step {} s",
                        interval.as_secs_f64(),
                        step.as_secs_f64()
                    )));
                }
                plan.attach_links(&resolved, config.start, step)?;
                (grid, (interval.0 / step.0) as u64)
            }
            Stepping::Variable(vs) => {
                for (what, t) in [("initial", vs.initial), ("min", vs.min), ("max", vs.max)] {
                    if t.0 <= 0 {
                        return Err(RunError::Config(format!(
                            "variable step: the {what} step must be positive"
                        )));
                    }
                }
                if !(vs.min <= vs.initial && vs.initial <= vs.max) {
                    return Err(RunError::Config("variable step: need min <= initial <= max".into()));
                }
                check_tolerance("variable step abs_tol", vs.abs_tol)?;
                check_tolerance("variable step rel_tol", vs.rel_tol)?;
                if vs.abs_tol == 0.0 && vs.rel_tol == 0.0 {
                    return Err(RunError::Config(
                        "variable step: abs_tol and rel_tol cannot both be zero".into(),
                    ));
                }
                if threads > 1 {
                    return Err(RunError::Config(
                        "variable step runs on one thread: use Jacobi with threads = 1 or \
                         Gauss-Seidel"
                            .into(),
                    ));
                }
                if let Some(c) = resolved.components.iter().find(|c| c.step_multiple != 1) {
                    return Err(RunError::Config(format!(
                        "variable step: component '{}' has step multiple {}; multi-rate needs a \
                         fixed step",
                        c.name, c.step_multiple
                    )));
                }
                if let Some(l) = resolved.links.first() {
                    return Err(RunError::Config(format!(
                        "variable step: connection {} carries a communication link; links need a \
                         fixed step",
                        l.name
                    )));
                }
                if let Some(c) = plan.comps.iter().find(|c| !c.can_save_state) {
                    return Err(RunError::CannotSaveState {
                        component: c.name.clone(),
                    });
                }
                if let Some(i) = config.output_interval
                    && i.0 <= 0
                {
                    return Err(RunError::Config("output interval must be positive".into()));
                }
                (TimeGrid::new(config.start, config.stop, vs.initial)?, 1)
            }
        };

        Ok(Simulation {
            system: resolved,
            graph,
            order,
            plan,
            config,
            grid,
            output_every,
            threads,
            interrupt: None,
        })
    }

    /// Stops the run at the next communication point once `flag` is set (by a signal handler,
    /// a Python KeyboardInterrupt, another thread): [`run`](Self::run) then finishes every
    /// observer and returns [`RunError::Interrupted`]. One relaxed load per step.
    pub fn with_interrupt(mut self, flag: Arc<AtomicBool>) -> Self {
        self.interrupt = Some(flag);
        self
    }

    fn check_interrupt(&self, time: Ticks) -> Result<(), RunError> {
        match &self.interrupt {
            Some(f) if f.load(Ordering::Relaxed) => Err(RunError::Interrupted { time }),
            _ => Ok(()),
        }
    }

    /// The algebraic loops found in the system.
    pub fn algebraic_loops(&self) -> &[AlgebraicLoop] {
        &self.graph.loops
    }

    /// The dependency graph.
    pub fn graph(&self) -> &DependencyGraph {
        &self.graph
    }

    /// The Gauss-Seidel order, by component name.
    pub fn component_order(&self) -> Vec<&str> {
        self.order
            .iter()
            .map(|&c| self.system.components[c].name.as_str())
            .collect()
    }

    /// The recorded columns (without `time`).
    pub fn columns(&self) -> &[Column] {
        &self.plan.columns
    }

    /// The fixed-step grid (for a variable step: start and stop only are meaningful).
    pub fn grid(&self) -> TimeGrid {
        self.grid
    }

    /// The configuration.
    pub fn config(&self) -> &SimulationConfig {
        &self.config
    }

    /// The shared state of one run (plan, system, grid, loop solver) its drivers read.
    fn context(&self) -> Ctx<'_> {
        Ctx::new(
            &self.plan,
            &self.system,
            self.grid,
            self.config.extrapolation,
            self.config.loop_solver,
            self.config.init_max_iterations,
        )
    }

    /// Does everything [`Simulation::run`] does before the first step (instantiate every
    /// component, apply start values and bindings, enter and exit initialization, solve
    /// the initial exchange), then terminates and frees the instances: `tern validate`.
    pub fn check_initialization(&self) -> Result<(), RunError> {
        let ctx = self.context();
        let mut driver = Serial::new(&ctx, &self.order);
        let result = driver
            .exec(Command::Instantiate)
            .and_then(|()| driver.exec(Command::Initialize));
        let terminated = driver.exec(Command::Terminate);
        result?;
        terminated
    }

    /// Runs the simulation, sending rows to every observer. On failure every observer's
    /// `finish` is called with the error message before the error is returned.
    pub fn run(&self, observers: &mut [&mut dyn Observer]) -> Result<RunSummary, RunError> {
        let ctx = self.context();
        // A panic of the master (not of a slave: those are Fatal slave errors) still ends
        // the run through every observer's `finish`, so the rows before it are on disk.
        let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            if self.threads <= 1 {
                let mut driver = Serial::new(&ctx, &self.order);
                self.drive(&mut driver, observers)
            } else {
                self.run_threaded(&ctx, observers)
            }
        }))
        .unwrap_or_else(|p| Err(RunError::Panicked(exec::panic_message(&*p))));
        let message = result.as_ref().err().map(ToString::to_string);
        let mut finish_error = None;
        for o in observers.iter_mut() {
            if let Err(e) = o.finish(message.as_deref())
                && finish_error.is_none()
            {
                finish_error = Some(e);
            }
        }
        let mut summary = result?;
        if let Some(e) = finish_error {
            return Err(e.into());
        }
        summary.components = self
            .plan
            .comps
            .iter()
            .enumerate()
            .map(|(c, p)| ComponentSummary {
                name: p.name.clone(),
                steps: ctx.steps[c].load(std::sync::atomic::Ordering::Relaxed),
                warnings: ctx.warnings[c].load(std::sync::atomic::Ordering::Relaxed),
            })
            .collect();
        summary.max_loop_iterations = ctx.max_loop_iterations.load(std::sync::atomic::Ordering::Relaxed);
        Ok(summary)
    }

    fn run_threaded(&self, ctx: &Ctx<'_>, observers: &mut [&mut dyn Observer]) -> Result<RunSummary, RunError> {
        let threads = self.threads;
        // Contiguous blocks of the declaration order: a fleet declared vehicle by vehicle
        // (plant, controller, plant, ...) gives every thread the same mix of models, where
        // round-robin would give one thread all plants and the other all controllers.
        let n = self.plan.comps.len();
        let assignment: Vec<Vec<usize>> = (0..threads)
            .map(|t| (t * n / threads..(t + 1) * n / threads).collect())
            .collect();
        // The calling thread is one of the `threads` workers (it owns the first group) and also
        // the leader; `threads - 1` more are spawned.
        let barrier = SpinBarrier::new(threads);
        let command = Mutex::new(Command::Instantiate);
        let order = &self.order;
        std::thread::scope(|s| {
            for comps in &assignment[1..] {
                let (barrier, command) = (&barrier, &command);
                s.spawn(move || {
                    let mut member = Member::new(Some(barrier));
                    let mut locals: Vec<Local<'_>> = Vec::new();
                    loop {
                        member.sync();
                        let cmd = *command.lock().unwrap_or_else(|e| e.into_inner());
                        execute(ctx, cmd, comps, &mut locals, &mut member, None, order);
                        member.sync();
                        if cmd == Command::Terminate {
                            break;
                        }
                    }
                });
            }
            let mut driver = Threaded {
                ctx,
                comps: &assignment[0],
                locals: Vec::new(),
                command: &command,
                member: Member::new(Some(&barrier)),
                leader: Leader::default(),
                order,
                terminated: false,
            };
            let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| self.drive(&mut driver, observers)));
            // The workers must always be released, or the scope would never end.
            if !driver.terminated {
                let _ = driver.exec(Command::Terminate);
            }
            match result {
                Ok(r) => r,
                Err(p) => std::panic::resume_unwind(p),
            }
        })
    }

    /// The algorithm proper, written once for the serial and the threaded driver.
    fn drive(&self, driver: &mut dyn Driver, observers: &mut [&mut dyn Observer]) -> Result<RunSummary, RunError> {
        let mut summary = RunSummary {
            end: self.grid.start,
            steps: 0,
            rejected_steps: 0,
            step_range: (self.grid.step, self.grid.step),
            rows: 0,
            components: Vec::new(),
            loops: self.graph.loops.iter().map(|l| l.description.clone()).collect(),
            max_loop_iterations: 0,
        };
        for o in observers.iter_mut() {
            o.start(&self.plan.columns)?;
        }
        let mut values = vec![0.0; self.plan.columns.len()];
        let result = self.drive_inner(driver, observers, &mut values, &mut summary);
        let terminated = driver.exec(Command::Terminate);
        result?;
        terminated?;
        Ok(summary)
    }

    fn emit(
        &self,
        ctx: &Ctx<'_>,
        observers: &mut [&mut dyn Observer],
        values: &mut [f64],
        time: Ticks,
        summary: &mut RunSummary,
    ) -> Result<(), RunError> {
        for (v, cell) in values.iter_mut().zip(&ctx.bus.record) {
            *v = f64::from_bits(cell.load(std::sync::atomic::Ordering::Relaxed));
        }
        for o in observers.iter_mut() {
            o.row(time, values)?;
        }
        summary.rows += 1;
        Ok(())
    }

    fn drive_inner(
        &self,
        driver: &mut dyn Driver,
        observers: &mut [&mut dyn Observer],
        values: &mut [f64],
        summary: &mut RunSummary,
    ) -> Result<(), RunError> {
        let mode = match self.config.scheme {
            Scheme::GaussSeidel => Mode::GaussSeidel,
            Scheme::Jacobi { .. } => Mode::Jacobi,
        };
        driver.exec(Command::Instantiate)?;
        driver.exec(Command::Initialize)?;
        self.emit(driver.ctx(), observers, values, self.grid.start, summary)?;
        match self.config.stepping {
            Stepping::Fixed(_) => {
                let n = self.grid.steps;
                for k in 0..n {
                    self.check_interrupt(summary.end)?;
                    let record = (k + 1) % self.output_every == 0 || k + 1 == n;
                    driver.exec(Command::Step {
                        at: StepAt::Grid(k),
                        mode,
                        record,
                    })?;
                    summary.steps += 1;
                    summary.end = self.grid.time(k + 1);
                    if record {
                        self.emit(driver.ctx(), observers, values, summary.end, summary)?;
                    }
                }
                if self.grid.last_step_shortened() && n > 1 {
                    let last = self.grid.stop - self.grid.time(n - 1);
                    summary.step_range.0 = last;
                }
                Ok(())
            }
            Stepping::Variable(vs) => self.drive_variable(driver, observers, values, summary, mode, vs),
        }
    }

    fn drive_variable(
        &self,
        driver: &mut dyn Driver,
        observers: &mut [&mut dyn Observer],
        values: &mut [f64],
        summary: &mut RunSummary,
        mode: Mode,
        vs: VariableStep,
    ) -> Result<(), RunError> {
        let start = self.grid.start;
        let stop = self.grid.stop;
        let interval = self.config.output_interval.unwrap_or(vs.initial);
        let mut next_output_index: i64 = 1;
        let output_point = |j: i64| -> Ticks {
            let t = start.0.saturating_add(interval.0.saturating_mul(j));
            Ticks(t.min(stop.0))
        };
        let real_slots: Vec<usize> = (0..self.plan.slot_type.len())
            .filter(|&s| self.plan.slot_type[s] == crate::slave::VariableType::Real)
            .collect();
        let mut big = vec![0.0; real_slots.len()];
        let mut t = start;
        let mut h = vs.initial;
        let mut range = (Ticks(i64::MAX), Ticks(0));
        while t < stop {
            self.check_interrupt(t)?;
            let target = output_point(next_output_index);
            let proposed = h.max(vs.min).min(vs.max);
            let remaining = target.0 - t.0;
            // Land on the target; split the approach in two equal steps rather than leave a
            // sliver of a step before it.
            let end = if remaining <= proposed.0 {
                target
            } else if remaining < 2 * proposed.0 {
                Ticks(t.0 + remaining / 2)
            } else {
                Ticks(t.0 + proposed.0)
            };
            let used = end - t;
            let record = end == target;
            let (error, worst) = if used.0 < 2 {
                // One tick cannot be halved: take it as it is.
                driver.exec(Command::Step {
                    at: StepAt::Free(end),
                    mode,
                    record,
                })?;
                (0.0, None)
            } else {
                // One step of `used`, then back, then two half steps.
                driver.exec(Command::Save)?;
                driver.exec(Command::Step {
                    at: StepAt::Free(end),
                    mode,
                    record: false,
                })?;
                let bus = &driver.ctx().bus;
                for (b, &s) in big.iter_mut().zip(&real_slots) {
                    *b = f64::from_bits(bus.cur[s].load(std::sync::atomic::Ordering::Relaxed));
                }
                driver.exec(Command::Restore)?;
                driver.exec(Command::Step {
                    at: StepAt::Free(Ticks(t.0 + used.0 / 2)),
                    mode,
                    record: false,
                })?;
                driver.exec(Command::Step {
                    at: StepAt::Free(end),
                    mode,
                    record,
                })?;
                let bus = &driver.ctx().bus;
                let mut worst = (0.0_f64, None);
                for (b, &s) in big.iter().zip(&real_slots) {
                    let small = f64::from_bits(bus.cur[s].load(std::sync::atomic::Ordering::Relaxed));
                    let scale = vs.abs_tol + vs.rel_tol * b.abs().max(small.abs());
                    let e = (b - small).abs() / scale;
                    if exec::exceeds(e, worst.0) {
                        worst = (e, Some(s));
                    }
                }
                worst
            };
            if error <= 1.0 {
                summary.steps += 1;
                range = (range.0.min(used), range.1.max(used));
                t = end;
                summary.end = t;
                if record {
                    self.emit(driver.ctx(), observers, values, t, summary)?;
                    next_output_index += 1;
                }
                // Growth assumes the error may scale like h^3 (a connected output two
                // integrations away from the coupling error), shrinking like h^2: both err on
                // the safe side for the other case.
                let factor = if error == 0.0 {
                    2.0
                } else {
                    (0.9 * error.powf(-1.0 / 3.0)).clamp(0.5, 2.0)
                };
                let grown = Ticks((used.0 as f64 * factor) as i64);
                h = if used < proposed { grown.max(proposed) } else { grown };
                h = h.max(vs.min).min(vs.max);
            } else {
                if used <= vs.min {
                    return Err(RunError::StepTooSmall {
                        time: t,
                        min_step: vs.min,
                        error,
                        variable: worst.map(|s| self.plan.slot_name[s].clone()).unwrap_or_default(),
                    });
                }
                driver.exec(Command::Restore)?;
                summary.rejected_steps += 1;
                let factor = (0.9 / error.sqrt()).clamp(0.2, 0.5);
                h = Ticks(((used.0 as f64 * factor) as i64).max(1)).max(vs.min);
            }
        }
        if range.1.0 > 0 {
            summary.step_range = range;
        }
        Ok(())
    }
}

/// Executes commands for the algorithm: on the calling thread, or through the workers.
trait Driver {
    fn exec(&mut self, command: Command) -> Result<(), RunError>;
    fn ctx(&self) -> &Ctx<'_>;
}

struct Serial<'p, 'c> {
    ctx: &'c Ctx<'p>,
    comps: Vec<usize>,
    locals: Vec<Local<'p>>,
    member: Member<'static>,
    leader: Leader,
    order: &'c [usize],
}

impl<'p, 'c> Serial<'p, 'c> {
    /// One participant owning every component, in Gauss-Seidel `order`.
    fn new(ctx: &'c Ctx<'p>, order: &'c [usize]) -> Self {
        Serial {
            ctx,
            comps: (0..ctx.plan.comps.len()).collect(),
            locals: Vec::new(),
            member: Member::new(None),
            leader: Leader::default(),
            order,
        }
    }
}

impl Driver for Serial<'_, '_> {
    fn exec(&mut self, command: Command) -> Result<(), RunError> {
        execute(
            self.ctx,
            command,
            &self.comps,
            &mut self.locals,
            &mut self.member,
            Some(&mut self.leader),
            self.order,
        );
        self.member.sync();
        match self.ctx.take_error() {
            Some(e) => Err(e),
            None => Ok(()),
        }
    }

    fn ctx(&self) -> &Ctx<'_> {
        self.ctx
    }
}

struct Threaded<'p, 'c> {
    ctx: &'c Ctx<'p>,
    comps: &'c [usize],
    locals: Vec<Local<'p>>,
    command: &'c Mutex<Command>,
    member: Member<'c>,
    leader: Leader,
    order: &'c [usize],
    terminated: bool,
}

impl Driver for Threaded<'_, '_> {
    fn exec(&mut self, command: Command) -> Result<(), RunError> {
        *self.command.lock().unwrap_or_else(|e| e.into_inner()) = command;
        self.member.sync();
        execute(
            self.ctx,
            command,
            self.comps,
            &mut self.locals,
            &mut self.member,
            Some(&mut self.leader),
            self.order,
        );
        self.member.sync();
        if command == Command::Terminate {
            self.terminated = true;
        }
        match self.ctx.take_error() {
            Some(e) => Err(e),
            None => Ok(()),
        }
    }

    fn ctx(&self) -> &Ctx<'_> {
        self.ctx
    }
}
