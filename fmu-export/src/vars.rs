//! The variable table: one source of truth for get/set dispatch, the generated
//! modelDescription.xml, the documentation page and the GUID.
//!
//! A model lists its variables with explicitly pinned value references, so that
//! reordering the table never silently changes the interface. Values live in a
//! [`Store`] indexed directly by value reference, one vector per base type.

use model_description::{Causality, Initial, Variability};

/// The base type of a variable and its start value.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// `fmi2Real`
    Real(f64),
    /// `fmi2Integer`
    Integer(i32),
    /// `fmi2Boolean`
    Boolean(bool),
    /// `fmi2String`
    String(String),
}

/// Base types, used to index lookups.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Kind {
    /// `fmi2Real`
    Real,
    /// `fmi2Integer`
    Integer,
    /// `fmi2Boolean`
    Boolean,
    /// `fmi2String`
    String,
}

impl Kind {
    /// The FMI type name.
    pub fn name(self) -> &'static str {
        match self {
            Kind::Real => "Real",
            Kind::Integer => "Integer",
            Kind::Boolean => "Boolean",
            Kind::String => "String",
        }
    }
}

impl Value {
    /// The base type.
    pub fn kind(&self) -> Kind {
        match self {
            Value::Real(_) => Kind::Real,
            Value::Integer(_) => Kind::Integer,
            Value::Boolean(_) => Kind::Boolean,
            Value::String(_) => Kind::String,
        }
    }
}

/// One scalar variable of a model.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    /// Value reference, unique per base type.
    pub vr: u32,
    /// Structured name, e.g. `R[1,2]`.
    pub name: String,
    /// One sentence for tools and the documentation page.
    pub description: String,
    /// FMI causality.
    pub causality: Causality,
    /// FMI variability.
    pub variability: Variability,
    /// FMI initial (None: the standard's default for the combination).
    pub initial: Option<Initial>,
    /// Start value (its type is the variable's type). For calculated outputs it is the
    /// value before the first computation and is not written to the XML.
    pub start: Value,
    /// SI unit, e.g. `m/s2`.
    pub unit: Option<&'static str>,
    /// Minimum (Real and Integer).
    pub min: Option<f64>,
    /// Maximum (Real and Integer).
    pub max: Option<f64>,
    /// For outputs: names of the inputs this output depends on directly (direct
    /// feedthrough). Empty means none: `dependencies=""` in ModelStructure.
    pub depends_on: Vec<String>,
}

impl Variable {
    fn new(vr: u32, name: &str, description: &str, causality: Causality, start: Value) -> Self {
        let variability = match (&causality, &start) {
            (Causality::Parameter, _) => Variability::Fixed,
            (_, Value::Real(_)) => Variability::Continuous,
            _ => Variability::Discrete,
        };
        Self {
            vr,
            name: name.to_owned(),
            description: description.to_owned(),
            causality,
            variability,
            initial: None,
            start,
            unit: None,
            min: None,
            max: None,
            depends_on: Vec::new(),
        }
    }

    /// A fixed parameter (set before initialization only), initial exact.
    pub fn parameter(vr: u32, name: &str, description: &str, start: impl Into<Value>) -> Self {
        let mut v = Self::new(vr, name, description, Causality::Parameter, start.into());
        v.initial = Some(Initial::Exact);
        v
    }

    /// A tunable parameter (may also change between steps).
    pub fn tunable(vr: u32, name: &str, description: &str, start: impl Into<Value>) -> Self {
        let mut v = Self::parameter(vr, name, description, start);
        v.variability = Variability::Tunable;
        v
    }

    /// An input with its start value (held until the importer sets it).
    pub fn input(vr: u32, name: &str, description: &str, start: impl Into<Value>) -> Self {
        Self::new(vr, name, description, Causality::Input, start.into())
    }

    /// A Real output, computed by the model (initial calculated, no feedthrough unless
    /// [`Variable::feedthrough`] says otherwise).
    pub fn output(vr: u32, name: &str, description: &str) -> Self {
        let mut v = Self::new(vr, name, description, Causality::Output, Value::Real(0.0));
        v.initial = Some(Initial::Calculated);
        v
    }

