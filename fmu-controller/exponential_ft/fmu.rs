//! The `exponential_ft` FMU binary: the FMI 2.0 C API of fmu-export over [`exponential_ft::ExponentialFt`], and the
//! `ternDescribe` symbol `fmu-pack` reads its modelDescription.xml from.
//! `cargo build --release -p exponential-ft --example exponential_ft` (scripts/build-fmus builds them all).
#![deny(unsafe_code)]

fmu_export::export_fmu!(exponential_ft::ExponentialFt);
