//! Truncated Taylor series in time ("jets") of order 3, for the analytic derivatives the
//! law needs (`u'`, `u''` of eq. 6, hence `R_d'`, `R_d''`).
//!
//! A jet stores the normalised Taylor coefficients `c_k = x^(k)(t) / k!`, `k = 0..=3`, so
//! products are Cauchy products and powers follow the recurrence of automatic
//! differentiation: for `h = f^r`,
//! `h_0 = f_0^r`, `h_k = 1/(k f_0) sum_{j=1..k} ((r + 1) j - k) f_j h_{k-j}` (needs `f_0 > 0`).
//! [`S::d`] and [`V::d`] differentiate (`c'_k = (k + 1) c_{k+1}`) and lose the top
//! coefficient, which they set to 0: the caller tracks which orders are valid.

use std::ops::{Add, Mul, Neg, Sub};

use nalgebra::{Matrix3, Vector3};

/// Number of coefficients (order 3).
pub const N: usize = 4;

const FACT: [f64; N] = [1.0, 1.0, 2.0, 6.0];

/// A scalar jet.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct S(pub [f64; N]);

/// A vector jet.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct V(pub [Vector3<f64>; N]);

impl S {
    /// A constant.
    pub fn constant(x: f64) -> Self {
        let mut c = [0.0; N];
        c[0] = x;
        S(c)
    }

    /// From the value and its derivatives `[x, x', x'', x''']`.
    pub fn from_derivs(d: [f64; N]) -> Self {
        S(std::array::from_fn(|k| d[k] / FACT[k]))
    }

    /// The value and its derivatives.
    pub fn derivs(&self) -> [f64; N] {
        std::array::from_fn(|k| self.0[k] * FACT[k])
    }

    /// The value.
    pub fn value(&self) -> f64 {
        self.0[0]
    }

    /// `f^r` (requires a positive value; see the module docs).
    pub fn powf(&self, r: f64) -> S {
        let f = &self.0;
        let mut h = [0.0; N];
        h[0] = f[0].powf(r);
        for k in 1..N {
            let mut acc = 0.0;
            for j in 1..=k {
                acc += ((r + 1.0) * j as f64 - k as f64) * f[j] * h[k - j];
            }
            h[k] = acc / (k as f64 * f[0]);
        }
        S(h)
    }

    /// The time derivative (top coefficient lost, set to 0).
    pub fn d(&self) -> S {
        S(std::array::from_fn(|k| {
            if k + 1 < N { (k + 1) as f64 * self.0[k + 1] } else { 0.0 }
        }))
    }

    /// `self + x`.
    pub fn plus(&self, x: f64) -> S {
        let mut c = self.0;
        c[0] += x;
        S(c)
    }
}

impl Add for S {
    type Output = S;
    fn add(self, o: S) -> S {
        S(std::array::from_fn(|k| self.0[k] + o.0[k]))
    }
}

impl Sub for S {
    type Output = S;
    fn sub(self, o: S) -> S {
        S(std::array::from_fn(|k| self.0[k] - o.0[k]))
    }
}

impl Mul for S {
    type Output = S;
    fn mul(self, o: S) -> S {
        S(std::array::from_fn(|k| (0..=k).map(|j| self.0[j] * o.0[k - j]).sum()))
    }
}

impl Mul<f64> for S {
    type Output = S;
    fn mul(self, x: f64) -> S {
        S(self.0.map(|c| c * x))
    }
}

impl V {
    /// Zero.
    pub fn zero() -> Self {
        V([Vector3::zeros(); N])
    }

    /// A constant.
    pub fn constant(x: Vector3<f64>) -> Self {
        let mut c = [Vector3::zeros(); N];
        c[0] = x;
        V(c)
    }

    /// From the value and its derivatives `[x, x', x'', x''']`.
    pub fn from_derivs(d: [Vector3<f64>; N]) -> Self {
        V(std::array::from_fn(|k| d[k] / FACT[k]))
    }

    /// The value and its derivatives.
    pub fn derivs(&self) -> [Vector3<f64>; N] {
        std::array::from_fn(|k| self.0[k] * FACT[k])
    }

    /// The value.
    pub fn value(&self) -> Vector3<f64> {
        self.0[0]
    }

    /// Dot product.
    pub fn dot(&self, o: &V) -> S {
        S(std::array::from_fn(|k| {
            (0..=k).map(|j| self.0[j].dot(&o.0[k - j])).sum()
        }))
    }

    /// Cross product.
    pub fn cross(&self, o: &V) -> V {
        V(std::array::from_fn(|k| {
            (0..=k).fold(Vector3::zeros(), |acc, j| acc + self.0[j].cross(&o.0[k - j]))
        }))
    }

    /// `self * s` (scalar jet).
    pub fn scale(&self, s: &S) -> V {
        V(std::array::from_fn(|k| {
            (0..=k).fold(Vector3::zeros(), |acc, j| acc + self.0[j] * s.0[k - j])
        }))
    }