    /// A discrete output of another type (start is its type's zero).
    pub fn output_of(vr: u32, name: &str, description: &str, zero: impl Into<Value>) -> Self {
        let mut v = Self::new(vr, name, description, Causality::Output, zero.into());
        v.initial = Some(Initial::Calculated);
        v
    }

    /// Sets the SI unit.
    pub fn unit(mut self, unit: &'static str) -> Self {
        self.unit = Some(unit);
        self
    }

    /// Sets the minimum.
    pub fn min(mut self, min: f64) -> Self {
        self.min = Some(min);
        self
    }

    /// Sets the maximum.
    pub fn max(mut self, max: f64) -> Self {
        self.max = Some(max);
        self
    }

    /// Declares the inputs this output depends on directly.
    pub fn feedthrough<S: AsRef<str>>(mut self, inputs: &[S]) -> Self {
        self.depends_on = inputs.iter().map(|s| s.as_ref().to_owned()).collect();
        self
    }

    /// The effective `initial` (explicit, or the standard's default).
    pub fn effective_initial(&self) -> Option<Initial> {
        self.initial
            .or_else(|| model_description::default_initial(self.causality, self.variability))
    }

    /// Whether the start value is part of the interface (written to the XML).
    pub fn has_start(&self) -> bool {
        self.causality == Causality::Input || matches!(self.effective_initial(), Some(Initial::Exact | Initial::Approx))
    }
}

impl From<f64> for Value {
    fn from(v: f64) -> Self {
        Value::Real(v)
    }
}
impl From<i32> for Value {
    fn from(v: i32) -> Self {
        Value::Integer(v)
    }
}
impl From<bool> for Value {
    fn from(v: bool) -> Self {
        Value::Boolean(v)
    }
}
impl From<&str> for Value {
    fn from(v: &str) -> Self {
        Value::String(v.to_owned())
    }
}

/// Names `base[1]..base[n]` with value references `vr..vr+n`.
pub fn vector(vr: u32, base: &str, n: u32, f: impl Fn(u32, &str, usize) -> Variable) -> Vec<Variable> {
    (0..n)
        .map(|i| f(vr + i, &format!("{base}[{}]", i + 1), i as usize))
        .collect()
}

/// Names `base[i,j]` (row-major, 1-based) with value references `vr + 3(i-1) + (j-1)`.
pub fn matrix3(vr: u32, base: &str, f: impl Fn(u32, &str, usize, usize) -> Variable) -> Vec<Variable> {
    let mut out = Vec::with_capacity(9);
    for i in 0..3u32 {
        for j in 0..3u32 {
            out.push(f(
                vr + 3 * i + j,
                &format!("{base}[{},{}]", i + 1, j + 1),
                i as usize,
                j as usize,
            ));
        }
    }
    out
}

/// Current values of every variable, indexed by value reference per base type.
///
/// Models read parameters and inputs and write outputs here directly, e.g.
/// `s.real[M]`; slots of value references that no variable uses stay unused.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Store {
    /// `fmi2Real` values by value reference.
    pub real: Vec<f64>,
    /// `fmi2Integer` values by value reference.
    pub integer: Vec<i32>,
    /// `fmi2Boolean` values by value reference.
    pub boolean: Vec<bool>,
    /// `fmi2String` values by value reference.
    pub string: Vec<String>,
}

impl Store {
    /// Three consecutive reals starting at `vr` as a vector.
    pub fn vec3(&self, vr: u32) -> [f64; 3] {
        let i = vr as usize;
        [self.real[i], self.real[i + 1], self.real[i + 2]]
    }

    /// Writes three consecutive reals starting at `vr`.
    pub fn set_vec3(&mut self, vr: u32, v: [f64; 3]) {
        let i = vr as usize;
        self.real[i..i + 3].copy_from_slice(&v);
    }

    /// Nine consecutive reals starting at `vr` as a row-major 3x3 matrix.
    pub fn mat3(&self, vr: u32) -> [[f64; 3]; 3] {
        let i = vr as usize;
        let r = &self.real[i..i + 9];
        [[r[0], r[1], r[2]], [r[3], r[4], r[5]], [r[6], r[7], r[8]]]
    }

