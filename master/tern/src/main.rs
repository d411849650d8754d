//! `tern`: the co-simulation master's command line (`run`, `info`, `validate`, `sweep`,
//! `plot-fleet`; see `tern --help`). Everything it runs is the `tern_master` library; this
//! crate adds the argument parser, plots, the progress bar and signal handling, so that an
//! embedder of the library pays for none of them.
#![forbid(unsafe_code)]

mod plot;
mod progress;
mod sweep;

use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

use clap::{Parser, Subcommand, ValueEnum};

use tern_master::algorithm::{RunError, Simulation, SimulationConfig};
use tern_master::import::{Fmu, ImportOptions};
use tern_master::load;
use tern_master::observer::Observer;
use tern_master::results::CsvWriter;
use tern_master::runs::{self, RunOptions};

/// Tern: FMI 2.0 co-simulation of drones, underwater vehicles and their controllers.
#[derive(Debug, Parser)]
#[command(name = "tern", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Clone, Copy, ValueEnum)]
enum Algorithm {
    /// Fixed step, components in dependency order, each sees the others' newest outputs.
    GaussSeidel,
    /// Fixed step, all components step in parallel from the same exchanged values.
    Jacobi,
    /// Step doubling with error control and rollback (needs FMU state get/set).
    Variable,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Run a system (.ssp, .ssd) or a single FMU (.fmu, optionally with --input table.csv).
    Run(Box<RunArgs>),
    /// Show what an FMU is: model, capabilities, default experiment, variables.
    Info {
        /// The .fmu file.
        fmu: PathBuf,
    },
    /// Check an FMU or a system file without running it; the exit code says whether it is valid.
    Validate {
        /// The .fmu, .ssp or .ssd file.
        file: PathBuf,
    },
    /// Run a study of many runs (grid, Monte Carlo or a samples table) on local cores: one row
    /// per run with its parameters and metrics.
    Sweep(Box<sweep::SweepArgs>),
    /// Plot a fleet result (CSV with auv<i>.p[1], auv<i>.p[2], ctrl<i>.varpi): trajectories in
    /// the horizontal plane and the path-parameter disagreement over time.
    PlotFleet {
        /// The CSV written by `tern run`.
        csv: PathBuf,
        /// The .png or .svg file.
        #[arg(long, short)]
        output: PathBuf,
    },
}

