//! The `auv6` FMU binary: the FMI 2.0 C API of fmu-export over [`auv6::Auv6`], and the
//! `ternDescribe` symbol `fmu-pack` reads its modelDescription.xml from.
//! `cargo build --release -p auv6 --example auv6` (scripts/build-fmus builds them all).
#![deny(unsafe_code)]

fmu_export::export_fmu!(auv6::Auv6);
