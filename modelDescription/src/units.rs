//! Ready-made `<Unit>` definitions for the units the Tern models use.

use std::f64::consts::PI;

use crate::types::{BaseUnit, ModelDescription, SimpleTypeKind, Unit, VariableKind};

/// Exponents in the order kg, m, s, A, K, mol, cd, rad.
type Exponents = [i32; 8];

/// (name, exponents, factor, offset) of every unit [`si_unit`] knows.
const KNOWN: &[(&str, Exponents, f64, f64)] = &[
    // base units
    ("kg", [1, 0, 0, 0, 0, 0, 0, 0], 1.0, 0.0),
    ("m", [0, 1, 0, 0, 0, 0, 0, 0], 1.0, 0.0),
    ("s", [0, 0, 1, 0, 0, 0, 0, 0], 1.0, 0.0),
    ("A", [0, 0, 0, 1, 0, 0, 0, 0], 1.0, 0.0),
    ("K", [0, 0, 0, 0, 1, 0, 0, 0], 1.0, 0.0),
    ("mol", [0, 0, 0, 0, 0, 1, 0, 0], 1.0, 0.0),
    ("cd", [0, 0, 0, 0, 0, 0, 1, 0], 1.0, 0.0),
    ("rad", [0, 0, 0, 0, 0, 0, 0, 1], 1.0, 0.0),
    // kinematics
    ("m/s", [0, 1, -1, 0, 0, 0, 0, 0], 1.0, 0.0),
    ("m/s2", [0, 1, -2, 0, 0, 0, 0, 0], 1.0, 0.0),
    ("m/s3", [0, 1, -3, 0, 0, 0, 0, 0], 1.0, 0.0),
    ("m/s4", [0, 1, -4, 0, 0, 0, 0, 0], 1.0, 0.0),
    ("rad/s", [0, 0, -1, 0, 0, 0, 0, 1], 1.0, 0.0),
    ("rad/s2", [0, 0, -2, 0, 0, 0, 0, 1], 1.0, 0.0),
    ("1/s", [0, 0, -1, 0, 0, 0, 0, 0], 1.0, 0.0),
    ("1/s2", [0, 0, -2, 0, 0, 0, 0, 0], 1.0, 0.0),
    ("1/s3", [0, 0, -3, 0, 0, 0, 0, 0], 1.0, 0.0),
    ("1/m", [0, -1, 0, 0, 0, 0, 0, 0], 1.0, 0.0),
    ("rad/m", [0, -1, 0, 0, 0, 0, 0, 1], 1.0, 0.0),
    ("rad/(m.s)", [0, -1, -1, 0, 0, 0, 0, 1], 1.0, 0.0),
    // path geometry: curvature derivative d(kappa)/ds, helix climb per rad of turn
    ("1/m2", [0, -2, 0, 0, 0, 0, 0, 0], 1.0, 0.0),
    ("m/rad", [0, 1, 0, 0, 0, 0, 0, -1], 1.0, 0.0),
    ("m.s", [0, 1, 1, 0, 0, 0, 0, 0], 1.0, 0.0),
    ("Hz", [0, 0, -1, 0, 0, 0, 0, 0], 1.0, 0.0),
    ("m2", [0, 2, 0, 0, 0, 0, 0, 0], 1.0, 0.0),
    ("m2/s2", [0, 2, -2, 0, 0, 0, 0, 0], 1.0, 0.0),
    ("m3", [0, 3, 0, 0, 0, 0, 0, 0], 1.0, 0.0),
    ("m3/s", [0, 3, -1, 0, 0, 0, 0, 0], 1.0, 0.0),
    // mechanics: N = kg.m.s-2
    ("N", [1, 1, -2, 0, 0, 0, 0, 0], 1.0, 0.0),
    ("N.m", [1, 2, -2, 0, 0, 0, 0, 0], 1.0, 0.0),
    ("N/s", [1, 1, -3, 0, 0, 0, 0, 0], 1.0, 0.0),
    ("J", [1, 2, -2, 0, 0, 0, 0, 0], 1.0, 0.0),
    ("W", [1, 2, -3, 0, 0, 0, 0, 0], 1.0, 0.0),
    ("Pa", [1, -1, -2, 0, 0, 0, 0, 0], 1.0, 0.0),
    ("kg.m2", [1, 2, 0, 0, 0, 0, 0, 0], 1.0, 0.0),
    ("kg.m", [1, 1, 0, 0, 0, 0, 0, 0], 1.0, 0.0),
    ("kg/m3", [1, -3, 0, 0, 0, 0, 0, 0], 1.0, 0.0),
    ("N/m", [1, 0, -2, 0, 0, 0, 0, 0], 1.0, 0.0),
    ("N.s/m", [1, 0, -1, 0, 0, 0, 0, 0], 1.0, 0.0),
    ("N.s2/m2", [1, -1, 0, 0, 0, 0, 0, 0], 1.0, 0.0),
    ("s/m", [0, -1, 1, 0, 0, 0, 0, 0], 1.0, 0.0),
    ("N.m.s/rad", [1, 2, -1, 0, 0, 0, 0, -1], 1.0, 0.0),
    ("N.m/rad", [1, 2, -2, 0, 0, 0, 0, -1], 1.0, 0.0),
    // rotor coefficients: thrust = kT * omega^2, torque = kQ * omega^2
    ("N.s2/rad2", [1, 1, 0, 0, 0, 0, 0, -2], 1.0, 0.0),
    ("N.m.s2/rad2", [1, 2, 0, 0, 0, 0, 0, -2], 1.0, 0.0),
    // electrics: V = W/A = kg.m2.s-3.A-1
    ("V", [1, 2, -3, -1, 0, 0, 0, 0], 1.0, 0.0),
    ("Ohm", [1, 2, -3, -2, 0, 0, 0, 0], 1.0, 0.0),
    // non-SI units with a factor / offset to their SI base
    ("deg", [0, 0, 0, 0, 0, 0, 0, 1], PI / 180.0, 0.0),
    ("rpm", [0, 0, -1, 0, 0, 0, 0, 1], 2.0 * PI / 60.0, 0.0),
    ("degC", [0, 0, 0, 0, 1, 0, 0, 0], 1.0, 273.15),
];

