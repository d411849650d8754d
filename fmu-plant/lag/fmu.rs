//! The `lag` FMU binary: the FMI 2.0 C API of fmu-export over [`lag::Lag`], and the
//! `ternDescribe` symbol `fmu-pack` reads its modelDescription.xml from.
//! `cargo build --release -p lag --features fmu --example lag` (scripts/build-fmus builds them all).
#![deny(unsafe_code)]

fmu_export::export_fmu!(lag::Lag);
