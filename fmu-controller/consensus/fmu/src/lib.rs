//! The `consensus` FMU binary. This crate holds nothing but the export: the model lives in the
//! `consensus-formation` crate, the C API in `fmu-export`.
#![deny(unsafe_code)]

fmu_export::export_fmu!(consensus_formation::Consensus);
