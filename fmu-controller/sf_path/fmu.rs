//! The `sf_path` FMU binary: the FMI 2.0 C API of fmu-export over [`sf_path_following::SfPath`], and the
//! `ternDescribe` symbol `fmu-pack` reads its modelDescription.xml from.
//! `cargo build --release -p sf-path-following --example sf_path` (scripts/build-fmus builds them all).
#![deny(unsafe_code)]

fmu_export::export_fmu!(sf_path_following::SfPath);
