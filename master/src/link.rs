//! Communication links: what happens to a value between an output and the input it feeds,
//! when the connection models a network rather than a wire.
//!
//! A link on a Real connection `a.y -> b.u` has (all optional):
//!
//! - a **transport delay** `D` [s], a whole number of base communication steps: the value
//!   delivered at `t` is the source's value at `t - D`; before `t0 + D`, the source's value at
//!   `t0` (its initial value). With `D > 0` the connection carries no direct feedthrough within
//!   the instant, so it breaks algebraic loops (the value delivered at `t` was sent earlier);
//! - a **sampling period** `P` [s] (default: the base step), a whole number of base steps:
//!   packets are sent at `t0 + j P`, `j = 0, 1, ...`, and the receiver holds the last delivered
//!   value in between (zero-order hold);
//! - a **packet-loss probability** `p`: packet `j` is lost, independently of every other, when
//!   `SplitMix64(key ^ SplitMix64(j)) < p 2^64`, where `key = SplitMix64(seed ^ FNV-1a("a.y->b.u"))`.
//!   A lost packet leaves the held value unchanged. The decision depends only on the seed, the
//!   connection's names and `j`: not on thread count, evaluation order or the other links;
//! - a **schedule** of switches `(time, on)`: the link is on before the first switch, then in
//!   the state of the latest switch at or before `t`. While off nothing is delivered (the
//!   receiver holds its value) and the status is 0;
//! - a **status** target: an input of the receiving component, set to 1.0 while the link is
//!   on and 0.0 while it is off.
//!
//! Packet `j` (sent at `s_j = t0 + j P`) is delivered at `s_j + D` when it is not lost and the
//! link is on at `s_j + D`. At `t0` the source's initial value is always delivered; for a
//! delayed link that is the source's value in the first exchange of initialization (from its
//! start values), held until `t0 + D`.
//!
//! [`Link`] is the run-time model in integer ticks; it is used by the master's exchange, and
//! unit-tested here on its own.

use std::collections::VecDeque;

use crate::time::Ticks;

/// A link as declared (seconds), before the time grid is known.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct LinkSpec {
    /// Transport delay [s], `>= 0`.
    pub delay: f64,
    /// Sampling period [s]; `None`: every base step.
    pub period: Option<f64>,
    /// Packet-loss probability in `[0, 1]`.
    pub loss: f64,
    /// Seed of the loss process.
    pub seed: u64,
    /// Input of the receiving component that gets the link status (1.0 up, 0.0 down).
    pub status: Option<String>,
    /// `(time [s], on)`, in increasing time.
    pub switches: Vec<(f64, bool)>,
    /// Where the link is declared, for messages (`file.ssd:12`); may be empty.
    pub origin: String,
}

impl LinkSpec {
    /// Checks the values that do not depend on the time grid.
    pub fn validate(&self) -> Result<(), String> {
        if !(self.delay.is_finite() && self.delay >= 0.0) {
            return Err(format!("delay = {} s must be finite and >= 0", self.delay));
        }
        if let Some(p) = self.period
            && !(p.is_finite() && p > 0.0)
        {
            return Err(format!("period = {p} s must be finite and > 0"));
        }
        if !(0.0..=1.0).contains(&self.loss) {
            return Err(format!("loss = {} must be a probability in [0, 1]", self.loss));
        }
        for w in self.switches.windows(2) {
            if w[1].0 <= w[0].0 || w[1].0.is_nan() {
                return Err(format!("switch times must increase: {} s then {} s", w[0].0, w[1].0));
            }
        }
        if let Some((t, _)) = self.switches.iter().find(|(t, _)| !t.is_finite()) {
            return Err(format!("switch time {t} must be finite"));
        }
        Ok(())
    }

    /// Whether values cross the link within the instant (no delay): then the connection keeps
    /// its direct-feedthrough edge in the dependency graph.
    pub fn is_instantaneous(&self) -> bool {
        self.delay == 0.0
    }
}

