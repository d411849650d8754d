//! Findings of the fuzz campaign of issue 15, each reproduced through the `tern` binary as a
//! user runs it: a truncated FMU binary, a component source that is a device or a FIFO,
//! `validate` doing what `run` does before the first step, Tern annotations that are not
//! understood, a connection written from an input to an output.
//!
//! Needs `dist/fmu/linear.fmu` (scripts/build-fmus).

use std::fs;
use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .ancestors()
        .nth(2)
        .unwrap()
        .to_path_buf()
}

fn linear() -> PathBuf {
    let p = repo().join("dist/fmu/linear.fmu");
    assert!(p.is_file(), "{} is missing: run scripts/build-fmus", p.display());
    p
}

/// A fresh folder with `resources/linear.fmu`.
fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("hardening-{name}-{}", std::process::id()));
    let _ = fs::remove_dir_all(&dir);
    fs::create_dir_all(dir.join("resources")).unwrap();
    fs::copy(linear(), dir.join("resources/linear.fmu")).unwrap();
    dir
}

/// What `tern args` did within `limit`: exit code (None: killed by a signal), stdout, stderr.
/// A run that outlives the limit is killed and fails the test.
fn tern(dir: &Path, args: &[&str], limit: Duration) -> (Option<i32>, String, String) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_tern"))
        .args(args)
        .current_dir(dir)
        .env("TERN_CACHE_DIR", dir.join("cache"))
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let t0 = Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().unwrap() {
            break s;
        }
        if t0.elapsed() > limit {
            let _ = child.kill();
            let _ = child.wait();
            panic!("tern {args:?} hangs (killed after {limit:?})");
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    let mut out = String::new();
    let mut err = String::new();
    child.stdout.take().unwrap().read_to_string(&mut out).unwrap();
    child.stderr.take().unwrap().read_to_string(&mut err).unwrap();
    assert!(!err.contains("panicked at"), "tern {args:?} panicked:\n{err}");
    (status.code(), out, err)
}

const LIMIT: Duration = Duration::from_secs(30);

/// An SSD of one `linear` component named `lin`, with `extra` inside the system element.
fn one_linear_ssd(source: &str, extra: &str, experiment: &str) -> String {
    format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" name="s" version="1.0">
  <ssd:System name="s">
    <ssd:Elements>
      <ssd:Component name="lin" source="{source}" type="application/x-fmu-sharedlibrary"/>
      <ssd:Component name="lin2" source="resources/linear.fmu" type="application/x-fmu-sharedlibrary"/>
    </ssd:Elements>
{extra}
  </ssd:System>
  {experiment}
</ssd:SystemStructureDescription>
"#
    )
}

fn connection(start: &str, end: &str, annotation: &str) -> String {
    let (se, sc) = start.split_once('.').unwrap();
    let (ee, ec) = end.split_once('.').unwrap();
    format!(
        r#"    <ssd:Connections>
      <ssd:Connection startElement="{se}" startConnector="{sc}" endElement="{ee}" endConnector="{ec}">{annotation}</ssd:Connection>
    </ssd:Connections>"#
    )
}

fn binding(name: &str, value: &str) -> String {
    format!(
        r#"    <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>
      <ssv:ParameterSet version="1.0" name="p"><ssv:Parameters>
        <ssv:Parameter name="{name}"><ssv:Real value="{value}"/></ssv:Parameter>
      </ssv:Parameters></ssv:ParameterSet>
    </ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>"#
    )
}

const EXPERIMENT: &str = r#"<ssd:DefaultExperiment startTime="0" stopTime="0.01"/>"#;

/// Finding 2: `dlopen` of a shared object cut to 60 % killed `run` and `validate` with
/// SIGBUS (exit 135). Now an error that names the FMU and the binary.
#[test]
fn a_truncated_fmu_binary_is_an_error_naming_fmu_and_binary_not_a_crash() {
    let dir = scratch("truncated");
    let mut z = zip::ZipArchive::new(fs::File::open(linear()).unwrap()).unwrap();
    let out_path = dir.join("cut.fmu");
    let mut w = zip::ZipWriter::new(fs::File::create(&out_path).unwrap());
    let opts = zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    for i in 0..z.len() {
        let mut f = z.by_index(i).unwrap();
        let name = f.name().unwrap().into_owned();
        let mut data = Vec::new();
        f.read_to_end(&mut data).unwrap();
        if name == "binaries/linux64/linear.so" {
            data.truncate(data.len() * 6 / 10);
        }
        w.start_file(name, opts).unwrap();
        w.write_all(&data).unwrap();
    }
    w.finish().unwrap();
    for cmd in ["validate", "run"] {
        let args: &[&str] = if cmd == "run" {
            &["run", "cut.fmu", "--stop-time", "0.01", "-q"]
        } else {
            &["validate", "cut.fmu"]
        };
        let (code, _, err) = tern(&dir, args, LIMIT);
        assert_eq!(
            code,
            Some(1),
            "tern {cmd}: exit code (None = killed by a signal):\n{err}"
        );
        assert!(
            err.contains("cut.fmu") && err.contains("linear.so") && err.contains("truncated"),
            "tern {cmd}: {err}"
        );
    }
}

