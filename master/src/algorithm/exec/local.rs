//! A participant's slaves: each [`Local`] owns one slave with its plan and scratch buffers, and
//! makes its calls (sets and gets in batches, steps, records, link sampling), turning a failure
//! into the run's error and a panic into a Fatal failure.

use std::panic::{AssertUnwindSafe, catch_unwind};

use super::bus::{decode_f64, encode_f64};
use super::{Ctx, Member, NO_TIME, RELAXED};
use crate::algorithm::plan::{Batch, CompPlan, LinkUse};
use crate::algorithm::{Extrapolation, RunError};
use crate::link::Link;
use crate::slave::{Call, FailureStatus, Slave, SlaveError, SlaveFailure, SlaveResult, StepOutcome, VariableType};
use crate::time::Ticks;

/// A slave with its plan, scratch buffers and counters, on its owning thread.
pub(crate) struct Local<'p> {
    pub(super) c: usize,
    pub(super) plan: &'p CompPlan,
    pub(super) slave: Box<dyn Slave>,
    pub(super) time: Ticks,
    pub(super) saved_time: Ticks,
    /// Time of this component's values on the bus.
    pub(super) history_time: Ticks,
    pub(super) saved_history_time: Ticks,
    pub(super) failed: bool,
    pub(super) steps: u64,
    pub(super) warnings: u64,
    pub(super) reals: Vec<f64>,
    pub(super) derivatives: Vec<f64>,
    pub(super) ints: Vec<i32>,
    pub(super) bools: Vec<bool>,
    /// The links this component receives through (state on the receiver's thread).
    pub(super) links: Vec<Link>,
}

impl std::fmt::Debug for Local<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Local")
            .field("component", &self.plan.name)
            .field("time", &self.time)
            .finish_non_exhaustive()
    }
}

pub(crate) fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic payload".to_string()
    }
}

/// Runs one slave call, turning a panic into a Fatal failure.
#[inline]
pub(super) fn guarded<T>(f: impl FnOnce() -> SlaveResult<T>) -> SlaveResult<T> {
    match catch_unwind(AssertUnwindSafe(f)) {
        Ok(r) => r,
        Err(p) => Err(SlaveFailure::new(
            FailureStatus::Fatal,
            format!("panicked: {}", panic_message(&*p)),
        )),
    }
}

pub(super) enum Target {
    Cur,
    Cand,
}

impl<'p> Local<'p> {
    pub(super) fn fail(&mut self, ctx: &Ctx<'_>, member: &Member<'_>, call: Call, time: Ticks, e: SlaveFailure) {
        self.failed = true;
        let log = self.slave.last_log_lines();
        ctx.report(
            member.phase,
            self.c,
            RunError::Slave(Box::new(SlaveError {
                component: self.plan.name.clone(),
                call,
                time,
                status: e.status,
                message: e.message,
                log,
            })),
        );
    }

    /// Sets the inputs of `b` from the bus, for this component's current time. In the exchange
    /// (`exchange`), links deliver the value for this instant; outside it (Gauss-Seidel's set
    /// before a step) they give the value they hold.
    pub(super) fn set_batch(&mut self, ctx: &Ctx<'_>, member: &Member<'_>, b: &Batch, exchange: bool) {
        if self.failed {
            return;
        }
        let n = b.len();
        let tau = self.time.0;
        let time = self.time;
        let result = match b.vtype {
            VariableType::Real => {
                for i in 0..n {
                    self.reals[i] = match b.links[i] {
                        LinkUse::None => b.transforms[i].apply(ctx.input_value(b.slots[i], b.src_comp[i], tau)),
                        LinkUse::Data(l) => {
                            let link = &mut self.links[l as usize];
                            if exchange {
                                let v = b.transforms[i].apply(ctx.input_value(b.slots[i], b.src_comp[i], tau));
                                link.deliver(tau, v)
                            } else {
                                link.output()
                            }
                        }
                        LinkUse::Status(l) => self.links[l as usize].status(tau),
                    };
                }
                let slave = &mut self.slave;
                let values = &self.reals[..n];
                match guarded(|| slave.set_real(&b.vrs, values)) {
                    Err(e) => Err((Call::SetReal, e)),
                    Ok(()) if self.plan.can_interpolate_inputs && ctx.extrapolation == Extrapolation::Linear => {
                        for i in 0..n {
                            self.derivatives[i] = if b.links[i] == LinkUse::None {
                                b.transforms[i].factor * ctx.input_derivative(b.slots[i], b.src_comp[i], tau)
                            } else {
                                0.0 // a link holds its value between deliveries
                            };
                        }
                        let slave = &mut self.slave;
                        let ders = &self.derivatives[..n];
                        guarded(|| slave.set_real_input_derivatives(&b.vrs, ders))
                            .map_err(|e| (Call::SetRealInputDerivatives, e))
                    }
                    Ok(()) => Ok(()),
                }
            }
            VariableType::Integer => {
                for i in 0..n {
                    self.ints[i] = ctx.bus.cur[b.slots[i]].load(RELAXED) as i64 as i32;
                }
                let slave = &mut self.slave;
                let values = &self.ints[..n];
                guarded(|| slave.set_integer(&b.vrs, values)).map_err(|e| (Call::SetInteger, e))
            }
            VariableType::Boolean => {
                for i in 0..n {
                    self.bools[i] = ctx.bus.cur[b.slots[i]].load(RELAXED) != 0;
                }
                let slave = &mut self.slave;
                let values = &self.bools[..n];
                guarded(|| slave.set_boolean(&b.vrs, values)).map_err(|e| (Call::SetBoolean, e))
            }
        };
        if let Err((call, e)) = result {
            self.fail(ctx, member, call, time, e);
        }
    }