/// A `<Unit>` definition (with `<BaseUnit>`, without display units) for a
/// unit name in Modelica notation, or `None` for a name this crate does not
/// know.
///
/// Known names: the base units `kg m s A K mol cd rad`, `m/s m/s2 m/s3 m/s4
/// rad/s rad/s2 1/s 1/s2 1/s3 1/m 1/m2 m/rad m.s Hz m2 m3 m3/s N N.m N/s J W Pa kg.m2 kg/m3 N/m N.s/m N.m.s/rad
/// N.m/rad N.s2/rad2 N.m.s2/rad2 kg.m N.s2/m2 s/m V Ohm`, and the scaled units `deg` (rad, factor
/// pi/180), `rpm` (rad/s, factor 2 pi/60) and `degC` (K, offset 273.15).
/// Dimensionless variables carry no unit, so `"1"` is not known.
pub fn si_unit(name: &str) -> Option<Unit> {
    let (name, e, factor, offset) = KNOWN.iter().find(|(n, ..)| *n == name)?;
    Some(Unit {
        name: (*name).to_owned(),
        base_unit: Some(BaseUnit {
            kg: e[0],
            m: e[1],
            s: e[2],
            a: e[3],
            k: e[4],
            mol: e[5],
            cd: e[6],
            rad: e[7],
            factor: *factor,
            offset: *offset,
        }),
        display_units: Vec::new(),
    })
}

/// The names [`si_unit`] knows.
pub fn si_unit_names() -> impl Iterator<Item = &'static str> {
    KNOWN.iter().map(|(n, ..)| *n)
}