/// Finding 3: `source="/dev/zero"` read until memory ran out, a FIFO blocked forever.
#[test]
fn a_component_source_that_is_a_device_or_a_fifo_is_refused() {
    let dir = scratch("devzero");
    let fifo = dir.join("pipe.fmu");
    let made = Command::new("mkfifo").arg(&fifo).status().is_ok_and(|s| s.success());
    let mut sources = vec![("/dev/zero".to_owned(), "a device")];
    if made {
        sources.push((fifo.display().to_string(), "a FIFO"));
    }
    for (source, kind) in sources {
        fs::write(dir.join("s.ssd"), one_linear_ssd(&source, "", EXPERIMENT)).unwrap();
        for cmd in ["validate", "run"] {
            let (code, _, err) = tern(&dir, &[cmd, "s.ssd"], LIMIT);
            assert_eq!(code, Some(1), "{cmd} {source}: {err}");
            assert!(
                err.contains(&source) && err.contains("not a regular file") && err.contains(kind),
                "{cmd} {source}: {err}"
            );
        }
    }
    // the system file itself
    let (code, _, err) = tern(&dir, &["validate", "/dev/zero"], LIMIT);
    assert_eq!(code, Some(1), "{err}");
    assert!(err.contains("/dev/zero"), "{err}");
}

/// Finding 6: `validate` said "valid" where `run` failed at once: a bound value the FMU
/// refuses (1e309 reads as infinity), NaN default-experiment times.
#[test]
fn validate_initializes_like_run_and_refuses_what_run_refuses() {
    let dir = scratch("validate-init");
    fs::write(
        dir.join("good.ssd"),
        one_linear_ssd("resources/linear.fmu", &binding("lin.k", "2"), EXPERIMENT),
    )
    .unwrap();
    let (code, out, err) = tern(&dir, &["validate", "good.ssd"], LIMIT);
    assert_eq!(code, Some(0), "{out}{err}");

    fs::write(
        dir.join("inf.ssd"),
        one_linear_ssd("resources/linear.fmu", &binding("lin.k", "1e309"), EXPERIMENT),
    )
    .unwrap();
    let (run_code, _, run_err) = tern(&dir, &["run", "inf.ssd", "-q"], LIMIT);
    assert_eq!(run_code, Some(1), "run refuses it: {run_err}");
    let (code, out, err) = tern(&dir, &["validate", "inf.ssd"], LIMIT);
    assert_eq!(code, Some(1), "validate refuses it too:\n{out}{err}");
    assert!(err.contains("inf.ssd") && err.contains("'k'"), "{err}");

    let nan = r#"<ssd:DefaultExperiment startTime="NaN" stopTime="1"/>"#;
    fs::write(dir.join("nan.ssd"), one_linear_ssd("resources/linear.fmu", "", nan)).unwrap();
    let (code, out, err) = tern(&dir, &["validate", "nan.ssd"], LIMIT);
    assert_eq!(code, Some(1), "{out}{err}");
    assert!(err.contains("nan.ssd") && err.contains("NaN"), "{err}");
}

/// Finding 7: a misspelt link annotation ran the system without its link, silently; a
/// connection from an input to an output was reversed silently.
#[test]
fn unknown_tern_annotations_and_reversed_connections_are_warned_about_and_links_listed() {
    let dir = scratch("annotations");
    let link = |ty: &str, ns: &str| {
        format!(
            r#"<ssd:Annotations><ssc:Annotation type="{ty}"><tern:Link xmlns:tern="{ns}" delay="0.3" loss="0.05" seed="7"/></ssc:Annotation></ssd:Annotations>"#
        )
    };
    let good = one_linear_ssd(
        "resources/linear.fmu",
        &connection("lin.y", "lin2.u", &link("org.tern.link", "urn:tern:link:1")),
        EXPERIMENT,
    );
    fs::write(dir.join("good.ssd"), good).unwrap();
    let (code, out, err) = tern(&dir, &["validate", "good.ssd"], LIMIT);
    assert_eq!(code, Some(0), "{out}{err}");
    assert!(
        out.contains("link lin.y -> lin2.u: delay 0.3 s") && out.contains("loss 0.05"),
        "{out}"
    );

    let typo = one_linear_ssd(
        "resources/linear.fmu",
        &connection("lin.y", "lin2.u", &link("org.tern.lnk", "urn:tern:link:1")),
        EXPERIMENT,
    );
    fs::write(dir.join("typo.ssd"), typo).unwrap();
    let (code, out, _) = tern(&dir, &["validate", "typo.ssd"], LIMIT);
    assert_eq!(code, Some(0), "{out}");
    assert!(
        out.contains("typo.ssd:") && out.contains("'org.tern.lnk'") && out.contains("not one Tern knows"),
        "{out}"
    );
    assert!(!out.contains("link lin.y"), "no link found: {out}");
    let (code, _, err) = tern(&dir, &["run", "typo.ssd"], LIMIT);
    assert_eq!(code, Some(0));
    assert!(err.contains("warning") && err.contains("org.tern.lnk"), "{err}");

    let other_ns = one_linear_ssd(
        "resources/linear.fmu",
        &connection("lin.y", "lin2.u", &link("org.tern.link", "urn:tern:link:2")),
        EXPERIMENT,
    );
    fs::write(dir.join("ns.ssd"), other_ns).unwrap();
    let (code, _, err) = tern(&dir, &["validate", "ns.ssd"], LIMIT);
    assert_eq!(
        code,
        Some(1),
        "a link annotation without a Link of its namespace: {err}"
    );
    assert!(err.contains("ns.ssd") && err.contains("urn:tern:link:1"), "{err}");

    let reversed = one_linear_ssd("resources/linear.fmu", &connection("lin2.u", "lin.y", ""), EXPERIMENT);
    fs::write(dir.join("rev.ssd"), reversed).unwrap();
    let (code, out, _) = tern(&dir, &["validate", "rev.ssd"], LIMIT);
    assert_eq!(code, Some(0), "{out}");
    assert!(
        out.contains("from an input to an output") && out.contains("read as lin.y -> lin2.u"),
        "{out}"
    );
}
