//! The `nn_path3d` FMU binary: the FMI 2.0 C API of fmu-export over [`nn_path3d::NnPath3d`], and the
//! `ternDescribe` symbol `fmu-pack` reads its modelDescription.xml from.
//! `cargo build --release -p nn-path3d --example nn_path3d` (scripts/build-fmus builds them all).
#![deny(unsafe_code)]

fmu_export::export_fmu!(nn_path3d::NnPath3d);
