//! The diagonal model parameters `m11, m22, m33, m55, m66, d11, d22, d33, d55, d66` as a shared
//! parameter block: the `auv5` plant and the controllers that use its model (e.g.
//! `line_tracking`) declare the same variables, each at its own value references.

use fmu_export::{Store, Variable};
use marine::reduced::Auv5;

/// The block's variables, one declaration each, at value references relative to the base.
mod block {
    use marine::reduced::Auv5;

    fmu_export::variables! {
        M11 = 0: parameter Real "m11" = Auv5::remus100().m11,
            "Inertia in surge including added mass (default: REMUS 100, diagonal of M_RB + M_A about CO)",
            unit "kg", min 1e-9;
        M22 = 1: parameter Real "m22" = Auv5::remus100().m22,
            "Inertia in sway including added mass (default: REMUS 100, diagonal of M_RB + M_A about CO)",
            unit "kg", min 1e-9;
        M33 = 2: parameter Real "m33" = Auv5::remus100().m33,
            "Inertia in heave including added mass (default: REMUS 100, diagonal of M_RB + M_A about CO)",
            unit "kg", min 1e-9;
        M55 = 3: parameter Real "m55" = Auv5::remus100().m55,
            "Inertia in pitch including added mass (default: REMUS 100, diagonal of M_RB + M_A about CO)",
            unit "kg.m2", min 1e-9;
        M66 = 4: parameter Real "m66" = Auv5::remus100().m66,
            "Inertia in yaw including added mass (default: REMUS 100, diagonal of M_RB + M_A about CO)",
            unit "kg.m2", min 1e-9;
        D11 = 5: parameter Real "d11" = Auv5::remus100().d11,
            "Linear damping in surge, >= 0 (default: REMUS 100 low-speed linear damping)", unit "N.s/m", min 0.0;
        D22 = 6: parameter Real "d22" = Auv5::remus100().d22,
            "Linear damping in sway, >= 0 (default: REMUS 100 low-speed linear damping)", unit "N.s/m", min 0.0;
        D33 = 7: parameter Real "d33" = Auv5::remus100().d33,
            "Linear damping in heave, >= 0 (default: REMUS 100 low-speed linear damping)", unit "N.s/m", min 0.0;
        D55 = 8: parameter Real "d55" = Auv5::remus100().d55,
            "Linear damping in pitch, >= 0 (default: REMUS 100 low-speed linear damping)", unit "N.m.s/rad",
            min 0.0;
        D66 = 9: parameter Real "d66" = Auv5::remus100().d66,
            "Linear damping in yaw, >= 0 (default: REMUS 100 low-speed linear damping)", unit "N.m.s/rad",
            min 0.0;
    }
}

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
        block::table()
            .into_iter()
            .map(|mut v| {
                v.vr += self.base;
                v
            })
            .collect()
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
