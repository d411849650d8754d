//! One declaration per variable: the [`variables!`](crate::variables) macro.
//!
//! A model declares each variable once, on one line: its pinned value reference, causality,
//! base type, name (with `[n]` or `[n, m]` for a vector or a row-major matrix), start value,
//! description and options (unit, range, direct feedthrough). From that line come
//!
//! - `vr::NAME`, the value reference as a `u32` (the first element's for an array);
//! - `var::NAME`, a typed handle ([`Var`]) read and written with [`Store::get`] and
//!   [`Store::set`] (`f64`, `i32`, `bool`, `String`, `[f64; n]`, `[[f64; m]; n]`, ...);
//! - `table()`, the variable table in declaration order, which is the order of
//!   ModelVariables in modelDescription.xml.
//!
//! ```
//! fmu_export::variables! {
//!     M = 0: parameter Real "m" = 1.0, "Mass", unit "kg", min 0.0;
//!     U = 1: input Real "u"[3] = 0.0, "Force, NED, {axis}", unit "N";
//!     A = 10: output Real "a"[3], "Acceleration u/m, NED, {axis}", unit "m/s2", feeds &["u"];
//!     N = 0: parameter Integer "n" = 3, "Count", min 1.0;
//! }
//! let t = table();
//! assert_eq!(t[2].name, "u[2]");
//! assert_eq!(t[2].vr, vr::U + 1);
//! assert_eq!(t[2].description, "Force, NED, east (world y)");
//! assert_eq!(t[4].depends_on, ["u[1]", "u[2]", "u[3]"]);
//! let mut s = fmu_export::Table::new(t).unwrap().start_store();
//! s.set(var::U, [1.0, 2.0, 3.0]);
//! assert_eq!(s.get(var::U)[1], 2.0);
//! assert_eq!(s.get(var::N), 3);
//! ```
//!
//! The grammar of one line (`;` ends it):
//!
//! ```text
//! NAME = vr: causality Type "name"[dims] = start, description, option value, ...;
//! use [NAME = vr, ...] expression;
//! ```
//!
//! - causality: `parameter` (fixed), `tunable`, `input`, `output`; Type: `Real`, `Integer`,
//!   `Boolean`, `String`. Parameters and inputs need `= start`; outputs start at their type's
//!   zero. An array's start is one value for every element or an array of the same shape.
//! - the description of an array element replaces `{i}` and `{j}` (1-based row and column),
//!   `{axis}` (the NED world axis of row i, [`AXES`]), `{body}` (the FRD body axis, [`BODY`])
//!   and `{label}` (the `labels` option's entry for the element);
//! - options: `unit "m/s"`, `min x`, `max x`, `feeds &["p", "v[3]"]` (inputs the output
//!   depends on directly: a name stands for the input of that name or every element of that
//!   array, in the order given; `{i}`, `{j}` as in descriptions, so `feeds &["u[{i}]"]` makes
//!   element i depend on `u[i]` only), `labels &["w", "x", "y", "z"]`, `units &["m/s", "m/s",
//!   "rad/s"]` (one unit per element, `""` for none);
//! - `use [P = 100, V = 103] block.inputs();` places the variables of a shared block (any
//!   `IntoIterator<Item = Variable>`) at that point of the table and declares its value
//!   references.
//!
//! Inside `table()` the `vr` constants are in scope; the macro's caller's items are visible
//! to `var` through `use super::*`.

use std::marker::PhantomData;

use crate::vars::{Kind, Store, Value, Variable};
use model_description::Causality;

/// The world axes (NED) in variable descriptions (`{axis}`).
pub const AXES: [&str; 3] = ["north (world x)", "east (world y)", "down (world z)"];
/// The body axes (FRD) in variable descriptions (`{body}`).
pub const BODY: [&str; 3] = ["forward (body x)", "right (body y)", "down (body z)"];

/// A typed handle of a declared variable: its value reference and the Rust type of its
/// value (`var::P: Var<[f64; 3]>`). Read and written with [`Store::get`], [`Store::set`].
pub struct Var<T> {
    vr: u32,
    _t: PhantomData<fn() -> T>,
}

impl<T> Var<T> {
    /// The handle of the variable (or array) at value reference `vr`.
    pub const fn new(vr: u32) -> Self {
        Var { vr, _t: PhantomData }
    }
    /// The value reference (of the first element of an array).
    pub const fn vr(self) -> u32 {
        self.vr
    }
}

impl<T> Clone for Var<T> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<T> Copy for Var<T> {}
impl<T> std::fmt::Debug for Var<T> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Var({} {})", self.vr, std::any::type_name::<T>())
    }
}

