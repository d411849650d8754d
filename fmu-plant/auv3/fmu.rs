//! The `auv3` FMU binary: the FMI 2.0 C API of fmu-export over [`auv3::Auv3`], and the
//! `ternDescribe` symbol `fmu-pack` reads its modelDescription.xml from.
//! `cargo build --release -p auv3 --example auv3` (scripts/build-fmus builds them all).
#![deny(unsafe_code)]

fmu_export::export_fmu!(auv3::Auv3);
