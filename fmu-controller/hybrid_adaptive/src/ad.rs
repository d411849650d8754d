//! Forward-mode automatic differentiation: a dual number `a + b eps` (`eps^2 = 0`) generic
//! over its own scalar, so `Dual<Dual<f64>>` carries exact second derivatives. The law is
//! written once, generic over [`Scalar`]; every partial derivative it needs is a directional
//! derivative obtained by evaluating it on duals (no finite differences anywhere).

use std::fmt::Debug;
use std::ops::{Add, Div, Mul, Neg, Sub};

/// The arithmetic the law needs.
pub trait Scalar:
    Copy
    + Debug
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + 'static
{
    /// A constant.
    fn cst(x: f64) -> Self;
    /// The real (f64) part.
    fn re(&self) -> f64;
    /// Square root.
    fn sqrt(self) -> Self;
    /// Hyperbolic tangent.
    fn tanh(self) -> Self;
    /// Sine.
    fn sin(self) -> Self;
    /// Cosine.
    fn cos(self) -> Self;
    /// Product with a constant.
    fn sc(self, k: f64) -> Self {
        self * Self::cst(k)
    }
}

impl Scalar for f64 {
    fn cst(x: f64) -> Self {
        x
    }
    fn re(&self) -> f64 {
        *self
    }
    fn sqrt(self) -> Self {
        f64::sqrt(self)
    }
    fn tanh(self) -> Self {
        f64::tanh(self)
    }
    fn sin(self) -> Self {
        f64::sin(self)
    }
    fn cos(self) -> Self {
        f64::cos(self)
    }
    fn sc(self, k: f64) -> Self {
        self * k
    }
}

/// `re + eps * d` with `eps^2 = 0`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dual<T> {
    /// Value.
    pub re: T,
    /// Directional derivative.
    pub eps: T,
}

impl<T: Scalar> Dual<T> {
    /// `re + eps d`.
    pub fn new(re: T, eps: T) -> Self {
        Dual { re, eps }
    }
    /// A constant (zero derivative).
    pub fn c(re: T) -> Self {
        Dual { re, eps: T::cst(0.0) }
    }
}

impl<T: Scalar> Add for Dual<T> {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        Dual::new(self.re + o.re, self.eps + o.eps)
    }
}
impl<T: Scalar> Sub for Dual<T> {
    type Output = Self;
    fn sub(self, o: Self) -> Self {
        Dual::new(self.re - o.re, self.eps - o.eps)
    }
}
impl<T: Scalar> Mul for Dual<T> {
    type Output = Self;
    fn mul(self, o: Self) -> Self {
        Dual::new(self.re * o.re, self.re * o.eps + self.eps * o.re)
    }
}
impl<T: Scalar> Div for Dual<T> {
    type Output = Self;
    fn div(self, o: Self) -> Self {
        let q = self.re / o.re;
        Dual::new(q, (self.eps - q * o.eps) / o.re)
    }
}
impl<T: Scalar> Neg for Dual<T> {
    type Output = Self;
    fn neg(self) -> Self {
        Dual::new(-self.re, -self.eps)
    }
}

impl<T: Scalar> Scalar for Dual<T> {
    fn cst(x: f64) -> Self {
        Dual::c(T::cst(x))
    }
    fn re(&self) -> f64 {
        self.re.re()
    }
    fn sqrt(self) -> Self {
        let s = self.re.sqrt();
        Dual::new(s, self.eps / (s + s))
    }
    fn tanh(self) -> Self {
        let t = self.re.tanh();
        Dual::new(t, self.eps * (T::cst(1.0) - t * t))
    }
    fn sin(self) -> Self {
        Dual::new(self.re.sin(), self.eps * self.re.cos())
    }
    fn cos(self) -> Self {
        Dual::new(self.re.cos(), -(self.eps * self.re.sin()))
    }
    fn sc(self, k: f64) -> Self {
        Dual::new(self.re.sc(k), self.eps.sc(k))
    }
}

/// A 3-vector over a scalar.
pub type V3<T> = [T; 3];

/// Lifts a vector to duals with direction `d`.
pub fn seed<T: Scalar>(x: &V3<T>, d: &V3<T>) -> V3<Dual<T>> {
    std::array::from_fn(|i| Dual::new(x[i], d[i]))
}

/// The derivative parts.
pub fn eps<T: Scalar>(x: &V3<Dual<T>>) -> V3<T> {
    std::array::from_fn(|i| x[i].eps)
}

/// The value parts.
pub fn re<T: Scalar>(x: &V3<Dual<T>>) -> V3<T> {
    std::array::from_fn(|i| x[i].re)
}

/// Constant lift.
pub fn lift<T: Scalar>(x: &V3<T>) -> V3<Dual<T>> {
    std::array::from_fn(|i| Dual::c(x[i]))
}

