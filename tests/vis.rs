//! `esys.lsm.vis.povray` (absent from Debian's ESyS, so esys-rs's own): a deck builds a scene
//! of coloured spheres and renders it off screen through POV-Ray (installed by `.ci/run`); the
//! image exists with the asked size, `check` renders nothing, and a deck's run leaves no scene
//! file behind.

mod common;

const DECK: &str = "from esys.lsm.vis import povray
from esys.lsm.util import Vec3
pkg = povray
scene = pkg.Scene()
for i in range(3):
    s = pkg.Sphere(Vec3(i - 1.0, 0.0, 0.0), 0.4)
    s.apply(pkg.Colors.Blue if i == 1 else pkg.Colors.Red)
    scene.add(s)
camera = scene.getCamera()
camera.setLookAt(Vec3(0, 0, 0))
camera.setPosn(Vec3(0, 0, 10))
camera.setZoom(2.0)
scene.render(offScreen=True, interactive=False, fileName='snap.png', size=[64, 48])
";

/// Width and height from a PNG's IHDR chunk.
fn png_size(b: &[u8]) -> (u32, u32) {
    assert_eq!(&b[1..4], b"PNG", "not a PNG");
    let be = |k: usize| u32::from_be_bytes([b[k], b[k + 1], b[k + 2], b[k + 3]]);
    (be(16), be(20))
}

#[test]
fn a_scene_renders_to_a_png_of_the_asked_size() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("deck.py"), DECK).unwrap();
    let out = common::esys_rs(dir.path(), &["check", "deck.py"]);
    common::check_ok(&out, "check");
    assert!(!dir.path().join("snap.png").exists(), "check rendered");
    let out = common::run(dir.path(), "deck.py", &[], 1);
    common::check_ok(&out, "run");
    let png = std::fs::read(dir.path().join("snap.png")).unwrap();
    assert_eq!(png_size(&png), (64, 48));
    assert!(
        !dir.path().join("snap.png.pov").exists(),
        "scene file left behind"
    );
}
