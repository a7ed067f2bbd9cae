//! The parts of Python's standard library that decks use (`os`, `os.path`, `shutil`, `time`,
//! `random`), and `esys.lsm.util.InstallInfo`, as the deck language's builtins. Under `esys-rs check` nothing is written, moved or
//! deleted (the call is checked and skipped); a deck never runs a shell command (`os.system` is
//! refused: strings from input files never become code). `random` is CPython's generator to
//! the bit (MT19937 with `init_by_array` seeding, [`crate::rng`]); an unseeded deck starts from
//! `seed(0)` so that a run repeats itself (CPython would seed from the clock).

use super::*;
use std::path::Path;

/// (module, its functions as builtin names, constants).
pub(super) const MODULES: &[(&str, &[&str])] = &[
    (
        "os",
        &[
            "os.getcwd",
            "os.listdir",
            "os.makedirs",
            "os.mkdir",
            "os.remove",
            "os.unlink",
            "os.rename",
            "os.system",
        ],
    ),
    (
        "os.path",
        &[
            "os.path.join",
            "os.path.exists",
            "os.path.isfile",
            "os.path.isdir",
            "os.path.basename",
            "os.path.dirname",
            "os.path.splitext",
            "os.path.split",
            "os.path.abspath",
        ],
    ),
    (
        "shutil",
        &[
            "shutil.copy",
            "shutil.copyfile",
            "shutil.move",
            "shutil.rmtree",
        ],
    ),
    (
        "time",
        &["time.time", "time.clock", "time.sleep", "time.ctime"],
    ),
    (
        INSTALL_INFO,
        &[
            "esys.lsm.util.InstallInfo.getDataFilePath",
            "esys.lsm.util.InstallInfo.getPovrayExePath",
            "esys.lsm.util.InstallInfo.havePovray",
            "esys.lsm.util.InstallInfo.haveVtk",
        ],
    ),
    (
        "random",
        &[
            "random.seed",
            "random.random",
            "random.uniform",
            "random.randint",
            "random.randrange",
            "random.choice",
            "random.shuffle",
        ],
    ),
];

/// ESyS's module of installation facts (measured in Debian's ESyS 2.3.5: constants of its
/// install, `havePovray()`, `haveVtk()`, `getPovrayExePath()`, `getDataFilePath(f)`).
pub(super) const INSTALL_INFO: &str = "esys.lsm.util.InstallInfo";

/// The `povray` executable on PATH, which `esys.lsm.vis.povray` renders with.
fn povray_on_path() -> Option<std::path::PathBuf> {
    let path = std::env::var_os("PATH")?;
    std::env::split_paths(&path)
        .map(|d| d.join("povray"))
        .find(|p| p.is_file())
}

/// InstallInfo's constants for esys-rs: ESyS's package name and the version of ESyS it
/// reproduces (Debian's 2.3.5 reports 2.3.4, as its checkpoints do), and directories laid out
/// as ESyS's are, under the folder above the one holding the esys-rs executable.
fn install_info_constants(d: &mut HashMap<String, Value>) {
    let exe = std::env::current_exe().unwrap_or_default();
    let bin = exe.parent().map(Path::to_path_buf).unwrap_or_default();
    let install = bin.parent().map(Path::to_path_buf).unwrap_or_default();
    let s = |p: &Path| Value::str(&p.to_string_lossy());
    let python = install.join("lib/python3/dist-packages");
    for (k, v) in [
        ("pkgName", Value::str("ESyS-Particle")),
        ("version", Value::str("2.3.4")),
        (
            "pkgHomePageUrl",
            Value::str("https://launchpad.net/esys-particle/"),
        ),
        ("installDir", s(&install)),
        ("binDir", s(&bin)),
        ("libDir", s(&install.join("lib"))),
        ("pkgDataDir", s(&install.join("share/esys-particle"))),
        ("pythonPkgDir", s(&python)),
        ("esysPkgDir", s(&python.join("esys"))),
        ("lsmPkgDir", s(&python.join("esys/lsm"))),
        (
            "povrayExe",
            Value::str(&povray_on_path().map_or("no".into(), |p| p.to_string_lossy().into_owned())),
        ),
    ] {
        d.insert(k.into(), v);
    }
}

pub(super) fn is_stdlib(module: &str) -> bool {
    MODULES.iter().any(|(m, _)| *m == module)
}

