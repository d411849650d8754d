//! The `tailsitter` FMU binary: the FMI 2.0 C API of fmu-export over [`tailsitter::Tailsitter`], and the
//! `ternDescribe` symbol `fmu-pack` reads its modelDescription.xml from.
//! `cargo build --release -p tailsitter --example tailsitter` (scripts/build-fmus builds them all).
#![deny(unsafe_code)]

fmu_export::export_fmu!(tailsitter::Tailsitter);
