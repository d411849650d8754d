//! Turning what the user names on the command line into a [`System`]: a single FMU
//! (optionally driven by an input table) or an SSP 1.0 system (`.ssp` archive or `.ssd`).

use std::path::{Path, PathBuf};
use std::sync::Arc;

use crate::import::{Fmu, FmuFactory, FmuVariableType, ImportOptions};
use crate::input_table::InputTable;
use crate::slave::{Causality, Slave, SlaveDescription, SlaveFactory, SlaveResult, Value, VariableType};
use crate::ssp;
use crate::system::{Endpoint, LinearTransformation, System};

/// A loaded system and what the run needs to know about its origin.
pub struct Loaded {
    /// The system.
    pub system: System,
    /// File the user named (for messages).
    pub file: PathBuf,
    /// A short name for default output files.
    pub name: String,
    /// Default start and stop time [s] from the SSD or the FMU's DefaultExperiment.
    pub default_start: Option<f64>,
    /// Default stop time [s].
    pub default_stop: Option<f64>,
    /// Default communication step [s] from the FMUs' DefaultExperiment (the smallest).
    pub default_step: Option<f64>,
    /// Notes for the user (skipped elements, SSP oddities).
    pub warnings: Vec<String>,
    /// The `--param` texts still to apply as start values (String ones were applied when
    /// the components were created).
    pub params: Vec<String>,
    /// The FMU of each component, in declaration order (an input table has none).
    pub fmus: Vec<(String, Arc<Fmu>)>,
}

impl Loaded {
    /// The default experiment of the file.
    pub fn defaults(&self) -> crate::runs::Defaults {
        crate::runs::Defaults {
            start: self.default_start,
            stop: self.default_stop,
            step: self.default_step,
        }
    }

    /// The FMU of component `name`.
    pub fn fmu(&self, name: &str) -> Option<&Fmu> {
        self.fmus.iter().find(|(n, _)| n == name).map(|(_, f)| &**f)
    }
}

impl std::fmt::Debug for Loaded {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Loaded")
            .field("file", &self.file)
            .field("name", &self.name)
            .finish()
    }
}

fn stem(p: &Path) -> String {
    p.file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "tern".into())
}

/// String parameters of one component (name, value), set right after `fmi2Instantiate`.
type Strings = Vec<(String, String)>;

/// An FMU factory that also sets String parameters on every instance it creates (the
/// master's exchange has no String type; String parameters are only ever start values).
struct WithStrings {
    inner: FmuFactory,
    strings: Vec<(u32, String)>,
}

impl SlaveFactory for WithStrings {
    fn description(&self) -> &SlaveDescription {
        SlaveFactory::description(&self.inner)
    }
    fn instantiate(&self, name: &str) -> SlaveResult<Box<dyn Slave>> {
        let mut s = self.inner.instantiate_fmu(name)?;
        for (vr, v) in &self.strings {
            s.set_string(&[*vr], &[v.as_str()])?;
        }
        Ok(Box::new(s))
    }
}

fn factory_for(fmu: &Fmu, options: &ImportOptions, strings: &Strings) -> Result<Arc<dyn SlaveFactory>, String> {
    let path = fmu.path();
    let inner = fmu.load_with(*options).map_err(|e| e.to_string())?;
    if strings.is_empty() {
        return Ok(inner.shared());
    }
    let mut resolved = Vec::new();
    for (name, value) in strings {
        match inner.variable(name) {
            Some(v) if v.variable_type == FmuVariableType::String => resolved.push((v.value_reference, value.clone())),
            Some(_) => {
                return Err(format!(
                    "parameter '{name}' of {} is not a String variable",
                    path.display()
                ));
            }
            None => return Err(format!("'{name}' is not a variable of {}", path.display())),
        }
    }
    Ok(Arc::new(WithStrings {
        inner,
        strings: resolved,
    }))
}

