//! The `path` FMU binary: the FMI 2.0 C API of fmu-export over [`path::PathModel`], and the
//! `ternDescribe` symbol `fmu-pack` reads its modelDescription.xml from.
//! `cargo build --release -p path --example path` (scripts/build-fmus builds them all).
#![deny(unsafe_code)]

fmu_export::export_fmu!(path::PathModel);
