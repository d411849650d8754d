//! The `depth_heading` FMU binary. This crate holds nothing but the export: the controller lives
//! in the `depth-heading` crate, the C API in `fmu-export`.
#![deny(unsafe_code)]

fmu_export::export_fmu!(depth_heading::DepthHeading);