    /// Reads the outputs of `b` into the bus (`cur` or the loop candidates).
    pub(super) fn get_batch(&mut self, ctx: &Ctx<'_>, member: &Member<'_>, b: &Batch, target: Target) {
        if self.failed {
            return;
        }
        let n = b.len();
        let dest = match target {
            Target::Cur => &ctx.bus.cur,
            Target::Cand => &ctx.bus.cand,
        };
        let slave = &mut self.slave;
        let result = match b.vtype {
            VariableType::Real => {
                let values = &mut self.reals[..n];
                guarded(|| slave.get_real(&b.vrs, values))
                    .map(|()| {
                        for (i, v) in values.iter().enumerate() {
                            dest[b.slots[i]].store(encode_f64(*v), RELAXED);
                        }
                    })
                    .map_err(|e| (Call::GetReal, e))
            }
            VariableType::Integer => {
                let values = &mut self.ints[..n];
                guarded(|| slave.get_integer(&b.vrs, values))
                    .map(|()| {
                        for (i, v) in values.iter().enumerate() {
                            dest[b.slots[i]].store(i64::from(*v) as u64, RELAXED);
                        }
                    })
                    .map_err(|e| (Call::GetInteger, e))
            }
            VariableType::Boolean => {
                let values = &mut self.bools[..n];
                guarded(|| slave.get_boolean(&b.vrs, values))
                    .map(|()| {
                        for (i, v) in values.iter().enumerate() {
                            dest[b.slots[i]].store(u64::from(*v), RELAXED);
                        }
                    })
                    .map_err(|e| (Call::GetBoolean, e))
            }
        };
        if let Err((call, e)) = result {
            self.fail(ctx, member, call, self.time, e);
        }
    }

    /// Reads the recorded variables into the record cells.
    pub(super) fn record(&mut self, ctx: &Ctx<'_>, member: &Member<'_>) {
        let plan = self.plan;
        for b in &plan.record {
            if self.failed {
                return;
            }
            let n = b.len();
            let slave = &mut self.slave;
            let cells = &ctx.bus.record;
            let result = match b.vtype {
                VariableType::Real => {
                    let values = &mut self.reals[..n];
                    guarded(|| slave.get_real(&b.vrs, values))
                        .map(|()| {
                            for (i, v) in values.iter().enumerate() {
                                cells[b.slots[i]].store(encode_f64(*v), RELAXED);
                            }
                        })
                        .map_err(|e| (Call::GetReal, e))
                }
                VariableType::Integer => {
                    let values = &mut self.ints[..n];
                    guarded(|| slave.get_integer(&b.vrs, values))
                        .map(|()| {
                            for (i, v) in values.iter().enumerate() {
                                cells[b.slots[i]].store(encode_f64(f64::from(*v)), RELAXED);
                            }
                        })
                        .map_err(|e| (Call::GetInteger, e))
                }
                VariableType::Boolean => {
                    let values = &mut self.bools[..n];
                    guarded(|| slave.get_boolean(&b.vrs, values))
                        .map(|()| {
                            for (i, v) in values.iter().enumerate() {
                                let x = if *v { 1.0 } else { 0.0 };
                                cells[b.slots[i]].store(encode_f64(x), RELAXED);
                            }
                        })
                        .map_err(|e| (Call::GetBoolean, e))
                }
            };
            if let Err((call, e)) = result {
                self.fail(ctx, member, call, self.time, e);
            }
        }
    }

