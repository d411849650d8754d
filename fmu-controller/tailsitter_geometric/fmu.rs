//! The `tailsitter_geometric` FMU binary: the FMI 2.0 C API of fmu-export over [`tailsitter_geometric::TailsitterGeometric`], and the
//! `ternDescribe` symbol `fmu-pack` reads its modelDescription.xml from.
//! `cargo build --release -p tailsitter-geometric --example tailsitter_geometric` (scripts/build-fmus builds them all).
#![deny(unsafe_code)]

fmu_export::export_fmu!(tailsitter_geometric::TailsitterGeometric);
