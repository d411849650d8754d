//! `tern sweep`: many runs of one system (grids, Monte Carlo, a samples table) on local cores,
//! one row per run with its parameters and metrics. The same core as the Python package's
//! `tern.sweep` ([`tern_master::sweep`]).

use std::io::IsTerminal;
use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::Arc;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Duration;

use indicatif::{ProgressBar, ProgressStyle};

use tern_master::import::ImportOptions;
use tern_master::load;
use tern_master::runs::{Algorithm, RunOptions};
use tern_master::sweep::{self, Distribution, Metric, Samples, Study};

/// Options of `tern sweep`.
#[derive(Debug, clap::Args)]
pub struct SweepArgs {
    /// The system (.ssp, .ssd) or FMU (.fmu).
    system: PathBuf,
    /// A grid parameter: NAME=a:b:n (n values from a to b) or NAME=v1,v2,... (repeatable; full
    /// factorial, the first varying slowest).
    #[arg(long = "grid", value_name = "COMPONENT.VARIABLE=LEVELS", allow_hyphen_values = true)]
    grid: Vec<String>,
    /// A Monte Carlo parameter: NAME=uniform(a,b) | normal(mu,sigma) | truncnormal(mu,sigma,a,b)
    /// | loguniform(a,b) (repeatable). With --grid, every grid point gets the same n draws.
    #[arg(
        long = "monte-carlo",
        value_name = "COMPONENT.VARIABLE=DISTRIBUTION",
        allow_hyphen_values = true
    )]
    monte_carlo: Vec<String>,
    /// Number of Monte Carlo draws.
    #[arg(short = 'n', long = "draws", default_value_t = 100, allow_negative_numbers = true, value_parser = crate::whole::<usize>)]
    draws: usize,
    /// Seed of the draws: draw k depends only on the seed, k and the parameter's name.
    #[arg(long, default_value_t = 0, allow_negative_numbers = true, value_parser = crate::whole::<u64>)]
    seed: u64,
    /// Latin hypercube sampling of the Monte Carlo parameters.
    #[arg(long)]
    lhs: bool,
    /// A samples table instead: CSV with a header of COMPONENT.VARIABLE names, one row per run.
    #[arg(long, conflicts_with_all = ["grid", "monte_carlo"])]
    samples: Option<PathBuf>,
    /// A metric: [NAME=]KIND:VARIABLE[<THRESHOLD][@T0:T1]; kinds final, initial, min, max,
    /// max_abs, mean, rms, integral, settle (e.g. 'settle:ctrl.e_x_norm<0.01'). Repeatable.
    #[arg(long = "metric", value_name = "SPEC", required = true)]
    metrics: Vec<String>,
    /// Runs at once (default: the number of cores).
    #[arg(long, allow_negative_numbers = true, value_parser = crate::whole::<usize>)]
    jobs: Option<usize>,
    /// The study table: .csv, or .parquet (typed columns: run INT64, parameters and metrics
    /// DOUBLE, status and error UTF-8, error null where the run succeeded).
    #[arg(long, short)]
    output: PathBuf,
    /// Stop time [s] (default: the DefaultExperiment).
    #[arg(long, allow_negative_numbers = true)]
    stop_time: Option<f64>,
    /// Start time [s].
    #[arg(long, allow_negative_numbers = true)]
    start_time: Option<f64>,
    /// Communication step [s].
    #[arg(long, allow_negative_numbers = true)]
    step: Option<f64>,
    /// gauss-seidel (default), jacobi or variable.
    #[arg(long)]
    algorithm: Option<String>,
    /// Time between the rows the metrics see [s] (default: every step).
    #[arg(long, allow_negative_numbers = true)]
    output_interval: Option<f64>,
    /// A parameter fixed for every run: component.variable=value (repeatable).
    #[arg(long = "param", value_name = "COMPONENT.VARIABLE=VALUE")]
    params: Vec<String>,
    /// No progress bar and no summary.
    #[arg(long, short)]
    quiet: bool,
}

fn split<'a>(text: &'a str, flag: &str) -> Result<(&'a str, &'a str), String> {
    text.split_once('=')
        .map(|(a, b)| (a.trim(), b.trim()))
        .ok_or_else(|| format!("{flag} '{text}': expected COMPONENT.VARIABLE=..."))
}

