//! The `hierarchical` FMU binary: the FMI 2.0 C API of fmu-export over [`hierarchical::Hierarchical`], and the
//! `ternDescribe` symbol `fmu-pack` reads its modelDescription.xml from.
//! `cargo build --release -p hierarchical --example hierarchical` (scripts/build-fmus builds them all).
#![deny(unsafe_code)]

fmu_export::export_fmu!(hierarchical::Hierarchical);
