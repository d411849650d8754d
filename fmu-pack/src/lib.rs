//! Packaging of every FMU binary of the workspace into `dist/fmu/<modelIdentifier>.fmu`.
//!
//! The packer holds no list of models: it loads each built `lib<id>.so` (the `[[example]]`
//! cdylib of a model's folder) and asks it, through its `ternDescribe` symbol, for its
//! modelDescription.xml and documentation page ([`fmu_export::ffi::DescribeFn`]), so the XML
//! of a `.fmu` is the one its binary was built with. Each `.fmu` holds
//! `modelDescription.xml`, `binaries/linux64/<id>.so`, `binaries/win64/<id>.dll` (when the
//! Windows build exists) and `documentation/index.html`. The zip is
//! deterministic: entries in a fixed order, fixed timestamps and permissions, so two
//! builds of the same sources give identical bytes.
#![deny(unsafe_code)]

use std::io::Write;
use std::path::{Path, PathBuf};

mod library;

/// One built FMU binary and what it says about itself (`ternDescribe`).
#[derive(Debug, Clone)]
pub struct Entry {
    /// The modelIdentifier.
    pub identifier: String,
    /// modelDescription.xml, as the binary generates it.
    pub xml: String,
    /// documentation/index.html.
    pub documentation: String,
}

/// The FMU binaries in `dir`: every `lib<id>.so` that exports `ternDescribe` (cargo's
/// hashed copies `lib<id>-<hash>.so` are skipped), sorted by identifier. A library whose
/// file name is not its modelIdentifier, or whose model cannot describe itself, is an error.
pub fn discover(dir: &Path) -> Result<Vec<Entry>, String> {
    let read = std::fs::read_dir(dir).map_err(|e| format!("{}: {e} (run scripts/build-fmus)", dir.display()))?;
    let mut libs: Vec<PathBuf> = read
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| {
            let name = p.file_name().and_then(|n| n.to_str()).unwrap_or("");
            name.starts_with("lib") && name.ends_with(".so") && !name.contains('-')
        })
        .collect();
    libs.sort();
    let mut out = Vec::new();
    for so in libs {
        let Some(d) = library::describe(&so)? else { continue };
        let stem = so.file_stem().and_then(|s| s.to_str()).unwrap_or("");
        if stem.strip_prefix("lib") != Some(d.identifier.as_str()) {
            return Err(format!(
                "{}: the library of modelIdentifier '{}' must be named lib{}.so (the example target's name)",
                so.display(),
                d.identifier,
                d.identifier
            ));
        }
        out.push(d);
    }
    if out.is_empty() {
        return Err(format!(
            "{}: no FMU binary (lib<id>.so exporting ternDescribe)",
            dir.display()
        ));
    }
    Ok(out)
}

/// Checks what a packed FMU promises: its XML names its identifier, and the documentation
/// page carries the GUID and documents every variable.
pub fn check_entry(e: &Entry) -> Result<(), String> {
    let md = fmu_export::model_description::ModelDescription::from_xml(&e.xml)
        .map_err(|err| format!("{}: modelDescription.xml does not parse: {err}", e.identifier))?;
    if !e.xml.contains(&format!("modelIdentifier=\"{}\"", e.identifier)) {
        return Err(format!(
            "{}: modelDescription.xml has another modelIdentifier",
            e.identifier
        ));
    }
    if !e.documentation.contains(&md.guid) {
        return Err(format!(
            "{}: the documentation page lacks the GUID {}",
            e.identifier, md.guid
        ));
    }
    for v in &md.model_variables {
        if !e.documentation.contains(&format!("<code>{}</code>", v.name)) {
            return Err(format!("{}: variable {} is not documented", e.identifier, v.name));
        }
    }
    Ok(())
}

/// Where the built libraries are.
#[derive(Debug, Clone)]
pub struct Binaries {
    /// `target/release/examples` (Linux `lib<id>.so`).
    pub linux64: PathBuf,
    /// `target/x86_64-pc-windows-gnu/win64/examples` (Windows `<id>.dll`), if built.
    pub win64: Option<PathBuf>,
}

