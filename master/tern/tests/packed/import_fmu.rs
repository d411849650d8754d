//! FMU import against the real multirotor FMU (`dist/fmu/multirotor.fmu`, built by
//! `scripts/build-fmus`) and against broken FMUs built here with the zip crate.

use std::fs;
use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU32, Ordering};

use tern_master::import::{self, Fmu, FmuFactory, FmuSlave, FmuVariableType, ImportError, StartValue};
use tern_master::observer::MemoryObserver;
use tern_master::slave::{Causality, FailureStatus, Slave, SlaveFactory, Value};
use tern_master::{Simulation, SimulationConfig, System};

// Value references of the multirotor FMU (see its modelDescription.xml).
const M: u32 = 0;
const G: u32 = 1;
const F: u32 = 100;
const P3: u32 = 202;
const V3: u32 = 205;

/// The real FMU; a missing file is a setup error with the command that makes it.
fn multirotor() -> PathBuf {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../dist/fmu/multirotor.fmu");
    assert!(
        p.is_file(),
        "{} is missing: run scripts/build-fmus (from the repository root) before these tests",
        p.display()
    );
    p
}

/// A directory under the target dir, removed when dropped.
struct Temp(PathBuf);

impl Temp {
    fn new(tag: &str) -> Temp {
        static N: AtomicU32 = AtomicU32::new(0);
        let p = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!(
            "import-{tag}-{}-{}",
            std::process::id(),
            N.fetch_add(1, Ordering::Relaxed)
        ));
        let _ = fs::remove_dir_all(&p);
        fs::create_dir_all(&p).unwrap();
        Temp(p)
    }
    fn path(&self) -> &Path {
        &self.0
    }
    fn cache(&self) -> PathBuf {
        self.0.join("cache")
    }
}

impl Drop for Temp {
    fn drop(&mut self) {
        let _ = fs::remove_dir_all(&self.0);
    }
}

fn entries(fmu: &Path) -> Vec<(String, Vec<u8>)> {
    let mut z = zip::ZipArchive::new(fs::File::open(fmu).unwrap()).unwrap();
    (0..z.len())
        .map(|i| {
            let mut f = z.by_index(i).unwrap();
            let mut data = Vec::new();
            f.read_to_end(&mut data).unwrap();
            (f.name().unwrap().into_owned(), data)
        })
        .collect()
}

fn write_zip(path: &Path, entries: &[(String, Vec<u8>)]) {
    let mut w = zip::ZipWriter::new(fs::File::create(path).unwrap());
    let opts = zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    for (name, data) in entries {
        w.start_file(name.as_str(), opts).unwrap();
        w.write_all(data).unwrap();
    }
    w.finish().unwrap();
}

fn model_description_xml() -> Vec<u8> {
    entries(&multirotor())
        .into_iter()
        .find(|(n, _)| n == "modelDescription.xml")
        .unwrap()
        .1
}

fn open(t: &Temp, fmu: &Path) -> Result<Fmu, ImportError> {
    Fmu::open_in(fmu, t.cache())
}

fn factory(t: &Temp) -> FmuFactory {
    open(t, &multirotor()).unwrap().load().unwrap()
}

fn initialized(f: &FmuFactory, name: &str) -> FmuSlave {
    let mut s = f.instantiate_fmu(name).unwrap();
    s.setup(0.0, Some(10.0)).unwrap();
    s.enter_initialization().unwrap();
    s.exit_initialization().unwrap();
    s
}

fn real(s: &mut dyn Slave, vr: u32) -> f64 {
    let mut v = [0.0];
    s.get_real(&[vr], &mut v).unwrap();
    v[0]
}

/// `n` steps of `h` from step index `from`, with t computed from the index (no summed float).
fn steps(s: &mut dyn Slave, from: u32, n: u32, h: f64) {
    for i in from..from + n {
        s.do_step(f64::from(i) * h, h, true).unwrap();
    }
}

