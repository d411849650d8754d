//! The `tern` binary as a user runs it: `info`, `validate` and `run` on the packed FMUs of
//! `dist/fmu` and the systems of `tests/systems` (copied into a scratch folder with the FMUs
//! under `resources/`, as the SSD sources name them).
//!
//! These tests need `dist/fmu/linear.fmu` and `dist/fmu/multirotor.fmu`: they FAIL, naming the
//! command that builds them, when the FMUs are missing (`scripts/test` builds them first).

use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .ancestors()
        .nth(2)
        .expect("master/tern/ is two levels below the repository root")
        .to_path_buf()
}

fn dist_fmu(name: &str) -> PathBuf {
    let p = repo().join("dist/fmu").join(format!("{name}.fmu"));
    assert!(
        p.is_file(),
        "{} is missing: build and pack the FMUs with scripts/build-fmus",
        p.display()
    );
    p
}

/// A fresh, empty folder under the target's temporary folder.
fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("cli-{name}-{}", std::process::id()));
    let _ = fs::remove_dir_all(&dir);
    fs::create_dir_all(dir.join("resources")).expect("scratch folder");
    dir
}

/// `tests/systems/<files>` copied into a scratch folder beside `resources/linear.fmu`.
fn system(name: &str, files: &[&str]) -> PathBuf {
    let dir = scratch(name);
    fs::copy(dist_fmu("linear"), dir.join("resources/linear.fmu")).expect("copy linear.fmu");
    for f in files {
        let to = dir.join(f);
        fs::create_dir_all(to.parent().expect("a file has a folder")).expect("sub-folder");
        fs::copy(repo().join("tests/systems").join(f), &to).unwrap_or_else(|e| panic!("copy {f}: {e}"));
    }
    dir
}