/// The names of a standard module, for `import`.
pub(super) fn fill(module: &str, dict: &Dict) {
    let mut d = dict.borrow_mut();
    if let Some((_, fs)) = MODULES.iter().find(|(m, _)| *m == module) {
        for f in *fs {
            d.insert(f[module.len() + 1..].into(), Value::Builtin(f));
        }
    }
    if module == INSTALL_INFO {
        install_info_constants(&mut d);
    }
    if module == "os" {
        d.insert("sep".into(), Value::str("/"));
        d.insert("curdir".into(), Value::str("."));
    }
}

/// `split("/a/b.c")` as Python's `os.path.split`: (head, tail).
fn split(p: &str) -> (String, String) {
    match p.rfind('/') {
        Some(k) => {
            let head = p[..k].trim_end_matches('/');
            let head = if head.is_empty() && k > 0 || p.starts_with('/') && head.is_empty() {
                "/"
            } else {
                head
            };
            (head.to_string(), p[k + 1..].to_string())
        }
        None => (String::new(), p.to_string()),
    }
}

impl Interp {
    fn strs(&self, pos: &[Value], sp: Sp) -> R<Vec<String>> {
        pos.iter()
            .map(|v| match v {
                Value::Str(s) => Ok(s.to_string()),
                other => Err(self.err(
                    sp,
                    format!("expected a string, found {}", other.type_name()),
                )),
            })
            .collect()
    }

    fn path_arg(&self, name: &str, pos: &[Value], sp: Sp) -> R<String> {
        self.strs(pos, sp)?
            .into_iter()
            .next()
            .ok_or_else(|| self.err(sp, format!("{name}() needs a path")))
    }

    /// A standard-library call, if `name` is one.
    pub(super) fn stdlib(
        &mut self,
        name: &str,
        pos: &[Value],
        kw: &[(String, Value)],
        sp: Sp,
    ) -> Option<R<Value>> {
        if let Some(f) = name
            .strip_prefix(INSTALL_INFO)
            .and_then(|f| f.strip_prefix('.'))
        {
            return Some(self.install_info(f, pos, sp));
        }
        let m = name.split('.').next()?;
        if !matches!(m, "os" | "shutil" | "time" | "random") {
            return None;
        }
        Some(match m {
            "random" => self.random(name, pos, sp),
            "time" => self.time(name, pos, sp),
            _ => self.files_call(name, pos, kw, sp),
        })
    }

    /// InstallInfo's functions. `havePovray()` says whether esys-rs can render (POV-Ray on PATH;
    /// Debian's ESyS says False, its POV-Ray module not being built); `haveVtk()` is False (no
    /// VTK renderer in esys-rs); `getDataFilePath(f)` is `./f` where that exists, else `f`
    /// unchanged (measured: 'y.txt' -> './y.txt' when it exists, 'x.txt' -> 'x.txt', '' -> './').
    fn install_info(&mut self, f: &str, pos: &[Value], sp: Sp) -> R<Value> {
        Ok(match f {
            "havePovray" => Value::Bool(povray_on_path().is_some()),
            "haveVtk" => Value::Bool(false),
            "getPovrayExePath" => {
                match povray_on_path() {
                    Some(p) => Value::str(&p.to_string_lossy()),
                    None => return Err(self.err(
                        sp,
                        "getPovrayExePath(): no povray on PATH (Debian: apt-get install povray)",
                    )),
                }
            }
            "getDataFilePath" => {
                let p = self.path_arg("getDataFilePath", pos, sp)?;
                // os.path.join('.', f): '' gives './'
                let here = format!("./{p}");
                if !p.starts_with('/') && self.dry.exists(Path::new(&here)) {
                    Value::str(&here)
                } else {
                    Value::str(&p)
                }
            }
            _ => return Err(self.err(sp, format!("InstallInfo has no function '{f}'"))),
        })
    }

    fn io_err(&self, sp: Sp, name: &str, p: &str, e: std::io::Error) -> Ctl {
        self.err(sp, format!("{name}('{p}'): {e}"))
    }

