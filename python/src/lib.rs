//! `tern._tern`: the binding of the tern-master library for Python, and nothing else.
//!
//! It converts types, releases the GIL while the master works, watches for Ctrl-C, and maps
//! errors to a small exception hierarchy. Every decision (defaults, checks, messages, the
//! algorithms, the sweep core) belongs to the master library, so the CLI and Python agree bit
//! for bit. The Python package `tern` (python/tern/) wraps this module with numpy, pandas,
//! pyarrow and Dask conveniences.
#![forbid(unsafe_code)]

use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use pyo3::create_exception;
use pyo3::exceptions::{PyException, PyKeyboardInterrupt, PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict, PyList};

use tern_master::algorithm::{RunError, Simulation};
use tern_master::columns::ColumnBuffer;
use tern_master::import::ImportOptions;
use tern_master::input_table::InputTable;
use tern_master::load::{self as loader, Loaded};
use tern_master::observer::Observer;
use tern_master::runs::{Algorithm, RunOptions, set_number};
use tern_master::sweep::{self, Distribution, Metric, Samples, Study};

create_exception!(
    _tern,
    SimulationError,
    PyException,
    "A run could not be set up or did not complete; the message is the command line's."
);
create_exception!(
    _tern,
    SystemFileError,
    SimulationError,
    "A system or FMU file is missing, malformed or inconsistent (the message names file and line)."
);
create_exception!(
    _tern,
    FmuError,
    SimulationError,
    "An FMU call failed (the message names component, call, time and the FMU's log)."
);

/// An input table from Python: (column names, times, rows).
type InputColumns = (Vec<String>, Vec<f64>, Vec<Vec<f64>>);

/// A loaded system: an SSP system (.ssp, .ssd) or a single FMU.
#[pyclass(name = "System", module = "tern._tern", frozen)]
struct PySystem {
    loaded: Arc<Loaded>,
    path: PathBuf,
    /// How messages name the file (the user's path; a Dask worker's copy keeps the original's).
    label: String,
}

fn load_file(path: &Path, params: &[String]) -> PyResult<Loaded> {
    let mut loaded = loader::load(path, None, &ImportOptions::default(), params).map_err(SystemFileError::new_err)?;
    for p in std::mem::take(&mut loaded.params) {
        loader::apply_param(&mut loaded.system, &p).map_err(PyValueError::new_err)?;
    }
    Ok(loaded)
}

/// Loads a system (.ssp, .ssd) or an FMU (.fmu); `label` names it in run messages (default:
/// the path).
#[pyfunction]
#[pyo3(signature = (path, label=None))]
fn load(py: Python<'_>, path: PathBuf, label: Option<String>) -> PyResult<PySystem> {
    let loaded = py.detach(|| load_file(&path, &[]))?;
    Ok(PySystem {
        loaded: Arc::new(loaded),
        label: label.unwrap_or_else(|| path.display().to_string()),
        path,
    })
}

/// The run options as the Python keyword arguments give them.
#[derive(Debug, Clone, Default, FromPyObject)]
#[pyo3(from_item_all)]
struct Options {
    start_time: Option<f64>,
    stop_time: Option<f64>,
    step: Option<f64>,
    algorithm: Option<String>,
    threads: Option<usize>,
    output_interval: Option<f64>,
    record: Option<Vec<String>>,
    tolerance: Option<f64>,
    extrapolation: Option<u8>,
}

impl Options {
    fn run_options(&self) -> PyResult<RunOptions> {
        let d = RunOptions::default();
        Ok(RunOptions {
            start_time: self.start_time,
            stop_time: self.stop_time,
            step: self.step,
            algorithm: self
                .algorithm
                .as_deref()
                .map(Algorithm::parse)
                .transpose()
                .map_err(PyValueError::new_err)?,
            threads: self.threads,
            extrapolation: self.extrapolation.unwrap_or(d.extrapolation),
            tolerance: self.tolerance.unwrap_or(d.tolerance),
            output_interval: self.output_interval,
            record: self.record.clone().unwrap_or_default(),
        })
    }
}

