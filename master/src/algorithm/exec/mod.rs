//! Execution of commands by the participants of a run.
//!
//! A run has one or more participants: the serial runner (one participant owning every slave),
//! or, for threaded Jacobi with N threads, the calling thread plus N - 1 spawned workers, each
//! owning a group of components. The calling thread is also the *leader*: it takes the
//! decisions that need all values (loop convergence, the initialization fixed point). Every
//! participant executes the same command with the same sequence of synchronisations, so the
//! control flow never depends on which thread owns which component, and the results are
//! bit-identical for any thread count.
//!
//! Values travel through the bus: one atomic 64-bit slot per connection source (Real: the f64
//! bits; Integer: the i32 widened; Boolean: 0/1), with the previous communication-point value
//! for extrapolation and a candidate value for loop iterations. Atomics with the barrier's
//! ordering keep this free of `unsafe` and of locks on the hot path.

mod bus;
mod exchange;
mod local;

use std::sync::Mutex;
use std::sync::atomic::{AtomicU8, AtomicU64, Ordering};

pub(crate) use bus::exceeds;
use bus::{Bus, BusSnapshot, atomics, decode_f64};
use exchange::{exchange, leader_check_init, record_all};
pub(crate) use local::{Local, panic_message};
use local::{Target, guarded, instantiate};

use super::barrier::SpinBarrier;
use super::plan::Plan;
use super::{Extrapolation, LoopSolver, RunError};
use crate::slave::Call;
use crate::system::ResolvedSystem;
use crate::time::{Ticks, TimeGrid};

const NO_TIME: i64 = i64::MIN;
const RELAXED: Ordering = Ordering::Relaxed;

/// Which components take part in an exchange.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Activity {
    /// Every component (initialization, variable step).
    All,
    /// The components at a communication point at base tick `k`.
    Tick(u64),
}

/// When the components step in a step command.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum StepAt {
    /// Fixed grid: the components due at base tick `k` step to their next point.
    Grid(u64),
    /// Every component steps from its current time to `end`.
    Free(Ticks),
}

/// The scheme of a step command.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Mode {
    GaussSeidel,
    Jacobi,
}

/// A command executed by every participant.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Command {
    /// Create the slaves, set up the experiment, apply start values.
    Instantiate,
    /// Initialization mode, fixed point of the exchange, exit, exchange, record.
    Initialize,
    /// One communication step, its exchange, and a record when `record`.
    Step { at: StepAt, mode: Mode, record: bool },
    /// Save every slave's state (and the bus).
    Save,
    /// Restore the saved states (and the bus).
    Restore,
    /// Terminate and drop the slaves; the participants stop.
    Terminate,
}

/// Decisions the leader broadcasts.
const CONTINUE: u8 = 0;
const DONE: u8 = 1;
const ABORT: u8 = 2;

/// State shared by all participants.
#[derive(Debug)]
pub(crate) struct Ctx<'a> {
    pub plan: &'a Plan,
    pub system: &'a ResolvedSystem,
    pub grid: TimeGrid,
    pub bus: Bus,
    pub extrapolation: Extrapolation,
    pub loop_solver: LoopSolver,
    pub init_max_iterations: u32,
    /// Earliest phase in which an error was reported (`u64::MAX`: none).
    failed_phase: AtomicU64,
    error: Mutex<Option<(u64, usize, RunError)>>,
    decision: AtomicU8,
    /// Per component: steps taken, warnings received (published at Terminate / on demand).
    pub steps: Vec<AtomicU64>,
    pub warnings: Vec<AtomicU64>,
    /// Maximum number of iterations any loop solve took.
    pub max_loop_iterations: AtomicU64,
}

impl<'a> Ctx<'a> {
    pub fn new(
        plan: &'a Plan,
        system: &'a ResolvedSystem,
        grid: TimeGrid,
        extrapolation: Extrapolation,
        loop_solver: LoopSolver,
        init_max_iterations: u32,
    ) -> Self {
        let n = plan.comps.len();
        Ctx {
            plan,
            system,
            grid,
            bus: Bus::new(plan.slot_type.len(), n, plan.columns.len()),
            extrapolation,
            loop_solver,
            init_max_iterations,
            failed_phase: AtomicU64::new(u64::MAX),
            error: Mutex::new(None),
            decision: AtomicU8::new(CONTINUE),
            steps: atomics(n),
            warnings: atomics(n),
            max_loop_iterations: AtomicU64::new(0),
        }
    }

