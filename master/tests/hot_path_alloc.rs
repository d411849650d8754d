//! The per-step hot path does not allocate: a run with twice the steps makes exactly as many
//! heap allocations as the shorter run.
//!
//! This test binary installs a counting global allocator, which needs one `unsafe impl` (the
//! library itself forbids `unsafe`). It holds a single test so that no other test allocates
//! concurrently.

#[path = "suite/common.rs"]
mod common;

use std::alloc::{GlobalAlloc, Layout, System as SystemAlloc};
use std::sync::atomic::{AtomicU64, Ordering};

use common::*;
use tern_master::algorithm::{Extrapolation, Simulation};
use tern_master::observer::{Column, Observer, ObserverError};
use tern_master::time::Ticks;

struct Counting;

static ALLOCATIONS: AtomicU64 = AtomicU64::new(0);

// SAFETY: every call is forwarded unchanged to the system allocator; the counter is an atomic.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        // SAFETY: same contract as the caller's.
        unsafe { SystemAlloc.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: same contract as the caller's.
        unsafe { SystemAlloc.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        // SAFETY: same contract as the caller's.
        unsafe { SystemAlloc.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Counts rows without storing them.
struct Null(u64);

impl Observer for Null {
    fn start(&mut self, _: &[Column]) -> Result<(), ObserverError> {
        Ok(())
    }
    fn row(&mut self, _: Ticks, values: &[f64]) -> Result<(), ObserverError> {
        self.0 += values.len() as u64;
        Ok(())
    }
    fn finish(&mut self, _: Option<&str>) -> Result<(), ObserverError> {
        Ok(())
    }
}

fn allocations_of_run(stop: f64, scheme: tern_master::algorithm::Scheme, e: Extrapolation) -> u64 {
    allocations_of(&wide_system(), stop, scheme, e)
}

fn allocations_of(
    system: &tern_master::System,
    stop: f64,
    scheme: tern_master::algorithm::Scheme,
    e: Extrapolation,
) -> u64 {
    let sim = Simulation::new(system, config_all(stop, 0.01, scheme, e)).unwrap();
    let mut null = Null(0);
    let before = ALLOCATIONS.load(Ordering::Relaxed);
    sim.run(&mut [&mut null]).unwrap();
    ALLOCATIONS.load(Ordering::Relaxed) - before
}

#[test]
fn steps_do_not_allocate() {
    // Warm-up: one-time lazy initializations of the runtime are not per-step costs.
    allocations_of_run(0.1, jacobi(3), Extrapolation::Linear);
    for scheme in [GS, jacobi(1), jacobi(3)] {
        for e in [Extrapolation::Constant, Extrapolation::Linear] {
            let short = allocations_of_run(3.0, scheme, e);
            let long = allocations_of_run(6.0, scheme, e);
            assert_eq!(
                short,
                long,
                "{scheme:?} {e:?}: 300 more steps made {} more allocations",
                long as i64 - short as i64
            );
        }
    }
    linked_steps_do_not_allocate();
}

/// Part of `steps_do_not_allocate`: the allocation counter is global, so the checks must not
/// run as parallel tests.
fn linked_steps_do_not_allocate() {
    use tern_master::link::LinkSpec;
    use tern_master::mock::{MockFactory, Pair, Ramp};
    let mut s = tern_master::System::new();
    s.add_component("src", MockFactory::new(Ramp { a: 0.0, b: 1.0 }).shared())
        .unwrap();
    s.add_component("rx", MockFactory::new(Pair).shared()).unwrap();
    let spec = LinkSpec {
        delay: 0.3,
        period: Some(0.02),
        loss: 0.2,
        seed: 5,
        status: Some("v".into()),
        switches: vec![(0.5, false), (1.0, true), (4.0, false), (5.0, true)],
        origin: String::new(),
    };
    s.connect_linked("src.y", "rx.u", spec).unwrap();
    allocations_of(&s, 0.1, jacobi(2), Extrapolation::Constant);
    for scheme in [GS, jacobi(1), jacobi(2)] {
        let short = allocations_of(&s, 3.0, scheme, Extrapolation::Constant);
        let long = allocations_of(&s, 6.0, scheme, Extrapolation::Constant);
        assert_eq!(short, long, "{scheme:?}: links allocate per step");
    }
}
