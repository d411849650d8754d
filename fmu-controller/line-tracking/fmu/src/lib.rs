//! The `line_tracking` FMU binary. This crate holds nothing but the export: the controller lives in
//! the `line-tracking` crate, the C API in `fmu-export`.
#![deny(unsafe_code)]

fmu_export::export_fmu!(line_tracking::LineTracking);