    fn files_call(
        &mut self,
        name: &str,
        pos: &[Value],
        kw: &[(String, Value)],
        sp: Sp,
    ) -> R<Value> {
        let exists = |s: &Self, p: &str| s.dry.exists(Path::new(p));
        Ok(match name {
            "os.path.join" => {
                let parts = self.strs(pos, sp)?;
                let mut out = String::new();
                for p in parts {
                    if p.starts_with('/') || out.is_empty() {
                        out = p;
                    } else {
                        if !out.ends_with('/') {
                            out.push('/');
                        }
                        out.push_str(&p);
                    }
                }
                Value::str(&out)
            }
            "os.path.exists" => Value::Bool(exists(self, &self.path_arg(name, pos, sp)?)),
            "os.path.isfile" => Value::Bool(self.dry.is_file(Path::new(&self.path_arg(name, pos, sp)?))),
            "os.path.isdir" => Value::Bool(self.dry.is_dir(Path::new(&self.path_arg(name, pos, sp)?))),
            "os.path.basename" => Value::str(&split(&self.path_arg(name, pos, sp)?).1),
            "os.path.dirname" => Value::str(&split(&self.path_arg(name, pos, sp)?).0),
            "os.path.split" => {
                let (h, t) = split(&self.path_arg(name, pos, sp)?);
                Value::Tuple(Rc::new(vec![Value::str(&h), Value::str(&t)]))
            }
            "os.path.splitext" => {
                let p = self.path_arg(name, pos, sp)?;
                let base_start = p.rfind('/').map_or(0, |k| k + 1);
                let (root, ext) = match p[base_start..].rfind('.') {
                    // a leading dot (".bashrc") is no extension
                    Some(k) if p[base_start..][..k].trim_start_matches('.').is_empty() => (p.clone(), String::new()),
                    Some(k) => (p[..base_start + k].to_string(), p[base_start + k..].to_string()),
                    None => (p.clone(), String::new()),
                };
                Value::Tuple(Rc::new(vec![Value::str(&root), Value::str(&ext)]))
            }
            "os.path.abspath" => {
                let p = self.path_arg(name, pos, sp)?;
                let cwd = std::env::current_dir().unwrap_or_default();
                Value::str(&cwd.join(p).to_string_lossy())
            }
            "os.getcwd" => Value::str(&std::env::current_dir().unwrap_or_default().to_string_lossy()),
            "os.listdir" => {
                let p = self.strs(pos, sp)?.into_iter().next().unwrap_or_else(|| ".".into());
                let on_disk: Vec<String> = match std::fs::read_dir(&p) {
                    Ok(d) => d
                        .filter_map(|e| e.ok().map(|e| e.file_name().to_string_lossy().into_owned()))
                        .collect(),
                    Err(_) if self.dry.is_dir(Path::new(&p)) => Vec::new(),
                    Err(e) => return Err(self.io_err(sp, name, &p, e)),
                };
                // Python gives the directory's order; sorted, a run repeats itself
                let names = self.dry.names_in(Path::new(&p), on_disk);
                self.check_items("the list of names", names.len(), sp)?;
                Value::list(names.iter().map(|n| Value::str(n)).collect())
            }
            "os.makedirs" | "os.mkdir" => {
                let p = self.path_arg(name, pos, sp)?;
                let exist_ok = kw.iter().any(|(k, v)| k == "exist_ok" && v.truthy())
                    || pos.get(2).is_some_and(|v| v.truthy());
                if self.dry.exists(Path::new(&p)) && !exist_ok {
                    return Err(self.err(sp, format!("FileExistsError: {name}('{p}'): the path exists already")));
                }
                if self.check_only {
                    self.dry.mkdir(Path::new(&p));
                } else if !Path::new(&p).exists() {
                    let r = if name == "os.mkdir" {
                        std::fs::create_dir(&p)
                    } else {
                        std::fs::create_dir_all(&p)
                    };
                    r.map_err(|e| self.io_err(sp, name, &p, e))?;
                }
                Value::None
            }
            "os.remove" | "os.unlink" => {
                let p = self.path_arg(name, pos, sp)?;
                if !exists(self, &p) {
                    return Err(self.err(sp, format!("FileNotFoundError: {name}('{p}'): no such file")));
                }
                if self.check_only {
                    self.dry.remove(Path::new(&p));
                } else {
                    std::fs::remove_file(&p).map_err(|e| self.io_err(sp, name, &p, e))?;
                }
                Value::None
            }
            "os.rename" | "shutil.move" | "shutil.copy" | "shutil.copyfile" => {
                let a = self.strs(pos, sp)?;
                let [src, dst] = [a.first(), a.get(1)].map(|x| x.cloned().unwrap_or_default());
                if !exists(self, &src) {
                    return Err(self.err(sp, format!("FileNotFoundError: {name}('{src}'): no such file")));
                }
                // shutil.copy into a folder keeps the file's name
                let dst = if name == "shutil.copy" && self.dry.is_dir(Path::new(&dst)) {
                    Path::new(&dst).join(split(&src).1).to_string_lossy().into_owned()
                } else {
                    dst
                };
                // a file that was there before is the user's: a failed run leaves it alone
                let existed = Path::new(&dst).exists();
                if self.check_only {
                    let (s, d) = (Path::new(&src), Path::new(&dst));
                    let r = match name {
                        "os.rename" | "shutil.move" => self.dry.rename(s, d),
                        _ => self.dry.copy(s, d),
                    };
                    r.map_err(|e| self.io_err(sp, name, &src, e))?;
                } else {
                    let r = match name {
                        "os.rename" | "shutil.move" => std::fs::rename(&src, &dst),
                        _ => std::fs::copy(&src, &dst).map(|_| ()),
                    };
                    r.map_err(|e| self.io_err(sp, name, &src, e))?;
                    if name.starts_with("shutil.copy") && !existed {
                        self.record_created(Path::new(&dst));
                    }
                }
                Value::str(&dst)
            }
            "shutil.rmtree" => {
                return Err(self.err(sp, "shutil.rmtree is not available in esys-rs's deck reader: a deck run by esys-rs never deletes a folder"))
            }
            "os.system" => {
                return Err(self.err(sp, "os.system is not available in esys-rs's deck reader: esys-rs runs no shell command from a deck"))
            }
            _ => return Err(self.err(sp, format!("{name} is not available in the deck language"))),
        })
    }

