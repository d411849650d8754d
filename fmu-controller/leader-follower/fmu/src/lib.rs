//! The `leader_follower` FMU binary. This crate holds nothing but the export: the model lives in
//! the `leader-follower` crate, the C API in `fmu-export`.
#![deny(unsafe_code)]

fmu_export::export_fmu!(leader_follower::LeaderFollower);
