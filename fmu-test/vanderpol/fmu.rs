//! The `vanderpol` FMU binary: the FMI 2.0 C API of fmu-export over [`vanderpol::VanDerPol`], and the
//! `ternDescribe` symbol `fmu-pack` reads its modelDescription.xml from.
//! `cargo build --release -p vanderpol --example vanderpol` (scripts/build-fmus builds them all).
#![deny(unsafe_code)]

fmu_export::export_fmu!(vanderpol::VanDerPol);
