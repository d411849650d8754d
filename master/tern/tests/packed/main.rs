//! The tests that need the packed FMUs of `dist/fmu` (`scripts/build-fmus`): the `tern` command
//! run as a user would (`CARGO_BIN_EXE_tern`), and the library's import of real FMUs. They
//! are the test target `packed`, built only with the feature `packed-fmus`, which the test
//! command (`scripts/test`) turns on after packing: a plain `cargo test --workspace` on a
//! clean clone, with no `dist/fmu`, does not build them.

mod binaries;
mod cli_results;
mod cli_tern;
mod hardening;
mod import_fmu;
