//! The `finite_time` FMU binary: the FMI 2.0 C API of fmu-export over [`finite_time::FiniteTime`], and the
//! `ternDescribe` symbol `fmu-pack` reads its modelDescription.xml from.
//! `cargo build --release -p finite-time --example finite_time` (scripts/build-fmus builds them all).
#![deny(unsafe_code)]

fmu_export::export_fmu!(finite_time::FiniteTime);