#[test]
fn open_unpacks_once_and_reuses_the_directory() {
    let t = Temp::new("reuse");
    let src = multirotor();
    let first = open(&t, &src).unwrap();
    assert!(first.was_unpacked());
    let hash = import::content_hash(&fs::read(&src).unwrap());
    assert_eq!(first.hash(), hash);
    assert_eq!(first.dir(), t.cache().join("fmu").join(&hash).canonicalize().unwrap());
    let marker = first.dir().join(import::MARKER);
    for f in [
        &marker,
        &first.dir().join("modelDescription.xml"),
        &first.library_path().to_path_buf(),
    ] {
        assert!(f.is_file(), "{} missing", f.display());
    }
    assert!(first.library_path().ends_with("binaries/linux64/multirotor.so"));
    let mtime = fs::metadata(&marker).unwrap().modified().unwrap();

    let second = open(&t, &src).unwrap();
    assert!(!second.was_unpacked(), "the second open reuses the directory");
    assert_eq!(second.dir(), first.dir());
    assert_eq!(fs::metadata(&marker).unwrap().modified().unwrap(), mtime);
    // Nothing but the one directory: no temporary left behind.
    let names: Vec<_> = fs::read_dir(t.cache().join("fmu"))
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .collect();
    assert_eq!(names, [hash]);

    let uri = second.resource_uri();
    assert!(uri.starts_with("file:///") && uri.ends_with("/resources"), "{uri}");
    assert_eq!(second.model_identifier(), "multirotor");
}

#[test]
fn concurrent_opens_share_one_directory() {
    let t = Temp::new("race");
    let src = multirotor();
    let dirs: Vec<PathBuf> = std::thread::scope(|s| {
        let hs: Vec<_> = (0..4)
            .map(|_| s.spawn(|| open(&t, &src).unwrap().dir().to_path_buf()))
            .collect();
        hs.into_iter().map(|h| h.join().unwrap()).collect()
    });
    assert!(dirs.windows(2).all(|w| w[0] == w[1]));
    let n = fs::read_dir(t.cache().join("fmu")).unwrap().count();
    assert_eq!(n, 1, "one directory, no temporaries");
}

#[test]
fn description_comes_from_the_model_description() {
    let t = Temp::new("describe");
    let f = factory(&t);
    let d = f.description();
    assert_eq!(d.model_name, "Tern multirotor rigid-body plant");
    assert!(d.can_save_state);
    assert!(!d.can_interpolate_inputs);
    let fi = d.find("f").unwrap();
    assert_eq!(d.variables[fi].causality, Causality::Input);
    assert_eq!(d.variables[fi].value_reference, F);
    assert_eq!(d.variables[fi].unit.as_deref(), Some("N"));
    let p3 = d.find("p[3]").unwrap();
    assert_eq!(d.variables[p3].causality, Causality::Output);
    assert!(!d.depends_directly(p3, fi), "position has no direct feedthrough");
    assert!(d.find("actuation").is_some(), "integers are described");
    assert!(
        d.output_dependencies
            .iter()
            .any(|(o, deps)| *deps != tern_master::slave::Dependencies::Only(vec![])
                && d.variables[*o].causality == Causality::Output),
        "some outputs have direct feedthrough"
    );

    let m = f.variable("m").unwrap();
    assert_eq!(m.variable_type, FmuVariableType::Real);
    assert_eq!(m.variability, import::Variability::Fixed);
    assert_eq!(m.start, Some(StartValue::Real(4.34)));
    assert_eq!(m.unit.as_deref(), Some("kg"));
    assert_eq!(
        f.variable("limit_thrust").unwrap().start,
        Some(StartValue::Boolean(false))
    );
}

#[test]
fn free_fall_matches_g_t_squared_over_two() {
    let t = Temp::new("fall");
    let f = factory(&t);
    let mut s = initialized(&f, "plant");
    assert_eq!(real(&mut s, P3), 0.0);
    steps(&mut s, 0, 1000, 1e-3);
    let g = real(&mut s, G);
    assert_eq!(g, 9.81);
    let p = real(&mut s, P3);
    let v = real(&mut s, V3);
    assert!((p - g / 2.0).abs() < 1e-9, "p[3] = {p}, expected {}", g / 2.0);
    assert!((v - g).abs() < 1e-9, "v[3] = {v}");
    s.terminate().unwrap();
    s.terminate().unwrap(); // idempotent
}