#[derive(Debug, clap::Args)]
struct RunArgs {
    /// The system (.ssp, .ssd) or FMU (.fmu) to run.
    system: PathBuf,
    /// Stop time [s] (default: the system's or FMU's DefaultExperiment).
    #[arg(long, allow_negative_numbers = true)]
    stop_time: Option<f64>,
    /// Start time [s] (default: DefaultExperiment or 0).
    #[arg(long, allow_negative_numbers = true)]
    start_time: Option<f64>,
    /// Communication step [s] (default: the smallest DefaultExperiment stepSize of the FMUs).
    #[arg(long, allow_negative_numbers = true)]
    step: Option<f64>,
    /// Co-simulation algorithm (default: gauss-seidel for systems; jacobi for a single FMU
    /// with --input, so the table is sampled at the start of each step as fmpy does).
    #[arg(long, value_enum)]
    algorithm: Option<Algorithm>,
    /// Worker threads for Jacobi (default: the number of cores).
    #[arg(long, allow_negative_numbers = true, value_parser = whole::<usize>)]
    threads: Option<usize>,
    /// Input extrapolation order between exchanges (0 or 1).
    #[arg(long, default_value_t = 0, allow_negative_numbers = true, value_parser = whole::<u8>)]
    extrapolation: u8,
    /// Relative tolerance of the variable-step algorithm.
    #[arg(long, default_value_t = 1e-6, allow_negative_numbers = true)]
    tolerance: f64,
    /// Time between result rows [s] (default: every step).
    #[arg(long, allow_negative_numbers = true)]
    output_interval: Option<f64>,
    /// Set a parameter or start value before initialization: component.variable=value (repeatable).
    #[arg(long = "param", value_name = "COMPONENT.VARIABLE=VALUE")]
    params: Vec<String>,
    /// Multi-rate: a component steps every N base steps: component=N (repeatable).
    #[arg(long = "step-multiple", value_name = "COMPONENT=N")]
    step_multiples: Vec<String>,
    /// Input table (CSV, header time,<input>,...) driving a single FMU.
    #[arg(long)]
    input: Option<PathBuf>,
    /// Result file: .csv (default <name>.csv), .parquet, .arrow (Arrow IPC file; also
    /// .feather, .ipc) or .mat (MATLAB v4 trajectory file that OMEdit and Dymola plot).
    /// Columns `time`, then `component.variable`.
    #[arg(long, short)]
    output: Option<PathBuf>,
    /// Rows per Parquet row group / Arrow record batch / MAT block, the rows held in memory (default:
    /// 2^21 values, 16 MiB, divided by the number of columns).
    #[arg(long, value_name = "N", allow_negative_numbers = true, value_parser = whole::<usize>)]
    block_rows: Option<usize>,
    /// Record only variables matching this pattern, e.g. 'quad.p[*]' (repeatable; * and ? wildcards).
    #[arg(long = "record", value_name = "PATTERN")]
    record: Vec<String>,
    /// Plot to a .png or .svg file.
    #[arg(long)]
    plot: Option<PathBuf>,
    /// One plot panel per use: comma-separated patterns of the variables drawn in it
    /// (default: all recorded outputs, one panel per unit).
    #[arg(long = "plot-var", value_name = "PATTERN[,PATTERN...]")]
    plot_vars: Vec<String>,
    /// No progress bar and no summary.
    #[arg(long, short)]
    quiet: bool,
    /// Print every log line of the FMUs as it comes.
    #[arg(long, short)]
    verbose: bool,
}

/// A count or order given on the command line. Negative numbers reach this check (the options
/// take them, `allow_negative_numbers`) so that `--threads -1` is refused as a negative count,
/// not taken for a flag.
fn whole<T: TryFrom<u64>>(text: &str) -> Result<T, String> {
    let n: i128 = text
        .trim()
        .parse()
        .map_err(|_| format!("'{text}' is not a whole number"))?;
    if n < 0 {
        return Err(format!("{n} is negative: expected a whole number >= 0"));
    }
    u64::try_from(n)
        .ok()
        .and_then(|n| T::try_from(n).ok())
        .ok_or_else(|| format!("{n} is too large"))
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let r = match cli.command {
        Command::Run(a) => run(*a),
        Command::Info { fmu } => info(&fmu),
        Command::Validate { file } => validate(&file),
        Command::Sweep(a) => sweep::run(&a),
        Command::PlotFleet { csv, output } => plot::draw_fleet(&csv, &output).map(|()| {
            eprintln!("tern: plot written to {}", output.display());
            ExitCode::SUCCESS
        }),
    };
    match r {
        Ok(code) => code,
        Err(e) => {
            eprintln!("tern: error: {e}");
            ExitCode::FAILURE
        }
    }
}

/// SIGINT (Ctrl-C) and SIGTERM: the first sets `any` (the run stops at the next communication
/// point, every observer is finished, so the results are on disk) and the signal's own flag; a
/// second one while the first is being handled ends the process at once with the usual code
/// (130, 143), losing the rows after the last flush (at most 0.2 s of them).
#[derive(Debug, Clone, Default)]
struct Signals {
    any: Arc<AtomicBool>,
    int: Arc<AtomicBool>,
    term: Arc<AtomicBool>,
}