fn f64_bytes<'py>(py: Python<'py>, v: &[f64]) -> Bound<'py, PyBytes> {
    let mut b = Vec::with_capacity(v.len() * 8);
    for x in v {
        b.extend_from_slice(&x.to_le_bytes());
    }
    PyBytes::new(py, &b)
}

fn columns_dict<'py>(py: Python<'py>, cols: &ColumnBuffer) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("time", f64_bytes(py, cols.time()))?;
    let names: Vec<&str> = cols.columns().iter().map(|c| c.name.as_str()).collect();
    let units: Vec<Option<&str>> = cols.columns().iter().map(|c| c.unit.as_deref()).collect();
    let kinds: Vec<String> = cols
        .columns()
        .iter()
        .map(|c| format!("{:?}", c.variable_type))
        .collect();
    d.set_item("names", names)?;
    d.set_item("units", units)?;
    d.set_item("types", kinds)?;
    let data = PyList::empty(py);
    for j in 0..cols.columns().len() {
        data.append(f64_bytes(py, cols.values(j)))?;
    }
    d.set_item("data", data)?;
    Ok(d)
}

/// Waits for `handle` with the GIL released, calling `tick` every 50 ms with the GIL held and
/// checking for Ctrl-C; on Ctrl-C raises `stop`, waits for the thread to wind down (it stops at
/// its next row) and returns the KeyboardInterrupt with the thread's result.
fn wait<T: Send + 'static>(
    py: Python<'_>,
    handle: JoinHandle<T>,
    stop: &AtomicBool,
    mut tick: impl FnMut(Python<'_>) -> PyResult<()>,
) -> PyResult<(T, Option<PyErr>)> {
    let mut interrupt = None;
    loop {
        let finished = py.detach(|| {
            let until = Instant::now() + Duration::from_millis(50);
            while !handle.is_finished() && Instant::now() < until {
                std::thread::sleep(Duration::from_millis(2));
            }
            handle.is_finished()
        });
        if let Err(e) = tick(py) {
            interrupt.get_or_insert(e);
        }
        if interrupt.is_none()
            && let Err(e) = py.check_signals()
        {
            interrupt = Some(e);
        }
        if interrupt.is_some() {
            stop.store(true, Ordering::SeqCst);
        }
        if finished {
            break;
        }
    }
    match py.detach(|| handle.join()) {
        Ok(v) => Ok((v, interrupt)),
        Err(_) => Err(PyRuntimeError::new_err("a tern worker thread panicked")),
    }
}

fn run_error(file: &str, e: &RunError) -> PyErr {
    let msg = format!("{file}: {e}");
    match e {
        RunError::Slave(_) => FmuError::new_err(msg),
        RunError::System(_) => SystemFileError::new_err(msg),
        _ => SimulationError::new_err(msg),
    }
}

#[pymethods]
impl PySystem {
    /// The file the system was loaded from.
    #[getter]
    fn path(&self) -> PathBuf {
        self.path.clone()
    }

    /// How run messages name the file.
    #[getter]
    fn label(&self) -> String {
        self.label.clone()
    }

    /// Component names in declaration order.
    #[getter]
    fn components(&self) -> Vec<String> {
        self.loaded.system.components().iter().map(|c| c.name.clone()).collect()
    }

    /// Notes from loading (skipped elements, SSP oddities).
    #[getter]
    fn warnings(&self) -> Vec<String> {
        self.loaded.warnings.clone()
    }

    /// The default experiment: (start, stop, step) in seconds, each None when absent.
    #[getter]
    fn default_experiment(&self) -> (Option<f64>, Option<f64>, Option<f64>) {
        let d = self.loaded.defaults();
        (d.start, d.stop, d.step)
    }

    /// Connections: (from, to, factor, offset, linked) with from/to as component.variable.
    #[getter]
    fn connections(&self) -> Vec<(String, String, f64, f64, bool)> {
        self.loaded
            .system
            .connections()
            .iter()
            .map(|c| {
                (
                    c.from.to_string(),
                    c.to.to_string(),
                    c.transform.factor,
                    c.transform.offset,
                    c.link.is_some(),
                )
            })
            .collect()
    }