#[test]
fn typed_get_and_set() {
    let t = Temp::new("typed");
    let f = factory(&t);
    let mut s = f.instantiate_fmu("plant").unwrap();
    s.setup(0.0, None).unwrap();
    s.set_boolean(&[0], &[true]).unwrap(); // limit_thrust
    s.set_integer(&[1], &[1]).unwrap(); // frame: quad x
    s.enter_initialization().unwrap();
    let mut i = [7, 7];
    s.get_integer(&[0, 1], &mut i).unwrap(); // actuation, frame
    assert_eq!(i, [0, 1]);
    let mut b = [false];
    s.get_boolean(&[0], &mut b).unwrap();
    assert_eq!(b, [true]);
    let mut two = [0.0];
    let err = s.get_real(&[M, G], &mut two).unwrap_err();
    assert!(err.message.contains("2 value references but 1 values"), "{err}");
}

#[test]
fn save_and_restore_continue_bit_identically() {
    let t = Temp::new("state");
    let f = factory(&t);
    let mut s = initialized(&f, "plant");
    s.set_real(&[F], &[30.0]).unwrap();
    let h = 1e-3;
    steps(&mut s, 0, 300, h);
    s.save_state().unwrap();
    steps(&mut s, 300, 100, h);
    s.save_state().unwrap(); // overwrites the one slot
    let at_400 = (real(&mut s, P3), real(&mut s, V3));
    steps(&mut s, 400, 300, h);
    let at_700 = (real(&mut s, P3), real(&mut s, V3));

    s.restore_state().unwrap();
    assert_eq!(real(&mut s, P3).to_bits(), at_400.0.to_bits());
    assert_eq!(real(&mut s, V3).to_bits(), at_400.1.to_bits());
    steps(&mut s, 400, 300, h);
    assert_eq!(real(&mut s, P3).to_bits(), at_700.0.to_bits());
    assert_eq!(real(&mut s, V3).to_bits(), at_700.1.to_bits());
    // Restoring again goes back to step 400 once more (the slot is kept).
    s.restore_state().unwrap();
    assert_eq!(real(&mut s, P3).to_bits(), at_400.0.to_bits());
}

#[test]
fn restore_without_save_is_an_error() {
    let t = Temp::new("nostate");
    let f = factory(&t);
    let mut s = initialized(&f, "plant");
    let e = s.restore_state().unwrap_err();
    assert!(e.message.contains("no state"), "{e}");
}

#[test]
fn missing_file_is_named() {
    let t = Temp::new("missing");
    let p = t.path().join("nope.fmu");
    let e = open(&t, &p).unwrap_err();
    assert!(matches!(e, ImportError::Read { .. }), "{e:?}");
    let s = e.to_string();
    assert!(s.contains("nope.fmu") && s.contains("cannot read"), "{s}");
}

#[test]
fn non_zip_file_is_named() {
    let t = Temp::new("notzip");
    let p = t.path().join("text.fmu");
    fs::write(&p, "this is not a zip archive\n").unwrap();
    let e = open(&t, &p).unwrap_err();
    assert!(matches!(e, ImportError::NotZip { .. }), "{e:?}");
    assert!(e.to_string().contains("text.fmu"), "{e}");
    assert!(!t.cache().join("fmu").exists(), "nothing unpacked");
}

#[test]
fn zip_without_model_description_is_named() {
    let t = Temp::new("nomd");
    let p = t.path().join("empty.fmu");
    write_zip(&p, &[("documentation/index.html".into(), b"<html/>".to_vec())]);
    let e = open(&t, &p).unwrap_err();
    assert!(matches!(e, ImportError::NoModelDescription { .. }), "{e:?}");
    let s = e.to_string();
    assert!(s.contains("empty.fmu") && s.contains("modelDescription.xml"), "{s}");
}

