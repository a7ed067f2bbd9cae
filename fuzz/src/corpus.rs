//! Seed inputs: the file to mutate and the files staged beside it in the run folder (helper
//! modules, the `.geo` files a deck reads, the fixed deck of the `.geo` target).

use std::path::{Path, PathBuf};

/// Files beside a seed larger than this are not staged: copying and hashing them for every
/// mutant would cost more than the deck they serve.
const MAX_STAGED: u64 = 400 << 10;

#[derive(Clone, Debug)]
pub struct Seed {
    /// Where it came from, relative to the repository root.
    pub origin: String,
    /// Its name in the run folder.
    pub file: String,
    pub data: Vec<u8>,
    pub staged: Vec<(String, Vec<u8>)>,
}

/// `dir`'s files whose name ends with `ext`, sorted (so a campaign is the same on every machine).
pub fn files_with(dir: &Path, ext: &str) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
        .map(|rd| rd.flatten().map(|e| e.path()).collect())
        .unwrap_or_default();
    v.retain(|p| p.is_file() && p.to_string_lossy().ends_with(ext));
    v.sort();
    v
}

/// The sub-folders of `dir`, sorted.
pub fn subdirs(dir: &Path) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
        .map(|rd| rd.flatten().map(|e| e.path()).collect())
        .unwrap_or_default();
    v.retain(|p| p.is_dir());
    v.sort();
    v
}

/// The small files beside `path` that a deck may read, except the bad_inputs harness's own.
pub fn siblings(path: &Path) -> Vec<(String, Vec<u8>)> {
    let dir = path.parent().unwrap_or(Path::new("."));
    let mut out = Vec::new();
    for p in files_with(dir, "") {
        let name = p.file_name().unwrap().to_string_lossy().into_owned();
        let small = p.metadata().map(|m| m.len() <= MAX_STAGED).unwrap_or(false);
        let harness = name == "expected.txt" || name == "args.txt";
        if p != path && small && !harness {
            if let Ok(b) = std::fs::read(&p) {
                out.push((name, b));
            }
        }
    }
    out
}

/// A seed read from `path`, named `file` in the run folder, with `staged` beside it.
pub fn seed(root: &Path, path: &Path, file: &str, staged: Vec<(String, Vec<u8>)>) -> Option<Seed> {
    let data = std::fs::read(path).ok()?;
    let origin = path
        .strip_prefix(root)
        .unwrap_or(path)
        .to_string_lossy()
        .into_owned();
    Some(Seed {
        origin,
        file: file.to_string(),
        data,
        staged,
    })
}

/// A deck seed with the files beside it.
pub fn deck_seed(root: &Path, path: &Path) -> Option<Seed> {
    let name = path.file_name()?.to_string_lossy().into_owned();
    seed(root, path, &name, siblings(path))
}

/// Every deck the project has: `esys_scripts/**/*.py`, `tests/decks/*.py`,
/// `tests/bad_inputs/*/deck.py` and the fuzzer's own run seeds.
pub fn project_decks(root: &Path) -> Vec<Seed> {
    let mut paths = Vec::new();
    for d in subdirs(&root.join("esys_scripts")) {
        paths.extend(files_with(&d, ".py"));
    }
    paths.extend(files_with(&root.join("tests/decks"), ".py"));
    for d in subdirs(&root.join("tests/bad_inputs")) {
        paths.extend(files_with(&d, "deck.py"));
    }
    paths.extend(files_with(&root.join("fuzz/seeds/run"), ".py"));
    paths.iter().filter_map(|p| deck_seed(root, p)).collect()
}

/// Small `.geo` files: the cross-checker's cases, the bad inputs', the fuzzer's and the
/// reference deposit.
pub fn geo_files(root: &Path) -> Vec<PathBuf> {
    let mut v = files_with(&root.join("compare/cases"), ".geo");
    for d in subdirs(&root.join("tests/bad_inputs")) {
        v.extend(files_with(&d, ".geo"));
    }
    v.extend(files_with(&root.join("fuzz/seeds/run"), ".geo"));
    v.extend(files_with(&root.join("esys_scripts/reference"), ".geo"));
    v.retain(|p| p.metadata().map(|m| m.len() <= MAX_STAGED).unwrap_or(false));
    v
}