    /// The variables of `component`: tuples (name, causality, variability, type, unit, start,
    /// description, value_reference).
    #[allow(clippy::type_complexity)]
    fn variables(
        &self,
        py: Python<'_>,
        component: &str,
    ) -> PyResult<
        Vec<(
            String,
            String,
            String,
            String,
            Option<String>,
            Option<Py<PyAny>>,
            Option<String>,
            u32,
        )>,
    > {
        use tern_master::import::StartValue as S;
        let fmu = self.loaded.fmu(component).ok_or_else(|| {
            PyValueError::new_err(format!(
                "no component '{component}' (components: {})",
                self.components().join(", ")
            ))
        })?;
        fmu.variables()
            .into_iter()
            .map(|v| {
                let start = match &v.start {
                    None => None,
                    Some(S::Real(x)) => Some(x.into_pyobject(py)?.into_any().unbind()),
                    Some(S::Integer(x)) => Some(x.into_pyobject(py)?.into_any().unbind()),
                    Some(S::Boolean(x)) => Some(x.into_pyobject(py)?.to_owned().into_any().unbind()),
                    Some(S::String(x)) => Some(x.into_pyobject(py)?.into_any().unbind()),
                };
                Ok((
                    v.name.clone(),
                    v.causality.as_str().to_owned(),
                    v.variability.as_str().to_owned(),
                    format!("{:?}", v.variable_type),
                    v.unit.clone(),
                    start,
                    v.description.clone(),
                    v.value_reference,
                ))
            })
            .collect()
    }

