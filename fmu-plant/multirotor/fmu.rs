//! The `multirotor` FMU binary: the FMI 2.0 C API of fmu-export over [`multirotor::Multirotor`], and the
//! `ternDescribe` symbol `fmu-pack` reads its modelDescription.xml from.
//! `cargo build --release -p multirotor --example multirotor` (scripts/build-fmus builds them all).
#![deny(unsafe_code)]

fmu_export::export_fmu!(multirotor::Multirotor);
