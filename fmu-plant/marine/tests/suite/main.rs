//! The integration tests of this crate as one test binary (one link instead of 3).

mod hydro;
mod reduced;
mod vehicle;
