//! Files a deck writes under `esys-rs check`: kept in memory, so that check creates, truncates
//! and changes no file, yet a deck that reads back what it wrote reads it, as it would under run.
//! The folders it makes and the files it copies, moves or removes (`os`, `shutil`) are kept the
//! same way, so that what the deck does next finds them as a run would.

use super::limits::MAX_STR_BYTES;
use std::cell::RefCell;
use std::collections::{HashMap, HashSet};
use std::io::{Error as E, ErrorKind as K, Write};
use std::path::{Path, PathBuf};
use std::rc::Rc;

type Buf = Rc<RefCell<Vec<u8>>>;

/// The files written so far, by the path the deck named them with.
#[derive(Default)]
pub struct DryFiles {
    files: HashMap<PathBuf, Buf>,
    /// Folders the deck made.
    dirs: HashSet<PathBuf>,
    /// Real files the deck removed or moved away.
    gone: HashSet<PathBuf>,
}

impl DryFiles {
    /// Open `path` for writing (`append`: at its end), after the checks a real open would make.
    pub fn open_write(&mut self, path: &Path, append: bool) -> std::io::Result<Box<dyn Write>> {
        let in_dry_dir = path.parent().is_some_and(|d| self.dirs.contains(d));
        if !in_dry_dir {
            check_writable(path)?;
        }
        self.gone.remove(path);
        let buf = match (append, self.files.get(path)) {
            (true, Some(b)) => b.clone(),
            (true, None) if path.is_file() => {
                let mut text = Vec::new();
                std::io::Read::read_to_end(
                    &mut std::io::Read::take(std::fs::File::open(path)?, MAX_STR_BYTES as u64),
                    &mut text,
                )?;
                Rc::new(RefCell::new(text))
            }
            _ => Buf::default(),
        };
        self.files.insert(path.to_path_buf(), buf.clone());
        Ok(Box::new(DryWriter(buf)))
    }

    /// What the deck wrote to `path`, if it did.
    pub fn read(&self, path: &Path) -> Option<String> {
        let b = self.files.get(path)?;
        let text = String::from_utf8_lossy(&b.borrow()).into_owned();
        Some(text)
    }

    /// Whether `path` exists as the deck would see it under run.
    pub fn exists(&self, path: &Path) -> bool {
        self.files.contains_key(path)
            || self.dirs.contains(path)
            || (!self.gone.contains(path) && path.exists())
    }

    pub fn is_dir(&self, path: &Path) -> bool {
        self.dirs.contains(path) || (!self.gone.contains(path) && path.is_dir())
    }

    pub fn is_file(&self, path: &Path) -> bool {
        self.files.contains_key(path) || (!self.gone.contains(path) && path.is_file())
    }

    /// A folder (and its parents) the deck made.
    pub fn mkdir(&mut self, path: &Path) {
        let mut p = Some(path);
        while let Some(d) = p.filter(|d| !d.as_os_str().is_empty() && !d.exists()) {
            self.dirs.insert(d.to_path_buf());
            p = d.parent();
        }
    }

    /// The content of a file the deck can read: written under check, or on disk.
    fn content(&self, path: &Path) -> std::io::Result<Vec<u8>> {
        if let Some(b) = self.files.get(path) {
            return Ok(b.borrow().clone());
        }
        if self.gone.contains(path) {
            return Err(E::from(K::NotFound));
        }
        let mut text = Vec::new();
        std::io::Read::read_to_end(
            &mut std::io::Read::take(std::fs::File::open(path)?, MAX_STR_BYTES as u64),
            &mut text,
        )?;
        Ok(text)
    }

    pub fn copy(&mut self, from: &Path, to: &Path) -> std::io::Result<()> {
        let text = self.content(from)?;
        self.gone.remove(to);
        self.files
            .insert(to.to_path_buf(), Rc::new(RefCell::new(text)));
        Ok(())
    }

    pub fn rename(&mut self, from: &Path, to: &Path) -> std::io::Result<()> {
        self.copy(from, to)?;
        self.remove(from);
        Ok(())
    }

    pub fn remove(&mut self, path: &Path) {
        self.files.remove(path);
        self.gone.insert(path.to_path_buf());
    }

    /// The names the deck would see in folder `dir`: on disk, plus what it made, minus what it
    /// removed.
    pub fn names_in(&self, dir: &Path, mut names: Vec<String>) -> Vec<String> {
        names.retain(|n| !self.gone.contains(&dir.join(n)));
        for p in self.files.keys().chain(self.dirs.iter()) {
            if p.parent() == Some(dir)
                || (p.parent() == Some(Path::new("")) && dir == Path::new("."))
            {
                if let Some(n) = p.file_name() {
                    let n = n.to_string_lossy().into_owned();
                    if !names.contains(&n) {
                        names.push(n);
                    }
                }
            }
        }
        names.sort();
        names
    }
}

struct DryWriter(Buf);

impl Write for DryWriter {
    fn write(&mut self, data: &[u8]) -> std::io::Result<usize> {
        let mut b = self.0.borrow_mut();
        if b.len() + data.len() > MAX_STR_BYTES {
            return Err(E::other(
                "check keeps at most 256 MiB of a file a deck writes (in memory; run writes it)",
            ));
        }
        b.extend_from_slice(data);
        Ok(data.len())
    }
    fn flush(&mut self) -> std::io::Result<()> {
        Ok(())
    }
}

/// What opening `p` for writing would refuse, found without creating it: a folder, a missing
/// parent folder, a read-only file (the messages are the OS's words for these cases).
fn check_writable(p: &Path) -> std::io::Result<()> {
    match std::fs::metadata(p) {
        Ok(m) if m.is_dir() => Err(E::other("is a directory")),
        Ok(m) if m.permissions().readonly() => Err(E::from(K::PermissionDenied)),
        Ok(_) => Ok(()),
        Err(_) => {
            let parent = p.parent().filter(|d| !d.as_os_str().is_empty());
            match parent.map(std::fs::metadata) {
                Some(Ok(m)) if !m.is_dir() => Err(E::other("not a directory")),
                Some(Err(e)) => Err(e),
                _ => Ok(()),
            }
        }
    }
}
