//! The conversions between the store's arrays and nalgebra that every model needs: a
//! declared `[3]` variable is a `[f64; 3]`, a `[3, 3]` one a row-major `[[f64; 3]; 3]`
//! ([`fmu_export`]'s typed handles).

use nalgebra::{Matrix3, Vector3};

/// The matrix of row-major `rows`.
#[inline]
pub fn mat3(rows: [[f64; 3]; 3]) -> Matrix3<f64> {
    Matrix3::from_fn(|i, j| rows[i][j])
}

/// The vector of `a`.
#[inline]
pub fn v3(a: [f64; 3]) -> Vector3<f64> {
    Vector3::from(a)
}

/// The rows of `m` (row-major, as a `[3, 3]` variable stores them).
#[inline]
pub fn rows(m: &Matrix3<f64>) -> [[f64; 3]; 3] {
    std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)]))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn row_major_round_trip() {
        let a = [[1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 9.0]];
        let m = mat3(a);
        assert_eq!(m[(0, 2)], 3.0);
        assert_eq!(m[(2, 0)], 7.0);
        assert_eq!(rows(&m), a);
        assert_eq!(v3([1.0, 2.0, 3.0]).y, 2.0);
    }
}