#[test]
fn xml_error_carries_the_line() {
    let t = Temp::new("badxml");
    let p = t.path().join("bad.fmu");
    let xml = "<?xml version=\"1.0\"?>\n<fmiModelDescription fmiVersion=\"2.0\" modelName=\"m\" guid=\"{x}\">\n\
               <CoSimulation modelIdentifier=\"m\">\n</fmiModelDescription>\n";
    write_zip(&p, &[("modelDescription.xml".into(), xml.as_bytes().to_vec())]);
    let e = open(&t, &p).unwrap_err();
    assert!(matches!(e, ImportError::ModelDescription { .. }), "{e:?}");
    let s = e.to_string();
    assert!(s.contains("bad.fmu") && s.contains("modelDescription.xml:"), "{s}");
    let ImportError::ModelDescription { source, .. } = e else {
        unreachable!()
    };
    assert!(source.line >= 3, "line {} in {s}", source.line);
}

#[test]
fn model_exchange_only_is_not_co_simulation() {
    let t = Temp::new("me");
    let p = t.path().join("me.fmu");
    let xml = String::from_utf8(model_description_xml()).unwrap();
    let start = xml.find("<CoSimulation").unwrap();
    let end = start + xml[start..].find("/>").unwrap() + 2;
    let me = format!(
        "{}<ModelExchange modelIdentifier=\"multirotor\"/>{}",
        &xml[..start],
        &xml[end..]
    );
    write_zip(&p, &[("modelDescription.xml".into(), me.into_bytes())]);
    let e = open(&t, &p).unwrap_err();
    assert!(
        matches!(
            e,
            ImportError::NotCoSimulation {
                model_exchange: true,
                ..
            }
        ),
        "{e:?}"
    );
    assert!(e.to_string().contains("me.fmu"), "{e}");
}

#[test]
fn win64_only_fmu_lists_its_platforms() {
    let t = Temp::new("win64");
    let p = t.path().join("windows.fmu");
    write_zip(
        &p,
        &[
            ("modelDescription.xml".into(), model_description_xml()),
            ("binaries/win64/multirotor.dll".into(), b"MZ".to_vec()),
            ("binaries/darwin64/multirotor.dylib".into(), b"\xcf\xfa".to_vec()),
        ],
    );
    let e = open(&t, &p).unwrap_err();
    assert!(matches!(e, ImportError::NoBinary { .. }), "{e:?}");
    let s = e.to_string();
    for part in [
        "windows.fmu",
        "linux64",
        "binaries/linux64/multirotor.so",
        "has darwin64, win64",
    ] {
        assert!(s.contains(part), "{part} missing in: {s}");
    }
    assert!(!t.cache().join("fmu").exists(), "nothing unpacked");
}

#[test]
fn zip_slip_entry_is_refused_and_nothing_is_written() {
    let t = Temp::new("slip");
    let p = t.path().join("slip.fmu");
    let mut files = entries(&multirotor());
    files.push(("resources/../../../evil.txt".into(), b"x".to_vec()));
    write_zip(&p, &files);
    let e = open(&t, &p).unwrap_err();
    assert!(matches!(e, ImportError::UnsafeEntry { .. }), "{e:?}");
    let s = e.to_string();
    assert!(
        s.contains("slip.fmu") && s.contains("resources/../../../evil.txt"),
        "{s}"
    );
    let fmu_dir = t.cache().join("fmu");
    assert_eq!(
        fs::read_dir(&fmu_dir).unwrap().count(),
        0,
        "no directory or temporary left"
    );
    assert!(!t.cache().join("evil.txt").exists() && !t.path().join("evil.txt").exists());
}