impl Signals {
    fn install() -> Signals {
        use signal_hook::consts::{SIGINT, SIGTERM};
        use signal_hook::flag;
        let s = Signals::default();
        for (sig, code, own) in [(SIGINT, 130, &s.int), (SIGTERM, 143, &s.term)] {
            // Handlers run in registration order: the shutdown checks `any` before it is set.
            let _ = flag::register_conditional_shutdown(sig, code, s.any.clone());
            let _ = flag::register(sig, own.clone());
            let _ = flag::register(sig, s.any.clone());
        }
        s
    }

    /// The signal received, its name and the exit code it calls for.
    fn received(&self) -> Option<(&'static str, u8)> {
        if self.term.load(Ordering::SeqCst) {
            Some(("SIGTERM", 143))
        } else if self.int.load(Ordering::SeqCst) {
            Some(("SIGINT (Ctrl-C)", 130))
        } else {
            None
        }
    }
}

fn run(a: RunArgs) -> Result<ExitCode, String> {
    let signals = Signals::install();
    let options = ImportOptions {
        verbose: a.verbose,
        ..ImportOptions::default()
    };
    let mut loaded = load::load(&a.system, a.input.as_deref(), &options, &a.params)?;
    for p in std::mem::take(&mut loaded.params) {
        load::apply_param(&mut loaded.system, &p)?;
    }
    for m in &a.step_multiples {
        let (comp, n) = m
            .rsplit_once('=')
            .ok_or_else(|| format!("--step-multiple '{m}': expected component=N"))?;
        let n: u32 = n
            .trim()
            .parse()
            .map_err(|_| format!("--step-multiple '{m}': '{n}' is not a positive whole number"))?;
        loaded
            .system
            .set_step_multiple(comp, n)
            .map_err(|e| format!("--step-multiple '{m}': {e}"))?;
    }
    if !a.quiet {
        for w in &loaded.warnings {
            eprintln!("tern: warning: {w}");
        }
    }
    let file = a.system.display().to_string();
    let options = RunOptions {
        start_time: a.start_time,
        stop_time: a.stop_time,
        step: a.step,
        algorithm: a.algorithm.map(|al| match al {
            Algorithm::GaussSeidel => runs::Algorithm::GaussSeidel,
            Algorithm::Jacobi => runs::Algorithm::Jacobi,
            Algorithm::Variable => runs::Algorithm::Variable,
        }),
        threads: a.threads,
        extrapolation: a.extrapolation,
        tolerance: a.tolerance,
        output_interval: a.output_interval,
        record: a.record.clone(),
    };
    let (start, stop, _) = options.times(&loaded.defaults(), &file)?;
    let config = options
        .config(&loaded.defaults(), &file, a.input.is_some())
        .map_err(|e| {
            e.replace("threads = 0", "--threads 0")
                .replace("extrapolation ", "--extrapolation ")
        })?;
    let sim = Simulation::new(&loaded.system, config).map_err(|e| format!("{file}: {e}"))?;
    if !a.quiet {
        for l in sim.algebraic_loops() {
            eprintln!("tern: algebraic loop, solved by iteration: {}", l.description);
        }
    }
    let out = a
        .output
        .clone()
        .unwrap_or_else(|| PathBuf::from(format!("{}.csv", loaded.name)));
    if let Some(dir) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    }
    let format = tern_master::columns::Format::of(&out);
    let mut results: Box<dyn Observer> = match format {
        Some(f) => tern_master::columns::create(&out, f, a.block_rows),
        None => CsvWriter::create(&out).map(|w| Box::new(w) as Box<dyn Observer>),
    }
    .map_err(|e| format!("{}: {e}", out.display()))?;
    let sim = sim.with_interrupt(signals.any.clone());
    let mut progress = progress::Progress::new(start, stop, a.quiet);
    let mut plot = a.plot.as_ref().map(|_| plot::PlotCollector::new(a.plot_vars.clone()));
    let wall = std::time::Instant::now();
    let result = {
        let mut obs: Vec<&mut dyn Observer> = vec![results.as_mut(), &mut progress];
        if let Some(p) = plot.as_mut() {
            obs.push(p);
        }
        sim.run(&mut obs)
    };
    drop(results);
    let secs = wall.elapsed().as_secs_f64();
    if let (Some(path), Some(p)) = (&a.plot, &plot) {
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        }
        let title = format!("{} ({})", loaded.name, a.system.display());
        match plot::draw(p, path, &title) {
            Ok(()) if !a.quiet => eprintln!("tern: plot written to {}", path.display()),
            Ok(()) => {}
            Err(e) => eprintln!("tern: warning: plot: {e}"),
        }
    }
    match result {
        Ok(summary) => {
            if !a.quiet {
                eprintln!(
                    "tern: {} from {start} s to {stop} s: {} steps, {} rows in {} in {secs:.3} s wall time",
                    loaded.name,
                    summary.steps,
                    summary.rows,
                    out.display()
                );
            }
            Ok(ExitCode::SUCCESS)
        }
        Err(RunError::Interrupted { time }) => {
            let (name, code) = signals.received().unwrap_or(("an interrupt", 130));
            eprintln!(
                "tern: interrupted by {name} at t = {} s; the rows up to there are in {}",
                time.as_secs_f64(),
                out.display()
            );
            Ok(ExitCode::from(code))
        }
        Err(e) => {
            eprintln!("tern: error: {file}: {e}");
            eprintln!("tern: results up to the failure are in {}", out.display());
            Ok(ExitCode::FAILURE)
        }
    }
}

