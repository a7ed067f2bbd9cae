//! LIGGGHTS 3.8.0: an input script (`in.case`) and its data file (`data.case`: the box, the
//! particles, their initial velocities and spins), and the dumps `dump.<step>.txt` read back.
//!
//! The script's language expands `$` variables and runs `shell` commands: the only case text in
//! it is the case name, a checked identifier, in the first comment line (and the data file's title
//! line); everything else is numbers formatted here.

use super::{
    dump_files, finite, frame, mass, missing_binary, numbers, package_version, particle_id,
    read_output, y_extent, Frames, Launch, Particles, PeerCode, Row,
};
use crate::crosscheck::case::Case;
use std::fmt::Write as _;
use std::path::Path;
use std::process::Command;

pub struct Liggghts;

impl PeerCode for Liggghts {
    fn name(&self) -> &'static str {
        "liggghts"
    }

    fn inputs(&self, case: &Case, p: &Particles) -> Result<Vec<(&'static str, String)>, String> {
        Ok(vec![
            ("in.case", script(case, p)?),
            ("data.case", data(case, p)?),
        ])
    }

    fn command(&self, _case: &Case) -> Launch {
        let mut cmd = Command::new("liggghts");
        cmd.args(["-in", "in.case", "-log", "log.liggghts"]);
        Launch {
            cmd,
            line: "liggghts -in in.case -log log.liggghts".into(),
        }
    }

    fn read_outputs(&self, case: &Case, p: &Particles, dir: &Path) -> Result<Frames, String> {
        read_frames(case, p, dir)
    }

    fn version(&self) -> String {
        package_version("liggghts").unwrap_or_else(|| "?".into())
    }

    fn missing(&self) -> Option<String> {
        missing_binary(self.name(), "liggghts", "liggghts")
    }
}

/// The data file: box, atoms (LIGGGHTS ids start at 1; types 1 mobile, 2 fixed, 3 walls) and the
/// Velocities section (id vx vy vz wx wy wz).
fn data(case: &Case, p: &Particles) -> Result<String, String> {
    let ph = &case.physics;
    let [x0, x1, z0, z1] = ph.domain;
    let (y0, y1) = y_extent(case, p);
    let (y0, y1) = (
        finite("the box's y min", y0)?,
        finite("the box's y max", y1)?,
    );
    let mut data = format!(
        "LIGGGHTS data file written by esys-rs compare, case {}\n\n{} atoms\n3 atom types\n\n{x0:e} {x1:e} xlo xhi\n{y0:e} {y1:e} ylo yhi\n{z0:e} {z1:e} zlo zhi\n\nAtoms\n\n",
        case.name,
        p.list.len()
    );
    for (id, x, r, fixed) in &p.list {
        let _ = writeln!(
            data,
            "{} {} {:e} {:e} {:e} {:e} {:e}",
            id + 1,
            if *fixed { 2 } else { 1 },
            2.0 * r,
            ph.rho,
            x[0],
            x[1],
            x[2]
        );
    }
    data.push_str("\nVelocities\n\n");
    for (id, _, _, _) in &p.list {
        let find = |l: &[[f64; 4]]| {
            l.iter()
                .find(|v| v[0] as i64 == *id)
                .map_or([0.0; 3], |v| [v[1], v[2], v[3]])
        };
        let (v, w) = (find(&case.initial.velocities), find(&case.initial.spins));
        let _ = writeln!(
            data,
            "{} {:e} {:e} {:e} {:e} {:e} {:e}",
            id + 1,
            v[0],
            v[1],
            v[2],
            w[0],
            w[1],
            w[2]
        );
    }
    Ok(data)
}

/// Nine copies of `v`: a 3 x 3 per-atom-type-pair property.
fn nine(v: f64) -> String {
    std::iter::repeat_n(format!("{v:e}"), 9)
        .collect::<Vec<_>>()
        .join(" ")
}