#[test]
fn guid_mismatch_fails_instantiate_with_the_fmus_log_line() {
    let t = Temp::new("guid");
    let p = t.path().join("other-guid.fmu");
    let files: Vec<_> = entries(&multirotor())
        .into_iter()
        .map(|(n, d)| {
            if n != "modelDescription.xml" {
                return (n, d);
            }
            let xml = String::from_utf8(d).unwrap();
            let a = xml.find("guid=\"").unwrap() + 6;
            let b = a + xml[a..].find('"').unwrap();
            let xml = format!("{}{{00000000-0000-0000-0000-000000000000}}{}", &xml[..a], &xml[b..]);
            (n, xml.into_bytes())
        })
        .collect();
    write_zip(&p, &files);
    let f = open(&t, &p).unwrap().load().unwrap();
    let e = f.instantiate("plant").map(|_| ()).unwrap_err();
    assert_eq!(e.status, FailureStatus::Error);
    for part in ["fmi2Instantiate", "'plant'", "other-guid.fmu", "GUID", "does not match"] {
        assert!(e.message.contains(part), "{part} missing in: {}", e.message);
    }
}

#[test]
fn nan_input_fails_with_status_error_and_the_fmus_message() {
    let t = Temp::new("nan");
    let f = factory(&t);
    let mut s = initialized(&f, "plant");
    let e = s.set_real(&[F], &[f64::NAN]).unwrap_err();
    assert_eq!(e.status, FailureStatus::Error);
    assert!(
        e.message.contains("fmi2SetReal") && e.message.contains("t = 0 s"),
        "{}",
        e.message
    );
    assert!(e.message.contains("not a finite number"), "{}", e.message);
    let log = s.last_log_lines();
    assert!(
        log.iter()
            .any(|l| l.contains("not a finite number") && l.starts_with("Error")),
        "{log:#?}"
    );
    assert!(log.len() <= import::LOG_LINES);
}

#[test]
fn diverging_step_is_a_discard_with_the_last_successful_time() {
    let t = Temp::new("discard");
    let f = factory(&t);
    let mut s = f.instantiate_fmu("plant").unwrap();
    s.setup(0.0, None).unwrap();
    s.set_real(&[M], &[1e-9]).unwrap();
    s.enter_initialization().unwrap();
    s.exit_initialization().unwrap();
    steps(&mut s, 0, 10, 1e-3);
    s.set_real(&[F], &[1e308]).unwrap();
    let e = s.do_step(0.01, 1e-3, true).unwrap_err();
    assert_eq!(e.status, FailureStatus::Discard);
    for part in [
        "fmi2DoStep",
        "t = 0.01 s",
        "Discard",
        "last successful time",
        "not finite",
    ] {
        assert!(e.message.contains(part), "{part} missing in: {}", e.message);
    }
}

#[test]
fn two_instances_on_two_threads_via_the_factory() {
    let t = Temp::new("threads");
    let f = factory(&t).shared();
    let results: Vec<(f64, f64)> = std::thread::scope(|scope| {
        let hs: Vec<_> = [9.81, 1.62]
            .into_iter()
            .enumerate()
            .map(|(k, g)| {
                let f = &f;
                scope.spawn(move || {
                    let mut s = f.instantiate(&format!("plant{k}")).unwrap();
                    s.setup(0.0, Some(1.0)).unwrap();
                    s.set_real(&[G], &[g]).unwrap();
                    s.enter_initialization().unwrap();
                    s.exit_initialization().unwrap();
                    steps(s.as_mut(), 0, 1000, 1e-3);
                    (g, real(s.as_mut(), P3))
                })
            })
            .collect();
        hs.into_iter().map(|h| h.join().unwrap()).collect()
    });
    for (g, p) in results {
        assert!((p - g / 2.0).abs() < 1e-9, "g = {g}: p[3] = {p}");
    }
}

#[test]
fn the_master_runs_the_fmu() {
    let t = Temp::new("master");
    let mut system = System::new();
    system.add_component("quad", factory(&t).shared()).unwrap();
    system.set_start_value("quad", "g", Value::Real(3.0)).unwrap();
    let sim = Simulation::new(&system, SimulationConfig::fixed_step(0.0, 1.0, 1e-3).unwrap()).unwrap();
    let mut rows = MemoryObserver::new();
    sim.run(&mut [&mut rows]).unwrap();
    assert_eq!(rows.times.len(), 1001);
    let p = rows.last("quad.p[3]");
    assert!((p - 1.5).abs() < 1e-9, "p[3] = {p}");
}
