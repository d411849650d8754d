//! The `line_tracking` FMU binary: the FMI 2.0 C API of fmu-export over [`line_tracking::LineTracking`], and the
//! `ternDescribe` symbol `fmu-pack` reads its modelDescription.xml from.
//! `cargo build --release -p line-tracking --example line_tracking` (scripts/build-fmus builds them all).
#![deny(unsafe_code)]

fmu_export::export_fmu!(line_tracking::LineTracking);
