//! Result files of the `tern` binary under the ways a run can end: SIGINT and SIGTERM at
//! random (seeded) moments of a long run, and an FMU that fails in the middle of a run. The
//! buffered CSV must hold whole rows only, consecutive from the start, equal byte for byte to
//! an uninterrupted run up to the same time, and every row up to the time the run reports.
//!
//! Needs `dist/fmu/linear.fmu` (scripts/test builds it first); FAILS naming the build command
//! otherwise.

use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

fn linear_fmu() -> PathBuf {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../dist/fmu/linear.fmu");
    assert!(
        p.is_file(),
        "{} is missing: build it with scripts/build-fmus",
        p.display()
    );
    p
}

fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("results-{name}-{}", std::process::id()));
    let _ = fs::remove_dir_all(&dir);
    fs::create_dir_all(&dir).expect("scratch folder");
    dir
}

fn tern() -> Command {
    Command::new(env!("CARGO_BIN_EXE_tern"))
}

/// The linear FMU with u = 1 (so x = t): step 1e-5 s, a row every 1e-3 s, stop far away.
const LONG: &[&str] = &[
    "--param",
    "linear.u=1",
    "--step",
    "1e-5",
    "--output-interval",
    "1e-3",
    "-q",
];

/// Runs the reference: the same run, uninterrupted, up to `stop`.
fn reference(dir: &Path, stop: &str) -> Vec<u8> {
    let out = dir.join("reference.csv");
    let status = tern()
        .arg("run")
        .arg(linear_fmu())
        .args(LONG)
        .args(["--stop-time", stop, "-o"])
        .arg(&out)
        .status()
        .expect("tern starts");
    assert!(status.success());
    fs::read(&out).unwrap()
}

/// Checks that `bytes` is a well-formed CSV of whole rows; returns the last row's time text.
fn whole_rows(bytes: &[u8], columns: usize) -> String {
    let text = std::str::from_utf8(bytes).expect("UTF-8");
    assert!(
        text.ends_with('\n'),
        "the file ends inside a row: ...{:?}",
        &text[text.len().saturating_sub(80)..]
    );
    let mut last = String::new();
    for (i, line) in text.lines().enumerate() {
        let fields: Vec<&str> = line.split(',').collect();
        assert_eq!(fields.len(), columns, "line {}: {line:?}", i + 1);
        if i > 0 {
            for f in &fields {
                f.parse::<f64>()
                    .unwrap_or_else(|_| panic!("line {}: {f:?} is not a number", i + 1));
            }
            last = fields[0].to_string();
        }
    }
    last
}

#[test]
fn sigint_and_sigterm_at_random_moments_leave_whole_consecutive_rows() {
    let dir = scratch("signals");
    // SplitMix64, seeded: the moments and the signals are the same in every run of the test.
    let mut s: u64 = 14;
    let mut next = move || {
        s = s.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = s;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    };
    for round in 0..6 {
        let (signal, code, name) = if round % 2 == 0 {
            ("-INT", 130, "SIGINT")
        } else {
            ("-TERM", 143, "SIGTERM")
        };
        let delay = Duration::from_millis(next() % 700);
        let out = dir.join(format!("run-{round}.csv"));
        let child = tern()
            .arg("run")
            .arg(linear_fmu())
            .args(LONG)
            .args(["--stop-time", "1e6", "-o"])
            .arg(&out)
            .stderr(Stdio::piped())
            .spawn()
            .expect("tern starts");
        // The signal handlers are installed before the result file is created.
        let t0 = Instant::now();
        while !out.is_file() {
            assert!(t0.elapsed() < Duration::from_secs(60), "no result file");
            std::thread::sleep(Duration::from_millis(1));
        }
        std::thread::sleep(delay);
        let status = Command::new("kill")
            .args([signal, &child.id().to_string()])
            .status()
            .expect("kill runs");
        assert!(status.success());
        let output = child.wait_with_output().expect("tern ends");
        let stderr = String::from_utf8_lossy(&output.stderr).into_owned();
        assert_eq!(output.status.code(), Some(code), "{name} after {delay:?}: {stderr}");
        assert!(stderr.contains(&format!("interrupted by {name}")), "{stderr}");
        let bytes = fs::read(&out).unwrap();
        let last = whole_rows(&bytes, 3);
        assert!(
            !last.is_empty(),
            "{name} after {delay:?}: not even the first row: {stderr}"
        );
        // Every row up to the reported time is there: the last row is the last output point
        // (every 1e-3 s) at or before the communication point where the run stopped.
        let stopped: f64 = stderr
            .split("at t = ")
            .nth(1)
            .and_then(|r| r.split(' ').next())
            .and_then(|t| t.parse().ok())
            .unwrap_or_else(|| panic!("no time in {stderr}"));
        let last_t: f64 = last.parse().unwrap();
        assert!(
            last_t <= stopped && stopped < last_t + 1e-3 - 1e-9,
            "last row at {last}, but: {stderr}"
        );
        // Rows are consecutive from the start and equal an uninterrupted run's, byte for byte.
        assert!(
            bytes == reference(&dir, &last),
            "{name} after {delay:?}: rows differ from the reference up to {last}"
        );
    }
}

#[test]
fn a_failing_fmu_leaves_every_row_before_the_failure() {
    let dir = scratch("failing");
    // x' = u = 1e308 with steps of 1e-3 s: x = k 1e305 after step k, infinite at step 1798
    // (1.798e308 > f64::MAX): the FMU refuses a non-finite output (fmi2Discard) at t = 1.798 s.
    let args = ["--param", "linear.u=1e308", "--step", "1e-3", "-q"];
    let out = dir.join("fail.csv");
    let output = tern()
        .arg("run")
        .arg(linear_fmu())
        .args(args)
        .args(["--stop-time", "10", "-o"])
        .arg(&out)
        .output()
        .expect("tern starts");
    let stderr = String::from_utf8_lossy(&output.stderr).into_owned();
    assert_eq!(output.status.code(), Some(1), "{stderr}");
    for part in ["'linear'", "t = 1.797 s", "'x'", "inf"] {
        assert!(stderr.contains(part), "{part} not in {stderr}");
    }
    let bytes = fs::read(&out).unwrap();
    assert_eq!(whole_rows(&bytes, 3), "1.797");
    let good = dir.join("good.csv");
    let status = tern()
        .arg("run")
        .arg(linear_fmu())
        .args(args)
        .args(["--stop-time", "1.797", "-o"])
        .arg(&good)
        .status()
        .expect("tern starts");
    assert!(status.success());
    assert!(
        bytes == fs::read(&good).unwrap(),
        "rows before the failure differ from a run that stops there"
    );
}