/// `writeln!` to standard output that ends the command quietly when the reader has gone
/// (`tern info X | head`): a closed pipe is not an error of ours.
macro_rules! outln {
    ($o:expr) => {
        if writeln!($o).is_err() {
            return Ok(ExitCode::SUCCESS);
        }
    };
    ($o:expr, $($t:tt)*) => {
        if writeln!($o, $($t)*).is_err() {
            return Ok(ExitCode::SUCCESS);
        }
    };
}

fn info(path: &Path) -> Result<ExitCode, String> {
    let mut o = std::io::stdout().lock();
    let fmu = Fmu::open(path).map_err(|e| e.to_string())?;
    let md = fmu.model_description();
    outln!(o, "Model name        {}", md.model_name);
    outln!(o, "Model identifier  {}", fmu.model_identifier());
    outln!(o, "FMI version       {}", md.fmi_version);
    outln!(o, "GUID              {}", md.guid);
    if let Some(d) = &md.description {
        outln!(o, "Description       {d}");
    }
    if let Some(t) = &md.generation_tool {
        outln!(o, "Generation tool   {t}");
    }
    if let Some(cs) = &md.co_simulation {
        outln!(
            o,
            "Capabilities      variable step: {}, get/set state: {}, serialize state: {}, interpolate inputs: {}",
            cs.can_handle_variable_communication_step_size,
            cs.can_get_and_set_fmu_state,
            cs.can_serialize_fmu_state,
            cs.can_interpolate_inputs
        );
    }
    if let Some(d) = &md.default_experiment {
        let f = |x: Option<f64>| x.map_or("-".into(), |x| x.to_string());
        outln!(
            o,
            "Default experiment start {} s, stop {} s, step {} s",
            f(d.start_time),
            f(d.stop_time),
            f(d.step_size)
        );
    }
    let mut platforms: Vec<String> = std::fs::read_dir(fmu.dir().join("binaries"))
        .map(|r| {
            r.filter_map(|e| e.ok())
                .map(|e| e.file_name().to_string_lossy().into_owned())
                .collect()
        })
        .unwrap_or_default();
    platforms.sort();
    outln!(o, "Platforms         {}", platforms.join(", "));
    outln!(o);
    outln!(
        o,
        "{:<24} {:<12} {:<10} {:<8} {:<10} {:>14}  description",
        "variable",
        "causality",
        "variability",
        "type",
        "unit",
        "start"
    );
    for v in fmu.variables() {
        outln!(
            o,
            "{:<24} {:<12} {:<10} {:<8} {:<10} {:>14}  {}",
            v.name,
            v.causality.as_str(),
            v.variability.as_str(),
            format!("{:?}", v.variable_type),
            v.unit.as_deref().unwrap_or(""),
            v.start.as_ref().map(start_text).unwrap_or_default(),
            v.description.as_deref().unwrap_or("")
        );
    }
    Ok(ExitCode::SUCCESS)
}

