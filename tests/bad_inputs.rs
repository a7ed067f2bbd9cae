//! The catalogue of bad inputs (`tests/bad_inputs/NN_name/`): each folder holds a deck (and the
//! files it reads) and `expected.txt`, the exact message esys-rs must print on stderr. The run must
//! fail, print exactly that, and leave no output file behind. `tests/warn_inputs/` holds decks that
//! must warn (`expected.txt` is the warning) and still run to the end.
//!
//! A folder may hold `args.txt`: the esys-rs command line to run instead of `run deck.py`, one
//! argument per line (for example `check`, `deck.py`, or `analyze`, `run_dir`), with the folder as
//! the working directory. Sub-folders are staged too (a run folder for `analyze`).

mod common;

use std::collections::BTreeSet;
use std::path::Path;

/// Every file under `dir` (relative paths) with its bytes, as a set to diff.
fn files_deep(dir: &Path) -> BTreeSet<(String, Vec<u8>)> {
    common::files_deep(dir).into_iter().collect()
}

/// One case's run: its name, expected.txt, the run's output, and the files before and after.
struct CaseRun {
    name: String,
    expected: String,
    out: std::process::Output,
    before: BTreeSet<(String, Vec<u8>)>,
    after: BTreeSet<(String, Vec<u8>)>,
}

fn each(folder: &str, f: &dyn Fn(&CaseRun)) -> usize {
    let root = common::root().join("tests").join(folder);
    let mut n = 0;
    let mut cases: Vec<_> = std::fs::read_dir(&root)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.is_dir())
        .collect();
    cases.sort();
    for case in cases {
        let name = case.file_name().unwrap().to_string_lossy().into_owned();
        let expected = std::fs::read_to_string(case.join("expected.txt"))
            .unwrap_or_else(|_| panic!("{name}: expected.txt missing"));
        let dir = common::stage_tree(&case);
        std::fs::remove_file(dir.path().join("expected.txt")).unwrap();
        let args = std::fs::read_to_string(dir.path().join("args.txt")).ok();
        if args.is_some() {
            std::fs::remove_file(dir.path().join("args.txt")).unwrap();
        }
        let before = files_deep(dir.path());
        let out = match &args {
            Some(a) => common::esys_rs(dir.path(), &a.lines().collect::<Vec<_>>()),
            None => common::run(dir.path(), "deck.py", &[], 2),
        };
        let after = files_deep(dir.path());
        f(&CaseRun {
            name,
            expected,
            out,
            before,
            after,
        });
        n += 1;
    }
    n
}

#[test]
fn bad_inputs_fail_with_their_exact_message_and_leave_nothing() {
    let n = each("bad_inputs", &|r| {
        let (name, expected, out, before, after) =
            (&r.name, &r.expected, &r.out, &r.before, &r.after);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(
            !out.status.success(),
            "{name}: the run should fail but exited {}",
            out.status
        );
        assert_eq!(&stderr, expected, "{name}: message differs");
        let left: Vec<_> = after.difference(before).map(|(n, _)| n).collect();
        assert!(left.is_empty(), "{name}: left or changed files: {left:?}");
        let gone: Vec<_> = before.difference(after).map(|(n, _)| n).collect();
        assert!(
            gone.is_empty(),
            "{name}: removed or changed files: {gone:?}"
        );
    });
    assert!(
        n >= 20,
        "the catalogue must hold at least 20 bad inputs, found {n}"
    );
}

#[test]
fn warnings_do_not_stop_the_run() {
    let n = each("warn_inputs", &|r| {
        let (name, expected, out, before, after) =
            (&r.name, &r.expected, &r.out, &r.before, &r.after);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(
            out.status.success(),
            "{name}: the run should go on, but exited {}: {stderr}",
            out.status
        );
        assert_eq!(&stderr, expected, "{name}: warning differs");
        assert!(
            after.len() > before.len(),
            "{name}: the run wrote no output"
        );
    });
    assert!(n >= 1);
}
