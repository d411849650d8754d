//! Checks of an FMU's shared library before the dynamic loader maps it.
//!
//! `dlopen` maps the file's segments and touches them: a truncated ELF file maps pages
//! past its end, and the first access to them kills the whole process with SIGBUS. So the
//! headers are read and every extent they declare is checked against the file's length
//! first: ELF header (class and byte order of this build, a shared object), program
//! headers, segment extents, section header table; for a PE DLL the DOS and PE headers and
//! the section extents. The loader still checks everything else; this only makes sure the
//! file is whole.

use std::path::Path;

/// Checks that `library` is a whole shared object of this platform's format. The message
/// says what is wrong; the caller names the FMU and the binary.
pub fn check(library: &Path) -> Result<(), String> {
    let meta = std::fs::metadata(library).map_err(|e| format!("cannot read: {e}"))?;
    if !meta.is_file() {
        return Err("not a regular file".into());
    }
    let bytes = std::fs::read(library).map_err(|e| format!("cannot read: {e}"))?;
    if cfg!(target_os = "windows") {
        check_pe(&bytes)
    } else if cfg!(target_os = "macos") {
        Ok(()) // Mach-O: left to the loader
    } else {
        check_elf(&bytes)
    }
}

fn u16_at(b: &[u8], off: u64, le: bool) -> Option<u64> {
    let s = b.get(off as usize..(off as usize).checked_add(2)?)?;
    let a = [s[0], s[1]];
    Some(if le {
        u16::from_le_bytes(a)
    } else {
        u16::from_be_bytes(a)
    } as u64)
}

fn u32_at(b: &[u8], off: u64, le: bool) -> Option<u64> {
    let s: [u8; 4] = b.get(off as usize..(off as usize).checked_add(4)?)?.try_into().ok()?;
    Some(if le {
        u32::from_le_bytes(s)
    } else {
        u32::from_be_bytes(s)
    } as u64)
}

fn u64_at(b: &[u8], off: u64, le: bool) -> Option<u64> {
    let s: [u8; 8] = b.get(off as usize..(off as usize).checked_add(8)?)?.try_into().ok()?;
    Some(if le {
        u64::from_le_bytes(s)
    } else {
        u64::from_be_bytes(s)
    })
}

/// Whether `[off, off + len)` lies within a file of `size` bytes.
fn within(off: u64, len: u64, size: u64) -> bool {
    off.checked_add(len).is_some_and(|end| end <= size)
}

/// The ELF checks (System V ABI, "ELF Header" and "Program Header").
pub fn check_elf(b: &[u8]) -> Result<(), String> {
    let size = b.len() as u64;
    let truncated = |what: &str| format!("truncated or corrupt ELF file ({size} bytes): {what}");
    if b.len() < 16 || &b[..4] != b"\x7fELF" {
        return Err("not an ELF shared object (no ELF magic number)".into());
    }
    let wide = match b[4] {
        1 => false,
        2 => true,
        c => return Err(format!("corrupt ELF header: class {c}")),
    };
    let le = match b[5] {
        1 => true,
        2 => false,
        d => return Err(format!("corrupt ELF header: data encoding {d}")),
    };
    let ours_wide = cfg!(target_pointer_width = "64");
    if wide != ours_wide {
        return Err(format!(
            "a {}-bit ELF file; this tern is {}-bit",
            if wide { 64 } else { 32 },
            if ours_wide { 64 } else { 32 }
        ));
    }
    if le != cfg!(target_endian = "little") {
        return Err("an ELF file of the other byte order than this machine's".into());
    }
    let header = if wide { 64 } else { 52 };
    if size < header {
        return Err(truncated("the ELF header is cut"));
    }
    let e_type = u16_at(b, 16, le).unwrap_or(0);
    if e_type != 3 {
        return Err(format!("ELF type {e_type}, not a shared object (ET_DYN = 3)"));
    }
    let (phoff, shoff, phentsize, phnum, shentsize, shnum) = if wide {
        (
            u64_at(b, 32, le),
            u64_at(b, 40, le),
            u16_at(b, 54, le),
            u16_at(b, 56, le),
            u16_at(b, 58, le),
            u16_at(b, 60, le),
        )
    } else {
        (
            u32_at(b, 28, le),
            u32_at(b, 32, le),
            u16_at(b, 42, le),
            u16_at(b, 44, le),
            u16_at(b, 46, le),
            u16_at(b, 48, le),
        )
    };
    let (Some(phoff), Some(shoff), Some(phentsize), Some(phnum), Some(shentsize), Some(shnum)) =
        (phoff, shoff, phentsize, phnum, shentsize, shnum)
    else {
        return Err(truncated("the ELF header is cut"));
    };
    let min_ph = if wide { 56 } else { 32 };
    if phnum == 0 || phentsize < min_ph {
        return Err(format!(
            "corrupt ELF header: {phnum} program headers of {phentsize} bytes"
        ));
    }
    if !within(phoff, phentsize * phnum, size) {
        return Err(truncated(&format!(
            "its {phnum} program headers at offset {phoff} end past the end of the file"
        )));
    }
    if shnum > 0 && !within(shoff, shentsize * shnum, size) {
        return Err(truncated(&format!(
            "its {shnum} section headers at offset {shoff} end past the end of the file"
        )));
    }
    for k in 0..phnum {
        let p = phoff + k * phentsize;
        let p_type = u32_at(b, p, le).unwrap_or(0);
        let (offset, filesz) = if wide {
            (u64_at(b, p + 8, le), u64_at(b, p + 32, le))
        } else {
            (u32_at(b, p + 4, le), u32_at(b, p + 16, le))
        };
        let (Some(offset), Some(filesz)) = (offset, filesz) else {
            return Err(truncated("a program header is cut"));
        };
        // PT_LOAD, PT_DYNAMIC, PT_INTERP, PT_NOTE, PT_TLS, PT_GNU_EH_FRAME: read by the loader.
        let read = matches!(p_type, 1..=4 | 7 | 0x6474_e550);
        if read && !within(offset, filesz, size) {
            return Err(truncated(&format!(
                "segment {k} (type {p_type:#x}) spans bytes {offset}..{} of a {size}-byte file",
                offset.saturating_add(filesz)
            )));
        }
    }
    Ok(())
}