    /// `m self` for a constant matrix.
    pub fn left(&self, m: &Matrix3<f64>) -> V {
        V(self.0.map(|c| m * c))
    }

    /// `self / |self|` (requires a non-zero value). The value is `x / |x|` with `|x|` from
    /// a square root, so an axis-aligned `x` gives an exact unit axis.
    pub fn normalize(&self) -> V {
        let mut out = self.scale(&self.dot(self).powf(-0.5));
        out.0[0] = self.0[0] / self.0[0].norm();
        out
    }

    /// The time derivative (top coefficient lost, set to 0).
    pub fn d(&self) -> V {
        V(std::array::from_fn(|k| {
            if k + 1 < N {
                self.0[k + 1] * (k + 1) as f64
            } else {
                Vector3::zeros()
            }
        }))
    }
}

impl Add for V {
    type Output = V;
    fn add(self, o: V) -> V {
        V(std::array::from_fn(|k| self.0[k] + o.0[k]))
    }
}

impl Sub for V {
    type Output = V;
    fn sub(self, o: V) -> V {
        V(std::array::from_fn(|k| self.0[k] - o.0[k]))
    }
}

impl Neg for V {
    type Output = V;
    fn neg(self) -> V {
        V(self.0.map(|c| -c))
    }
}

impl Mul<f64> for V {
    type Output = V;
    fn mul(self, x: f64) -> V {
        V(self.0.map(|c| c * x))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Jets of t -> (sin t, cos 2t, 1 + t^2) at t0, exact derivatives.
    fn sample(t: f64) -> (S, S, S) {
        let (s, c) = t.sin_cos();
        let (s2, c2) = (2.0 * t).sin_cos();
        (
            S::from_derivs([s, c, -s, -c]),
            S::from_derivs([c2, -2.0 * s2, -4.0 * c2, 8.0 * s2]),
            S::from_derivs([1.0 + t * t, 2.0 * t, 2.0, 0.0]),
        )
    }

    #[test]
    fn products_and_powers_match_closed_forms() {
        let t = 0.7;
        let (a, b, c) = sample(t);
        // (sin t cos 2t)''' by the Leibniz rule, written out
        let p = (a * b).derivs();
        let (s, co) = t.sin_cos();
        let (s2, c2) = (2.0 * t).sin_cos();
        let f = [s, co, -s, -co];
        let g = [c2, -2.0 * s2, -4.0 * c2, 8.0 * s2];
        let leibniz3 = f[3] * g[0] + 3.0 * f[2] * g[1] + 3.0 * f[1] * g[2] + f[0] * g[3];
        assert!((p[3] - leibniz3).abs() < 1e-13);
        // (1 + t^2)^r: derivatives r(r-1)... in closed form
        let r = -0.37;
        let h = c.powf(r).derivs();
        let u = 1.0 + t * t;
        let d1 = r * u.powf(r - 1.0) * 2.0 * t;
        let d2 = r * (r - 1.0) * u.powf(r - 2.0) * 4.0 * t * t + r * u.powf(r - 1.0) * 2.0;
        let d3 =
            r * (r - 1.0) * (r - 2.0) * u.powf(r - 3.0) * 8.0 * t * t * t + r * (r - 1.0) * u.powf(r - 2.0) * 12.0 * t;
        for (x, y) in h.iter().zip([u.powf(r), d1, d2, d3]) {
            assert!((x - y).abs() < 1e-13 * y.abs().max(1.0), "{h:?}");
        }
        // d() shifts
        assert_eq!(a.d().derivs()[..3], [co, -s, -co][..]);
        assert_eq!(a.d().derivs()[3], 0.0);
    }

    #[test]
    fn vector_operations_follow_the_product_rule() {
        let t = 1.1;
        let (a, b, c) = sample(t);
        let x = V(std::array::from_fn(|k| Vector3::new(a.0[k], b.0[k], c.0[k])));
        let y = V(std::array::from_fn(|k| Vector3::new(c.0[k], a.0[k], 2.0 * b.0[k])));
        // |x|^2 = sin^2 + cos^2 2t + (1 + t^2)^2
        let n = x.dot(&x);
        let direct = a * a + b * b + c * c;
        for k in 0..N {
            assert!((n.0[k] - direct.0[k]).abs() < 1e-14);
        }
        // x . (x cross y) = 0 to every order
        let z = x.cross(&y);
        assert!(x.dot(&z).0.iter().all(|v| v.abs() < 1e-13));
        // a unit vector has u . u = 1 and u . u' = 0, u . u'' = -|u'|^2
        let u = x.normalize();
        let du = u.derivs();
        assert!((du[0].norm() - 1.0).abs() < 1e-15);
        assert!(du[0].dot(&du[1]).abs() < 1e-14);
        assert!((du[0].dot(&du[2]) + du[1].norm_squared()).abs() < 1e-13);
    }
}