    /// Runs the system once. `numbers`: (name, value) start values; `strings`: `name=value`
    /// String parameters (they make the FMUs be instantiated anew with them); `inputs`: for a
    /// single FMU, (column names, times, rows) of an input table. Returns the recorded columns
    /// and the summary as a dict; raises SimulationError (or a subclass) with the command line's
    /// message, or KeyboardInterrupt carrying the partial result as `partial`.
    #[pyo3(signature = (options, numbers, strings, inputs=None))]
    fn run<'py>(
        &self,
        py: Python<'py>,
        options: Options,
        numbers: Vec<(String, f64)>,
        strings: Vec<String>,
        inputs: Option<InputColumns>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let run_options = options.run_options()?;
        let file = self.label.clone();
        let reloaded;
        let loaded: &Loaded = if strings.is_empty() {
            &self.loaded
        } else {
            reloaded = py.detach(|| load_file(&self.path, &strings))?;
            &reloaded
        };
        let mut system = loaded.system.clone();
        for (n, v) in &numbers {
            set_number(&mut system, n, *v, &format!("params['{n}']")).map_err(PyValueError::new_err)?;
        }
        let driven = inputs.is_some();
        if let Some((names, times, rows)) = inputs {
            let comp = match loaded.system.components() {
                [c] => c.name.clone(),
                _ => {
                    return Err(PyValueError::new_err(format!(
                        "{file}: inputs= drives a single FMU; a system file wires its own inputs"
                    )));
                }
            };
            let table = input_table(names, times, rows, &comp)?;
            loader::attach_inputs(&mut system, &comp, table).map_err(PyValueError::new_err)?;
        }
        let config = run_options
            .config(&loaded.defaults(), &file, driven)
            .map_err(PyValueError::new_err)?;
        let stop = Arc::new(AtomicBool::new(false));
        let sim = Simulation::new(&system, config)
            .map_err(|e| run_error(&file, &e))?
            .with_interrupt(Arc::clone(&stop));
        let handle = std::thread::spawn(move || {
            let wall = Instant::now();
            let mut cols = ColumnBuffer::new();
            let r = sim.run(&mut [&mut cols as &mut dyn Observer]);
            (cols, r, wall.elapsed().as_secs_f64(), sim.algebraic_loops().len())
        });
        let ((cols, result, wall, loops), interrupt) = wait(py, handle, &stop, |_| Ok(()))?;
        let d = columns_dict(py, &cols)?;
        let summary = PyDict::new(py);
        summary.set_item("wall_time", wall)?;
        summary.set_item("rows", cols.len())?;
        summary.set_item("warnings", loaded.warnings.clone())?;
        summary.set_item("algebraic_loops", loops)?;
        match &result {
            Ok(s) => {
                summary.set_item("steps", s.steps)?;
                summary.set_item("rejected_steps", s.rejected_steps)?;
                let w: u64 = s.components.iter().map(|c| c.warnings).sum();
                summary.set_item("step_warnings", w)?;
            }
            Err(e) => summary.set_item("error", format!("{file}: {e}"))?,
        }
        d.set_item("summary", summary)?;
        if let Some(e) = interrupt {
            if e.is_instance_of::<PyKeyboardInterrupt>(py) {
                e.value(py).setattr("partial", &d)?;
            }
            return Err(e);
        }
        match result {
            Ok(_) => Ok(d),
            Err(e) => {
                let err = run_error(&file, &e);
                err.value(py).setattr("partial", &d)?;
                Err(err)
            }
        }
    }

    /// Runs a study (the sweep core): `names` x `rows` are the samples, `metrics` (name, spec)
    /// the built-in metrics, `fixed` start values set for every run. `progress(done)` is called
    /// about every 50 ms. With `keep`, each outcome carries its recorded columns. Returns a list
    /// of (index, metrics, error, columns or None) in the order of `indices`.
    #[pyo3(signature = (options, names, rows, indices, metrics, fixed, jobs, keep, progress=None))]
    #[allow(clippy::too_many_arguments, clippy::type_complexity)]
    fn sweep<'py>(
        &self,
        py: Python<'py>,
        options: Options,
        names: Vec<String>,
        rows: Vec<Vec<f64>>,
        indices: Vec<usize>,
        metrics: Vec<(String, String)>,
        fixed: Vec<(String, f64)>,
        jobs: usize,
        keep: bool,
        progress: Option<Py<PyAny>>,
    ) -> PyResult<Vec<(usize, Vec<f64>, Option<String>, Option<Bound<'py, PyDict>>)>> {
        let file = self.label.clone();
        let mut system = self.loaded.system.clone();
        for (n, v) in &fixed {
            set_number(&mut system, n, *v, &format!("params['{n}']")).map_err(PyValueError::new_err)?;
        }
        let metrics = metrics
            .iter()
            .map(|(name, spec)| {
                Metric::parse(spec).map(|mut m| {
                    m.name.clone_from(name);
                    m
                })
            })
            .collect::<Result<Vec<_>, _>>()
            .map_err(PyValueError::new_err)?;
        let study = Study::new(system, self.loaded.defaults(), file, options.run_options()?, metrics)
            .map_err(PyValueError::new_err)?
            .keep_columns(keep);
        let samples = Samples { names, rows };
        study.check_samples(&samples).map_err(PyValueError::new_err)?;
        if let Some(k) = indices.iter().find(|&&k| k >= samples.len()) {
            return Err(PyValueError::new_err(format!(
                "run index {k} is beyond the {} samples",
                samples.len()
            )));
        }
        if jobs == 0 {
            return Err(PyValueError::new_err("jobs = 0: at least one job"));
        }
        let study = Arc::new(study);
        let stop = Arc::new(AtomicBool::new(false));
        let done = Arc::new(AtomicUsize::new(0));
        let handle = {
            let (study, stop, done) = (Arc::clone(&study), Arc::clone(&stop), Arc::clone(&done));
            std::thread::spawn(move || study.run(&samples, &indices, jobs, &done, &stop))
        };
        let mut shown = usize::MAX;
        let (outcomes, interrupt) = wait(py, handle, &stop, |py| {
            let n = done.load(Ordering::Relaxed);
            if let Some(cb) = &progress
                && n != shown
            {
                shown = n;
                cb.call1(py, (n,))?;
            }
            Ok(())
        })?;
        if let Some(e) = interrupt {
            return Err(e);
        }
        outcomes
            .into_iter()
            .map(|o| {
                let cols = o.columns.as_ref().map(|c| columns_dict(py, c)).transpose()?;
                Ok((o.index, o.metrics, o.error, cols))
            })
            .collect()
    }
}

