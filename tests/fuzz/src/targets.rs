//! Fuzz targets of the master library: modelDescription parser, SSD parser, SSP loading.
//!
//! Uses only `master`, `zip`, `tempfile`, std and `crate::mutate` so that
//! `master/tests/hardening_fuzz_short.rs` can include it with `#[path]` next to the mutator.
//! A target returns an [`Outcome`]; a panic is caught by the caller (the campaign driver).

use crate::mutate::{Kind, Mutator, Rng};
use std::io::Write;
use std::path::{Path, PathBuf};

/// What one input did.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Outcome {
    /// Rejected with an error (the expected answer to garbage).
    Rejected,
    /// Accepted (the mutation kept the input valid).
    Accepted,
    /// Accepted as a foreign FMU state and rebuilt (see
    /// `system_tests::fuzz_state::Outcome::Adopted`).
    Adopted,
    /// A bug: the message says what happened.
    Finding(String),
}

/// Seed files of a corpus directory, sorted by name.
pub fn read_corpus(dir: &Path) -> Vec<Vec<u8>> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .filter_map(|e| Some(e.ok()?.path()))
        .filter(|p| p.is_file())
        .collect();
    files.sort();
    files.iter().map(|p| std::fs::read(p).unwrap()).collect()
}

/// An error message must say what went wrong and where: non-empty and naming the file.
fn judge_error(msg: &str, path: &str) -> Outcome {
    if msg.trim().is_empty() || !msg.contains(path) {
        Outcome::Finding(format!("error message does not name {path}: {msg:?}"))
    } else {
        Outcome::Rejected
    }
}

/// Target (a): `master::import::model_description::ModelDescription::parse`.
pub fn md(input: &[u8]) -> Outcome {
    let text = String::from_utf8_lossy(input);
    let path = Path::new("fuzz/modelDescription.xml");
    match master::import::model_description::ModelDescription::parse(&text, path) {
        Ok(_) => Outcome::Accepted,
        Err(e) => judge_error(&e.to_string(), "fuzz/modelDescription.xml"),
    }
}

/// Target (b1): `master::ssp::Ssd::parse`.
pub fn ssd(input: &[u8]) -> Outcome {
    let text = String::from_utf8_lossy(input);
    let path = Path::new("fuzz/SystemStructure.ssd");
    match master::ssp::Ssd::parse(&text, path, Path::new("fuzz")) {
        Ok(_) => Outcome::Accepted,
        // Semantic errors name the component/variable instead of the file: only require text.
        Err(e) if !e.to_string().trim().is_empty() => Outcome::Rejected,
        Err(e) => Outcome::Finding(format!("empty error message: {e:?}")),
    }
}

/// Entry names an attacker or a broken tool may put in an archive.
const EVIL_NAMES: &[&str] = &[
    "../gosfuzzescape",
    "resources/../../gosfuzzescape",
    "/tmp/gosfuzzescape",
    "..\\gosfuzzescape",
    "resources/",
    "SystemStructure.ssd/",
    "resources/Passthrough.fmu/inner",
    "./SystemStructure.ssd",
    "",
    "/",
    "a//b",
    "\u{0}x",
    "resources/\u{202e}uf.mf",
];

/// Target (b2): `master::ssp::load` on a `.ssp` archive written to a temporary directory.
/// Inputs are built from SSD seeds (mutated text, zipped with the real Passthrough FMU),
/// by zip-aware mutation of whole archives, or as archives with odd entry names.
pub struct SspFuzz {
    fmu: Vec<u8>,
    ssd: Mutator,
    zips: Mutator,
    dir: tempfile::TempDir,
    /// A directory that must stay empty (the process' TMPDIR during a campaign): anything left
    /// there after a run is a leaked temp folder or an escaped archive entry.
    pub must_stay_empty: Option<PathBuf>,
    /// Step the built system this many times when an input loads and builds.
    pub steps: u32,
}

fn zip_of(entries: &[(String, &[u8])]) -> Option<Vec<u8>> {
    let mut w = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
    let opts =
        zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Stored);
    for (name, data) in entries {
        if name.ends_with('/') {
            w.add_directory(name.as_str(), opts).ok()?;
        } else {
            w.start_file(name.as_str(), opts).ok()?;
            w.write_all(data).ok()?;
        }
    }
    Some(w.finish().ok()?.into_inner())
}