    /// Steps from the current time to `end`.
    pub(super) fn do_step(&mut self, ctx: &Ctx<'_>, member: &Member<'_>, end: Ticks, no_set_prior: bool) {
        if self.failed {
            return;
        }
        let t = self.time;
        let h = end - t;
        let slave = &mut self.slave;
        match guarded(|| slave.do_step(t.as_secs_f64(), h.as_secs_f64(), no_set_prior)) {
            Ok(outcome) => {
                self.steps += 1;
                if outcome == StepOutcome::Warning {
                    self.warnings += 1;
                }
            }
            Err(e) => {
                self.fail(ctx, member, Call::DoStep, t, e);
                return;
            }
        }
        self.time = end;
    }

    /// Before the first read at a new communication point: the values on the bus become the
    /// previous ones (for extrapolation) and are stamped with the new time.
    pub(super) fn advance_history(&mut self, ctx: &Ctx<'_>) {
        if self.history_time == self.time {
            return;
        }
        let bus = &ctx.bus;
        for &s in &self.plan.own_slots {
            bus.prev[s].store(bus.cur[s].load(RELAXED), RELAXED);
        }
        bus.prev_t[self.c].store(bus.cur_t[self.c].load(RELAXED), RELAXED);
        bus.cur_t[self.c].store(self.time.0, RELAXED);
        self.history_time = self.time;
    }

    /// Delayed links: record the sources' values at this communication point; at the start
    /// time the input gets the source's initial value, now known.
    pub(super) fn sample_links(&mut self, ctx: &Ctx<'_>, member: &Member<'_>) {
        let t = self.time.0;
        let at_start = self.time <= ctx.grid.start;
        for (i, &(_, slot, tr, vr)) in self.plan.links.iter().enumerate() {
            let link = &mut self.links[i];
            if link.delay_ticks() == 0 {
                continue;
            }
            link.sample(t, tr.apply(decode_f64(ctx.bus.cur[slot].load(RELAXED))));
            if at_start && !self.failed {
                let v = [link.output()];
                let slave = &mut self.slave;
                if let Err(e) = guarded(|| slave.set_real(&[vr], &v)) {
                    self.fail(ctx, member, Call::SetReal, self.time, e);
                }
            }
        }
    }

    pub(super) fn publish_counters(&self, ctx: &Ctx<'_>) {
        ctx.steps[self.c].store(self.steps, RELAXED);
        ctx.warnings[self.c].store(self.warnings, RELAXED);
    }
}

/// Creates and sets up the slaves of components `comps`, on the calling thread.
pub(super) fn instantiate<'p>(ctx: &Ctx<'p>, member: &Member<'_>, comps: &[usize], locals: &mut Vec<Local<'p>>) {
    let start = ctx.grid.start;
    for &c in comps {
        let plan = &ctx.plan.comps[c];
        let factory = &ctx.system.components[c].factory;
        let slave = match guarded(|| factory.instantiate(&plan.name)) {
            Ok(s) => s,
            Err(e) => {
                ctx.report(
                    member.phase,
                    c,
                    RunError::Slave(Box::new(SlaveError {
                        component: plan.name.clone(),
                        call: Call::Instantiate,
                        time: start,
                        status: e.status,
                        message: e.message,
                        log: Vec::new(),
                    })),
                );
                continue;
            }
        };
        let n = plan.max_batch.max(1);
        let mut local = Local {
            c,
            plan,
            slave,
            time: start,
            saved_time: start,
            history_time: start,
            saved_history_time: start,
            failed: false,
            steps: 0,
            warnings: 0,
            reals: vec![0.0; n],
            derivatives: vec![0.0; n],
            ints: vec![0; n],
            bools: vec![false; n],
            links: plan.link_models.clone(),
        };
        ctx.bus.cur_t[c].store(start.0, RELAXED);
        ctx.bus.prev_t[c].store(NO_TIME, RELAXED);
        let (t0, t1) = (start.as_secs_f64(), ctx.grid.stop.as_secs_f64());
        let slave = &mut local.slave;
        if let Err(e) = guarded(|| slave.setup(t0, Some(t1))) {
            local.fail(ctx, member, Call::SetupExperiment, start, e);
        }
        for &(vr, value) in &plan.start_values {
            if local.failed {
                break;
            }
            let slave = &mut local.slave;
            let result = match value {
                crate::slave::Value::Real(v) => guarded(|| slave.set_real(&[vr], &[v])).map_err(|e| (Call::SetReal, e)),
                crate::slave::Value::Integer(v) => {
                    guarded(|| slave.set_integer(&[vr], &[v])).map_err(|e| (Call::SetInteger, e))
                }
                crate::slave::Value::Boolean(v) => {
                    guarded(|| slave.set_boolean(&[vr], &[v])).map_err(|e| (Call::SetBoolean, e))
                }
            };
            if let Err((call, e)) = result {
                local.fail(ctx, member, call, start, e);
            }
        }
        locals.push(local);
    }
}