/// Takes out of `params` the `--param component.variable=value` texts whose variable is a
/// String variable of `fmu` (opened for `component`): those are set at instantiation.
fn take_string_params(component: &str, fmu: &Fmu, params: &mut Vec<String>, into: &mut Strings) {
    let prefix = format!("{component}.");
    let vars = fmu.variables();
    params.retain(|p| {
        let Some((lhs, value)) = p.split_once('=') else {
            return true;
        };
        let Some(var) = lhs.strip_prefix(&prefix) else {
            return true;
        };
        if vars
            .iter()
            .any(|v| v.name == var && v.variable_type == FmuVariableType::String)
        {
            into.push((var.to_owned(), value.to_owned()));
            false
        } else {
            true
        }
    });
}

/// Loads `file`: `.fmu` (with an optional input table) or `.ssp`/`.ssd`.
pub fn load(file: &Path, input: Option<&Path>, options: &ImportOptions, params: &[String]) -> Result<Loaded, String> {
    if !file.exists() {
        return Err(format!("{}: no such file", file.display()));
    }
    match file
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
        .as_deref()
    {
        Some("fmu") => load_fmu(file, input, options, params.to_vec()),
        Some("ssp") | Some("ssd") => {
            if input.is_some() {
                return Err("--input drives a single FMU; a system file wires its own inputs".into());
            }
            load_ssp(file, options, params.to_vec())
        }
        _ => Err(format!("{}: expected an .fmu, .ssp or .ssd file", file.display())),
    }
}

fn default_experiment(fmu: &Fmu) -> (Option<f64>, Option<f64>, Option<f64>) {
    match &fmu.model_description().default_experiment {
        Some(d) => (d.start_time, d.stop_time, d.step_size),
        None => (None, None, None),
    }
}

fn load_fmu(
    file: &Path,
    input: Option<&Path>,
    options: &ImportOptions,
    mut params: Vec<String>,
) -> Result<Loaded, String> {
    let fmu = Fmu::open(file).map_err(|e| e.to_string())?;
    let name = fmu.model_identifier().to_owned();
    let mut strings = Vec::new();
    take_string_params(&name, &fmu, &mut params, &mut strings);
    let factory = factory_for(&fmu, options, &strings)?;
    let mut system = System::new();
    let desc = factory.description().clone();
    system.add_component(name.clone(), factory).map_err(|e| e.to_string())?;
    let mut warnings = Vec::new();
    if let Some(path) = input {
        let table = InputTable::read(path)?;
        attach_inputs(&mut system, &name, table)?;
    } else if desc.variables.iter().any(|v| v.causality == Causality::Input) {
        warnings.push(format!(
            "{}: no --input table: inputs keep their start values",
            file.display()
        ));
    }
    let (default_start, default_stop, default_step) = default_experiment(&fmu);
    Ok(Loaded {
        system,
        file: file.to_owned(),
        name: stem(file),
        default_start,
        default_stop,
        default_step,
        warnings,
        params,
        fmus: vec![(name, Arc::new(fmu))],
    })
}

/// Drives the Real inputs of component `fmu_component` with the columns of `table` (a component
/// named `input`, or `input_` if that name is taken). Errors name the table's file and column.
pub fn attach_inputs(system: &mut System, fmu_component: &str, table: InputTable) -> Result<(), String> {
    let path = table.file.clone();
    let comp_desc = system
        .components()
        .iter()
        .find(|c| c.name == fmu_component)
        .map(|c| c.factory.description().clone())
        .ok_or_else(|| format!("no component '{fmu_component}' to drive with {}", path.display()))?;
    for col in &table.names {
        match comp_desc.find(col).map(|i| &comp_desc.variables[i]) {
            Some(v) if v.causality == Causality::Input && v.variable_type == VariableType::Real => {}
            Some(v) => {
                return Err(format!(
                    "{}: column '{col}' names {} variable '{}' of {fmu_component}, not a Real input",
                    path.display(),
                    v.causality,
                    v.name,
                ));
            }
            None => {
                return Err(format!(
                    "{}: column '{col}' is not a variable of {fmu_component}",
                    path.display(),
                ));
            }
        }
    }
    let cols = table.names.clone();
    let mut comp = "input".to_owned();
    while system.components().iter().any(|c| c.name == comp) {
        comp.push('_');
    }
    system
        .add_component(comp.clone(), table.factory())
        .map_err(|e| e.to_string())?;
    for col in cols {
        system.connect_endpoints(
            Endpoint::new(comp.clone(), col.clone()),
            Endpoint::new(fmu_component.to_owned(), col),
            LinearTransformation::IDENTITY,
        );
    }
    Ok(())
}

