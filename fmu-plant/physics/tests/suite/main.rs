//! The integration tests of this crate as one test binary (one link instead of 6).

mod common;

mod elliptic;
mod ground_effect;
mod quat;
mod rigid_body;
mod rotors;
mod so3;
