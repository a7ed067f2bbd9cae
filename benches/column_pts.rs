//! Benchmark (not a test): particle-steps per second of esys-rs and of real ESyS-Particle on the
//! same deck (`esys_scripts/column_collapse/bench.py`, the shared bench column: 18336 particles,
//! RotFriction, periodic x), on this machine, and their ratio.
//!
//! PTS/s = particles x steps / (wall(steps) - wall(0 steps)): the zero-step run takes out start-up
//! (reading the .geo, MPI start for ESyS), so both codes are timed on their time loop alone.
//! ESyS runs with 2 workers along x (np = 3), the only correct layout for a periodic-x deck.
//! Run: `cargo bench --bench column_pts` (ESYS_BENCH_STEPS, RS_BENCH_STEPS override the step counts).

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

const PARTICLES: f64 = 18336.0;

fn stage() -> tempfile::TempDir {
    let src = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("esys_scripts/column_collapse");
    let dir = tempfile::tempdir().unwrap();
    for e in std::fs::read_dir(&src).unwrap() {
        let p = e.unwrap().path();
        std::fs::copy(&p, dir.path().join(p.file_name().unwrap())).unwrap();
    }
    dir
}

fn wall(cmd: &mut Command) -> f64 {
    let t = Instant::now();
    let out = cmd.output().expect("command runs");
    let s = t.elapsed().as_secs_f64();
    assert!(
        out.status.success(),
        "{:?} failed: {}",
        cmd,
        String::from_utf8_lossy(&out.stderr)
    );
    s
}

fn esys_rs(dir: &Path, steps: u64, threads: usize) -> f64 {
    wall(
        Command::new(env!("CARGO_BIN_EXE_esys-rs"))
            .current_dir(dir)
            .args([
                "run",
                "--quiet",
                &format!("--threads={threads}"),
                "bench.py",
                &steps.to_string(),
                "2",
            ]),
    )
}

fn esys(dir: &Path, steps: u64) -> f64 {
    wall(
        Command::new("mpirun")
            .current_dir(dir)
            .env("OMPI_ALLOW_RUN_AS_ROOT", "1")
            .env("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
            .args([
                "--oversubscribe",
                "-np",
                "3",
                "/usr/bin/esysparticle",
                "bench.py",
                &steps.to_string(),
                "2",
            ]),
    )
}

fn steps(var: &str, default: u64) -> u64 {
    std::env::var(var)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

fn main() {
    let dir = stage();
    let rs_steps = steps("RS_BENCH_STEPS", 4000);
    let es_steps = steps("ESYS_BENCH_STEPS", 1000);
    let mut rs = Vec::new();
    for threads in [1, 2] {
        let t0 = esys_rs(dir.path(), 0, threads);
        let t = esys_rs(dir.path(), rs_steps, threads);
        let pts = PARTICLES * rs_steps as f64 / (t - t0);
        println!("esys-rs  {threads} thread(s): {rs_steps} steps in {:.2} s (+{:.2} s start-up): {:.3e} PTS/s", t - t0, t0, pts);
        rs.push(pts);
    }
    let have_esys = Path::new("/usr/bin/esysparticle").exists();
    if !have_esys {
        println!("ESyS-Particle is not installed (apt-get install esys-particle): no ratio");
        return;
    }
    let t0 = esys(dir.path(), 0);
    let t = esys(dir.path(), es_steps);
    let es = PARTICLES * es_steps as f64 / (t - t0);
    println!("ESyS 2.3.5 2 workers [2,1,1] (np=3): {es_steps} steps in {:.2} s (+{:.2} s start-up): {:.3e} PTS/s", t - t0, t0, es);
    println!(
        "ratio esys-rs/ESyS on 2 cores: {:.1}x (esys-rs 2 threads vs ESyS 2 workers)",
        rs[1] / es
    );
    println!(
        "ratio per core: {:.1}x (esys-rs 1 thread vs ESyS per worker)",
        rs[0] / (es / 2.0)
    );
    println!("esys-rs 2-thread speed-up: {:.2}", rs[1] / rs[0]);
}
