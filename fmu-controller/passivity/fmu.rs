//! The `passivity` FMU binary: the FMI 2.0 C API of fmu-export over [`passivity::Passivity`], and the
//! `ternDescribe` symbol `fmu-pack` reads its modelDescription.xml from.
//! `cargo build --release -p passivity --example passivity` (scripts/build-fmus builds them all).
#![deny(unsafe_code)]

fmu_export::export_fmu!(passivity::Passivity);
