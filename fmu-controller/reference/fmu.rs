//! The `reference` FMU binary: the FMI 2.0 C API of fmu-export over [`reference::Reference`], and the
//! `ternDescribe` symbol `fmu-pack` reads its modelDescription.xml from.
//! `cargo build --release -p reference --example reference` (scripts/build-fmus builds them all).
#![deny(unsafe_code)]

fmu_export::export_fmu!(reference::Reference);
