//! The `nn_path3d` FMU binary. This crate holds nothing but the export: the controller lives
//! in the `nn-path-following` crate, the C API in `fmu-export`.
#![deny(unsafe_code)]

fmu_export::export_fmu!(nn_path_following::NnPath3d);
