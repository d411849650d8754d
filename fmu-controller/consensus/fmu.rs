//! The `consensus` FMU binary: the FMI 2.0 C API of fmu-export over [`consensus::Consensus`], and the
//! `ternDescribe` symbol `fmu-pack` reads its modelDescription.xml from.
//! `cargo build --release -p consensus --example consensus` (scripts/build-fmus builds them all).
#![deny(unsafe_code)]

fmu_export::export_fmu!(consensus::Consensus);