fn input_table(names: Vec<String>, times: Vec<f64>, rows: Vec<Vec<f64>>, comp: &str) -> PyResult<InputTable> {
    let bad = |m: String| PyValueError::new_err(format!("inputs: {m}"));
    if names.is_empty() {
        return Err(bad("no input column besides 'time'".into()));
    }
    if times.is_empty() {
        return Err(bad("no rows".into()));
    }
    if rows.len() != times.len() {
        return Err(bad(format!("{} rows for {} times", rows.len(), times.len())));
    }
    for (k, (t, r)) in times.iter().zip(&rows).enumerate() {
        if !t.is_finite() || (k > 0 && *t < times[k - 1]) {
            return Err(bad(format!("time {t} in row {k} is not finite or goes backwards")));
        }
        if r.len() != names.len() {
            return Err(bad(format!(
                "row {k} has {} values for {} columns",
                r.len(),
                names.len()
            )));
        }
        if let Some(x) = r.iter().find(|x| !x.is_finite()) {
            return Err(bad(format!("row {k} holds the non-finite value {x}")));
        }
    }
    let prefix = format!("{comp}.");
    let names = names
        .into_iter()
        .map(|n| n.strip_prefix(&prefix).map(str::to_owned).unwrap_or(n))
        .collect();
    Ok(InputTable {
        file: PathBuf::from("inputs="),
        names,
        times,
        rows,
    })
}

/// The full-factorial grid of (name, levels) pairs; levels a list of numbers or a text
/// (`a:b:n`, `v1,v2`). Returns (names, rows).
#[pyfunction]
fn grid(params: Vec<(String, Bound<'_, PyAny>)>) -> PyResult<(Vec<String>, Vec<Vec<f64>>)> {
    let mut levels = Vec::new();
    for (name, l) in params {
        let values = if let Ok(text) = l.extract::<String>() {
            sweep::parse_levels(&text).map_err(|e| PyValueError::new_err(format!("grid '{name}': {e}")))?
        } else {
            let v: Vec<f64> = l.extract().map_err(|_| {
                PyValueError::new_err(format!("grid '{name}': levels must be numbers or a text 'a:b:n'"))
            })?;
            if let Some(x) = v.iter().find(|x| !x.is_finite()) {
                return Err(PyValueError::new_err(format!("grid '{name}': level {x} is not finite")));
            }
            v
        };
        levels.push((name, values));
    }
    let s = sweep::grid(&levels).map_err(PyValueError::new_err)?;
    Ok((s.names, s.rows))
}

/// `n` seeded draws of (name, distribution text) pairs; returns (names, rows).
#[pyfunction]
#[pyo3(signature = (params, n, seed=0, latin_hypercube=false))]
fn monte_carlo(
    params: Vec<(String, String)>,
    n: usize,
    seed: u64,
    latin_hypercube: bool,
) -> PyResult<(Vec<String>, Vec<Vec<f64>>)> {
    let dists = params
        .into_iter()
        .map(|(name, d)| {
            Distribution::parse(&d)
                .map(|d| (name.clone(), d))
                .map_err(|e| PyValueError::new_err(format!("'{name}': {e}")))
        })
        .collect::<PyResult<Vec<_>>>()?;
    let s = sweep::monte_carlo(&dists, n, seed, latin_hypercube).map_err(PyValueError::new_err)?;
    Ok((s.names, s.rows))
}

/// Evaluates the built-in metric `spec` on a series (for tests and custom tables).
#[pyfunction]
fn metric(spec: &str, time: Vec<f64>, values: Vec<f64>) -> PyResult<f64> {
    if time.len() != values.len() {
        return Err(PyValueError::new_err("time and values differ in length"));
    }
    let m = Metric::parse(spec).map_err(PyValueError::new_err)?;
    Ok(m.eval(&time, &values))
}

#[pymodule]
fn _tern(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("SimulationError", py.get_type::<SimulationError>())?;
    m.add("SystemFileError", py.get_type::<SystemFileError>())?;
    m.add("FmuError", py.get_type::<FmuError>())?;
    m.add_class::<PySystem>()?;
    m.add_function(wrap_pyfunction!(load, m)?)?;
    m.add_function(wrap_pyfunction!(grid, m)?)?;
    m.add_function(wrap_pyfunction!(monte_carlo, m)?)?;
    m.add_function(wrap_pyfunction!(metric, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
