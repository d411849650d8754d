//! The exchange at a communication point: values propagated stage by stage, algebraic loops
//! solved by fixed-point iteration (the leader decides convergence), the initialization fixed
//! point, and recording.

use std::sync::atomic::Ordering;

use super::bus::{as_f64, decode_f64, encode_f64, exceeds};
use super::local::{Local, Target};
use super::{ABORT, Activity, CONTINUE, Ctx, DONE, Leader, Member, RELAXED, StepAt};
use crate::algorithm::RunError;
use crate::slave::VariableType;
use crate::time::Ticks;

/// The exchange at the current communication point: values propagated level by level, loops
/// solved, only for the components active at this point.
pub(super) fn exchange(
    ctx: &Ctx<'_>,
    locals: &mut [Local<'_>],
    member: &mut Member<'_>,
    mut leader: Option<&mut Leader>,
    activity: Activity,
) {
    for stage in 0..ctx.plan.stage_count {
        if stage > 0 {
            member.sync();
        }
        if !member.skip(ctx) {
            for local in locals.iter_mut() {
                if !ctx.active(local.c, activity) {
                    continue;
                }
                if stage == 0 {
                    local.advance_history(ctx);
                }
                let plan = local.plan;
                for b in &plan.stage_sets[stage] {
                    local.set_batch(ctx, member, b, true);
                }
                for b in &plan.stage_gets[stage] {
                    local.get_batch(ctx, member, b, Target::Cur);
                }
            }
        }
        if !ctx.plan.loops_at_stage[stage].is_empty() {
            // The loops read values read or shifted by other participants in this stage.
            member.sync();
        }
        for &l in &ctx.plan.loops_at_stage[stage] {
            solve_loop(ctx, locals, member, leader.as_deref_mut(), l, activity);
        }
    }
    if ctx.plan.delayed_links {
        // Delayed links sample their sources once every value of the instant is on the bus.
        member.sync();
        if !member.skip(ctx) {
            for local in locals.iter_mut() {
                if ctx.active(local.c, activity) {
                    local.sample_links(ctx, member);
                }
            }
        }
    }
}

/// Fixed-point iteration on one algebraic loop (Jacobi sweeps over the loop's connections,
/// optional relaxation, convergence on the loop outputs).
fn solve_loop(
    ctx: &Ctx<'_>,
    locals: &mut [Local<'_>],
    member: &mut Member<'_>,
    leader: Option<&mut Leader>,
    l: usize,
    activity: Activity,
) {
    let mut iteration: u32 = 0;
    // The leader is the same participant throughout.
    let is_leader = leader.is_some();
    loop {
        if !member.skip(ctx) {
            for local in locals.iter_mut() {
                if !ctx.active(local.c, activity) {
                    continue;
                }
                let plan = local.plan;
                for (_, sets) in plan.loop_sets.iter().filter(|(x, _)| *x == l) {
                    for b in sets {
                        local.set_batch(ctx, member, b, true);
                    }
                }
                for (_, gets) in plan.loop_gets.iter().filter(|(x, _)| *x == l) {
                    for b in gets {
                        local.get_batch(ctx, member, b, Target::Cand);
                    }
                }
            }
        }
        member.sync();
        iteration += 1;
        if is_leader {
            let decision = if member.skip(ctx) {
                ABORT
            } else {
                leader_check_loop(ctx, member, l, iteration, activity)
            };
            ctx.decision.store(decision, Ordering::Release);
        }
        member.sync();
        match ctx.decision.load(Ordering::Acquire) {
            CONTINUE => continue,
            DONE => {
                ctx.max_loop_iterations.fetch_max(u64::from(iteration), RELAXED);
                // Leave the loop inputs consistent with the accepted values.
                for local in locals.iter_mut() {
                    if !ctx.active(local.c, activity) {
                        continue;
                    }
                    let plan = local.plan;
                    for (_, sets) in plan.loop_sets.iter().filter(|(x, _)| *x == l) {
                        for b in sets {
                            local.set_batch(ctx, member, b, true);
                        }
                    }
                }
                return;
            }
            _ => return,
        }
    }
}

/// Leader: compares the candidates with the values used for this iteration.
fn leader_check_loop(ctx: &Ctx<'_>, member: &Member<'_>, l: usize, iteration: u32, activity: Activity) -> u8 {
    let solver = ctx.loop_solver;
    let lp = &ctx.plan.loops[l];
    let bus = &ctx.bus;
    let mut worst = 0.0_f64;
    let mut worst_slot = None;
    let mut worst_change = 0.0_f64;
    let mut converged = true;
    for &s in &lp.out_slots {
        if !ctx.active(ctx.plan.slot_comp[s], activity) {
            continue;
        }
        let t = ctx.plan.slot_type[s];
        let old = as_f64(t, bus.cur[s].load(RELAXED));
        let new = as_f64(t, bus.cand[s].load(RELAXED));
        let change = (new - old).abs();
        let scaled = change / (solver.abs_tol + solver.rel_tol * new.abs());
        if exceeds(scaled, 1.0) {
            converged = false;
        }
        if exceeds(scaled, worst) {
            worst = scaled;
            worst_slot = Some(s);
            worst_change = change;
        }
    }
    if converged {
        for &s in &lp.out_slots {
            if ctx.active(ctx.plan.slot_comp[s], activity) {
                bus.cur[s].store(bus.cand[s].load(RELAXED), RELAXED);
            }
        }
        return DONE;
    }
    if iteration >= solver.max_iterations {
        let time = match activity {
            Activity::Tick(k) => ctx.grid.time(k),
            Activity::All => ctx.bus_time(),
        };
        ctx.report(
            member.phase,
            usize::MAX,
            RunError::LoopNotConverged {
                description: lp.description.clone(),
                time,
                iterations: iteration,
                variable: worst_slot.map(|s| ctx.plan.slot_name[s].clone()).unwrap_or_default(),
                change: worst_change,
                abs_tol: solver.abs_tol,
                rel_tol: solver.rel_tol,
            },
        );
        return ABORT;
    }
    let w = solver.relaxation;
    for &s in &lp.out_slots {
        if !ctx.active(ctx.plan.slot_comp[s], activity) {
            continue;
        }
        let cand = bus.cand[s].load(RELAXED);
        let next = if ctx.plan.slot_type[s] == VariableType::Real && w != 1.0 {
            let old = decode_f64(bus.cur[s].load(RELAXED));
            encode_f64(old + w * (decode_f64(cand) - old))
        } else {
            cand
        };
        bus.cur[s].store(next, RELAXED);
    }
    CONTINUE
}

impl Ctx<'_> {
    /// Where a component due in a step command steps to, or `None` when it is not due.
    #[inline]
    pub(super) fn step_end(&self, at: StepAt, c: usize) -> Option<Ticks> {
        match at {
            StepAt::Grid(k) => {
                let m = self.plan.comps[c].step_multiple;
                let g = self.grid;
                (k % m == 0 && k < g.steps).then(|| g.time((k + m).min(g.steps)))
            }
            StepAt::Free(end) => Some(end),
        }
    }

    /// The latest communication time of any component (for messages outside the grid).
    pub(super) fn bus_time(&self) -> Ticks {
        Ticks(
            self.bus
                .cur_t
                .iter()
                .map(|t| t.load(RELAXED))
                .max()
                .unwrap_or(self.grid.start.0)
                .max(self.grid.start.0),
        )
    }
}

/// Leader: compares the bus with the previous initialization pass.
pub(super) fn leader_check_init(ctx: &Ctx<'_>, member: &Member<'_>, leader: &mut Leader, pass: u32) -> u8 {
    let bus = &ctx.bus;
    let solver = ctx.loop_solver;
    let mut converged = pass > 0;
    let mut worst = (0.0_f64, None);
    if pass > 0 {
        for (s, old_bits) in leader.init_snapshot.iter().enumerate() {
            let t = ctx.plan.slot_type[s];
            let old = as_f64(t, *old_bits);
            let new = as_f64(t, bus.cur[s].load(RELAXED));
            let change = (new - old).abs();
            if exceeds(change, solver.abs_tol + solver.rel_tol * new.abs()) {
                converged = false;
                if exceeds(change, worst.0) {
                    worst = (change, Some(s));
                }
            }
        }
    }
    if converged {
        return DONE;
    }
    if pass + 1 >= ctx.init_max_iterations {
        ctx.report(
            member.phase,
            usize::MAX,
            RunError::InitializationNotConverged {
                iterations: pass + 1,
                variable: worst.1.map(|s| ctx.plan.slot_name[s].clone()).unwrap_or_default(),
                change: worst.0,
            },
        );
        return ABORT;
    }
    leader.init_snapshot.clear();
    leader.init_snapshot.extend(bus.cur.iter().map(|a| a.load(RELAXED)));
    CONTINUE
}

pub(super) fn record_all(ctx: &Ctx<'_>, locals: &mut [Local<'_>], member: &Member<'_>, activity: Activity) {
    if member.skip(ctx) {
        return;
    }
    for local in locals.iter_mut() {
        if ctx.active(local.c, activity) {
            local.record(ctx, member);
        }
    }
}
