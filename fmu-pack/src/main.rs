//! `fmu-pack`: writes `dist/fmu/<id>.fmu` for every FMU binary it finds in `--linux64 DIR`
//! (used by `scripts/build-fmus`).
#![forbid(unsafe_code)]

use std::path::PathBuf;
use std::process::ExitCode;

const USAGE: &str = "usage: fmu-pack [--linux64 DIR] [--win64 DIR] [--out DIR] [--snapshots DIR] [--update-snapshots] [--scenarios DIR]";

fn main() -> ExitCode {
    let mut linux64 = PathBuf::from("target/release/examples");
    let mut win64 = None;
    let mut out = PathBuf::from("dist/fmu");
    let mut snapshots = PathBuf::from("modelDescription/snapshots");
    let mut update = false;
    let mut scenarios: Option<PathBuf> = None;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let mut val = |name: &str| args.next().ok_or_else(|| format!("{name} needs a value\n{USAGE}"));
        let r = match a.as_str() {
            "--linux64" => val("--linux64").map(|v| linux64 = v.into()),
            "--win64" => val("--win64").map(|v| win64 = Some(PathBuf::from(v))),
            "--out" => val("--out").map(|v| out = v.into()),
            "--snapshots" => val("--snapshots").map(|v| snapshots = v.into()),
            "--scenarios" => val("--scenarios").map(|v| scenarios = Some(v.into())),
            "--update-snapshots" => {
                update = true;
                Ok(())
            }
            "-h" | "--help" => {
                println!("{USAGE}");
                return ExitCode::SUCCESS;
            }
            other => Err(format!("unknown argument '{other}'\n{USAGE}")),
        };
        if let Err(e) = r {
            eprintln!("fmu-pack: {e}");
            return ExitCode::from(2);
        }
    }
    let entries = match fmu_pack::discover(&linux64) {
        Ok(e) => e,
        Err(e) => {
            eprintln!("fmu-pack: {e}");
            return ExitCode::FAILURE;
        }
    };
    let bins = fmu_pack::Binaries { linux64, win64 };
    let mut ok = true;
    for e in &entries {
        if let Err(err) = fmu_pack::check_entry(e) {
            eprintln!("fmu-pack: {err}");
            ok = false;
            continue;
        }
        match fmu_pack::pack(e, &bins, &out) {
            Ok(p) => println!(
                "fmu-pack: wrote {}{}",
                p.display(),
                if bins.win64.is_some() {
                    " (linux64, win64)"
                } else {
                    " (linux64)"
                }
            ),
            Err(err) => {
                eprintln!("fmu-pack: {}: {err}", e.identifier);
                ok = false;
            }
        }
    }
    if let Some(dir) = &scenarios {
        let mut ssds: Vec<PathBuf> = std::fs::read_dir(dir)
            .map(|r| r.filter_map(|e| e.ok()).map(|e| e.path()).collect())
            .unwrap_or_default();
        ssds.retain(|p| p.extension().is_some_and(|e| e == "ssd"));
        ssds.sort();
        for ssd in ssds {
            match fmu_pack::pack_scenario(&ssd, &out) {
                Ok(p) => println!("fmu-pack: wrote {}", p.display()),
                Err(e) => {
                    eprintln!("fmu-pack: {e}");
                    ok = false;
                }
            }
        }
    }
    match fmu_pack::check_snapshots(&entries, &snapshots, update) {
        Ok(d) if d.is_empty() => {}
        Ok(d) if update => println!("fmu-pack: updated snapshots of {}", d.join(", ")),
        Ok(d) => {
            eprintln!(
                "fmu-pack: generated modelDescription.xml differs from {} for {}: review the interface change and run scripts/build-fmus --update-snapshots",
                snapshots.display(),
                d.join(", ")
            );
            ok = false;
        }
        Err(e) => {
            eprintln!("fmu-pack: snapshots: {e}");
            ok = false;
        }
    }
    if ok { ExitCode::SUCCESS } else { ExitCode::FAILURE }
}
