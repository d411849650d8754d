//! The `geometric` FMU binary: the FMI 2.0 C API of fmu-export over [`geometric::Geometric`], and the
//! `ternDescribe` symbol `fmu-pack` reads its modelDescription.xml from.
//! `cargo build --release -p geometric --example geometric` (scripts/build-fmus builds them all).
#![deny(unsafe_code)]

fmu_export::export_fmu!(geometric::Geometric);