impl ModelDescription {
    /// Adds an [`si_unit`] definition for every unit referenced by a Real
    /// variable or Real type definition that `unit_definitions` does not
    /// define yet, in order of first use. Returns the referenced names that
    /// are neither defined nor known to [`si_unit`] (nothing is added for
    /// those).
    pub fn fill_unit_definitions(&mut self) -> Vec<String> {
        let mut used: Vec<String> = Vec::new();
        let types = self.type_definitions.iter().filter_map(|t| match &t.kind {
            SimpleTypeKind::Real(r) => r.unit.clone(),
            _ => None,
        });
        let vars = self.model_variables.iter().filter_map(|v| match &v.kind {
            VariableKind::Real(r) => r.unit.clone(),
            _ => None,
        });
        for name in types.chain(vars) {
            if !used.contains(&name) {
                used.push(name);
            }
        }
        let mut unknown = Vec::new();
        for name in used {
            if self.unit(&name).is_some() {
                continue;
            }
            match si_unit(&name) {
                Some(unit) => self.unit_definitions.push(unit),
                None => unknown.push(name),
            }
        }
        unknown
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::types::{RealAttributes, ScalarVariable};

    /// (kg, m, s, A, K, mol, cd, rad) of a unit, for compact assertions.
    fn dims(name: &str) -> Exponents {
        let b = si_unit(name)
            .and_then(|u| u.base_unit)
            .unwrap_or_else(|| panic!("unit {name} unknown"));
        [b.kg, b.m, b.s, b.a, b.k, b.mol, b.cd, b.rad]
    }

    fn factor(name: &str) -> (f64, f64) {
        let b = si_unit(name).and_then(|u| u.base_unit).expect("known unit");
        (b.factor, b.offset)
    }

    #[test]
    fn base_units() {
        assert_eq!(dims("kg"), [1, 0, 0, 0, 0, 0, 0, 0]);
        assert_eq!(dims("m"), [0, 1, 0, 0, 0, 0, 0, 0]);
        assert_eq!(dims("s"), [0, 0, 1, 0, 0, 0, 0, 0]);
        assert_eq!(dims("A"), [0, 0, 0, 1, 0, 0, 0, 0]);
        assert_eq!(dims("K"), [0, 0, 0, 0, 1, 0, 0, 0]);
        assert_eq!(dims("mol"), [0, 0, 0, 0, 0, 1, 0, 0]);
        assert_eq!(dims("cd"), [0, 0, 0, 0, 0, 0, 1, 0]);
        assert_eq!(dims("rad"), [0, 0, 0, 0, 0, 0, 0, 1]);
    }

    #[test]
    fn kinematic_units() {
        assert_eq!(dims("m/s"), [0, 1, -1, 0, 0, 0, 0, 0]);
        assert_eq!(dims("m/s2"), [0, 1, -2, 0, 0, 0, 0, 0]);
        // jerk and snap
        assert_eq!(dims("m/s3"), [0, 1, -3, 0, 0, 0, 0, 0]);
        assert_eq!(dims("m/s4"), [0, 1, -4, 0, 0, 0, 0, 0]);
        assert_eq!(dims("rad/s"), [0, 0, -1, 0, 0, 0, 0, 1]);
        assert_eq!(dims("rad/s2"), [0, 0, -2, 0, 0, 0, 0, 1]);
        assert_eq!(dims("1/s"), [0, 0, -1, 0, 0, 0, 0, 0]);
        // second derivative of a unit vector
        assert_eq!(dims("1/s2"), [0, 0, -2, 0, 0, 0, 0, 0]);
        // integral-gain and integrated-position units (controllers with integral action)
        assert_eq!(dims("1/s3"), [0, 0, -3, 0, 0, 0, 0, 0]);
        assert_eq!(dims("1/m"), [0, -1, 0, 0, 0, 0, 0, 0]);
        assert_eq!(dims("rad/m"), [0, -1, 0, 0, 0, 0, 0, 1]);
        assert_eq!(dims("rad/(m.s)"), [0, -1, -1, 0, 0, 0, 0, 1]);
        assert_eq!(dims("1/m2"), [0, -2, 0, 0, 0, 0, 0, 0]);
        assert_eq!(dims("m/rad"), [0, 1, 0, 0, 0, 0, 0, -1]);
        assert_eq!(dims("m.s"), [0, 1, 1, 0, 0, 0, 0, 0]);
        assert_eq!(dims("Hz"), [0, 0, -1, 0, 0, 0, 0, 0]);
        assert_eq!(dims("m2"), [0, 2, 0, 0, 0, 0, 0, 0]);
        assert_eq!(dims("m2/s2"), [0, 2, -2, 0, 0, 0, 0, 0]);
        assert_eq!(dims("m3"), [0, 3, 0, 0, 0, 0, 0, 0]);
        assert_eq!(dims("m3/s"), [0, 3, -1, 0, 0, 0, 0, 0]);
    }

    #[test]
    fn mechanical_units() {
        // N = kg m s^-2
        assert_eq!(dims("N"), [1, 1, -2, 0, 0, 0, 0, 0]);
        // N/s = kg m s^-3 (thrust rate)
        assert_eq!(dims("N/s"), [1, 1, -3, 0, 0, 0, 0, 0]);
        // N.m = J = kg m^2 s^-2
        assert_eq!(dims("N.m"), [1, 2, -2, 0, 0, 0, 0, 0]);
        assert_eq!(dims("J"), [1, 2, -2, 0, 0, 0, 0, 0]);
        // W = J/s
        assert_eq!(dims("W"), [1, 2, -3, 0, 0, 0, 0, 0]);
        // Pa = N/m^2
        assert_eq!(dims("Pa"), [1, -1, -2, 0, 0, 0, 0, 0]);
        assert_eq!(dims("kg.m2"), [1, 2, 0, 0, 0, 0, 0, 0]);
        assert_eq!(dims("kg/m3"), [1, -3, 0, 0, 0, 0, 0, 0]);
        // N/m = kg s^-2
        assert_eq!(dims("N/m"), [1, 0, -2, 0, 0, 0, 0, 0]);
        // N.s/m = kg s^-1
        assert_eq!(dims("N.s/m"), [1, 0, -1, 0, 0, 0, 0, 0]);
        // marine damping and inertia: quadratic drag N per (m/s)^2 = kg/m, decay rate per speed,
        // added-mass coupling kg.m
        assert_eq!(dims("N.s2/m2"), [1, -1, 0, 0, 0, 0, 0, 0]);
        assert_eq!(dims("s/m"), [0, -1, 1, 0, 0, 0, 0, 0]);
        assert_eq!(dims("kg.m"), [1, 1, 0, 0, 0, 0, 0, 0]);
        // N.m.s/rad = kg m^2 s^-1 rad^-1
        assert_eq!(dims("N.m.s/rad"), [1, 2, -1, 0, 0, 0, 0, -1]);
        // N.m/rad = kg m^2 s^-2 rad^-1 (angular stiffness)
        assert_eq!(dims("N.m/rad"), [1, 2, -2, 0, 0, 0, 0, -1]);
        // N per (rad/s)^2 = kg m s^-2 s^2 rad^-2 = kg m rad^-2
        assert_eq!(dims("N.s2/rad2"), [1, 1, 0, 0, 0, 0, 0, -2]);
        // N.m per (rad/s)^2 = kg m^2 rad^-2
        assert_eq!(dims("N.m.s2/rad2"), [1, 2, 0, 0, 0, 0, 0, -2]);
    }

    #[test]
    fn electrical_units() {
        assert_eq!(dims("V"), [1, 2, -3, -1, 0, 0, 0, 0]);
        assert_eq!(dims("Ohm"), [1, 2, -3, -2, 0, 0, 0, 0]);
    }

    #[test]
    fn scaled_units() {
        assert_eq!(dims("deg"), [0, 0, 0, 0, 0, 0, 0, 1]);
        assert_eq!(factor("deg"), (PI / 180.0, 0.0));
        assert_eq!(dims("rpm"), [0, 0, -1, 0, 0, 0, 0, 1]);
        assert_eq!(factor("rpm"), (PI / 30.0, 0.0));
        assert_eq!(dims("degC"), [0, 0, 0, 0, 1, 0, 0, 0]);
        assert_eq!(factor("degC"), (1.0, 273.15));
        // Unscaled units keep the defaults.
        assert_eq!(factor("N"), (1.0, 0.0));
    }

    #[test]
    fn unknown_and_dimensionless_names() {
        assert!(si_unit("1").is_none());
        assert!(si_unit("furlong").is_none());
        assert!(si_unit("").is_none());
        assert_eq!(si_unit("m").map(|u| u.name), Some("m".to_owned()));
    }

    #[test]
    fn names_are_unique() {
        let names: Vec<_> = si_unit_names().collect();
        for (i, n) in names.iter().enumerate() {
            assert!(!names[..i].contains(n), "{n} listed twice");
        }
    }

    #[test]
    fn fill_unit_definitions_adds_missing_units_once() {
        let real = |name: &str, unit: Option<&str>| ScalarVariable {
            name: name.to_owned(),
            value_reference: 0,
            description: None,
            causality: Default::default(),
            variability: Default::default(),
            initial: None,
            can_handle_multiple_set_per_time_instant: None,
            kind: VariableKind::Real(RealAttributes {
                unit: unit.map(str::to_owned),
                ..Default::default()
            }),
        };
        let mut md = ModelDescription {
            unit_definitions: vec![si_unit("m").expect("known")],
            model_variables: vec![
                real("x", Some("m")),
                real("v", Some("m/s")),
                real("v2", Some("m/s")),
                real("k", None),
                real("q", Some("furlong")),
            ],
            ..Default::default()
        };
        let unknown = md.fill_unit_definitions();
        assert_eq!(unknown, vec!["furlong".to_owned()]);
        let names: Vec<_> = md.unit_definitions.iter().map(|u| u.name.as_str()).collect();
        assert_eq!(names, ["m", "m/s"]);
    }
}