/// The files of one FMU, in archive order.
pub fn files(e: &Entry, bins: &Binaries) -> Result<Vec<(String, Vec<u8>)>, String> {
    let mut files = vec![("modelDescription.xml".to_owned(), e.xml.clone().into_bytes())];
    let so = bins.linux64.join(format!("lib{}.so", e.identifier));
    let so_bytes =
        std::fs::read(&so).map_err(|err| format!("{}: {err} (run cargo build --release first)", so.display()))?;
    files.push((format!("binaries/linux64/{}.so", e.identifier), so_bytes));
    if let Some(w) = &bins.win64 {
        let dll = w.join(format!("{}.dll", e.identifier));
        let b = std::fs::read(&dll).map_err(|err| format!("{}: {err}", dll.display()))?;
        files.push((format!("binaries/win64/{}.dll", e.identifier), b));
    }
    files.push((
        "documentation/index.html".to_owned(),
        e.documentation.clone().into_bytes(),
    ));
    Ok(files)
}

/// A deterministic zip of `files`.
pub fn zip_bytes(files: &[(String, Vec<u8>)]) -> Result<Vec<u8>, String> {
    use zip::write::SimpleFileOptions;
    let mut w = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
    let opts = SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .compression_level(Some(6))
        .last_modified_time(zip::DateTime::default())
        .unix_permissions(0o644);
    for (name, bytes) in files {
        w.start_file(name.as_str(), opts)
            .map_err(|e| format!("zip {name}: {e}"))?;
        w.write_all(bytes).map_err(|e| format!("zip {name}: {e}"))?;
    }
    Ok(w.finish().map_err(|e| format!("zip: {e}"))?.into_inner())
}

/// Writes `<out>/<id>.fmu` and returns its path.
pub fn pack(e: &Entry, bins: &Binaries, out: &Path) -> Result<PathBuf, String> {
    let bytes = zip_bytes(&files(e, bins)?)?;
    std::fs::create_dir_all(out).map_err(|err| format!("{}: {err}", out.display()))?;
    let path = out.join(format!("{}.fmu", e.identifier));
    std::fs::write(&path, bytes).map_err(|err| format!("{}: {err}", path.display()))?;
    Ok(path)
}

/// Packs `scenarios/<name>.ssd` into `scenarios/<name>.ssp`: the SSD as
/// `SystemStructure.ssd` with its `../dist/fmu/<id>.fmu` sources pointing into the archive's
/// `resources/`, and those FMUs from `fmu_dir`. Deterministic like the FMUs.
pub fn pack_scenario(ssd: &Path, fmu_dir: &Path) -> Result<PathBuf, String> {
    const PREFIX: &str = "source=\"../dist/fmu/";
    let text = std::fs::read_to_string(ssd).map_err(|e| format!("{}: {e}", ssd.display()))?;
    let mut files = Vec::new();
    let mut fmus = Vec::new();
    let mut rest = text.as_str();
    while let Some(i) = rest.find(PREFIX) {
        let after = &rest[i + PREFIX.len()..];
        let end = after
            .find('"')
            .ok_or_else(|| format!("{}: unterminated source attribute", ssd.display()))?;
        let name = &after[..end];
        if !fmus.iter().any(|f: &String| f == name) {
            fmus.push(name.to_owned());
        }
        rest = &after[end..];
    }
    files.push((
        "SystemStructure.ssd".to_owned(),
        text.replace(PREFIX, "source=\"resources/").into_bytes(),
    ));
    for f in &fmus {
        let p = fmu_dir.join(f);
        let b = std::fs::read(&p).map_err(|e| format!("{}: {}: {e}", ssd.display(), p.display()))?;
        files.push((format!("resources/{f}"), b));
    }
    let out = ssd.with_extension("ssp");
    std::fs::write(&out, zip_bytes(&files)?).map_err(|e| format!("{}: {e}", out.display()))?;
    Ok(out)
}

