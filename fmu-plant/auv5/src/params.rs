//! The diagonal model parameters `m11, m22, m33, m55, m66, d11, d22, d33, d55, d66` as a shared
//! parameter block: the `auv5` plant and the controllers that use its model (e.g.
//! `line_tracking`) declare the same variables, each at its own value references.

use fmu_export::{Store, Variable};
use marine::reduced::Auv5;

/// The block: ten consecutive Real parameters from `base` (m11, m22, m33, m55, m66, d11, d22,
/// d33, d55, d66), defaults the REMUS 100 diagonal of [`Auv5::remus100`].
#[derive(Debug, Clone, Copy)]
pub struct DiagonalParams {
    /// Value reference of `m11`.
    pub base: u32,
}

impl DiagonalParams {
    /// Number of value references used.
    pub const COUNT: u32 = 10;

    /// The variables.
    pub fn variables(&self) -> Vec<Variable> {
        let d = Auv5::remus100();
        let b = self.base;
        let mut t = Vec::new();
        let mass = [
            ("m11", "surge", d.m11, "kg"),
            ("m22", "sway", d.m22, "kg"),
            ("m33", "heave", d.m33, "kg"),
            ("m55", "pitch", d.m55, "kg.m2"),
            ("m66", "yaw", d.m66, "kg.m2"),
        ];
        for (i, (n, dof, v, unit)) in mass.into_iter().enumerate() {
            t.push(
                Variable::parameter(
                    b + i as u32,
                    n,
                    &format!(
                        "Inertia in {dof} including added mass (default: REMUS 100, diagonal of M_RB + M_A about CO)"
                    ),
                    v,
                )
                .unit(unit)
                .min(1e-9),
            );
        }
        let damp = [
            ("d11", "surge", d.d11, "N.s/m"),
            ("d22", "sway", d.d22, "N.s/m"),
            ("d33", "heave", d.d33, "N.s/m"),
            ("d55", "pitch", d.d55, "N.m.s/rad"),
            ("d66", "yaw", d.d66, "N.m.s/rad"),
        ];
        for (i, (n, dof, v, unit)) in damp.into_iter().enumerate() {
            t.push(
                Variable::parameter(
                    b + 5 + i as u32,
                    n,
                    &format!("Linear damping in {dof}, >= 0 (default: REMUS 100 low-speed linear damping)"),
                    v,
                )
                .unit(unit)
                .min(0.0),
            );
        }
        t
    }

    /// The model (with `k_theta = 0`), checked: inertias positive, damping finite and `>= 0`.
    pub fn parse(&self, s: &Store) -> Result<Auv5, String> {
        let r = |i: u32| s.real[(self.base + i) as usize];
        let model = Auv5 {
            m11: r(0),
            m22: r(1),
            m33: r(2),
            m55: r(3),
            m66: r(4),
            d11: r(5),
            d22: r(6),
            d33: r(7),
            d55: r(8),
            d66: r(9),
            k_theta: 0.0,
        };
        model.check()?;
        Ok(model)
    }
}
