//! The `auv5` FMU binary: the FMI 2.0 C API of fmu-export over [`auv5::Auv5Plant`], and the
//! `ternDescribe` symbol `fmu-pack` reads its modelDescription.xml from.
//! `cargo build --release -p auv5 --example auv5` (scripts/build-fmus builds them all).
#![deny(unsafe_code)]

fmu_export::export_fmu!(auv5::Auv5Plant);