fn ssp_value(v: &ssp::Value) -> Option<Value> {
    match v {
        ssp::Value::Real(x) => Some(Value::Real(*x)),
        ssp::Value::Integer(x) => Some(Value::Integer(*x)),
        ssp::Value::Boolean(x) => Some(Value::Boolean(*x)),
        _ => None,
    }
}

/// An FMU opened once per source file, with the factory shared by its components that have no
/// String parameters.
type Opened = (Arc<Fmu>, Option<Arc<dyn SlaveFactory>>);

/// Annotations in Tern's own `org.tern.` space that this version does not understand (a
/// misspelt `org.tern.lnk`): silently skipping them would run a fleet without its links.
fn unknown_tern_annotations(ssd: &str, annotations: &[ssp::Annotation], on: &str) -> Vec<String> {
    const KNOWN: &[&str] = &[ssp::link::LINK_TYPE];
    annotations
        .iter()
        .filter(|a| a.ty.starts_with("org.tern.") && !KNOWN.contains(&a.ty.as_str()))
        .map(|a| {
            format!(
                "{ssd}:{}: {on}: annotation type '{}' is in Tern's own space (org.tern.) but not one Tern knows \
                 ({}); it is ignored",
                a.line,
                a.ty,
                KNOWN.join(", ")
            )
        })
        .collect()
}