/// A Rust type a variable's value can be read as from a [`Store`] (scalars, vectors and
/// row-major matrices of `f64`, `i32`, `bool`; `String`).
pub trait Slot: Sized {
    /// The value at `vr` (and the following value references for an array).
    fn read(s: &Store, vr: u32) -> Self;
    /// Writes the value at `vr` (and the following ones).
    fn write(s: &mut Store, vr: u32, v: Self);
}

macro_rules! slots {
    ($t:ty, $field:ident) => {
        impl Slot for $t {
            #[inline]
            fn read(s: &Store, vr: u32) -> Self {
                s.$field[vr as usize]
            }
            #[inline]
            fn write(s: &mut Store, vr: u32, v: Self) {
                s.$field[vr as usize] = v;
            }
        }
        impl<const N: usize> Slot for [$t; N] {
            #[inline]
            fn read(s: &Store, vr: u32) -> Self {
                let i = vr as usize;
                std::array::from_fn(|k| s.$field[i + k])
            }
            #[inline]
            fn write(s: &mut Store, vr: u32, v: Self) {
                let i = vr as usize;
                s.$field[i..i + N].copy_from_slice(&v);
            }
        }
        impl<const N: usize, const M: usize> Slot for [[$t; M]; N] {
            #[inline]
            fn read(s: &Store, vr: u32) -> Self {
                let i = vr as usize;
                std::array::from_fn(|r| std::array::from_fn(|c| s.$field[i + M * r + c]))
            }
            #[inline]
            fn write(s: &mut Store, vr: u32, v: Self) {
                let i = vr as usize;
                for (r, row) in v.iter().enumerate() {
                    s.$field[i + M * r..i + M * r + M].copy_from_slice(row);
                }
            }
        }
    };
}
slots!(f64, real);
slots!(i32, integer);
slots!(bool, boolean);

impl Slot for String {
    fn read(s: &Store, vr: u32) -> Self {
        s.string[vr as usize].clone()
    }
    fn write(s: &mut Store, vr: u32, v: Self) {
        s.string[vr as usize] = v;
    }
}

impl Store {
    /// The value of a declared variable (`s.get(var::P)` is `[f64; 3]`).
    #[inline]
    pub fn get<T: Slot>(&self, v: Var<T>) -> T {
        T::read(self, v.vr)
    }
    /// Writes the value of a declared variable.
    #[inline]
    pub fn set<T: Slot>(&mut self, v: Var<T>, x: T) {
        T::write(self, v.vr, x)
    }
}

/// The start values of a declaration: one value for every element, or one per element
/// (arrays and row-major matrices).
pub trait Starts {
    /// The values, row-major; one value means every element.
    fn values(self) -> Vec<Value>;
}

macro_rules! starts {
    ($($t:ty),*) => {$(
        impl Starts for $t {
            fn values(self) -> Vec<Value> {
                vec![self.into()]
            }
        }
        impl<const N: usize> Starts for [$t; N] {
            fn values(self) -> Vec<Value> {
                self.into_iter().map(Into::into).collect()
            }
        }
        impl<const N: usize, const M: usize> Starts for [[$t; M]; N] {
            fn values(self) -> Vec<Value> {
                self.into_iter().flatten().map(Into::into).collect()
            }
        }
    )*};
}
starts!(f64, i32, bool, &str);

/// One declaration line of [`variables!`](crate::variables) before it is expanded into its
/// elements.
#[derive(Debug, Clone)]
pub struct Decl {
    vr: u32,
    name: &'static str,
    dims: Vec<usize>,
    kind: Kind,
    causality: Causality,
    tunable: bool,
    description: String,
    start: Option<Vec<Value>>,
    unit: Option<&'static str>,
    min: Option<f64>,
    max: Option<f64>,
    feeds: Vec<&'static str>,
    labels: Option<&'static [&'static str]>,
    units: Option<&'static [&'static str]>,
}

impl Decl {
    fn new(
        causality: Causality,
        vr: u32,
        name: &'static str,
        dims: &[usize],
        kind: Kind,
        description: impl AsRef<str>,
        start: Option<Vec<Value>>,
    ) -> Self {
        Decl {
            vr,
            name,
            dims: dims.to_vec(),
            kind,
            causality,
            tunable: false,
            description: description.as_ref().to_owned(),
            start,
            unit: None,
            min: None,
            max: None,
            feeds: Vec::new(),
            labels: None,
            units: None,
        }
    }

    /// A fixed parameter.
    pub fn parameter(
        vr: u32,
        name: &'static str,
        dims: &[usize],
        kind: Kind,
        description: impl AsRef<str>,
        start: Option<Vec<Value>>,
    ) -> Self {
        Self::new(Causality::Parameter, vr, name, dims, kind, description, start)
    }