    fn time(&mut self, name: &str, pos: &[Value], sp: Sp) -> R<Value> {
        let now = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map(|d| d.as_secs_f64())
            .unwrap_or(0.0);
        Ok(match name {
            "time.time" => Value::Float(now),
            // Python 2's processor time; the wall time since the deck began serves its uses
            "time.clock" => Value::Float(self.started_at.elapsed().as_secs_f64()),
            "time.sleep" => {
                let s = pos.first().and_then(|v| v.as_f64()).unwrap_or(0.0);
                if !self.check_only && s > 0.0 {
                    let end = std::time::Instant::now()
                        + std::time::Duration::from_secs_f64(s.min(86_400.0));
                    while std::time::Instant::now() < end {
                        if let Some(sig) = crate::interrupt::requested() {
                            return Err(self.err(sp, format!("interrupted by {sig}")));
                        }
                        std::thread::sleep(std::time::Duration::from_millis(50));
                    }
                }
                Value::None
            }
            "time.ctime" => Value::str(&format!("{now:.0} s since 1970")),
            _ => return Err(self.err(sp, format!("{name} is not available in the deck language"))),
        })
    }

    fn random(&mut self, name: &str, pos: &[Value], sp: Sp) -> R<Value> {
        let num = |k: usize| pos.get(k).and_then(|v| v.as_f64());
        let int = |k: usize| pos.get(k).and_then(|v| v.as_i64());
        Ok(match name {
            "random.seed" => {
                self.rng = crate::rng::python_seeded(int(0).unwrap_or(0));
                Value::None
            }
            "random.random" => Value::Float(self.rng.random()),
            "random.uniform" => {
                let (a, b) = (num(0).unwrap_or(0.0), num(1).unwrap_or(1.0));
                Value::Float(a + (b - a) * self.rng.random())
            }
            "random.randint" | "random.randrange" => {
                let (a, b) = match (int(0), int(1)) {
                    (Some(a), Some(b)) if name == "random.randint" => (a, b.saturating_add(1)),
                    (Some(a), Some(b)) => (a, b),
                    (Some(b), None) if name == "random.randrange" => (0, b),
                    _ => return Err(self.err(sp, format!("{name}() needs integer bounds"))),
                };
                if b <= a {
                    return Err(self.err(sp, format!("ValueError: empty range for {name}()")));
                }
                let n = (b as i128 - a as i128) as u64;
                Value::Int((a as i128 + self.rng.below(n) as i128) as i64)
            }
            "random.choice" => {
                let items = self.iterate(pos.first().unwrap_or(&Value::None), sp)?;
                if items.is_empty() {
                    return Err(self.err(sp, "IndexError: cannot choose from an empty sequence"));
                }
                items[self.rng.below(items.len() as u64) as usize].clone()
            }
            "random.shuffle" => {
                let Some(Value::List(l)) = pos.first() else {
                    return Err(self.err(sp, "random.shuffle() needs a list"));
                };
                let mut v = l.borrow().clone();
                for i in (1..v.len()).rev() {
                    let j = self.rng.below(i as u64 + 1) as usize;
                    v.swap(i, j);
                }
                *l.borrow_mut() = v;
                Value::None
            }
            _ => return Err(self.err(sp, format!("{name} is not available in the deck language"))),
        })
    }
}
