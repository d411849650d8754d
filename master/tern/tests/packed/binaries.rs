//! The library checks of `tern_master::import` on the real binaries of a packed FMU.

use std::io::Read;
use std::path::Path;

use tern_master::import::{check_elf, check_pe};

/// The binaries of a packed FMU pass, and cut to 60 % they are refused (the ELF one killed
/// `tern run` with SIGBUS before the check).
#[test]
fn real_fmu_binaries_pass_and_their_cuts_do_not() {
    let fmu = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../dist/fmu/linear.fmu");
    let mut z =
        zip::ZipArchive::new(std::fs::File::open(&fmu).expect("dist/fmu/linear.fmu: run scripts/build-fmus")).unwrap();
    let mut read = |name: &str| -> Option<Vec<u8>> {
        let mut f = z.by_name(name).ok()?;
        let mut b = Vec::new();
        f.read_to_end(&mut b).unwrap();
        Some(b)
    };
    let so = read("binaries/linux64/linear.so").expect("a linux64 binary");
    if cfg!(all(target_os = "linux", target_arch = "x86_64")) {
        assert_eq!(check_elf(&so), Ok(()));
        let e = check_elf(&so[..so.len() * 6 / 10]).unwrap_err();
        assert!(e.contains("truncated"), "{e}");
    }
    if let Some(dll) = read("binaries/win64/linear.dll") {
        let want = if cfg!(target_arch = "x86_64") {
            Ok(())
        } else {
            check_pe(&dll)
        };
        assert_eq!(check_pe(&dll), want);
        assert!(check_pe(&dll[..dll.len() * 6 / 10]).is_err());
    }
}