/// The samples table the options describe.
fn samples(a: &SweepArgs) -> Result<Samples, String> {
    if let Some(path) = &a.samples {
        let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
        return sweep::read_samples_csv(&text, &path.display().to_string());
    }
    let mut levels = Vec::new();
    for g in &a.grid {
        let (n, l) = split(g, "--grid")?;
        levels.push((
            n.to_owned(),
            sweep::parse_levels(l).map_err(|e| format!("--grid '{g}': {e}"))?,
        ));
    }
    let mut s = sweep::grid(&levels)?;
    if !a.monte_carlo.is_empty() {
        let mut dists = Vec::new();
        for m in &a.monte_carlo {
            let (n, d) = split(m, "--monte-carlo")?;
            dists.push((
                n.to_owned(),
                Distribution::parse(d).map_err(|e| format!("--monte-carlo '{m}': {e}"))?,
            ));
        }
        s = s.product(&sweep::monte_carlo(&dists, a.draws, a.seed, a.lhs)?)?;
    }
    Ok(s)
}

/// Runs `tern sweep`.
pub fn run(a: &SweepArgs) -> Result<ExitCode, String> {
    let parquet = match a.output.extension().and_then(|e| e.to_str()) {
        Some(e) if e.eq_ignore_ascii_case("parquet") => true,
        Some(e) if e.eq_ignore_ascii_case("csv") => false,
        _ => {
            return Err(format!(
                "{}: the study table is written as .csv or .parquet",
                a.output.display()
            ));
        }
    };
    let samples = samples(a)?;
    let mut loaded = load::load(&a.system, None, &ImportOptions::default(), &a.params)?;
    for p in std::mem::take(&mut loaded.params) {
        load::apply_param(&mut loaded.system, &p)?;
    }
    let options = RunOptions {
        start_time: a.start_time,
        stop_time: a.stop_time,
        step: a.step,
        algorithm: a.algorithm.as_deref().map(Algorithm::parse).transpose()?,
        output_interval: a.output_interval,
        ..RunOptions::default()
    };
    let metrics = a
        .metrics
        .iter()
        .map(|m| Metric::parse(m))
        .collect::<Result<Vec<_>, _>>()?;
    let file = a.system.display().to_string();
    let defaults = loaded.defaults();
    let study = Study::new(loaded.system, defaults, file, options, metrics)?;
    study.check_samples(&samples)?;
    let jobs = a
        .jobs
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
    if jobs == 0 {
        return Err("--jobs 0: at least one job".into());
    }
    let signals = crate::Signals::install();
    let stop = Arc::clone(&signals.any);
    let rows: Vec<usize> = (0..samples.len()).collect();
    let done = AtomicUsize::new(0);
    let bar = (!a.quiet && std::io::stderr().is_terminal()).then(|| {
        let b = ProgressBar::new(rows.len() as u64);
        b.set_style(
            ProgressStyle::with_template("{spinner} [{elapsed_precise}] {wide_bar} {pos}/{len} runs (eta {eta})")
                .unwrap_or_else(|_| ProgressStyle::default_bar()),
        );
        b
    });
    let wall = std::time::Instant::now();
    let outcomes = std::thread::scope(|s| {
        let h = s.spawn(|| study.run(&samples, &rows, jobs, &done, &stop));
        while !h.is_finished() {
            if let Some(b) = &bar {
                b.set_position(done.load(Ordering::Relaxed) as u64);
            }
            std::thread::sleep(Duration::from_millis(100));
        }
        h.join().map_err(|_| "the study panicked".to_string())
    })?;
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    if let Some(dir) = a.output.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    }
    let f = std::fs::File::create(&a.output).map_err(|e| format!("{}: {e}", a.output.display()))?;
    let mut f = std::io::BufWriter::new(f);
    if parquet {
        sweep::write_parquet(f, &samples, study.metrics(), &outcomes)
    } else {
        sweep::write_csv(&mut f, &samples, study.metrics(), &outcomes).map_err(|e| e.to_string())
    }
    .map_err(|e| format!("{}: {e}", a.output.display()))?;
    let failed = outcomes.iter().filter(|o| o.error.is_some()).count();
    if !a.quiet {
        eprintln!(
            "tern: {} runs ({failed} failed) on {jobs} jobs in {:.3} s wall time: {}",
            outcomes.len(),
            wall.elapsed().as_secs_f64(),
            a.output.display()
        );
    }
    Ok(if stop.load(Ordering::SeqCst) {
        eprintln!(
            "tern: interrupted: runs not done are marked 'not run' in {}",
            a.output.display()
        );
        ExitCode::from(130)
    } else {
        ExitCode::SUCCESS
    })
}