/// The input script.
fn script(case: &Case, p: &Particles) -> Result<String, String> {
    let ph = &case.physics;
    let periodic = ph.width > 0.0;
    let (kn, ks, mu) = (ph.kn, finite("Ks", case.ks())?, ph.mu);
    let mut s = String::new();
    let _ = writeln!(s, "# written by esys-rs compare for case '{}'", case.name);
    let _ = writeln!(
        s,
        "units si\natom_style granular\natom_modify map array\nboundary f {} f\nnewton off\ncommunicate single vel yes\nread_data data.case\nneighbor {:e} bin\nneigh_modify delay 0{}",
        if periodic { "p" } else { "f" },
        2.0e-4,
        if p.list.iter().any(|x| x.3) { " exclude type 2 2" } else { "" }
    );
    let _ = writeln!(
        s,
        "fix m1 all property/global kn peratomtypepair 3 {}",
        nine(kn)
    );
    let _ = writeln!(
        s,
        "fix m2 all property/global kt peratomtypepair 3 {}",
        nine(ks)
    );
    let _ = writeln!(
        s,
        "fix m3 all property/global gamman peratomtypepair 3 {}",
        nine(0.0)
    );
    let _ = writeln!(
        s,
        "fix m4 all property/global gammat peratomtypepair 3 {}",
        nine(0.0)
    );
    let _ = writeln!(s, "fix m5 all property/global coefficientFriction peratomtypepair 3 {mu} {mu} 0 {mu} {mu} 0 0 0 0");
    let model = if case.rolling() {
        // epsd3: kr = rollingStiffness kn rmu^2 reff^2, M_max = rmu reff Fn with reff = r1 r2/(r1+r2)
        let rmu = finite("rmu = 2 eta", 2.0 * ph.eta)?;
        let crs = finite("rollingStiffness", 4.0 * ph.beta * (ks / kn) / (rmu * rmu))?;
        let _ = writeln!(s, "fix m6 all property/global coefficientRollingFriction peratomtypepair 3 {rmu} {rmu} 0 {rmu} {rmu} 0 0 0 0");
        let _ = writeln!(
            s,
            "fix m7 all property/global coefficientRollingViscousDamping peratomtypepair 3 {}",
            nine(0.0)
        );
        let _ = writeln!(
            s,
            "fix m8 all property/global rollingStiffness scalar {crs}"
        );
        "model hooke/stiffness tangential history rolling_friction epsd3"
    } else {
        "model hooke/stiffness tangential history"
    };
    let _ = writeln!(
        s,
        "pair_style gran {model} tangential_damping off\npair_coeff * *\ntimestep {:e}",
        ph.dt
    );
    s.push_str("group mobile type 1\n");
    if ph.g > 0.0 {
        let _ = writeln!(s, "fix grav all gravity {} vector 0.0 0.0 -1.0", ph.g);
    }
    // model keywords after the primitive (peers.md §1.1)
    if ph.back_wall {
        let _ = writeln!(
            s,
            "fix wallA mobile wall/gran {model} primitive type 3 xplane 0.0 tangential_damping off"
        );
    }
    if ph.floor_wall {
        let _ = writeln!(
            s,
            "fix wallZ mobile wall/gran {model} primitive type 3 zplane 0.0 tangential_damping off"
        );
    }
    s.push_str("fix integr mobile nve/sphere\n");
    let _ = writeln!(
        s,
        "thermo {}\ndump d all custom {} dump.*.txt id x y z vx vy vz omegax omegay omegaz radius\ndump_modify d format \"%d %.12e %.12e %.12e %.12e %.12e %.12e %.12e %.12e %.12e %.12e\"\nrun {}",
        ph.every, ph.every, ph.nsteps
    );
    Ok(s)
}

/// The dumps: `ITEM: ATOMS id x y z vx vy vz omegax omegay omegaz radius`.
fn read_frames(case: &Case, p: &Particles, dir: &Path) -> Result<Frames, String> {
    let info = p.info();
    let mut frames = Vec::new();
    for (step, f) in dump_files(case, dir, "dump.")? {
        let t = read_output(&f)?;
        let mut rows = Vec::new();
        let mut in_atoms = false;
        for l in t.lines() {
            if l.starts_with("ITEM: ATOMS") {
                in_atoms = true;
                continue;
            }
            if l.starts_with("ITEM:") {
                in_atoms = false;
                continue;
            }
            if !in_atoms {
                continue;
            }
            let v = numbers(&f, l, 11)?;
            let id = particle_id(&f, v[0] - 1.0, &info)?;
            let fixed = info.get(&id).is_some_and(|x| x.1);
            rows.push(Row {
                id,
                pos: [v[1], v[2], v[3]],
                v: [v[4], v[5], v[6]],
                w: [v[7], v[8], v[9]],
                r: v[10],
                m: mass(case, v[10]),
                fixed,
            });
        }
        frames.push(frame(&f, step, rows, p.list.len())?);
    }
    Ok(Frames { frames })
}
