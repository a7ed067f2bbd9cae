//! Files a deck writes under `esys-rs check`: kept in memory, so that check creates, truncates
//! and changes no file, yet a deck that reads back what it wrote reads it, as it would under run.

use super::limits::MAX_STR_BYTES;
use std::cell::RefCell;
use std::collections::HashMap;
use std::io::{Error as E, ErrorKind as K, Write};
use std::path::{Path, PathBuf};
use std::rc::Rc;

type Buf = Rc<RefCell<Vec<u8>>>;

/// The files written so far, by the path the deck named them with.
#[derive(Default)]
pub struct DryFiles {
    files: HashMap<PathBuf, Buf>,
}

impl DryFiles {
    /// Open `path` for writing (`append`: at its end), after the checks a real open would make.
    pub fn open_write(&mut self, path: &Path, append: bool) -> std::io::Result<Box<dyn Write>> {
        check_writable(path)?;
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