fn load_ssp(file: &Path, options: &ImportOptions, mut params: Vec<String>) -> Result<Loaded, String> {
    let s = ssp::load(file).map_err(|e| e.to_string())?;
    // Name the archive in messages, not the cache folder it was unpacked into.
    let ssd = match (&s.archive, s.file.file_name()) {
        (Some(a), Some(n)) => a.join(n).display().to_string(),
        _ => s.file.display().to_string(),
    };
    let mut system = System::new();
    let mut warnings: Vec<String> = s.warnings.iter().map(|w| w.to_string()).collect();
    let mut step: Option<f64> = None;
    let mut factories = Vec::new();
    let effective = s.effective_parameters();
    let mut strings_of: std::collections::HashMap<&str, Strings> = std::collections::HashMap::new();
    for p in &effective {
        if let (Some(comp), ssp::Value::String(v)) = (&p.component, &p.value) {
            strings_of
                .entry(comp.as_str())
                .or_default()
                .push((p.name.clone(), v.clone()));
        }
    }
    // One Fmu (and one factory for the instances without String parameters) per source: a
    // fleet has thousands of components made of three FMUs.
    let mut opened: std::collections::HashMap<PathBuf, Opened> = std::collections::HashMap::new();
    let mut fmus = Vec::with_capacity(s.components.len());
    warnings.extend(unknown_tern_annotations(&ssd, &s.annotations, "the system"));
    for c in &s.components {
        warnings.extend(unknown_tern_annotations(
            &ssd,
            &c.annotations,
            &format!("component '{}'", c.name),
        ));
        let at = |e: String| format!("{ssd}:{}: component '{}': {e}", c.line, c.name);
        if !opened.contains_key(&c.source) {
            let fmu = Fmu::open(&c.source).map_err(|e| at(e.to_string()))?;
            opened.insert(c.source.clone(), (Arc::new(fmu), None));
        }
        let (fmu, plain) = opened.get_mut(&c.source).expect("just inserted");
        let mut strings: Strings = strings_of.remove(c.name.as_str()).unwrap_or_default();
        take_string_params(&c.name, fmu, &mut params, &mut strings);
        let factory = match (strings.is_empty(), plain.as_ref()) {
            (true, Some(f)) => Arc::clone(f),
            _ => {
                let f = factory_for(fmu, options, &strings).map_err(at)?;
                if strings.is_empty() {
                    *plain = Some(Arc::clone(&f));
                }
                f
            }
        };
        fmus.push((c.name.clone(), Arc::clone(fmu)));
        let fmu = &**fmu;
        if let (_, _, Some(h)) = default_experiment(fmu) {
            step = Some(step.map_or(h, |s: f64| s.min(h)));
        }
        factories.push((c.name.clone(), factory.clone()));
        system
            .add_component(c.name.clone(), factory)
            .map_err(|e| format!("{ssd}:{}: {e}", c.line))?;
    }
    let by_name: std::collections::HashMap<&str, &Arc<dyn SlaveFactory>> =
        factories.iter().map(|(n, f)| (n.as_str(), f)).collect();
    let var_index: std::collections::HashMap<*const SlaveDescription, std::collections::HashMap<&str, usize>> =
        factories
            .iter()
            .map(|(_, f)| {
                let d = f.description();
                let m = d
                    .variables
                    .iter()
                    .enumerate()
                    .map(|(i, v)| (v.name.as_str(), i))
                    .collect();
                (std::ptr::from_ref(d), m)
            })
            .collect();
    let find = |comp: &str, var: &str| -> Option<(Causality, VariableType, Option<String>)> {
        let f = by_name.get(comp)?;
        let d = f.description();
        var_index[&std::ptr::from_ref(d)].get(var).copied().map(|i| {
            let v = &d.variables[i];
            (v.causality, v.variable_type, v.unit.clone())
        })
    };
    for k in &s.connections {
        let (Some(sc), Some(ec)) = (&k.start_element, &k.end_element) else {
            let show = |e: &Option<String>, c: &str| match e {
                Some(e) => format!("{e}.{c}"),
                None => format!("(system).{c}"),
            };
            warnings.push(format!(
                "{ssd}:{}: connection {} -> {} involves a system connector; tern does not drive system-level \
                 inputs and outputs, the connection is ignored",
                k.line,
                show(&k.start_element, &k.start_connector),
                show(&k.end_element, &k.end_connector)
            ));
            continue;
        };
        let at0 = format!(
            "{ssd}:{}: connection {sc}.{} -> {ec}.{}",
            k.line, k.start_connector, k.end_connector
        );
        let a = find(sc, &k.start_connector).ok_or_else(|| {
            format!(
                "{at0}: '{}' is not a variable of the FMU of component '{sc}'",
                k.start_connector
            )
        })?;
        let b = find(ec, &k.end_connector).ok_or_else(|| {
            format!(
                "{at0}: '{}' is not a variable of the FMU of component '{ec}'",
                k.end_connector
            )
        })?;
        // SSP lets a connection be written in either direction: the FMUs' causalities decide.
        let ((from, fa), (to, fb)) = if a.0 == Causality::Input && b.0 == Causality::Output {
            warnings.push(format!(
                "{at0}: runs from an input to an output; read as {ec}.{} -> {sc}.{} (the FMUs' causalities decide)",
                k.end_connector, k.start_connector
            ));
            (
                (Endpoint::new(ec.clone(), k.end_connector.clone()), b),
                (Endpoint::new(sc.clone(), k.start_connector.clone()), a),
            )
        } else {
            (
                (Endpoint::new(sc.clone(), k.start_connector.clone()), a),
                (Endpoint::new(ec.clone(), k.end_connector.clone()), b),
            )
        };
        let at = format!("{ssd}:{}: connection {from} -> {to}", k.line);
        if fa.0 != Causality::Output {
            return Err(format!("{at}: {from} is {} in its FMU, not an output", fa.0));
        }
        if fb.0 != Causality::Input {
            return Err(format!("{at}: {to} is {} in its FMU, not an input", fb.0));
        }
        if fa.1 != fb.1 {
            return Err(format!("{at}: {from} is {:?} but {to} is {:?}", fa.1, fb.1));
        }
        let tr = match &k.transformation {
            Some(t) => LinearTransformation::new(t.factor, t.offset),
            None => {
                if let (Some(ua), Some(ub)) = (&fa.2, &fb.2)
                    && ua != ub
                    && !k.suppress_unit_conversion
                {
                    return Err(format!(
                        "{at}: unit '{ua}' of {from} differs from unit '{ub}' of {to} and no LinearTransformation converts them"
                    ));
                }
                LinearTransformation::IDENTITY
            }
        };
        let shown = format!("{from} -> {to}");
        let conn = system.connect_endpoints(from, to, tr);
        warnings.extend(unknown_tern_annotations(
            &ssd,
            &k.annotations,
            &format!("connection {shown}"),
        ));
        let mut links = k.annotations.iter().filter(|a| a.ty == ssp::link::LINK_TYPE);
        if let Some(a) = links.next() {
            conn.link = Some(ssp::link::parse_link(a, &shown).map_err(|e| e.to_string())?);
        }
        if let Some(a) = links.next() {
            return Err(format!(
                "{}:{}: connection {shown}: more than one {} annotation",
                a.file.display(),
                a.line,
                ssp::link::LINK_TYPE
            ));
        }
    }
    for p in effective {
        let Some(comp) = &p.component else {
            warnings.push(format!(
                "{}:{}: parameter '{}' is not bound to a component; ignored",
                p.file.display(),
                p.line,
                p.name
            ));
            continue;
        };
        let Some(v) = ssp_value(&p.value) else {
            continue; // a String value: set when the component was created
        };
        if find(comp, &p.name).is_none() {
            return Err(format!(
                "{}:{}: parameter {comp}.{} is not a variable of the FMU of '{comp}'",
                p.file.display(),
                p.line,
                p.name
            ));
        }
        system
            .set_start_value(comp, &p.name, v)
            .map_err(|e| format!("{}:{}: {e}", p.file.display(), p.line))?;
    }
    let (default_start, default_stop) = match &s.default_experiment {
        Some(d) => (d.start, d.stop),
        None => (None, None),
    };
    Ok(Loaded {
        system,
        file: file.to_owned(),
        name: stem(file),
        default_start,
        default_stop,
        default_step: step,
        warnings,
        params,
        fmus,
    })
}

/// Applies `--param component.variable=value` (component names may contain dots: the
/// longest component name that prefixes the text wins).
pub fn apply_param(system: &mut System, text: &str) -> Result<(), String> {
    let (lhs, value) = text
        .split_once('=')
        .ok_or_else(|| format!("--param '{text}': expected component.variable=value"))?;
    let (comp, var, ty) = crate::runs::find_variable(system, lhs, &format!("--param '{text}'"))?;
    let value = value.trim();
    let parsed = match ty {
        VariableType::Real => value.parse::<f64>().ok().filter(|x| x.is_finite()).map(Value::Real),
        VariableType::Integer => value.parse::<i32>().ok().map(Value::Integer),
        VariableType::Boolean => match value {
            "true" | "1" => Some(Value::Boolean(true)),
            "false" | "0" => Some(Value::Boolean(false)),
            _ => None,
        },
    }
    .ok_or_else(|| format!("--param '{text}': '{value}' is not a valid {ty:?} value for {comp}.{var}"))?;
    system.set_start_value(&comp, &var, parsed).map_err(|e| e.to_string())
}