impl SspFuzz {
    /// `ssd_seeds`: SSD texts whose components use `resources/Passthrough.fmu`;
    /// `passthrough_fmu`: the bytes of that FMU.
    pub fn new(ssd_seeds: Vec<Vec<u8>>, passthrough_fmu: Vec<u8>) -> SspFuzz {
        let zips = ssd_seeds
            .iter()
            .map(|s| {
                zip_of(&[
                    ("SystemStructure.ssd".into(), s.as_slice()),
                    (
                        "resources/Passthrough.fmu".into(),
                        passthrough_fmu.as_slice(),
                    ),
                ])
                .unwrap()
            })
            .collect();
        SspFuzz {
            fmu: passthrough_fmu,
            ssd: Mutator::new(ssd_seeds),
            zips: Mutator::new(zips),
            dir: tempfile::Builder::new()
                .prefix("gos-fuzz-in-")
                .tempdir()
                .unwrap(),
            must_stay_empty: None,
            steps: 3,
        }
    }

    /// The `.ssp` bytes of iteration `i` of a campaign with `seed`.
    pub fn generate(&self, seed: u64, i: u64) -> Vec<u8> {
        let mut rng = Rng::for_iteration(seed, i);
        let fmu = self.fmu.as_slice();
        match rng.below(10) {
            0..=4 => {
                let ssd = self.ssd.generate(&mut rng, Kind::Xml);
                zip_of(&[
                    ("SystemStructure.ssd".into(), ssd.as_slice()),
                    ("resources/Passthrough.fmu".into(), fmu),
                ])
                .unwrap_or_default()
            }
            5..=7 => {
                // Stacked header-aimed mutations need the mutator per step (offsets move).
                let mut z = rng.pick(&self.zips.corpus).clone();
                for _ in 0..1 + rng.below(3) {
                    self.zips.mutate(&mut rng, Kind::Zip, &mut z);
                }
                z
            }
            _ => {
                let ssd = rng.pick(&self.ssd.corpus).clone();
                let evil = rng.pick(EVIL_NAMES).to_string();
                let mut entries: Vec<(String, &[u8])> = vec![
                    ("SystemStructure.ssd".into(), ssd.as_slice()),
                    ("resources/Passthrough.fmu".into(), fmu),
                ];
                let at = rng.below(entries.len() + 1);
                entries.insert(at, (evil, b"gosfuzzescape".as_slice()));
                if rng.one_in(3) {
                    entries.push(("x".repeat(200 + rng.below(400)), b"long".as_slice()));
                }
                zip_of(&entries).unwrap_or_default()
            }
        }
    }

    /// Loads the archive; when it loads, builds and steps the system.
    pub fn run(&self, input: &[u8]) -> Outcome {
        let path = self.dir.path().join("fuzz.ssp");
        std::fs::write(&path, input).unwrap();
        let out = match master::ssp::load(&path) {
            Err(e) if e.to_string().trim().is_empty() => {
                Outcome::Finding(format!("empty error message: {e:?}"))
            }
            Err(_) => Outcome::Rejected,
            Ok(loaded) => match loaded.builder.build() {
                Err(_) => Outcome::Rejected,
                Ok(mut sys) => {
                    for _ in 0..self.steps {
                        if sys.step().is_err() {
                            break;
                        }
                    }
                    Outcome::Accepted
                }
            },
        };
        if std::path::Path::new("/tmp/gosfuzzescape").exists() {
            let _ = std::fs::remove_file("/tmp/gosfuzzescape");
            return Outcome::Finding("an archive entry was written to /tmp/gosfuzzescape".into());
        }
        if let Some(d) = &self.must_stay_empty {
            let left: Vec<String> = std::fs::read_dir(d)
                .map(|r| {
                    r.filter_map(|e| Some(e.ok()?.file_name().to_string_lossy().into_owned()))
                        .collect()
                })
                .unwrap_or_default();
            if !left.is_empty() {
                for l in &left {
                    let p = d.join(l);
                    let _ = std::fs::remove_dir_all(&p).or_else(|_| std::fs::remove_file(&p));
                }
                return Outcome::Finding(format!(
                    "left behind in the temp dir after the run: {left:?} (outcome {out:?})"
                ));
            }
        }
        out
    }
}
