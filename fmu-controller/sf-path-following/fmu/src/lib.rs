//! The `sf_path` FMU binary. This crate holds nothing but the export: the model lives in the
//! `sf-path-following` crate, the C API in `fmu-export`.
#![deny(unsafe_code)]

fmu_export::export_fmu!(sf_path_following::SfPath);
