fn main() {
    // The C shim of the importers' logger (feature `logger`); an FMU binary, which only calls
    // the importer's logger, needs no C compiler for its target.
    if std::env::var_os("CARGO_FEATURE_LOGGER").is_some() {
        println!("cargo:rerun-if-changed=src/logger.c");
        cc::Build::new()
            .file("src/logger.c")
            .warnings(true)
            .compile("tern_fmi2_logger");
    }
}
