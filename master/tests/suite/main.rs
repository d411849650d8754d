//! The master's integration tests as one test binary (one link instead of seven; they share
//! `common`). `hot_path_alloc` stays a binary of its own: it installs a counting global
//! allocator. The tests that load the packed FMUs of `dist/fmu` are in `tern/tests/packed`.

mod common;

mod algorithms;
mod links;
mod loops_and_faults;
mod ssp_errors;
mod ssp_read;
mod variable_and_system;
mod xml_mutants;