/// SplitMix64 (Steele, Lea, Flood 2014): a bijective 64-bit mixer.
#[inline]
pub fn splitmix64(x: u64) -> u64 {
    let mut z = x.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// 64-bit FNV-1a over the concatenation of `parts`: a stable key (link identities from the
/// connection's names, archive cache folders), not a defence against crafted collisions.
pub fn fnv1a(parts: &[&[u8]]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in parts.iter().flat_map(|p| p.iter()) {
        h ^= u64::from(*b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// The run-time link model, in ticks.
#[derive(Debug, Clone)]
pub struct Link {
    t0: i64,
    delay: i64,
    period: i64,
    /// Packet lost when the mixed value is below this; `None`: never lost.
    threshold: Option<u64>,
    always_lost: bool,
    key: u64,
    switches: Vec<(i64, bool)>,
    /// Samples `(send time, value)` still to be delivered (delayed links only).
    history: VecDeque<(i64, f64)>,
    initial: f64,
    /// Whether `initial` was sampled (delayed links).
    initial_known: bool,
    /// The delivered value.
    out: f64,
    /// Time of the latest delivery computation, and the value held before it (recomputations
    /// at the same instant, e.g. initialization passes, start from there).
    out_t: i64,
    out_before: f64,
}

fn ticks_multiple(what: &'static str, secs: f64, step: Ticks) -> Result<i64, String> {
    let t = Ticks::from_secs_f64(what, secs).map_err(|e| e.to_string())?;
    if t.0 % step.0 != 0 {
        return Err(format!(
            "{what} = {secs} s is not a whole number of base communication steps ({} s)",
            step.as_secs_f64()
        ));
    }
    Ok(t.0)
}

impl Link {
    /// The link of connection `name` (`a.y->b.u`, its identity for the loss process) on the
    /// grid starting at `t0` with base step `step`.
    pub fn new(spec: &LinkSpec, name: &str, t0: Ticks, step: Ticks) -> Result<Link, String> {
        spec.validate()?;
        let delay = ticks_multiple("delay", spec.delay, step)?;
        let period = match spec.period {
            Some(p) => ticks_multiple("period", p, step)?,
            None => step.0,
        };
        if period <= 0 {
            return Err("period must be > 0".into());
        }
        let mut switches = Vec::with_capacity(spec.switches.len());
        for &(t, on) in &spec.switches {
            let tt = Ticks::from_secs_f64("switch time", t).map_err(|e| e.to_string())?;
            switches.push((tt.0, on));
        }
        let threshold = if spec.loss <= 0.0 {
            None
        } else {
            // p 2^64, exact for the probabilities that matter; 1 is handled apart.
            Some((spec.loss * 18_446_744_073_709_551_616.0_f64) as u64)
        };
        let capacity = usize::try_from(delay / period + 2).unwrap_or(2).min(1 << 20);
        Ok(Link {
            t0: t0.0,
            delay,
            period,
            threshold,
            always_lost: spec.loss >= 1.0,
            key: splitmix64(spec.seed ^ fnv1a(&[name.as_bytes()])),
            switches,
            history: VecDeque::with_capacity(capacity),
            initial: 0.0,
            initial_known: false,
            out: 0.0,
            out_t: i64::MIN,
            out_before: 0.0,
        })
    }

    /// The delay in ticks.
    pub fn delay_ticks(&self) -> i64 {
        self.delay
    }

    /// Whether packet `j` is lost.
    #[inline]
    pub fn lost(&self, j: i64) -> bool {
        if self.always_lost {
            return true;
        }
        match self.threshold {
            None => false,
            Some(th) => splitmix64(self.key ^ splitmix64(j as u64)) < th,
        }
    }

    /// Whether the link is on at `t` (ticks).
    #[inline]
    pub fn is_on(&self, t: i64) -> bool {
        let k = self.switches.partition_point(|&(ts, _)| ts <= t);
        k == 0 || self.switches[k - 1].1
    }

    /// Status at `t`: 1.0 on, 0.0 off.
    #[inline]
    pub fn status(&self, t: i64) -> f64 {
        if self.is_on(t) { 1.0 } else { 0.0 }
    }

    /// Index of the packet sent at `s`, when `s` is a send instant.
    #[inline]
    fn packet(&self, s: i64) -> Option<i64> {
        let d = s - self.t0;
        (d >= 0 && d % self.period == 0).then(|| d / self.period)
    }

    /// The value delivered to the receiver at `t` (ticks), in the exchange. `current` is the
    /// source's value on the bus at `t` (used only by links without delay). May be called again
    /// at the same `t` (initialization passes, loop iterations): the result is recomputed from
    /// the value held before `t`.
    pub fn deliver(&mut self, t: i64, current: f64) -> f64 {
        if t != self.out_t {
            self.out_before = self.out;
            self.out_t = t;
        }
        let z = if t <= self.t0 {
            if self.delay == 0 {
                self.initial = current;
            }
            self.initial
        } else if t < self.t0 + self.delay {
            self.initial
        } else {
            let s = t - self.delay;
            match self.packet(s) {
                Some(j) if self.is_on(t) && !self.lost(j) => {
                    if self.delay == 0 {
                        current
                    } else {
                        self.history
                            .iter()
                            .find(|&&(ts, _)| ts == s)
                            .map_or(self.out_before, |&(_, v)| v)
                    }
                }
                _ => self.out_before,
            }
        };
        self.out = z;
        z
    }

    /// The value held now (between exchanges, e.g. Gauss-Seidel's set before a step).
    #[inline]
    pub fn output(&self) -> f64 {
        self.out
    }

    /// Delayed links: records the source's value `y` at `t` after the exchange at `t`
    /// (again at the same `t`: overwritten). Samples no longer needed are dropped. At `t0` the
    /// held value becomes `y` (the initial value), which the master then sets on the input.
    pub fn sample(&mut self, t: i64, y: f64) {
        if self.delay == 0 {
            return;
        }
        if t <= self.t0 && !self.initial_known {
            // The first exchange of initialization: the source's start value. Not re-read in
            // the later passes, so delayed links never couple the instant t0 (a chain of
            // delayed feedthrough would make the initialization fixed point crawl).
            self.initial = y;
            self.initial_known = true;
            if self.out_t == t {
                self.out = y;
            }
        }
        if self.packet(t).is_some() {
            match self.history.back_mut() {
                Some(last) if last.0 == t => last.1 = y,
                _ => self.history.push_back((t, y)),
            }
        }
        while let Some(&(ts, _)) = self.history.front() {
            if ts < t - self.delay {
                self.history.pop_front();
            } else {
                break;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const MS: i64 = 1_000_000;

    fn link(spec: LinkSpec) -> Link {
        Link::new(&spec, "a.y->b.u", Ticks(0), Ticks(100 * MS)).unwrap()
    }

    /// Drives a link on the grid with source y(t) = f(t), as the exchange does: deliver at t,
    /// then sample at t. Returns the delivered values.
    fn drive(l: &mut Link, n: i64, f: impl Fn(i64) -> f64) -> Vec<f64> {
        (0..=n)
            .map(|k| {
                let t = k * 100 * MS;
                let z = l.deliver(t, f(t));
                l.sample(t, f(t));
                // Sampling changes the held value only at t0 (the initial value), where the
                // master sets the input again.
                assert!(t == 0 || l.output() == z);
                l.output()
            })
            .collect()
    }

    #[test]
    fn delay_is_exact_to_the_tick() {
        let mut l = link(LinkSpec {
            delay: 0.3,
            ..Default::default()
        });
        let z = drive(&mut l, 50, |t| 10.0 + t as f64 / (100 * MS) as f64);
        // Before t0 + 0.3 s: the initial value 10; then y(t - 0.3) = 10 + k - 3.
        assert_eq!(&z[..4], &[10.0, 10.0, 10.0, 10.0]);
        for (k, &v) in z.iter().enumerate().skip(3) {
            assert_eq!(v, 10.0 + k as f64 - 3.0, "k = {k}");
        }
        assert!(l.history.len() <= 5, "history pruned: {}", l.history.len());
    }

    #[test]
    fn delay_must_be_a_multiple_of_the_step() {
        let e = Link::new(
            &LinkSpec {
                delay: 0.25,
                ..Default::default()
            },
            "x",
            Ticks(0),
            Ticks(100 * MS),
        )
        .unwrap_err();
        assert!(e.contains("delay = 0.25 s is not a whole number"), "{e}");
        let e = Link::new(
            &LinkSpec {
                period: Some(0.15),
                ..Default::default()
            },
            "x",
            Ticks(0),
            Ticks(100 * MS),
        )
        .unwrap_err();
        assert!(e.contains("period = 0.15 s"), "{e}");
    }

    #[test]
    fn zero_order_hold_between_samples() {
        for delay in [0.0, 0.2] {
            let mut l = link(LinkSpec {
                period: Some(0.5),
                delay,
                ..Default::default()
            });
            let z = drive(&mut l, 40, |t| (t / (100 * MS)) as f64);
            let d = (delay * 10.0).round() as usize;
            for (k, &v) in z.iter().enumerate() {
                // Latest send instant 5 j with 5 j + d <= k.
                let expect = if k < d { 0.0 } else { (5 * ((k - d) / 5)) as f64 };
                assert_eq!(v, expect, "delay {delay}, k = {k}");
            }
        }
    }

    #[test]
    fn loss_rate_within_binomial_bounds_and_reproducible() {
        let n = 100_000_i64;
        let p = 0.05;
        let count = |seed: u64| -> Vec<bool> {
            let l = link(LinkSpec {
                loss: p,
                seed,
                ..Default::default()
            });
            (0..n).map(|j| l.lost(j)).collect()
        };
        let a = count(7);
        let lost = a.iter().filter(|&&x| x).count() as f64;
        let sigma = (n as f64 * p * (1.0 - p)).sqrt();
        // 5 sigma: the test is deterministic, the bound is the binomial one.
        assert!((lost - n as f64 * p).abs() < 5.0 * sigma, "lost {lost}");
        assert_eq!(a, count(7), "same seed, same losses");
        let b = count(8);
        let differ = a.iter().zip(&b).filter(|(x, y)| x != y).count();
        assert!(differ > 1000, "different seeds differ in {differ} packets");
        // Different links (names) with the same seed are independent too.
        let other = Link::new(
            &LinkSpec {
                loss: p,
                seed: 7,
                ..Default::default()
            },
            "c.y->d.u",
            Ticks(0),
            Ticks(100 * MS),
        )
        .unwrap();
        let differ = (0..n).filter(|&j| other.lost(j) != a[j as usize]).count();
        assert!(differ > 1000);
        // Runs of losses are not correlated: P(lost j+1 | lost j) ~ p.
        let pairs = a.windows(2).filter(|w| w[0] && w[1]).count() as f64;
        assert!((pairs / lost - p).abs() < 0.02, "{}", pairs / lost);
    }

    #[test]
    fn lost_packets_hold_the_last_delivered_value() {
        let mut l = link(LinkSpec {
            loss: 0.3,
            seed: 3,
            ..Default::default()
        });
        let z = drive(&mut l, 200, |t| (t / (100 * MS)) as f64);
        let mut held = 0.0;
        for (k, &v) in z.iter().enumerate().skip(1) {
            if !l.lost(k as i64) {
                held = k as f64;
            }
            assert_eq!(v, held, "k = {k}");
        }
        let always = link(LinkSpec {
            loss: 1.0,
            ..Default::default()
        });
        assert!((0..1000).all(|j| always.lost(j)));
    }

    #[test]
    fn switch_times_are_exact() {
        let mut l = link(LinkSpec {
            switches: vec![(2.0, false), (4.0, true)],
            ..Default::default()
        });
        let z = drive(&mut l, 60, |t| (t / (100 * MS)) as f64);
        for (k, &v) in z.iter().enumerate() {
            let t = k as i64 * 100 * MS;
            let on = !(20..40).contains(&k);
            assert_eq!(l.status(t), if on { 1.0 } else { 0.0 }, "k = {k}");
            let expect = if on { k as f64 } else { 19.0 };
            assert_eq!(v, expect, "k = {k}");
        }
        assert!(l.is_on(2 * 1000 * MS - 1));
        assert!(!l.is_on(2 * 1000 * MS));
        assert!(l.is_on(4 * 1000 * MS));
    }

    #[test]
    fn repeated_delivery_at_one_instant_is_idempotent() {
        let mut l = link(LinkSpec {
            loss: 0.5,
            seed: 1,
            ..Default::default()
        });
        l.deliver(0, 1.0);
        for k in 1..50 {
            let t = k * 100 * MS;
            let first = l.deliver(t, k as f64);
            let again = l.deliver(t, k as f64);
            assert_eq!(first, again);
        }
        // Initialization: a delayed link keeps the source's value of the first pass (its start
        // value) until t0 + D; packet 0 carries the final value at t0.
        let mut d = link(LinkSpec {
            delay: 0.5,
            ..Default::default()
        });
        for y in [1.0, 2.0, 3.0] {
            d.deliver(0, f64::NAN);
            d.sample(0, y);
        }
        assert_eq!(d.deliver(0, f64::NAN), 1.0);
        assert_eq!(d.deliver(100 * MS, f64::NAN), 1.0);
        for k in 2..=5 {
            d.deliver(k * 100 * MS, f64::NAN);
        }
        assert_eq!(d.output(), 3.0, "packet 0 at t0 + D");
    }

    #[test]
    fn bad_values_are_refused() {
        for (spec, text) in [
            (
                LinkSpec {
                    delay: -1.0,
                    ..Default::default()
                },
                "delay = -1",
            ),
            (
                LinkSpec {
                    loss: 1.5,
                    ..Default::default()
                },
                "loss = 1.5",
            ),
            (
                LinkSpec {
                    switches: vec![(3.0, false), (2.0, true)],
                    ..Default::default()
                },
                "switch times must increase",
            ),
        ] {
            let e = spec.validate().unwrap_err();
            assert!(e.contains(text), "{e}");
        }
    }
}
