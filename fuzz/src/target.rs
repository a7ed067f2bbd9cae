//! The four fuzz targets: what is mutated, which seeds, the command line and how files left
//! behind are judged. The command line is a template (`{file}` is the mutated file) so it can be
//! changed per target with `--cmd` while the binary grows commands.

use crate::classify::FilesRule;
use crate::corpus::{self, Seed};
use crate::exec;
use crate::mutate::Grammar;
use std::path::Path;

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Kind {
    Check,
    Run,
    Geo,
    Case,
}

impl Kind {
    pub fn parse(s: &str) -> Option<Kind> {
        Some(match s {
            "check" => Kind::Check,
            "run" => Kind::Run,
            "geo" => Kind::Geo,
            "case" => Kind::Case,
            _ => return None,
        })
    }

    pub fn name(self) -> &'static str {
        match self {
            Kind::Check => "check",
            Kind::Run => "run",
            Kind::Geo => "geo",
            Kind::Case => "case",
        }
    }
}

#[derive(Clone, Debug)]
pub struct Target {
    pub kind: Kind,
    pub grammar: Grammar,
    /// The arguments after the binary; `{file}` stands for the mutated file's name.
    pub argv: Vec<String>,
    pub files: FilesRule,
    /// Folder prefixes not judged for files left (the compare report folder).
    pub ignore: Vec<String>,
    /// A run past the time limit that stops on SIGINT is only slow (a long simulation), not a
    /// hang. `check` must be bounded, so there any time-out is a hang.
    pub may_run_long: bool,
    pub seeds: Vec<Seed>,
}

impl Target {
    /// The target with its default command line; `case` asks `exe` whether `check` reads case
    /// files yet and uses `compare` if not.
    pub fn new(kind: Kind, root: &Path, exe: &Path) -> Target {
        match kind {
            Kind::Check => Target {
                kind,
                grammar: Grammar::Deck,
                argv: words("check {file}"),
                files: FilesRule::Never,
                ignore: vec![],
                may_run_long: false,
                seeds: corpus::project_decks(root),
            },
            Kind::Run => Target {
                kind,
                grammar: Grammar::Deck,
                argv: words("run --threads 1 --quiet {file}"),
                files: FilesRule::OnlyMarked,
                ignore: vec![],
                may_run_long: true,
                seeds: run_seeds(root),
            },
            Kind::Geo => Target {
                kind,
                grammar: Grammar::Geo,
                argv: words("check deck.py"),
                files: FilesRule::Never,
                ignore: vec![],
                may_run_long: false,
                seeds: geo_seeds(root),
            },
            Kind::Case => case_target(root, exe),
        }
    }

    /// Replace the command-line template.
    pub fn with_cmd(mut self, cmd: &str) -> Target {
        self.argv = words(cmd);
        self
    }

    /// The arguments for a mutant named `file`.
    pub fn args_for(&self, file: &str) -> Vec<String> {
        self.argv
            .iter()
            .map(|a| a.replace("{file}", file))
            .collect()
    }
}

fn words(s: &str) -> Vec<String> {
    s.split_whitespace().map(String::from).collect()
}

fn run_seeds(root: &Path) -> Vec<Seed> {
    let dir = root.join("fuzz/seeds/run");
    corpus::files_with(&dir, ".py")
        .iter()
        .filter_map(|p| corpus::deck_seed(root, p))
        .collect()
}

fn geo_seeds(root: &Path) -> Vec<Seed> {
    let deck = std::fs::read(root.join("fuzz/seeds/geo/deck.py")).unwrap_or_default();
    corpus::geo_files(root)
        .iter()
        .filter_map(|p| corpus::seed(root, p, "in.geo", vec![("deck.py".into(), deck.clone())]))
        .collect()
}

fn case_seeds(root: &Path) -> Vec<Seed> {
    let dir = root.join("compare/cases");
    let geos: Vec<(String, Vec<u8>)> = corpus::files_with(&dir, ".geo")
        .iter()
        .filter_map(|p| {
            let name = p.file_name()?.to_string_lossy().into_owned();
            Some((name, std::fs::read(p).ok()?))
        })
        .collect();
    corpus::files_with(&dir, ".toml")
        .iter()
        .filter_map(|p| {
            let name = p.file_name()?.to_string_lossy().into_owned();
            corpus::seed(root, p, &name, geos.clone())
        })
        .collect()
}

fn case_target(root: &Path, exe: &Path) -> Target {
    let seeds = case_seeds(root);
    let check = Target {
        kind: Kind::Case,
        grammar: Grammar::Toml,
        argv: words("check {file}"),
        files: FilesRule::Never,
        ignore: vec![],
        may_run_long: false,
        seeds,
    };
    if check_reads_cases(&check, exe) {
        return check;
    }
    // Until `check` reads case files: the cross-checker itself, esys-rs only. It writes its
    // report folder even when a check fails, so that folder is not judged.
    Target {
        argv: words("compare {file} --out out --codes esys-rs"),
        files: FilesRule::OnlyMarked,
        ignore: vec!["out/".into()],
        may_run_long: true,
        ..check
    }
}

/// Does `esys-rs check CASE.toml` accept the first seed case that should pass?
fn check_reads_cases(t: &Target, exe: &Path) -> bool {
    let Some(s) = t
        .seeds
        .iter()
        .find(|s| s.origin.ends_with("two_normal.toml"))
    else {
        return false;
    };
    let Ok(dir) = crate::campaign::stage(s, &s.data, "probe") else {
        return false;
    };
    let limits = exec::Limits::default();
    let r = exec::run(exe, &t.args_for(&s.file), &dir, &limits, &[]);
    let _ = std::fs::remove_dir_all(&dir);
    matches!(r, Ok(r) if r.ending == exec::Ending::Exited(0))
}
