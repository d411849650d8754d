//! A reusable barrier that spins briefly before sleeping.
//!
//! The Jacobi workers meet at a barrier a few times per communication step. A plain
//! `std::sync::Barrier` always goes through a mutex and a condition variable, which costs a
//! futex wake-up per thread per meeting. This one first spins on a generation counter for up
//! to [`SPIN_TIME`] (the others usually arrive within tens of microseconds: the skew of one
//! block of FMU steps against another), then yields, then sleeps on a condition variable, so
//! an idle run does not burn a core. Measured on a 100-vehicle fleet (201 FMUs, 5 meetings
//! per step) on 2 cores: with a 256-iteration spin (a few microseconds) nearly every meeting
//! ended in a futex sleep and 2 threads were slower than 1; spinning up to 200 us gives the
//! expected speed-up.

use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Condvar, Mutex};

/// How long a waiting thread spins before it yields and then sleeps.
const SPIN_TIME: std::time::Duration = std::time::Duration::from_micros(200);
/// Spin iterations between two looks at the clock.
const SPINS_PER_CHECK: u32 = 64;
const YIELDS: u32 = 8;

/// A barrier for a fixed number of threads.
#[derive(Debug)]
pub(crate) struct SpinBarrier {
    parties: usize,
    arrived: AtomicUsize,
    generation: AtomicUsize,
    sleepers: AtomicUsize,
    lock: Mutex<()>,
    wake: Condvar,
}

impl SpinBarrier {
    pub fn new(parties: usize) -> Self {
        SpinBarrier {
            parties,
            arrived: AtomicUsize::new(0),
            generation: AtomicUsize::new(0),
            sleepers: AtomicUsize::new(0),
            lock: Mutex::new(()),
            wake: Condvar::new(),
        }
    }

    /// Blocks until all parties have called `wait`. Everything written by any party before its
    /// `wait` is visible to every party after it.
    pub fn wait(&self) {
        let generation = self.generation.load(Ordering::Acquire);
        if self.arrived.fetch_add(1, Ordering::AcqRel) + 1 == self.parties {
            self.arrived.store(0, Ordering::Relaxed);
            self.generation.store(generation.wrapping_add(1), Ordering::SeqCst);
            if self.sleepers.load(Ordering::SeqCst) > 0 {
                let _guard = self.lock.lock().unwrap_or_else(|e| e.into_inner());
                self.wake.notify_all();
            }
            return;
        }
        let start = std::time::Instant::now();
        loop {
            for _ in 0..SPINS_PER_CHECK {
                if self.generation.load(Ordering::Acquire) != generation {
                    return;
                }
                std::hint::spin_loop();
            }
            if start.elapsed() >= SPIN_TIME {
                break;
            }
        }
        for _ in 0..YIELDS {
            if self.generation.load(Ordering::Acquire) != generation {
                return;
            }
            std::thread::yield_now();
        }
        let mut guard = self.lock.lock().unwrap_or_else(|e| e.into_inner());
        self.sleepers.fetch_add(1, Ordering::SeqCst);
        while self.generation.load(Ordering::SeqCst) == generation {
            guard = self.wake.wait(guard).unwrap_or_else(|e| e.into_inner());
        }
        self.sleepers.fetch_sub(1, Ordering::SeqCst);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::atomic::AtomicU64;

    #[test]
    fn every_round_sees_all_writes_of_the_previous_round() {
        let parties = 4;
        let rounds = 2_000;
        let barrier = SpinBarrier::new(parties);
        let cells: Vec<AtomicU64> = (0..parties).map(|_| AtomicU64::new(0)).collect();
        std::thread::scope(|s| {
            for me in 0..parties {
                let (barrier, cells) = (&barrier, &cells);
                s.spawn(move || {
                    for r in 1..=rounds {
                        cells[me].store(r, Ordering::Relaxed);
                        barrier.wait();
                        for c in cells {
                            assert_eq!(c.load(Ordering::Relaxed), r);
                        }
                        barrier.wait();
                    }
                });
            }
        });
    }
}
