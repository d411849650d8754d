//! The `depth_heading` FMU binary: the FMI 2.0 C API of fmu-export over [`depth_heading::DepthHeading`], and the
//! `ternDescribe` symbol `fmu-pack` reads its modelDescription.xml from.
//! `cargo build --release -p depth-heading --example depth_heading` (scripts/build-fmus builds them all).
#![deny(unsafe_code)]

fmu_export::export_fmu!(depth_heading::DepthHeading);
