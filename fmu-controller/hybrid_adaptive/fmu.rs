//! The `hybrid_adaptive` FMU binary: the FMI 2.0 C API of fmu-export over [`hybrid_adaptive::HybridAdaptive`], and the
//! `ternDescribe` symbol `fmu-pack` reads its modelDescription.xml from.
//! `cargo build --release -p hybrid-adaptive --example hybrid_adaptive` (scripts/build-fmus builds them all).
#![deny(unsafe_code)]

fmu_export::export_fmu!(hybrid_adaptive::HybridAdaptive);