    /// The Real parameter at `vr` when it is finite and `> 0`; otherwise a message naming
    /// the parameter `name` and its value (for `initialize` errors).
    pub fn positive(&self, vr: u32, name: &str) -> Result<f64, String> {
        let x = self.real[vr as usize];
        if x > 0.0 && x.is_finite() {
            Ok(x)
        } else {
            Err(format!("parameter {name} = {x} must be positive"))
        }
    }

    /// The Real parameter at `vr` when it is finite and `>= 0`; otherwise a message naming it.
    pub fn non_negative(&self, vr: u32, name: &str) -> Result<f64, String> {
        let x = self.real[vr as usize];
        if x >= 0.0 && x.is_finite() {
            Ok(x)
        } else {
            Err(format!("parameter {name} = {x} must be >= 0"))
        }
    }

    /// Writes a row-major 3x3 matrix to nine consecutive reals starting at `vr`.
    pub fn set_mat3(&mut self, vr: u32, m: [[f64; 3]; 3]) {
        let i = vr as usize;
        for (k, row) in m.iter().enumerate() {
            self.real[i + 3 * k..i + 3 * k + 3].copy_from_slice(row);
        }
    }
}

/// The states of the FMI 2.0 state machine in which a variable may be set (FMI 2.0.4 section
/// 4.2.4, table of allowed calls and the conditions on causality, variability and initial),
/// as bits: [`Settable::INSTANTIATED`], [`Settable::INITIALIZATION_MODE`],
/// [`Settable::STEP_COMPLETE`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Settable(u8);

impl Settable {
    /// In Instantiated: inputs and variables with initial exact or approx.
    pub const INSTANTIATED: u8 = 1;
    /// In Initialization Mode: inputs and variables with initial exact.
    pub const INITIALIZATION_MODE: u8 = 2;
    /// In Step Complete: inputs and tunable parameters.
    pub const STEP_COMPLETE: u8 = 4;

    /// The states in which `v` may be set (never a constant).
    pub fn of(v: &Variable) -> Settable {
        if v.variability == Variability::Constant {
            return Settable(0);
        }
        let init = v.effective_initial();
        let input = v.causality == Causality::Input;
        let mut bits = 0;
        if input || matches!(init, Some(Initial::Exact | Initial::Approx)) {
            bits |= Self::INSTANTIATED;
        }
        if input || init == Some(Initial::Exact) {
            bits |= Self::INITIALIZATION_MODE;
        }
        if input || (v.causality == Causality::Parameter && v.variability == Variability::Tunable) {
            bits |= Self::STEP_COMPLETE;
        }
        Settable(bits)
    }

    /// Whether any of the state bits `state` is set.
    #[inline]
    pub fn contains(self, state: u8) -> bool {
        self.0 & state != 0
    }
}

/// Index of a variable in the table, per value reference of one base type.
#[derive(Debug, Clone, Default)]
struct Lookup(Vec<u32>);

const NONE: u32 = u32::MAX;

impl Lookup {
    fn get(&self, vr: u32) -> Option<usize> {
        match self.0.get(vr as usize) {
            Some(&i) if i != NONE => Some(i as usize),
            _ => None,
        }
    }
    fn insert(&mut self, vr: u32, idx: usize) -> bool {
        let vr = vr as usize;
        if self.0.len() <= vr {
            self.0.resize(vr + 1, NONE);
        }
        if self.0[vr] != NONE {
            return false;
        }
        self.0[vr] = idx as u32;
        true
    }
    fn len(&self) -> usize {
        self.0.len()
    }
}

/// The checked variable table of a model.
#[derive(Debug, Clone)]
pub struct Table {
    vars: Vec<Variable>,
    /// Per variable (table order): in which states `fmi2Set*` may set it ([`Settable`]).
    settable: Vec<Settable>,
    real_outputs: Vec<(u32, usize)>,
    real_output_runs: Vec<std::ops::Range<usize>>,
    real: Lookup,
    integer: Lookup,
    boolean: Lookup,
    string: Lookup,
}

/// Largest value reference a model may use (the store is indexed by it).
pub const MAX_VR: u32 = 1 << 16;

