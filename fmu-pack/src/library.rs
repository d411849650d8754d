//! Reading a built FMU binary's own description through its `ternDescribe` symbol
//! ([`fmu_export::ffi::DescribeFn`]). The only `unsafe` code of the packer.
#![allow(unsafe_code)]

use std::ffi::{CStr, c_char};
use std::path::Path;

use fmu_export::ffi::{DESCRIBE_DOCUMENTATION, DESCRIBE_ERROR, DESCRIBE_IDENTIFIER, DESCRIBE_XML, DescribeFn};

use crate::Entry;

/// The description of the library at `so`, or `None` when it exports no `ternDescribe`
/// (not an FMU of this workspace).
pub fn describe(so: &Path) -> Result<Option<Entry>, String> {
    // SAFETY: the libraries are this workspace's own build output; loading one runs no
    // initialisers beyond Rust's std.
    let lib = unsafe { libloading::Library::new(so) }.map_err(|e| format!("{}: cannot load: {e}", so.display()))?;
    // SAFETY: `ternDescribe` has the signature `DescribeFn` (checked where export_fmu! emits it).
    let f: DescribeFn = match unsafe { lib.get::<DescribeFn>(b"ternDescribe\0") } {
        Ok(sym) => *sym,
        Err(_) => return Ok(None),
    };
    let text = |what| {
        let p: *const c_char = f(what);
        // SAFETY: null or a NUL-terminated string that lives as long as the library, which
        // is alive here; copied out before it is unloaded.
        (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
    };
    let identifier = text(DESCRIBE_IDENTIFIER).unwrap_or_default();
    match (text(DESCRIBE_XML), text(DESCRIBE_DOCUMENTATION)) {
        (Some(xml), Some(documentation)) => Ok(Some(Entry {
            identifier,
            xml,
            documentation,
        })),
        _ => Err(format!(
            "{}: model '{identifier}' cannot describe itself: {}",
            so.display(),
            text(DESCRIBE_ERROR).unwrap_or_default()
        )),
    }
}