    /// Records an error. The one kept is the earliest phase, then the lowest component index,
    /// which does not depend on thread timing.
    pub fn report(&self, phase: u64, component: usize, error: RunError) {
        let mut slot = self.error.lock().unwrap_or_else(|e| e.into_inner());
        let replace = match &*slot {
            None => true,
            Some((p, c, _)) => (phase, component) < (*p, *c),
        };
        if replace {
            *slot = Some((phase, component, error));
        }
        self.failed_phase.fetch_min(phase, Ordering::AcqRel);
    }

    /// Takes the reported error, if any.
    pub fn take_error(&self) -> Option<RunError> {
        self.error
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .take()
            .map(|(_, _, e)| e)
    }

    fn active(&self, c: usize, activity: Activity) -> bool {
        match activity {
            Activity::All => true,
            Activity::Tick(k) => k % self.plan.comps[c].step_multiple == 0 || k >= self.grid.steps,
        }
    }

    /// Value to set on an input fed by `slot` (owned by `src`) for a receiver at time `tau`.
    ///
    /// Order 0: the latest value. Order 1: when the latest value is older than `tau` (a slower
    /// source in the middle of its step), linear extrapolation from the source's last two
    /// communication points to `tau`; otherwise the latest value.
    #[inline]
    fn input_value(&self, slot: usize, src: usize, tau: i64) -> f64 {
        let cur = decode_f64(self.bus.cur[slot].load(RELAXED));
        if self.extrapolation == Extrapolation::Constant {
            return cur;
        }
        let ct = self.bus.cur_t[src].load(RELAXED);
        let pt = self.bus.prev_t[src].load(RELAXED);
        if ct >= tau || pt == NO_TIME || pt >= ct {
            return cur;
        }
        let prev = decode_f64(self.bus.prev[slot].load(RELAXED));
        cur + (cur - prev) * ((tau - ct) as f64 / (ct - pt) as f64)
    }

    /// Input derivative (per second) for order 1: the slope of the source's last two points,
    /// when the latest one is not newer than `tau`; else 0.
    #[inline]
    fn input_derivative(&self, slot: usize, src: usize, tau: i64) -> f64 {
        let ct = self.bus.cur_t[src].load(RELAXED);
        let pt = self.bus.prev_t[src].load(RELAXED);
        if ct > tau || pt == NO_TIME || pt >= ct {
            return 0.0;
        }
        let cur = decode_f64(self.bus.cur[slot].load(RELAXED));
        let prev = decode_f64(self.bus.prev[slot].load(RELAXED));
        (cur - prev) / Ticks(ct - pt).as_secs_f64()
    }
}

/// A participant's view of the synchronisation: a barrier (threaded) or nothing (serial), and
/// the count of phases passed, identical in every participant.
#[derive(Debug)]
pub(crate) struct Member<'b> {
    barrier: Option<&'b SpinBarrier>,
    pub phase: u64,
}

impl<'b> Member<'b> {
    pub fn new(barrier: Option<&'b SpinBarrier>) -> Self {
        Member { barrier, phase: 0 }
    }

    /// Ends the current phase.
    #[inline]
    pub fn sync(&mut self) {
        if let Some(b) = self.barrier {
            b.wait();
        }
        self.phase += 1;
    }

    /// Whether an error was reported in an earlier phase (then slave calls are skipped).
    #[inline]
    fn skip(&self, ctx: &Ctx<'_>) -> bool {
        ctx.failed_phase.load(Ordering::Acquire) < self.phase
    }
}

/// What only the leader keeps.
#[derive(Debug, Default)]
pub(crate) struct Leader {
    init_snapshot: Vec<u64>,
    pub bus_snapshot: BusSnapshot,
}