impl Table {
    /// Checks and indexes a model's variables: unique names, unique value references
    /// per type, legal causality/variability/initial combinations, finite start values,
    /// feedthrough naming existing inputs.
    pub fn new(vars: Vec<Variable>) -> Result<Self, String> {
        let mut t = Table {
            vars: Vec::new(),
            settable: Vec::new(),
            real_outputs: Vec::new(),
            real_output_runs: Vec::new(),
            real: Lookup::default(),
            integer: Lookup::default(),
            boolean: Lookup::default(),
            string: Lookup::default(),
        };
        let mut names = std::collections::BTreeSet::new();
        for (idx, v) in vars.iter().enumerate() {
            if v.vr >= MAX_VR {
                return Err(format!("variable '{}': value reference {} >= {MAX_VR}", v.name, v.vr));
            }
            if !names.insert(v.name.clone()) {
                return Err(format!("variable name '{}' used twice", v.name));
            }
            if !model_description::is_valid_combination(v.causality, v.variability) {
                return Err(format!(
                    "variable '{}': causality {:?} with variability {:?} is not allowed",
                    v.name, v.causality, v.variability
                ));
            }
            if let Some(init) = v.initial
                && !model_description::allowed_initials(v.causality, v.variability).contains(&init)
            {
                return Err(format!("variable '{}': initial {init:?} is not allowed", v.name));
            }
            if let Value::Real(x) = v.start
                && !x.is_finite()
            {
                return Err(format!("variable '{}': start value {x} is not finite", v.name));
            }
            let ok = match v.start.kind() {
                Kind::Real => t.real.insert(v.vr, idx),
                Kind::Integer => t.integer.insert(v.vr, idx),
                Kind::Boolean => t.boolean.insert(v.vr, idx),
                Kind::String => t.string.insert(v.vr, idx),
            };
            if !ok {
                return Err(format!(
                    "variable '{}': {} value reference {} used twice",
                    v.name,
                    v.start.kind().name(),
                    v.vr
                ));
            }
        }
        for v in &vars {
            if !v.depends_on.is_empty() && v.causality != Causality::Output {
                return Err(format!("variable '{}': only outputs have feedthrough", v.name));
            }
            for d in &v.depends_on {
                match vars.iter().find(|w| &w.name == d) {
                    Some(w) if w.causality == Causality::Input => {}
                    Some(_) => {
                        return Err(format!("output '{}' depends on '{d}', which is not an input", v.name));
                    }
                    None => return Err(format!("output '{}' depends on unknown '{d}'", v.name)),
                }
            }
        }
        t.real_outputs = vars
            .iter()
            .enumerate()
            .filter(|(_, v)| v.causality == Causality::Output && v.start.kind() == Kind::Real)
            .map(|(i, v)| (v.vr, i))
            .collect();
        let mut vrs: Vec<usize> = t.real_outputs.iter().map(|&(vr, _)| vr as usize).collect();
        vrs.sort_unstable();
        for vr in vrs {
            match t.real_output_runs.last_mut() {
                Some(r) if r.end == vr => r.end = vr + 1,
                _ => t.real_output_runs.push(vr..vr + 1),
            }
        }
        t.settable = vars.iter().map(Settable::of).collect();
        t.vars = vars;
        Ok(t)
    }

    /// All variables in table order (the order of ModelVariables).
    pub fn variables(&self) -> &[Variable] {
        &self.vars
    }

    /// Value references and table indices of the Real outputs.
    pub fn real_outputs(&self) -> &[(u32, usize)] {
        &self.real_outputs
    }

    /// The Real outputs' value references as runs of consecutive values (checked for
    /// finiteness after every step, a slice at a time).
    pub fn real_output_runs(&self) -> &[std::ops::Range<usize>] {
        &self.real_output_runs
    }

    /// The variable of base type `kind` with value reference `vr`, and the states in which it
    /// may be set (computed once, when the table is built: `fmi2SetReal` asks for every value).
    pub fn get_settable(&self, kind: Kind, vr: u32) -> Option<(&Variable, Settable)> {
        let l = match kind {
            Kind::Real => &self.real,
            Kind::Integer => &self.integer,
            Kind::Boolean => &self.boolean,
            Kind::String => &self.string,
        };
        l.get(vr).map(|i| (&self.vars[i], self.settable[i]))
    }

    /// The variable of base type `kind` with value reference `vr`.
    pub fn get(&self, kind: Kind, vr: u32) -> Option<&Variable> {
        let l = match kind {
            Kind::Real => &self.real,
            Kind::Integer => &self.integer,
            Kind::Boolean => &self.boolean,
            Kind::String => &self.string,
        };
        l.get(vr).map(|i| &self.vars[i])
    }

