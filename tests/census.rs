//! Coverage of ESyS-Particle 2.3.5's public surface (`reference_data/esys_surface/`, the census
//! of Debian's `esys.lsm`): every name of `esys.lsm`, `esys.lsm.util`, `esys.lsm.geometry` and
//! every method of `LsmMpi`, `RotSphere` and `NRotSphere` is used in a one-line deck through
//! `esys-rs check`. Each is then implemented (it binds, or fails only on its arguments), or
//! honestly "not implemented in esys-rs yet"; none may be unknown or said to be absent from ESyS.
//! The test prints the coverage and the list of what is still missing.

mod common;

use std::collections::BTreeMap;

#[derive(Debug, PartialEq, Eq, PartialOrd, Ord, Clone, Copy)]
enum Outcome {
    Implemented,
    NotYet,
    Unknown,
}

fn classify(stderr: &str) -> Outcome {
    if stderr.contains("in esys-rs yet") || stderr.contains("by esys-rs yet") {
        Outcome::NotYet
    } else if stderr.contains("does not exist in ESyS-Particle")
        || stderr.contains("has no attribute")
        || stderr.contains("has no method")
        || stderr.contains("is not defined")
        || stderr.contains("cannot import")
    {
        Outcome::Unknown
    } else {
        Outcome::Implemented
    }
}

const PRELUDE: &str =
    "from esys.lsm import *\nfrom esys.lsm.util import *\nfrom esys.lsm.geometry import *\n";

/// The probe deck for one entry of the census.
fn probe(module: &str, class: Option<&str>, name: &str) -> String {
    match class {
        None => format!("{PRELUDE}from {module} import {name}\n{name}()\n"),
        Some("LsmMpi") => format!(
            "{PRELUDE}sim = LsmMpi(numWorkerProcesses=1, mpiDimList=[1, 1, 1])\nsim.{name}()\n"
        ),
        Some(c) => format!(
            "{PRELUDE}p = {c}(id=0, posn=Vec3(0.0, 0.0, 0.0), radius=1.0, mass=1.0)\np.{name}()\n"
        ),
    }
}

#[test]
fn every_esys_name_is_implemented_or_honestly_not_yet() {
    let path = common::root().join("reference_data/esys_surface/esys_lsm_surface.json");
    let census: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let mut entries: Vec<(String, Option<String>, String)> = Vec::new();
    for module in ["esys.lsm", "esys.lsm.util", "esys.lsm.geometry"] {
        for name in census[module].as_object().unwrap().keys() {
            entries.push((module.into(), None, name.clone()));
        }
    }
    for class in ["LsmMpi", "RotSphere", "NRotSphere"] {
        for m in census["esys.lsm"][class]["methods"]
            .as_object()
            .unwrap()
            .keys()
        {
            entries.push(("esys.lsm".into(), Some(class.into()), m.clone()));
        }
    }
    let dir = tempfile::tempdir().unwrap();
    let mut by: BTreeMap<Outcome, Vec<String>> = BTreeMap::new();
    for (module, class, name) in &entries {
        std::fs::write(
            dir.path().join("probe.py"),
            probe(module, class.as_deref(), name),
        )
        .unwrap();
        let o = common::esys_rs(dir.path(), &["check", "probe.py"]);
        let err = String::from_utf8_lossy(&o.stderr);
        let label = match class {
            Some(c) => format!("{c}.{name}"),
            None => format!("{module}.{name}"),
        };
        let outcome = classify(&err);
        if outcome == Outcome::Unknown {
            eprintln!("unknown: {label}: {}", err.lines().next().unwrap_or(""));
        }
        by.entry(outcome).or_default().push(label);
    }
    let n = |o| by.get(&o).map_or(0, |v: &Vec<String>| v.len());
    let total = entries.len();
    println!(
        "census coverage: {} of {total} implemented ({:.0} %), {} not implemented yet, {} unknown",
        n(Outcome::Implemented),
        100.0 * n(Outcome::Implemented) as f64 / total as f64,
        n(Outcome::NotYet),
        n(Outcome::Unknown)
    );
    println!(
        "not implemented yet: {}",
        by.get(&Outcome::NotYet)
            .cloned()
            .unwrap_or_default()
            .join(", ")
    );
    assert_eq!(total, 259, "the census changed: update this test's count");
    assert_eq!(
        n(Outcome::Unknown),
        0,
        "names of ESyS-Particle 2.3.5 that esys-rs calls unknown: {:?}",
        by.get(&Outcome::Unknown)
    );
    // nothing wrote a file
    let left: Vec<String> = common::files_deep(dir.path()).into_keys().collect();
    assert_eq!(left, ["probe.py"]);
}
