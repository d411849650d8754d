//! The `figure_eight` FMU binary: the FMI 2.0 C API of fmu-export over [`figure_eight::FigureEight`], and the
//! `ternDescribe` symbol `fmu-pack` reads its modelDescription.xml from.
//! `cargo build --release -p figure-eight --example figure_eight` (scripts/build-fmus builds them all).
#![deny(unsafe_code)]

fmu_export::export_fmu!(figure_eight::FigureEight);
