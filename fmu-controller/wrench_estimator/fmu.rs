//! The `wrench_estimator` FMU binary: the FMI 2.0 C API of fmu-export over [`wrench_estimator::WrenchEstimator`], and the
//! `ternDescribe` symbol `fmu-pack` reads its modelDescription.xml from.
//! `cargo build --release -p wrench-estimator --example wrench_estimator` (scripts/build-fmus builds them all).
#![deny(unsafe_code)]

fmu_export::export_fmu!(wrench_estimator::WrenchEstimator);