fn tern(dir: &Path, args: &[&str]) -> Output {
    let out = Command::new(env!("CARGO_BIN_EXE_tern"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("tern starts");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!stderr.contains("panicked at"), "tern {args:?} panicked:\n{stderr}");
    out
}

fn ok(dir: &Path, args: &[&str]) -> Output {
    let out = tern(dir, args);
    assert!(
        out.status.success(),
        "tern {args:?} failed ({}):\n{}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

/// The CSV: header and rows of numbers.
fn csv(path: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let t = fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut lines = t.lines();
    let header = split(lines.next().expect("a header"));
    let rows = lines
        .map(|l| {
            split(l)
                .iter()
                .map(|v| v.parse::<f64>().unwrap_or_else(|e| panic!("{v:?}: {e}")))
                .collect()
        })
        .collect();
    (header, rows)
}

/// Splits one CSV line (fields with commas are quoted, e.g. `"quad.R[1,2]"`).
fn split(line: &str) -> Vec<String> {
    let (mut out, mut cur, mut quoted) = (Vec::new(), String::new(), false);
    for ch in line.chars() {
        match ch {
            '"' => quoted = !quoted,
            ',' if !quoted => out.push(std::mem::take(&mut cur)),
            c => cur.push(c),
        }
    }
    out.push(cur);
    out
}

#[test]
fn info_lists_every_variable_with_causality_and_unit() {
    let fmu = dist_fmu("multirotor");
    let out = ok(&repo(), &["info", fmu.to_str().expect("UTF-8 path")]);
    let stdout = text(&out.stdout);
    assert!(stdout.contains("Model identifier  multirotor"), "{stdout}");
    let table: Vec<Vec<&str>> = stdout
        .lines()
        .skip_while(|l| !l.starts_with("variable "))
        .skip(1)
        .map(|l| l.split_whitespace().collect())
        .collect();
    let row = |name: &str| {
        table
            .iter()
            .find(|r| r.first() == Some(&name))
            .unwrap_or_else(|| panic!("no line for {name}:\n{stdout}"))
    };
    // name, causality, variability, type, unit, ...
    assert_eq!(row("p[1]")[..5], ["p[1]", "output", "continuous", "Real", "m"]);
    assert_eq!(row("f")[..5], ["f", "input", "continuous", "Real", "N"]);
    assert_eq!(row("a[3]")[4], "m/s2");
    assert_eq!(row("m")[..6], ["m", "parameter", "fixed", "Real", "kg", "4.34"]);
    assert_eq!(row("J[1,1]")[4], "kg.m2");
    assert_eq!(row("actuation")[..4], ["actuation", "parameter", "fixed", "Integer"]);
    // As many lines as the model description has variables.
    let md = fs::read(&fmu).expect("read the FMU");
    let mut zip = zip::ZipArchive::new(std::io::Cursor::new(md)).expect("an FMU is a zip archive");
    let mut xml = String::new();
    std::io::Read::read_to_string(
        &mut zip.by_name("modelDescription.xml").expect("modelDescription.xml"),
        &mut xml,
    )
    .expect("UTF-8 XML");
    assert_eq!(
        table.iter().filter(|r| !r.is_empty()).count(),
        xml.matches("<ScalarVariable").count()
    );
}

#[test]
fn validate_accepts_a_good_system_and_refuses_bad_ones() {
    let dir = system(
        "validate",
        &[
            "two-linear.ssd",
            "two-linear.ssv",
            "bad/unknown-variable.ssd",
            "bad/malformed.ssd",
            "bad/missing-fmu.ssd",
        ],
    );
    let good = ok(&dir, &["validate", "two-linear.ssd"]);
    let stdout = text(&good.stdout);
    assert!(stdout.contains("two-linear.ssd: valid"), "{stdout}");
    assert!(
        stdout.contains("components in Gauss-Seidel order: lin1, lin2"),
        "{stdout}"
    );

    for (file, needle) in [
        (
            "bad/unknown-variable.ssd",
            "bad/unknown-variable.ssd:19: connection lin1.y -> lin2.speed",
        ),
        ("bad/malformed.ssd", "bad/malformed.ssd:13: not well-formed XML"),
        ("bad/missing-fmu.ssd", "no-such-unit.fmu"),
    ] {
        let out = tern(&dir, &["validate", file]);
        let stderr = text(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "validate {file}: {stderr}");
        assert!(
            stderr.contains(needle),
            "validate {file}: expected {needle:?} in:\n{stderr}"
        );
    }
    let fmu = ok(&repo(), &["validate", dist_fmu("linear").to_str().expect("UTF-8 path")]);
    assert!(text(&fmu.stdout).contains("linear.fmu: valid"));
}

/// The picture of `lin2.*` (one panel, unit 1): `lin2.y = 3 t + 0.5` in the first series colour
/// and `lin2.x = t^2 / 2` in the second (plotters' Palette99: (230, 25, 75), (60, 180, 75)),
/// over t in [0, 1], on 1100 x 400 pixels. Read back from the pixels, left of the legend box
/// (upper right): y is a straight line rising to the right; and the two strokes obey the data
/// on one shared axis: the gap between them at t = 0 is 0.5 (so u pixels per unit), y's rise
/// to a later column gives that column's time t = rise / (3 u), and x must have risen
/// t^2 / 2 u pixels by then (within 3 pixels: the strokes are 2 pixels wide).
fn assert_plot_shows_the_two_series(png: &[u8]) {
    let img = image::load_from_memory(png).expect("a decodable PNG").to_rgb8();
    assert_eq!(
        img.dimensions(),
        (1100, 400),
        "one panel: 1100 x max(260 + 60, 400) pixels"
    );
    const RIGHT: u32 = 950; // the legend box is to the right of this column
    let pixels = |rgb: [u8; 3]| -> Vec<(u32, f64)> {
        img.enumerate_pixels()
            .filter(|(x, _, p)| p.0 == rgb && *x < RIGHT)
            .map(|(x, y, _)| (x, f64::from(y)))
            .collect()
    };
    let (y_line, x_curve) = (pixels([230, 25, 75]), pixels([60, 180, 75]));
    assert!(
        y_line.len() > 1000 && x_curve.len() > 1000,
        "{} and {} stroke pixels",
        y_line.len(),
        x_curve.len()
    );
    // Straight and rising: image rows grow downwards, so the correlation of column and row is -1.
    let n = y_line.len() as f64;
    let mx = y_line.iter().map(|p| f64::from(p.0)).sum::<f64>() / n;
    let my = y_line.iter().map(|p| p.1).sum::<f64>() / n;
    let (sxy, sxx, syy) = y_line.iter().fold((0.0, 0.0, 0.0), |(a, b, c), p| {
        let dx = f64::from(p.0) - mx;
        (a + dx * (p.1 - my), b + dx * dx, c + (p.1 - my).powi(2))
    });
    let r = sxy / (sxx * syy).sqrt();
    assert!(
        r < -0.999,
        "lin2.y is not drawn as a rising straight line (correlation {r})"
    );
    // The centre row of a stroke in a column.
    let row = |pts: &[(u32, f64)], x: u32| {
        let v: Vec<f64> = pts.iter().filter(|p| p.0 == x).map(|p| p.1).collect();
        assert!(!v.is_empty(), "no stroke pixel in column {x}");
        v.iter().sum::<f64>() / v.len() as f64
    };
    let x0 = y_line.iter().chain(&x_curve).map(|p| p.0).min().unwrap() + 1;
    let xm = RIGHT - 10;
    let u = (row(&x_curve, x0) - row(&y_line, x0)) / 0.5;
    let t = (row(&y_line, x0) - row(&y_line, xm)) / (3.0 * u);
    assert!(
        u > 50.0 && (0.7..1.0).contains(&t),
        "{u} px per unit, t = {t} s at column {xm}"
    );
    let rise = row(&x_curve, x0) - row(&x_curve, xm);
    let want = 0.5 * t * t * u;
    assert!(
        (rise - want).abs() < 3.0,
        "lin2.x rose {rise} px by t = {t} s, the data says {want} px"
    );
}

#[test]
fn plot_writes_a_png_and_record_limits_the_columns() {
    let dir = system("plot", &["two-linear.ssd", "two-linear.ssv"]);
    ok(
        &dir,
        &[
            "run",
            "two-linear.ssd",
            "--step",
            "0.01",
            "-o",
            "out.csv",
            "--plot",
            "plots/out.png",
            "--record",
            "lin2.*",
            "-q",
        ],
    );
    let png = fs::read(dir.join("plots/out.png")).expect("the plot was written (its folder created)");
    assert_eq!(png[..8], *b"\x89PNG\r\n\x1a\n", "PNG signature");
    assert_plot_shows_the_two_series(&png);

    let (header, rows) = csv(&dir.join("out.csv"));
    assert_eq!(
        header,
        [
            "time",
            "lin2.k",
            "lin2.c",
            "lin2.x0",
            "lin2.u",
            "lin2.y",
            "lin2.x",
            "lin2.max_substeps"
        ]
    );
    assert_eq!(rows.len(), 101);
    assert!(rows.iter().all(|r| r.len() == header.len()));

    ok(
        &dir,
        &[
            "run",
            "two-linear.ssd",
            "--step",
            "0.01",
            "-o",
            "two.csv",
            "--record",
            "lin1.x",
            "--record",
            "lin2.y",
            "-q",
        ],
    );
    let (header, _) = csv(&dir.join("two.csv"));
    assert_eq!(header, ["time", "lin1.x", "lin2.y"]);

    // Without --record: every output and nothing else (no parameter, no input).
    ok(
        &dir,
        &["run", "two-linear.ssd", "--step", "0.01", "-o", "all.csv", "-q"],
    );
    let (header, _) = csv(&dir.join("all.csv"));
    assert_eq!(header, ["time", "lin1.y", "lin1.x", "lin2.y", "lin2.x"]);
}

#[test]
fn a_run_ends_exactly_at_a_stop_time_that_is_not_a_multiple_of_the_step() {
    let dir = system("stop", &["decay.ssd"]);
    // Step 0.3 to 1.0: points 0, 0.3, 0.6, 0.9 and a shortened last step of 0.1.
    let out = ok(
        &dir,
        &["run", "decay.ssd", "--step", "0.3", "--stop-time", "1", "-o", "d.csv"],
    );
    let (header, rows) = csv(&dir.join("d.csv"));
    let times: Vec<f64> = rows.iter().map(|r| r[0]).collect();
    assert_eq!(times, [0.0, 0.3, 0.6, 0.9, 1.0]);
    // x1' = -x1 by explicit Euler: the FMU really got the 0.1 s of the last step.
    let x1 = header.iter().position(|h| h == "lin1.x").expect("lin1.x recorded");
    let expected = [1.0, 0.7, 0.7 * 0.7, 0.7 * 0.7 * 0.7, 0.7 * 0.7 * 0.7 * 0.9];
    for (r, e) in rows.iter().zip(expected) {
        assert!(
            (r[x1] - e).abs() <= 1e-15,
            "lin1.x at t = {}: {} against {e}",
            r[0],
            r[x1]
        );
    }
    let summary = text(&out.stderr);
    assert!(summary.contains("4 steps, 5 rows"), "{summary}");

    // An output interval that does not divide the run still ends with a row at the stop time.
    ok(
        &dir,
        &[
            "run",
            "decay.ssd",
            "--step",
            "0.1",
            "--output-interval",
            "0.3",
            "--stop-time",
            "1",
            "-o",
            "o.csv",
            "-q",
        ],
    );
    let times: Vec<f64> = csv(&dir.join("o.csv")).1.iter().map(|r| r[0]).collect();
    assert_eq!(times, [0.0, 0.3, 0.6, 0.9, 1.0]);

    // A single FMU, stop time from the command line, step from its DefaultExperiment (1 ms).
    let lin = dist_fmu("linear");
    ok(
        &dir,
        &[
            "run",
            lin.to_str().expect("UTF-8 path"),
            "--stop-time",
            "0.0125",
            "-o",
            "l.csv",
            "-q",
        ],
    );
    let (_, rows) = csv(&dir.join("l.csv"));
    assert_eq!(rows.len(), 14, "0, 1 ms, ..., 12 ms and 12.5 ms");
    assert_eq!(rows.last().expect("rows")[0], 0.0125);
}

#[test]
fn quiet_runs_print_nothing_and_errors_exit_with_1() {
    let dir = system(
        "quiet",
        &["two-linear.ssd", "two-linear.ssv", "bad/unknown-variable.ssd"],
    );
    let out = ok(&dir, &["run", "two-linear.ssd", "--step", "0.01", "-o", "q.csv", "-q"]);
    assert!(
        out.stdout.is_empty() && out.stderr.is_empty(),
        "{}{}",
        text(&out.stdout),
        text(&out.stderr)
    );
    let out = tern(
        &dir,
        &[
            "run",
            "bad/unknown-variable.ssd",
            "--stop-time",
            "1",
            "-o",
            "x.csv",
            "-q",
        ],
    );
    assert_eq!(out.status.code(), Some(1));
    assert!(text(&out.stderr).contains("'speed' is not a variable of the FMU of component 'lin2'"));
    let out = tern(&dir, &["run", "two-linear.ssd", "--algorithm", "sideways"]);
    assert_eq!(out.status.code(), Some(2), "a usage error is clap's exit code 2");
}