/// Compares (or with `write`, updates) `modelDescription/snapshots/<id>.xml` against the
/// generated XML; returns the identifiers that differ.
pub fn check_snapshots(entries: &[Entry], dir: &Path, write: bool) -> Result<Vec<String>, String> {
    let mut differ = Vec::new();
    for e in entries {
        let path = dir.join(format!("{}.xml", e.identifier));
        let old = std::fs::read_to_string(&path).unwrap_or_default();
        if old != e.xml {
            differ.push(e.identifier.clone());
            if write {
                std::fs::write(&path, &e.xml).map_err(|err| format!("{}: {err}", path.display()))?;
            }
        }
    }
    Ok(differ)
}

#[cfg(test)]
mod tests {
    use super::*;
    use fmu_export::{Ctx, Model, ModelError, ModelInfo, Store, Variable};

    mod probe_vars {
        fmu_export::variables! {
            K = 0: parameter Real "k" = 1.0, "Gain";
            U = 1: input Real "u" = 0.0, "Input";
            Y = 2: output Real "y", "k u", feeds &["u"];
        }
    }

    #[derive(Debug, Clone)]
    struct Probe;

    impl Model for Probe {
        type Config = ();
        fn info() -> ModelInfo {
            ModelInfo {
                identifier: "probe",
                name: "probe",
                description: "test",
                start_time: 0.0,
                stop_time: 1.0,
                step_size: 0.1,
                documentation: "",
            }
        }
        fn variables() -> Vec<Variable> {
            probe_vars::table()
        }
        fn configure(_: &Store, _: &mut Ctx<'_>) -> Result<(), ModelError> {
            Ok(())
        }
        fn new(_: &Store) -> Self {
            Probe
        }
        fn initialize(&mut self, _: &(), _: &mut Store, _: &mut Ctx<'_>) -> Result<(), ModelError> {
            Ok(())
        }
        fn step(&mut self, _: &(), _: &mut Store, _: f64, _: f64, _: &mut Ctx<'_>) -> Result<(), ModelError> {
            Ok(())
        }
        fn outputs(&mut self, _: &(), _: &mut Store, _: f64) {}
    }

    fn probe() -> Entry {
        Entry {
            identifier: "probe".into(),
            xml: fmu_export::describe::describe::<Probe>().unwrap().xml,
            documentation: fmu_export::describe::documentation_html::<Probe>().unwrap(),
        }
    }

    /// What fmu-pack checks before it packs a binary's description: its identifier, the GUID
    /// on the documentation page, every variable documented.
    #[test]
    fn a_packed_description_names_its_identifier_and_documents_every_variable() {
        let e = probe();
        check_entry(&e).unwrap();
        let mut other = e.clone();
        other.identifier = "other".into();
        assert!(check_entry(&other).unwrap_err().contains("another modelIdentifier"));
        let mut undocumented = e.clone();
        undocumented.documentation = undocumented.documentation.replace("<code>y</code>", "y");
        assert!(
            check_entry(&undocumented)
                .unwrap_err()
                .contains("variable y is not documented")
        );
        let mut no_guid = e;
        let guid = fmu_export::model_description::ModelDescription::from_xml(&no_guid.xml)
            .unwrap()
            .guid;
        no_guid.documentation = no_guid.documentation.replace(&guid, "");
        assert!(check_entry(&no_guid).unwrap_err().contains("GUID"));
    }

    /// The packer reads a description from a built library's ternDescribe; a directory without
    /// one is an error naming it.
    #[test]
    fn a_directory_without_fmu_binaries_is_an_error() {
        let dir = std::env::temp_dir().join(format!("fmu-pack-empty-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let e = discover(&dir).unwrap_err();
        assert!(e.contains("no FMU binary"), "{e}");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn zip_is_deterministic_and_readable() {
        let files = vec![
            ("a.txt".to_owned(), b"hello".to_vec()),
            ("dir/b.bin".to_owned(), vec![0u8; 1000]),
        ];
        let a = zip_bytes(&files).unwrap();
        let b = zip_bytes(&files).unwrap();
        assert_eq!(a, b);
        let mut z = zip::ZipArchive::new(std::io::Cursor::new(a)).unwrap();
        assert_eq!(z.len(), 2);
        let mut s = String::new();
        std::io::Read::read_to_string(&mut z.by_name("a.txt").unwrap(), &mut s).unwrap();
        assert_eq!(s, "hello");
    }
}