    /// A tunable parameter.
    pub fn tunable(
        vr: u32,
        name: &'static str,
        dims: &[usize],
        kind: Kind,
        description: impl AsRef<str>,
        start: Option<Vec<Value>>,
    ) -> Self {
        let mut d = Self::parameter(vr, name, dims, kind, description, start);
        d.tunable = true;
        d
    }

    /// An input.
    pub fn input(
        vr: u32,
        name: &'static str,
        dims: &[usize],
        kind: Kind,
        description: impl AsRef<str>,
        start: Option<Vec<Value>>,
    ) -> Self {
        Self::new(Causality::Input, vr, name, dims, kind, description, start)
    }

    /// An output computed by the model.
    pub fn output(
        vr: u32,
        name: &'static str,
        dims: &[usize],
        kind: Kind,
        description: impl AsRef<str>,
        start: Option<Vec<Value>>,
    ) -> Self {
        Self::new(Causality::Output, vr, name, dims, kind, description, start)
    }

    /// The SI unit.
    pub fn unit(mut self, unit: &'static str) -> Self {
        self.unit = Some(unit);
        self
    }
    /// The minimum.
    pub fn min(mut self, min: f64) -> Self {
        self.min = Some(min);
        self
    }
    /// The maximum.
    pub fn max(mut self, max: f64) -> Self {
        self.max = Some(max);
        self
    }
    /// The inputs this output depends on directly: names of inputs or of input arrays.
    pub fn feeds(mut self, inputs: &[&'static str]) -> Self {
        self.feeds.extend_from_slice(inputs);
        self
    }
    /// Labels of the elements, for `{label}` in the description.
    pub fn labels(mut self, labels: &'static [&'static str]) -> Self {
        self.labels = Some(labels);
        self
    }
    /// One SI unit per element, row-major (`""` for none): for arrays whose elements differ
    /// in unit (a 6-DOF velocity, a mass matrix).
    pub fn units(mut self, units: &'static [&'static str]) -> Self {
        self.units = Some(units);
        self
    }

    fn zero(kind: Kind) -> Value {
        match kind {
            Kind::Real => Value::Real(0.0),
            Kind::Integer => Value::Integer(0),
            Kind::Boolean => Value::Boolean(false),
            Kind::String => Value::String(String::new()),
        }
    }

    /// The elements (row-major), with their feedthrough still as declared.
    fn expand(self) -> Result<Vec<Variable>, String> {
        let (rows, cols) = match self.dims[..] {
            [] => (1, 0),
            [n] => (n, 0),
            [n, m] => (n, m),
            _ => return Err(format!("variable '{}': at most two dimensions", self.name)),
        };
        let count = rows * cols.max(1);
        let starts = match (&self.start, self.causality) {
            (Some(v), _) => v.clone(),
            (None, Causality::Output) => vec![Self::zero(self.kind)],
            (None, _) => return Err(format!("variable '{}' needs a start value", self.name)),
        };
        if starts.len() != 1 && starts.len() != count {
            return Err(format!(
                "variable '{}': {} start values for {count} elements",
                self.name,
                starts.len()
            ));
        }
        if let Some(s) = starts.iter().find(|s| s.kind() != self.kind) {
            return Err(format!(
                "variable '{}': start {s:?} is not {}",
                self.name,
                self.kind.name()
            ));
        }
        let mut out = Vec::with_capacity(count);
        for k in 0..count {
            let w = cols.max(1);
            let (i, j) = (k / w, k % w);
            let name = match self.dims.len() {
                0 => self.name.to_owned(),
                1 => format!("{}[{}]", self.name, i + 1),
                _ => format!("{}[{},{}]", self.name, i + 1, j + 1),
            };
            let mut d = self
                .description
                .replace("{i}", &(i + 1).to_string())
                .replace("{j}", &(j + 1).to_string());
            if d.contains("{axis}") {
                d = d.replace(
                    "{axis}",
                    AXES.get(i).ok_or_else(|| format!("'{name}': no axis {}", i + 1))?,
                );
            }
            if d.contains("{body}") {
                d = d.replace(
                    "{body}",
                    BODY.get(i).ok_or_else(|| format!("'{name}': no body axis {}", i + 1))?,
                );
            }
            if let Some(l) = self.labels {
                d = d.replace(
                    "{label}",
                    l.get(k).ok_or_else(|| format!("'{name}': no label {}", k + 1))?,
                );
            }
            let vr = self.vr + k as u32;
            let start = starts[if starts.len() == 1 { 0 } else { k }].clone();
            let mut v = match self.causality {
                Causality::Parameter if self.tunable => Variable::tunable(vr, &name, &d, start),
                Causality::Parameter => Variable::parameter(vr, &name, &d, start),
                Causality::Input => Variable::input(vr, &name, &d, start),
                _ => Variable::output_of(vr, &name, &d, start),
            };
            v.unit = match self.units {
                Some(u) => {
                    let u = *u.get(k).ok_or_else(|| format!("'{name}': no unit {}", k + 1))?;
                    (!u.is_empty()).then_some(u)
                }
                None => self.unit,
            };
            v.min = self.min;
            v.max = self.max;
            v.depends_on = self
                .feeds
                .iter()
                .map(|s| {
                    s.replace("{i}", &(i + 1).to_string())
                        .replace("{j}", &(j + 1).to_string())
                })
                .collect();
            out.push(v);
        }
        Ok(out)
    }
}

