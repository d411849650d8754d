//! Packaging of every FMU in the workspace into `dist/fmu/<modelIdentifier>.fmu`.
//!
//! Each `.fmu` holds `modelDescription.xml`, `binaries/linux64/<id>.so`,
//! `binaries/win64/<id>.dll` (when the Windows build exists) and
//! `documentation/index.html`, all generated from the model's variable table. The zip is
//! deterministic: entries in a fixed order, fixed timestamps and permissions, so two
//! builds of the same sources give identical bytes.
#![forbid(unsafe_code)]

use std::io::Write;
use std::path::{Path, PathBuf};

use fmu_export::Model;
use fmu_export::describe::{self, Described};

/// One FMU of the workspace.
#[derive(Debug, Clone, Copy)]
pub struct Entry {
    /// The modelIdentifier.
    pub identifier: &'static str,
    /// The library name of the `cdylib` crate that exports the model.
    pub cdylib: &'static str,
    /// The model's description (XML, GUID, table).
    pub describe: fn() -> Result<Described, String>,
    /// The documentation page.
    pub documentation: fn() -> Result<String, String>,
}

fn entry<M: Model>(cdylib: &'static str) -> Entry {
    Entry {
        identifier: M::info().identifier,
        cdylib,
        describe: describe::describe::<M>,
        documentation: describe::documentation_html::<M>,
    }
}

/// Every FMU of the workspace. A new model adds one line here.
pub fn all() -> Vec<Entry> {
    vec![
        entry::<multirotor::Multirotor>("multirotor_fmu"),
        entry::<linear::Linear>("linear_fmu"),
        entry::<vanderpol::VanDerPol>("vanderpol_fmu"),
        entry::<reference::Reference>("reference_fmu"),
        entry::<geometric::Geometric>("geometric_fmu"),
        entry::<exponential_ft::ExponentialFt>("exponential_ft_fmu"),
        entry::<finite_time::FiniteTime>("finite_time_fmu"),
        entry::<hybrid_adaptive::HybridAdaptive>("hybrid_adaptive_fmu"),
        entry::<tailsitter::Tailsitter>("tailsitter_fmu"),
        entry::<tailsitter_geometric::TailsitterGeometric>("tailsitter_geometric_fmu"),
        entry::<figure_eight::FigureEight>("figure_eight_fmu"),
        entry::<hierarchical::Hierarchical>("hierarchical_fmu"),
        entry::<wrench_estimator::WrenchEstimator>("wrench_estimator_fmu"),
        entry::<passivity::Passivity>("passivity_fmu"),
        entry::<auv6::Auv6>("auv6_fmu"),
        entry::<auv5::Auv5Plant>("auv5_fmu"),
        entry::<auv3::Auv3>("auv3_fmu"),
        entry::<guidance_path::PathModel>("path_fmu"),
        entry::<sf_path_following::SfPath>("sf_path_fmu"),
        entry::<consensus_formation::Consensus>("consensus_fmu"),
        entry::<leader_follower::LeaderFollower>("leader_follower_fmu"),
        entry::<line_tracking::LineTracking>("line_tracking_fmu"),
        entry::<depth_heading::DepthHeading>("depth_heading_fmu"),
        entry::<nn_path_following::NnPath3d>("nn_path3d_fmu"),
    ]
}

/// Where the built libraries are.
#[derive(Debug, Clone)]
pub struct Binaries {
    /// `target/release` (Linux `.so`).
    pub linux64: PathBuf,
    /// `target/x86_64-pc-windows-gnu/release` (Windows `.dll`), if built.
    pub win64: Option<PathBuf>,
}

/// The files of one FMU, in archive order.
pub fn files(e: &Entry, bins: &Binaries) -> Result<Vec<(String, Vec<u8>)>, String> {
    let d = (e.describe)()?;
    let mut files = vec![("modelDescription.xml".to_owned(), d.xml.into_bytes())];
    let so = bins.linux64.join(format!("lib{}.so", e.cdylib));
    let so_bytes =
        std::fs::read(&so).map_err(|err| format!("{}: {err} (run cargo build --release first)", so.display()))?;
    files.push((format!("binaries/linux64/{}.so", e.identifier), so_bytes));
    if let Some(w) = &bins.win64 {
        let dll = w.join(format!("{}.dll", e.cdylib));
        let b = std::fs::read(&dll).map_err(|err| format!("{}: {err}", dll.display()))?;
        files.push((format!("binaries/win64/{}.dll", e.identifier), b));
    }
    files.push(("documentation/index.html".to_owned(), (e.documentation)()?.into_bytes()));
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
pub fn check_snapshots(dir: &Path, write: bool) -> Result<Vec<String>, String> {
    let mut differ = Vec::new();
    for e in all() {
        let xml = (e.describe)()?.xml;
        let path = dir.join(format!("{}.xml", e.identifier));
        let old = std::fs::read_to_string(&path).unwrap_or_default();
        if old != xml {
            differ.push(e.identifier.to_owned());
            if write {
                std::fs::write(&path, &xml).map_err(|err| format!("{}: {err}", path.display()))?;
            }
        }
    }
    Ok(differ)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn snapshots() -> PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../modelDescription/snapshots")
    }

    #[test]
    fn committed_snapshots_match_generated_xml() {
        let differ = check_snapshots(&snapshots(), false).unwrap();
        assert!(
            differ.is_empty(),
            "modelDescription.xml of {differ:?} differs from modelDescription/snapshots/: the interface \
             changed; review it and run `scripts/build-fmus --update-snapshots`"
        );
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

    #[test]
    fn every_model_describes_and_documents_itself() {
        for e in all() {
            let d = (e.describe)().unwrap();
            assert!(d.xml.contains(&format!("modelIdentifier=\"{}\"", e.identifier)));
            let doc = (e.documentation)().unwrap();
            assert!(doc.contains(&d.guid));
            // every variable of the table is documented
            for v in d.table.variables() {
                assert!(
                    doc.contains(&format!("<code>{}</code>", v.name)),
                    "{} undocumented",
                    v.name
                );
            }
        }
    }
}
