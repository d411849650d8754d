//! A dependency-free fuzz harness for the XML readers, on stable Rust: mutants of the
//! modelDescription snapshots and of the SSDs of tests/systems (bytes flipped, cut,
//! duplicated; attribute values replaced by hostile ones) go through
//! `ModelDescription::from_xml` and `ssp::parse_ssd`. Neither may panic; an error must
//! say where (a line number).
//!
//! `cargo fuzz` needs nightly and libFuzzer, and `bolero` brings a large dependency tree:
//! a seeded generator here is enough for readers that take a `&str`.

use std::path::{Path, PathBuf};

use tern_master::ssp;

/// xorshift64*: a small deterministic generator (no dependency).
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

const HOSTILE: &[&str] = &[
    "NaN",
    "inf",
    "-inf",
    "1e309",
    "-0",
    "",
    "4294967296",
    "-2147483649",
    "&amp;",
    "&#0;",
    "&#x110000;",
    "<",
    "\"",
    "]]>",
    "é",
    "0x10",
    "99999999999999999999999",
];

fn mutate(rng: &mut Rng, text: &str) -> String {
    let mut b = text.as_bytes().to_vec();
    for _ in 0..1 + rng.below(3) {
        let n = b.len().max(1);
        match rng.below(6) {
            0 => {
                let i = rng.below(n);
                if i < b.len() {
                    b[i] ^= 1 << rng.below(8);
                }
            }
            1 => b.truncate(rng.below(n)),
            2 => {
                let i = rng.below(n).min(b.len());
                let j = (i + rng.below(300)).min(b.len());
                let chunk = b[i..j].to_vec();
                b.splice(i..i, chunk);
            }
            3 => {
                let i = rng.below(n).min(b.len());
                let j = (i + rng.below(80)).min(b.len());
                b.drain(i..j);
            }
            _ => {
                // an attribute value replaced by a hostile one
                let quotes: Vec<usize> = b
                    .iter()
                    .enumerate()
                    .filter(|(_, c)| **c == b'"')
                    .map(|(i, _)| i)
                    .collect();
                if quotes.len() >= 2 {
                    let k = rng.below(quotes.len() / 2) * 2;
                    if let (Some(&s), Some(&e)) = (quotes.get(k), quotes.get(k + 1)) {
                        let v = HOSTILE[rng.below(HOSTILE.len())].as_bytes().to_vec();
                        b.splice(s + 1..e, v);
                    }
                }
            }
        }
    }
    String::from_utf8_lossy(&b).into_owned()
}

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap().to_path_buf()
}

fn files(dir: &Path, ext: &str) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == ext))
        .collect();
    v.sort();
    assert!(!v.is_empty(), "no .{ext} in {}", dir.display());
    v
}

#[test]
fn model_description_reader_never_panics_on_mutants() {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let mut refused = 0;
    for f in files(&repo().join("modelDescription/snapshots"), "xml") {
        let text = std::fs::read_to_string(&f).unwrap();
        for k in 0..60 {
            let m = mutate(&mut rng, &text);
            let r = std::panic::catch_unwind(|| model_description::ModelDescription::from_xml(&m).map(|_| ()));
            match r {
                Err(_) => panic!("{} mutant {k}: from_xml panicked on:\n{m}", f.display()),
                Ok(Err(e)) => {
                    refused += 1;
                    assert!(e.line > 0, "{} mutant {k}: error without a line: {e}", f.display());
                }
                Ok(Ok(())) => {}
            }
        }
    }
    assert!(refused > 0, "the mutants reach the error paths");
}

#[test]
fn ssd_reader_never_panics_on_mutants() {
    let mut rng = Rng(0x2545_f491_4f6c_dd1d);
    let dir = repo().join("tests/systems");
    let mut refused = 0;
    for f in files(&dir, "ssd") {
        let text = std::fs::read_to_string(&f).unwrap();
        for k in 0..150 {
            let m = mutate(&mut rng, &text);
            let r = std::panic::catch_unwind(|| ssp::parse_ssd(&m, &f).map(|_| ()));
            match r {
                Err(_) => panic!("{} mutant {k}: parse_ssd panicked on:\n{m}", f.display()),
                Ok(Err(e)) => {
                    refused += 1;
                    let s = e.to_string();
                    assert!(
                        s.contains(&*f.to_string_lossy()),
                        "{} mutant {k}: error names no file: {s}",
                        f.display()
                    );
                }
                Ok(Ok(_)) => {}
            }
        }
    }
    assert!(refused > 0, "the mutants reach the error paths");
}
