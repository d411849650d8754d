//! The integration tests of this crate as one test binary (one link instead of 3).

mod common;

mod read_errors;
mod third_party;
mod write;