fn start_text(s: &tern_master::import::StartValue) -> String {
    use tern_master::import::StartValue as S;
    match s {
        S::Real(x) => x.to_string(),
        S::Integer(x) => x.to_string(),
        S::Boolean(x) => x.to_string(),
        S::String(x) => format!("{x:?}"),
    }
}

fn validate(path: &Path) -> Result<ExitCode, String> {
    let mut o = std::io::stdout().lock();
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .unwrap_or("")
        .to_ascii_lowercase();
    let mut problems = Vec::new();
    if ext == "fmu" {
        let fmu = Fmu::open(path).map_err(|e| e.to_string())?;
        problems.extend(
            fmu.model_description()
                .validate()
                .into_iter()
                .map(|p| format!("{}: modelDescription.xml: {p}", path.display())),
        );
        let factory = fmu.load().map_err(|e| e.to_string())?;
        let slave = factory
            .instantiate_fmu("tern-validate")
            .map_err(|e| format!("{}: fmi2Instantiate: {e}", path.display()))?;
        drop(slave);
    }
    // What `run` does before the first step: load, bindings and start values, the default
    // experiment, instantiation and initialization of every component.
    let file = path.display().to_string();
    let loaded = load::load(path, None, &ImportOptions::default(), &[])?;
    problems.extend(loaded.warnings.iter().cloned());
    loaded.system.resolve().map_err(|e| format!("{file}: {e}"))?;
    for (name, x) in [
        ("startTime", loaded.default_start),
        ("stopTime", loaded.default_stop),
        ("stepSize", loaded.default_step),
    ] {
        if let Some(x) = x
            && !x.is_finite()
        {
            return Err(format!("{file}: DefaultExperiment {name} = {x} is not a finite number"));
        }
    }
    let start = loaded.default_start.unwrap_or(0.0);
    let step = loaded.default_step.unwrap_or(1e-3);
    let stop = loaded.default_stop.unwrap_or(start + step);
    let config = SimulationConfig::fixed_step(start, stop, step).map_err(|e| format!("{file}: {e}"))?;
    let sim = Simulation::new(&loaded.system, config).map_err(|e| format!("{file}: {e}"))?;
    if ext != "fmu" {
        for l in sim.algebraic_loops() {
            outln!(
                o,
                "{file}: algebraic loop (solved by iteration at run time): {}",
                l.description
            );
        }
        outln!(
            o,
            "{file}: components in Gauss-Seidel order: {}",
            sim.component_order().join(", ")
        );
        for c in loaded.system.connections() {
            if let Some(l) = &c.link {
                outln!(
                    o,
                    "{file}: link {} -> {}: delay {} s, period {}, loss {}, seed {}{}{} ({})",
                    c.from,
                    c.to,
                    l.delay,
                    l.period.map_or("every step".into(), |p| format!("{p} s")),
                    l.loss,
                    l.seed,
                    l.status.as_ref().map_or(String::new(), |s| format!(", status {s}")),
                    if l.switches.is_empty() {
                        String::new()
                    } else {
                        format!(", {} switches", l.switches.len())
                    },
                    l.origin
                );
            }
        }
    }
    sim.check_initialization()
        .map_err(|e| format!("{file}: initialization (as `tern run` does it) failed: {e}"))?;
    for p in &problems {
        outln!(o, "{p}");
    }
    outln!(
        o,
        "{}: valid{}",
        path.display(),
        if problems.is_empty() {
            String::new()
        } else {
            format!(" with {} note(s)", problems.len())
        }
    );
    Ok(ExitCode::SUCCESS)
}