/// Executes one command as one participant. `comps` are the components this participant owns
/// (used by `Instantiate`); `locals` its slaves. Returns whether the participant should stop.
pub(crate) fn execute<'p>(
    ctx: &Ctx<'p>,
    command: Command,
    comps: &[usize],
    locals: &mut Vec<Local<'p>>,
    member: &mut Member<'_>,
    mut leader: Option<&mut Leader>,
    order: &[usize],
) {
    match command {
        Command::Instantiate => instantiate(ctx, member, comps, locals),
        Command::Initialize => {
            if !member.skip(ctx) {
                for local in locals.iter_mut() {
                    let slave = &mut local.slave;
                    if let Err(e) = guarded(|| slave.enter_initialization()) {
                        local.fail(ctx, member, Call::EnterInitializationMode, local.time, e);
                    }
                }
            }
            member.sync();
            let mut pass = 0;
            loop {
                exchange(ctx, locals, member, leader.as_deref_mut(), Activity::All);
                member.sync();
                if let Some(l) = leader.as_deref_mut() {
                    let d = if member.skip(ctx) {
                        ABORT
                    } else {
                        leader_check_init(ctx, member, l, pass)
                    };
                    ctx.decision.store(d, Ordering::Release);
                }
                member.sync();
                if ctx.decision.load(Ordering::Acquire) != CONTINUE {
                    break;
                }
                pass += 1;
            }
            if !member.skip(ctx) {
                for local in locals.iter_mut() {
                    let slave = &mut local.slave;
                    if let Err(e) = guarded(|| slave.exit_initialization()) {
                        local.fail(ctx, member, Call::ExitInitializationMode, local.time, e);
                    }
                }
            }
            member.sync();
            exchange(ctx, locals, member, leader, Activity::All);
            record_all(ctx, locals, member, Activity::All);
        }
        Command::Step { at, mode, record } => {
            let after = match at {
                StepAt::Grid(k) => Activity::Tick(k + 1),
                StepAt::Free(_) => Activity::All,
            };
            let no_set_prior = matches!(at, StepAt::Grid(_));
            match mode {
                Mode::Jacobi => {
                    if !member.skip(ctx) {
                        for local in locals.iter_mut() {
                            if let Some(end) = ctx.step_end(at, local.c) {
                                local.do_step(ctx, member, end, no_set_prior);
                            }
                        }
                    }
                    member.sync();
                }
                Mode::GaussSeidel => {
                    // Serial only: `locals` holds every component, `order` is the GS order.
                    for &c in order {
                        if member.skip(ctx) {
                            break;
                        }
                        let pos = match locals.get(c) {
                            Some(l) if l.c == c => c,
                            _ => match locals.iter().position(|l| l.c == c) {
                                Some(p) => p,
                                None => continue,
                            },
                        };
                        let local = &mut locals[pos];
                        if let Some(end) = ctx.step_end(at, c) {
                            let plan = local.plan;
                            for b in &plan.all_sets {
                                local.set_batch(ctx, member, b, false);
                            }
                            local.do_step(ctx, member, end, no_set_prior);
                            local.advance_history(ctx);
                            for b in &plan.all_gets {
                                local.get_batch(ctx, member, b, Target::Cur);
                            }
                        }
                        member.sync();
                    }
                }
            }
            exchange(ctx, locals, member, leader, after);
            if record {
                record_all(ctx, locals, member, after);
            }
        }
        Command::Save => {
            if !member.skip(ctx) {
                for local in locals.iter_mut() {
                    let slave = &mut local.slave;
                    if let Err(e) = guarded(|| slave.save_state()) {
                        local.fail(ctx, member, Call::GetFmuState, local.time, e);
                    }
                    local.saved_time = local.time;
                    local.saved_history_time = local.history_time;
                }
            }
            if let Some(l) = leader {
                ctx.bus.save(&mut l.bus_snapshot);
            }
        }
        Command::Restore => {
            if !member.skip(ctx) {
                for local in locals.iter_mut() {
                    let slave = &mut local.slave;
                    if let Err(e) = guarded(|| slave.restore_state()) {
                        local.fail(ctx, member, Call::SetFmuState, local.time, e);
                    }
                    local.time = local.saved_time;
                    local.history_time = local.saved_history_time;
                }
            }
            if let Some(l) = leader {
                ctx.bus.restore(&l.bus_snapshot);
            }
        }
        Command::Terminate => {
            for local in locals.iter_mut() {
                local.publish_counters(ctx);
                if local.failed || member.skip(ctx) {
                    continue;
                }
                let slave = &mut local.slave;
                if let Err(e) = guarded(|| slave.terminate()) {
                    local.fail(ctx, member, Call::Terminate, local.time, e);
                }
            }
            locals.clear();
        }
    }
}
