//! A folder's full listing with a hash of each file's bytes, and the difference of two listings:
//! how the fuzzer sees that a run created, changed or deleted a file.

use std::collections::BTreeMap;
use std::io::Read;
use std::path::Path;

/// Relative path -> content hash; folders are listed as `name/` so an empty new folder shows too.
pub type Listing = BTreeMap<String, u64>;

pub fn list(dir: &Path) -> Listing {
    let mut out = Listing::new();
    walk(dir, dir, &mut out);
    out
}

fn walk(root: &Path, dir: &Path, out: &mut Listing) {
    let Ok(rd) = std::fs::read_dir(dir) else {
        return;
    };
    for e in rd.flatten() {
        let p = e.path();
        let rel = p
            .strip_prefix(root)
            .unwrap_or(&p)
            .to_string_lossy()
            .into_owned();
        // symlink_metadata: a link a deck made is a change in itself, not a way out of the folder
        match std::fs::symlink_metadata(&p) {
            Ok(m) if m.is_dir() => {
                out.insert(format!("{rel}/"), 0);
                walk(root, &p, out);
            }
            Ok(m) => {
                out.insert(rel, hash_file(&p, m.len()));
            }
            Err(_) => {}
        }
    }
}

/// FNV-1a over the bytes and the length: not cryptographic, only to see a change.
fn hash_file(p: &Path, len: u64) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325 ^ len;
    let Ok(f) = std::fs::File::open(p) else {
        return h;
    };
    let mut buf = [0u8; 65536];
    let mut f = f.take(64 << 20);
    while let Ok(n) = f.read(&mut buf) {
        if n == 0 {
            break;
        }
        for b in &buf[..n] {
            h = (h ^ *b as u64).wrapping_mul(0x0100_0000_01b3);
        }
    }
    h
}

/// The changes from `before` to `after` as `+ path` (created), `~ path` (changed) and `- path`
/// (deleted), leaving out paths under any of `ignore` (folder prefixes such as `out/`).
pub fn diff(before: &Listing, after: &Listing, ignore: &[String]) -> Vec<String> {
    let skip = |p: &str| ignore.iter().any(|i| p.starts_with(i.as_str()));
    let mut d = Vec::new();
    for (p, h) in after {
        match before.get(p) {
            None if !skip(p) => d.push(format!("+ {p}")),
            Some(b) if b != h && !skip(p) => d.push(format!("~ {p}")),
            _ => {}
        }
    }
    for p in before.keys() {
        if !after.contains_key(p) && !skip(p) {
            d.push(format!("- {p}"));
        }
    }
    d
}