/// Collects the declarations of a table in order and resolves their feedthrough.
#[derive(Debug, Default)]
pub struct Builder {
    vars: Vec<Variable>,
    /// Indices of variables whose `depends_on` still holds declared names.
    declared: Vec<usize>,
}

impl Builder {
    /// An empty table.
    pub fn new() -> Self {
        Self::default()
    }

    /// Appends a declaration's elements.
    ///
    /// # Panics
    /// On a malformed declaration (no start value for a parameter, wrong number of start
    /// values, a missing label): a programming error that every model's table test finds.
    pub fn push(&mut self, d: Decl) {
        let has_feeds = !d.feeds.is_empty();
        for v in d.expand().unwrap_or_else(|e| panic!("variables!: {e}")) {
            if has_feeds {
                self.declared.push(self.vars.len());
            }
            self.vars.push(v);
        }
    }

    /// Appends variables built elsewhere (shared blocks), unchanged.
    pub fn extend(&mut self, vars: impl IntoIterator<Item = Variable>) {
        self.vars.extend(vars);
    }

    /// The table: each declared feedthrough name becomes the input of that name or every
    /// element of the input array of that name, in table order, in the order declared.
    /// A name matching no input is kept, so that [`crate::Table::new`] reports it.
    pub fn finish(mut self) -> Vec<Variable> {
        for &k in &self.declared {
            let mut deps = Vec::new();
            for base in &self.vars[k].depends_on {
                let prefix = format!("{base}[");
                let before = deps.len();
                deps.extend(
                    self.vars
                        .iter()
                        .filter(|v| v.causality == Causality::Input && (v.name == *base || v.name.starts_with(&prefix)))
                        .map(|v| v.name.clone()),
                );
                if deps.len() == before {
                    deps.push(base.clone());
                }
            }
            self.vars[k].depends_on = deps;
        }
        self.vars
    }
}

