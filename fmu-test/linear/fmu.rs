//! The `linear` FMU binary: the FMI 2.0 C API of fmu-export over [`linear::Linear`], and the
//! `ternDescribe` symbol `fmu-pack` reads its modelDescription.xml from.
//! `cargo build --release -p linear --example linear` (scripts/build-fmus builds them all).
#![deny(unsafe_code)]

fmu_export::export_fmu!(linear::Linear);
