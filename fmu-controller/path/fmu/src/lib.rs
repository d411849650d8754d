//! The `path` FMU binary. This crate holds nothing but the export: the model lives in the
//! `guidance-path` crate, the C API in `fmu-export`.
#![deny(unsafe_code)]

fmu_export::export_fmu!(guidance_path::PathModel);
