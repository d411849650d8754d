//! FMU import: FMI 2.0 Co-Simulation FMUs as [`Slave`](crate::slave::Slave)s.
//!
//! * [`Fmu::open`] hashes the `.fmu` file, unpacks it once into the cache
//!   (`${TERN_CACHE_DIR:-${XDG_CACHE_HOME:-~/.cache}/tern}/fmu/<hash>/`, see [`cache_root`])
//!   and reads its `modelDescription.xml` with the `model-description` crate. Every error
//!   names the FMU file ([`ImportError`]).
//! * [`Fmu::load`] loads `binaries/<platform>/<modelIdentifier>.<ext>` and resolves the
//!   FMI 2.0 Co-Simulation functions, giving an [`FmuFactory`] (`Send + Sync`, the
//!   [`SlaveFactory`](crate::slave::SlaveFactory) of the master).
//! * [`FmuFactory::instantiate`](crate::slave::SlaveFactory::instantiate) creates an
//!   [`FmuSlave`] on the calling thread (FMU instances are not `Send`). Each instance has its
//!   own log sink keeping the last [`LOG_LINES`] lines for error reports.
//!
//! ```no_run
//! use tern_master::Slave;
//! use tern_master::import::Fmu;
//!
//! let fmu = Fmu::open("dist/fmu/multirotor.fmu")?;
//! let factory = fmu.load()?;
//! let mut slave = factory.instantiate_fmu("plant")?;
//! slave.setup(0.0, Some(1.0))?;
//! slave.enter_initialization()?;
//! slave.exit_initialization()?;
//! slave.do_step(0.0, 1e-3, true)?;
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! This module is the only place of the master with `unsafe` code: the FFI calls into the
//! FMU's library (`ffi.rs`, `instance.rs`) and the log sink (`log.rs`).

use std::path::PathBuf;

mod binary;
mod cache;
mod describe;
mod ffi;
mod fmu;
mod instance;
mod log;

pub use binary::{check as check_library, check_elf, check_pe};
pub use cache::{MARKER, cache_root, content_hash};
pub(crate) use cache::{MAX_ENTRY_BYTES, copy_bounded};
pub use describe::{FmuVariable, FmuVariableType, StartValue, slave_description, variables};
pub(crate) use fmu::file_kind;
pub use fmu::{BINARY_EXTENSION, Fmu, PLATFORM};
pub use instance::{FmuFactory, FmuSlave, ImportOptions};
pub use log::LOG_LINES;
/// The FMI attribute types of [`FmuVariable`], from the `model-description` crate.
pub use model_description::{Causality as FmuCausality, Initial, ModelDescription, Variability};

/// Why an FMU could not be opened or loaded. Every variant names the `.fmu` file.
#[derive(Debug, thiserror::Error)]
pub enum ImportError {
    /// The file could not be read (missing, unreadable).
    #[error("FMU '{}': cannot read the file: {source}", fmu.display())]
    Read {
        /// The FMU file.
        fmu: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
    /// The file is not a zip archive, or an entry could not be extracted.
    #[error("FMU '{}': not a valid zip archive: {message}", fmu.display())]
    NotZip {
        /// The FMU file.
        fmu: PathBuf,
        /// What the zip reader said.
        message: String,
    },
    /// An entry name would escape the unpack directory (zip-slip).
    #[error("FMU '{}': refusing archive entry '{entry}': its name {reason}", fmu.display())]
    UnsafeEntry {
        /// The FMU file.
        fmu: PathBuf,
        /// The entry name as stored in the archive.
        entry: String,
        /// Why it is refused.
        reason: &'static str,
    },
    /// The archive has no `modelDescription.xml` at its root.
    #[error("FMU '{}': the archive has no modelDescription.xml at its root", fmu.display())]
    NoModelDescription {
        /// The FMU file.
        fmu: PathBuf,
    },
    /// `modelDescription.xml` could not be read (line and column in the reader's error).
    #[error("FMU '{}': {source}", fmu.display())]
    ModelDescription {
        /// The FMU file.
        fmu: PathBuf,
        /// The reader's error (`modelDescription.xml:LINE: …`).
        source: Box<model_description::ReadError>,
    },
    /// The model description has no `<CoSimulation>` element.
    #[error(
        "FMU '{}' is not a Co-Simulation FMU: its modelDescription.xml has no <CoSimulation> element{}",
        fmu.display(),
        if *model_exchange { " (it is Model Exchange only)" } else { "" }
    )]
    NotCoSimulation {
        /// The FMU file.
        fmu: PathBuf,
        /// Whether it has a `<ModelExchange>` element instead.
        model_exchange: bool,
    },
    /// The archive has no binary for this platform.
    #[error(
        "FMU '{}' has no binary for {platform} (expected {expected}); {}",
        fmu.display(),
        describe_platforms(available, found)
    )]
    NoBinary {
        /// The FMU file.
        fmu: PathBuf,
        /// This platform's FMI name ([`PLATFORM`]).
        platform: &'static str,
        /// The path expected inside the archive.
        expected: String,
        /// The platforms (sub-directories of `binaries/`) the FMU has.
        available: Vec<String>,
        /// The files found in `binaries/<platform>/`, if that directory exists.
        found: Vec<String>,
    },
    /// The cache directory could not be determined (no `TERN_CACHE_DIR`, `XDG_CACHE_HOME`
    /// or `HOME`).
    #[error("no cache directory: set TERN_CACHE_DIR (or XDG_CACHE_HOME or HOME)")]
    NoCacheDir,
    /// The cache directory could not be written.
    #[error("FMU '{}': cannot unpack into '{}': {source}", fmu.display(), path.display())]
    Cache {
        /// The FMU file.
        fmu: PathBuf,
        /// The path that failed.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
    /// The shared library could not be loaded.
    #[error("FMU '{}': cannot load '{}': {message}", fmu.display(), library.display())]
    Load {
        /// The FMU file.
        fmu: PathBuf,
        /// The library.
        library: PathBuf,
        /// The loader's message.
        message: String,
    },
    /// A function the FMU must export is missing from its library.
    #[error("FMU '{}': '{}' does not export {symbol} ({why})", fmu.display(), library.display())]
    MissingSymbol {
        /// The FMU file.
        fmu: PathBuf,
        /// The library.
        library: PathBuf,
        /// The missing symbol.
        symbol: &'static str,
        /// Why it is needed.
        why: &'static str,
    },
}

fn describe_platforms(available: &[String], found: &[String]) -> String {
    let mut s = if available.is_empty() {
        "it has no binaries at all".to_owned()
    } else {
        format!("it has {}", available.join(", "))
    };
    if !found.is_empty() {
        s.push_str(&format!(
            " (its directory for this platform holds {})",
            found.join(", ")
        ));
    }
    s
}
