//! The bus: one atomic 64-bit slot per connection source (Real: the f64 bits; Integer: the
//! i32 widened; Boolean: 0/1), with the previous communication-point value for extrapolation
//! and a candidate value for loop iterations, and the recorded values.

use std::sync::atomic::{AtomicI64, AtomicU64};

use super::{NO_TIME, RELAXED};
use crate::slave::VariableType;

#[inline]
pub(super) fn encode_f64(v: f64) -> u64 {
    v.to_bits()
}

#[inline]
pub(super) fn decode_f64(b: u64) -> f64 {
    f64::from_bits(b)
}

/// The value of a bus slot or record cell as f64, whatever its type.
#[inline]
pub(crate) fn as_f64(vtype: VariableType, bits: u64) -> f64 {
    match vtype {
        VariableType::Real => decode_f64(bits),
        VariableType::Integer => f64::from(bits as i64 as i32),
        VariableType::Boolean => f64::from(u8::from(bits != 0)),
    }
}

/// `x > limit`, or `x` is NaN (a NaN never passes a tolerance test).
#[inline]
pub(crate) fn exceeds(x: f64, limit: f64) -> bool {
    !matches!(
        x.partial_cmp(&limit),
        Some(std::cmp::Ordering::Less | std::cmp::Ordering::Equal)
    )
}

pub(super) fn atomics(n: usize) -> Vec<AtomicU64> {
    (0..n).map(|_| AtomicU64::new(0)).collect()
}

/// Shared values.
#[derive(Debug)]
pub(crate) struct Bus {
    pub cur: Vec<AtomicU64>,
    pub prev: Vec<AtomicU64>,
    pub cand: Vec<AtomicU64>,
    /// Per component: time of its latest communication point (the time of `cur`).
    pub cur_t: Vec<AtomicI64>,
    /// Per component: time of the one before (`prev`), or `NO_TIME`.
    pub prev_t: Vec<AtomicI64>,
    /// Recorded values, one per column, as f64 bits.
    pub record: Vec<AtomicU64>,
}

/// A copy of the bus (variable-step rollback, initialization fixed point).
#[derive(Debug, Clone, Default)]
pub(crate) struct BusSnapshot {
    cur: Vec<u64>,
    prev: Vec<u64>,
    cur_t: Vec<i64>,
    prev_t: Vec<i64>,
    record: Vec<u64>,
}

impl Bus {
    pub(super) fn new(slots: usize, comps: usize, columns: usize) -> Bus {
        Bus {
            cur: atomics(slots),
            prev: atomics(slots),
            cand: atomics(slots),
            cur_t: (0..comps).map(|_| AtomicI64::new(NO_TIME)).collect(),
            prev_t: (0..comps).map(|_| AtomicI64::new(NO_TIME)).collect(),
            record: atomics(columns),
        }
    }

    pub fn save(&self, into: &mut BusSnapshot) {
        let load = |v: &[AtomicU64], out: &mut Vec<u64>| {
            out.clear();
            out.extend(v.iter().map(|a| a.load(RELAXED)));
        };
        let load_t = |v: &[AtomicI64], out: &mut Vec<i64>| {
            out.clear();
            out.extend(v.iter().map(|a| a.load(RELAXED)));
        };
        load(&self.cur, &mut into.cur);
        load(&self.prev, &mut into.prev);
        load(&self.record, &mut into.record);
        load_t(&self.cur_t, &mut into.cur_t);
        load_t(&self.prev_t, &mut into.prev_t);
    }

    pub fn restore(&self, from: &BusSnapshot) {
        for (a, &v) in self.cur.iter().zip(&from.cur) {
            a.store(v, RELAXED);
        }
        for (a, &v) in self.prev.iter().zip(&from.prev) {
            a.store(v, RELAXED);
        }
        for (a, &v) in self.record.iter().zip(&from.record) {
            a.store(v, RELAXED);
        }
        for (a, &v) in self.cur_t.iter().zip(&from.cur_t) {
            a.store(v, RELAXED);
        }
        for (a, &v) in self.prev_t.iter().zip(&from.prev_t) {
            a.store(v, RELAXED);
        }
    }
}