    /// The variable named `name`.
    pub fn by_name(&self, name: &str) -> Option<&Variable> {
        self.vars.iter().find(|v| v.name == name)
    }

    /// A store holding every variable's start value.
    pub fn start_store(&self) -> Store {
        let mut s = Store {
            real: vec![0.0; self.real.len()],
            integer: vec![0; self.integer.len()],
            boolean: vec![false; self.boolean.len()],
            string: vec![String::new(); self.string.len()],
        };
        for v in &self.vars {
            let i = v.vr as usize;
            match &v.start {
                Value::Real(x) => s.real[i] = *x,
                Value::Integer(x) => s.integer[i] = *x,
                Value::Boolean(x) => s.boolean[i] = *x,
                Value::String(x) => s.string[i].clone_from(x),
            }
        }
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table() -> Vec<Variable> {
        let mut v = vec![
            Variable::parameter(0, "m", "mass", 1.0).unit("kg"),
            Variable::input(1, "u", "input", 0.0),
            Variable::output(2, "y", "output").feedthrough(&["u"]),
            Variable::parameter(0, "n", "count", 3),
        ];
        v.extend(vector(10, "p", 3, |vr, name, _| {
            Variable::output(vr, name, "position").unit("m")
        }));
        v
    }

    #[test]
    fn lookup_by_type_and_vr() {
        let t = Table::new(table()).unwrap();
        assert_eq!(t.get(Kind::Real, 0).unwrap().name, "m");
        assert_eq!(t.get(Kind::Integer, 0).unwrap().name, "n");
        assert_eq!(t.get(Kind::Real, 12).unwrap().name, "p[3]");
        assert!(t.get(Kind::Real, 5).is_none());
        assert!(t.get(Kind::Real, 13).is_none());
        assert!(t.get(Kind::Boolean, 0).is_none());
        let s = t.start_store();
        assert_eq!(s.real[0], 1.0);
        assert_eq!(s.integer[0], 3);
    }

    #[test]
    fn rejects_duplicates_and_bad_feedthrough() {
        let mut v = table();
        v.push(Variable::input(1, "w", "dup vr", 0.0));
        assert!(Table::new(v).unwrap_err().contains("used twice"));
        let mut v = table();
        v.push(Variable::input(40, "u", "dup name", 0.0));
        assert!(Table::new(v).unwrap_err().contains("name 'u'"));
        let mut v = table();
        v.push(Variable::output(41, "z", "bad").feedthrough(&["m"]));
        assert!(Table::new(v).unwrap_err().contains("not an input"));
        let mut v = table();
        v.push(Variable::parameter(42, "k", "nan", f64::NAN));
        assert!(Table::new(v).unwrap_err().contains("not finite"));
    }

    /// FMI 2.0.4 section 4.2.4: which variables fmi2Set* may set in each state.
    #[test]
    fn settable_states_follow_the_standard() {
        let (i, m, c) = (
            Settable::INSTANTIATED,
            Settable::INITIALIZATION_MODE,
            Settable::STEP_COMPLETE,
        );
        let cases = [
            (Variable::parameter(0, "fixed", "", 1.0), [true, true, false]),
            (Variable::tunable(0, "tunable", "", 1.0), [true, true, true]),
            (Variable::input(0, "u", "", 0.0), [true, true, true]),
            (Variable::output(0, "y", ""), [false, false, false]),
        ];
        for (v, want) in cases {
            let s = Settable::of(&v);
            assert_eq!([s.contains(i), s.contains(m), s.contains(c)], want, "{}", v.name);
            assert!(!s.contains(0), "no state is the empty set");
        }
        let mut constant = Variable::parameter(0, "k", "", 1.0);
        constant.variability = Variability::Constant;
        assert_eq!(Settable::of(&constant), Settable::default());
    }

    #[test]
    fn matrix_names_row_major() {
        let m = matrix3(100, "R", |vr, name, _, _| Variable::output(vr, name, "R"));
        assert_eq!(m[1].name, "R[1,2]");
        assert_eq!(m[1].vr, 101);
        assert_eq!(m[3].name, "R[2,1]");
        assert_eq!(m[8].vr, 108);
    }
}