/// Vector helpers.
pub mod v {
    use super::{Scalar, V3};
    /// Constant vector.
    pub fn c<T: Scalar>(a: [f64; 3]) -> V3<T> {
        a.map(T::cst)
    }
    /// Zero.
    pub fn zero<T: Scalar>() -> V3<T> {
        c([0.0; 3])
    }
    /// a + b.
    pub fn add<T: Scalar>(a: &V3<T>, b: &V3<T>) -> V3<T> {
        std::array::from_fn(|i| a[i] + b[i])
    }
    /// a - b.
    pub fn sub<T: Scalar>(a: &V3<T>, b: &V3<T>) -> V3<T> {
        std::array::from_fn(|i| a[i] - b[i])
    }
    /// k a.
    pub fn scale<T: Scalar>(k: T, a: &V3<T>) -> V3<T> {
        std::array::from_fn(|i| k * a[i])
    }
    /// k a, k constant.
    pub fn sc<T: Scalar>(k: f64, a: &V3<T>) -> V3<T> {
        std::array::from_fn(|i| a[i].sc(k))
    }
    /// diag(d) a.
    pub fn diag<T: Scalar>(d: &[f64; 3], a: &V3<T>) -> V3<T> {
        std::array::from_fn(|i| a[i].sc(d[i]))
    }
    /// a . b.
    pub fn dot<T: Scalar>(a: &V3<T>, b: &V3<T>) -> T {
        a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
    }
    /// a x b.
    pub fn cross<T: Scalar>(a: &V3<T>, b: &V3<T>) -> V3<T> {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    }
    /// m a (m row-major).
    pub fn mat<T: Scalar>(m: &[V3<T>; 3], a: &V3<T>) -> V3<T> {
        std::array::from_fn(|i| dot(&m[i], a))
    }
    /// m^T a.
    pub fn mat_t<T: Scalar>(m: &[V3<T>; 3], a: &V3<T>) -> V3<T> {
        std::array::from_fn(|j| m[0][j] * a[0] + m[1][j] * a[1] + m[2][j] * a[2])
    }
    /// Matrix with the given columns (row-major storage).
    pub fn from_cols<T: Scalar>(c: &[V3<T>; 3]) -> [V3<T>; 3] {
        std::array::from_fn(|i| std::array::from_fn(|j| c[j][i]))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn f<T: Scalar>(x: T, y: T) -> T {
        (x * y).tanh() / (x * x + y).sqrt() + x.sin() * y.cos() - T::cst(2.0) * x / y
    }

    /// Hand derivatives of `f` (independent of the dual arithmetic).
    fn fx(x: f64, y: f64) -> f64 {
        let t = (x * y).tanh();
        let s = (x * x + y).sqrt();
        y * (1.0 - t * t) / s - t * x / (s * s * s) + x.cos() * y.cos() - 2.0 / y
    }
    fn fxx(x: f64, y: f64) -> f64 {
        let t = (x * y).tanh();
        let sech2 = 1.0 - t * t;
        let s2 = x * x + y;
        let s = s2.sqrt();
        // d/dx [y sech2 / s] = y (-2 t sech2 y) / s - y sech2 x / s^3
        let a = -2.0 * y * y * t * sech2 / s - y * sech2 * x / (s * s2);
        // d/dx [-t x / s^3] = -(y sech2 x + t)/s^3 + 3 t x^2 / s^5
        let b = -(y * sech2 * x + t) / (s * s2) + 3.0 * t * x * x / (s * s2 * s2);
        a + b - x.sin() * y.cos()
    }

    #[test]
    fn first_and_second_derivatives_match_hand_derivation() {
        for &(x, y) in &[(0.3, 1.7), (-1.2, 2.5), (2.0, 0.4), (0.01, 3.0)] {
            let d1 = f(Dual::new(x, 1.0), Dual::c(y));
            assert!((d1.re - f(x, y)).abs() < 1e-15);
            assert!((d1.eps - fx(x, y)).abs() < 1e-12, "{x} {y}: {} vs {}", d1.eps, fx(x, y));
            let xx = Dual::new(Dual::new(x, 1.0), Dual::new(1.0, 0.0));
            let d2 = f(xx, Dual::c(Dual::c(y)));
            assert!(
                (d2.eps.eps - fxx(x, y)).abs() < 1e-11,
                "{} vs {}",
                d2.eps.eps,
                fxx(x, y)
            );
            assert!((d2.eps.re - fx(x, y)).abs() < 1e-12 && (d2.re.eps - fx(x, y)).abs() < 1e-12);
        }
    }

    #[test]
    fn vector_helpers() {
        let a = v::c::<f64>([1.0, 2.0, 3.0]);
        let b = v::c::<f64>([-2.0, 0.5, 4.0]);
        assert_eq!(v::cross(&a, &b), [8.0 - 1.5, -6.0 - 4.0, 0.5 + 4.0]);
        assert_eq!(v::dot(&a, &b), 11.0);
        let m = [[1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 10.0]];
        assert_eq!(v::mat(&m, &a), [14.0, 32.0, 53.0]);
        assert_eq!(v::mat_t(&m, &a), [30.0, 36.0, 45.0]);
        assert_eq!(v::from_cols(&m), [[1.0, 4.0, 7.0], [2.0, 5.0, 8.0], [3.0, 6.0, 10.0]]);
    }
}
