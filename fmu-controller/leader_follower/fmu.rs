//! The `leader_follower` FMU binary: the FMI 2.0 C API of fmu-export over [`leader_follower::LeaderFollower`], and the
//! `ternDescribe` symbol `fmu-pack` reads its modelDescription.xml from.
//! `cargo build --release -p leader-follower --example leader_follower` (scripts/build-fmus builds them all).
#![deny(unsafe_code)]

fmu_export::export_fmu!(leader_follower::LeaderFollower);