/// The PE checks (Microsoft PE/COFF specification: MS-DOS stub, COFF file header, section
/// table).
pub fn check_pe(b: &[u8]) -> Result<(), String> {
    let size = b.len() as u64;
    let truncated = |what: &str| format!("truncated or corrupt PE file ({size} bytes): {what}");
    if b.len() < 64 || &b[..2] != b"MZ" {
        return Err("not a PE DLL (no MZ signature)".into());
    }
    let pe = u32_at(b, 0x3c, true).unwrap_or(u64::MAX);
    if !within(pe, 24, size) || &b[pe as usize..pe as usize + 4] != b"PE\0\0" {
        return Err(truncated("no PE signature where the DOS header points"));
    }
    let coff = pe + 4;
    let machine = u16_at(b, coff, true).unwrap_or(0);
    let want = if cfg!(target_arch = "x86_64") {
        Some(0x8664)
    } else if cfg!(target_arch = "aarch64") {
        Some(0xaa64)
    } else if cfg!(target_arch = "x86") {
        Some(0x14c)
    } else {
        None
    };
    if want.is_some_and(|w| w != machine) {
        return Err(format!("a PE file for machine {machine:#x}, not this machine's"));
    }
    let nsections = u16_at(b, coff + 2, true).unwrap_or(0);
    let optional = u16_at(b, coff + 16, true).unwrap_or(0);
    let characteristics = u16_at(b, coff + 18, true).unwrap_or(0);
    if characteristics & 0x2000 == 0 {
        return Err("a PE file that is not a DLL (IMAGE_FILE_DLL not set)".into());
    }
    let table = coff + 20 + optional;
    if !within(table, 40 * nsections, size) {
        return Err(truncated(&format!(
            "its {nsections} section headers end past the end of the file"
        )));
    }
    for k in 0..nsections {
        let s = table + 40 * k;
        let raw_size = u32_at(b, s + 16, true).unwrap_or(0);
        let raw_ptr = u32_at(b, s + 20, true).unwrap_or(0);
        if raw_size > 0 && !within(raw_ptr, raw_size, size) {
            return Err(truncated(&format!(
                "section {k} spans bytes {raw_ptr}..{} of a {size}-byte file",
                raw_ptr + raw_size
            )));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// This test binary's own ELF file passes, and every cut of it is refused without a
    /// crash (the checks read only within the bytes).
    #[cfg(target_os = "linux")]
    #[test]
    fn elf_cuts_are_refused() {
        let me = std::fs::read(std::env::current_exe().unwrap()).unwrap();
        // A test executable is ET_DYN (position independent) on current toolchains; only
        // the extents are of interest here.
        let whole = check_elf(&me);
        if let Err(e) = &whole {
            assert!(e.contains("ELF type 2"), "{e}");
            return;
        }
        for frac in [0.0, 0.01, 0.3, 0.6, 0.9, 0.999] {
            let cut = &me[..(me.len() as f64 * frac) as usize];
            let e = check_elf(cut).unwrap_err();
            assert!(e.contains("ELF") && !e.is_empty(), "{frac}: {e}");
        }
        let mut bad = me.clone();
        bad[4] = 9;
        assert!(check_elf(&bad).unwrap_err().contains("class 9"));
        assert!(check_elf(b"MZ not an elf").unwrap_err().contains("no ELF magic"));
    }

    #[test]
    fn pe_garbage_and_cuts_are_refused() {
        assert!(check_pe(b"\x7fELF").unwrap_err().contains("MZ"));
        let mut b = vec![0u8; 512];
        b[..2].copy_from_slice(b"MZ");
        b[0x3c] = 0x80;
        b[0x80..0x84].copy_from_slice(b"PE\0\0");
        b[0x84..0x86].copy_from_slice(&0x8664u16.to_le_bytes());
        b[0x86..0x88].copy_from_slice(&1u16.to_le_bytes()); // one section
        b[0x94..0x96].copy_from_slice(&0u16.to_le_bytes()); // no optional header
        b[0x96..0x98].copy_from_slice(&0x2000u16.to_le_bytes()); // DLL
        let sec = 0x98;
        b[sec + 16..sec + 20].copy_from_slice(&100u32.to_le_bytes());
        b[sec + 20..sec + 24].copy_from_slice(&400u32.to_le_bytes());
        if cfg!(target_arch = "x86_64") {
            assert_eq!(check_pe(&b), Ok(()));
            let e = check_pe(&b[..450]).unwrap_err();
            assert!(e.contains("section 0 spans bytes 400..500 of a 450-byte file"), "{e}");
            assert!(check_pe(&b[..0x90]).is_err());
        }
    }
}