/// Declares a model's variables once: value references (`vr`), typed handles (`var`) and
/// the table (`table()`). See [the module documentation](crate::declare) for the grammar.
#[macro_export]
macro_rules! variables {
    (@vr) => {};
    (@vr use [$($id:ident = $vr:literal),* $(,)?] $e:expr; $($rest:tt)*) => {
        $(#[allow(missing_docs)] pub const $id: u32 = $vr;)*
        $crate::variables!(@vr $($rest)*);
    };
    (@vr $id:ident = $vr:literal: $caus:ident $ty:ident $name:literal $([$($dim:expr),+])? $(= $start:expr)?,
        $desc:expr $(, $key:ident $val:expr)*; $($rest:tt)*) => {
        #[doc = concat!("`", $name, "`", $("[", $(stringify!($dim), " ",)+ "]",)? " (", stringify!($ty), " ", stringify!($caus), ")")]
        pub const $id: u32 = $vr;
        $crate::variables!(@vr $($rest)*);
    };

    (@var) => {};
    (@var use [$($id:ident = $vr:literal),* $(,)?] $e:expr; $($rest:tt)*) => {
        $crate::variables!(@var $($rest)*);
    };
    (@var $id:ident = $vr:literal: $caus:ident $ty:ident $name:literal $([$($dim:expr),+])? $(= $start:expr)?,
        $desc:expr $(, $key:ident $val:expr)*; $($rest:tt)*) => {
        #[doc = concat!("`", $name, "`")]
        pub const $id: $crate::declare::Var<$crate::variables!(@type $ty $([$($dim),+])?)> =
            $crate::declare::Var::new($vr);
        $crate::variables!(@var $($rest)*);
    };

    (@type Real) => { f64 };
    (@type Integer) => { i32 };
    (@type Boolean) => { bool };
    (@type String) => { ::std::string::String };
    (@type $ty:ident [$n:expr]) => { [$crate::variables!(@type $ty); $n] };
    (@type $ty:ident [$n:expr, $m:expr]) => { [[$crate::variables!(@type $ty); $m]; $n] };

    (@start) => { ::std::option::Option::None };
    (@start $s:expr) => { ::std::option::Option::Some($crate::declare::Starts::values($s)) };

    (@push $t:ident;) => {};
    (@push $t:ident; use [$($id:ident = $vr:literal),* $(,)?] $e:expr; $($rest:tt)*) => {
        $t.extend($e);
        $crate::variables!(@push $t; $($rest)*);
    };
    (@push $t:ident; $id:ident = $vr:literal: $caus:ident $ty:ident $name:literal $([$($dim:expr),+])? $(= $start:expr)?,
        $desc:expr $(, $key:ident $val:expr)*; $($rest:tt)*) => {
        $t.push(
            $crate::declare::Decl::$caus(
                $vr,
                $name,
                &[$($(($dim) as usize),+)?],
                $crate::Kind::$ty,
                $desc,
                $crate::variables!(@start $($start)?),
            )
            $(.$key($val))*,
        );
        $crate::variables!(@push $t; $($rest)*);
    };

    ($($body:tt)*) => {
        /// Value references (per base type), pinned: the interface that scenarios and users
        /// rely on. An array's constant is its first element's.
        #[allow(dead_code)]
        pub mod vr {
            $crate::variables!(@vr $($body)*);
        }

        /// Typed handles of the declared variables, for [`Store::get`]/[`Store::set`].
        ///
        /// [`Store::get`]: $crate::Store::get
        /// [`Store::set`]: $crate::Store::set
        #[allow(dead_code, unused_imports)]
        pub mod var {
            use super::*;
            $crate::variables!(@var $($body)*);
        }

        /// The variable table, in declaration order (the order of ModelVariables).
        #[allow(unused_imports)]
        pub fn table() -> ::std::vec::Vec<$crate::Variable> {
            use vr::*;
            let mut t = $crate::declare::Builder::new();
            $crate::variables!(@push t; $($body)*);
            t.finish()
        }
    };
}

#[cfg(test)]
mod tests {
    mod decl {
        crate::variables! {
            R = 10: input Real "R"[3, 3] = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]], "Attitude ({i},{j})";
            W = 20: input Real "w" = 0.5, "Weight", unit "kg";
            Q = 30: output Real "q"[4], "Quaternion {label}", labels &["w", "x", "y", "z"], feeds &["w", "R"];
            ON = 0: parameter Boolean "on"[2] = [true, false], "Switch {i}";
            NU = 40: output Real "nu"[3], "Velocity {i}", units &["m/s", "", "rad/s"], feeds &["w", "R[{i},1]"];
        }
    }

    mod bad {
        crate::variables! {
            W = 20: input Real "w", "Weight", unit "kg";
        }
    }

    #[test]
    fn arrays_expand_row_major_with_their_starts() {
        let t = decl::table();
        assert_eq!(t[1].name, "R[1,2]");
        assert_eq!(t[1].vr, 11);
        assert_eq!(t[1].description, "Attitude (1,2)");
        assert_eq!(t[4].start, crate::Value::Real(1.0));
        assert_eq!(t[13].description, "Quaternion z");
        assert_eq!(t[15].start, crate::Value::Boolean(false));
        // feedthrough in the order declared, each array in table order
        let mut want = vec!["w".to_owned()];
        want.extend((1..=3).flat_map(|i| (1..=3).map(move |j| format!("R[{i},{j}]"))));
        assert_eq!(t[10].depends_on, want);
        let mut s = crate::Table::new(t).unwrap().start_store();
        assert_eq!(s.get(decl::var::R)[2][2], 1.0);
        s.set(decl::var::R, [[0.0; 3]; 3]);
        assert_eq!(s.real[18], 0.0);
        assert_eq!(s.get(decl::var::ON), [true, false]);
        assert_eq!(decl::var::Q.vr(), decl::vr::Q);
        // per-element units and feedthrough
        let t = decl::table();
        let nu: Vec<_> = t.iter().filter(|v| v.name.starts_with("nu[")).collect();
        assert_eq!(
            nu.iter().map(|v| v.unit).collect::<Vec<_>>(),
            [Some("m/s"), None, Some("rad/s")]
        );
        assert_eq!(nu[2].depends_on, ["w", "R[3,1]"]);
    }

    #[test]
    #[should_panic(expected = "'w' needs a start value")]
    fn an_input_needs_a_start() {
        let _ = bad::table();
    }
}
