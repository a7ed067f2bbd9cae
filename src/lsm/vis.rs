//! `esys.lsm.vis.povray`: the scene objects ESyS's tutorial renders snapshots with (`Scene`,
//! `Sphere`, `Colors`, the scene's camera, `Scene.render(...)`), rendered by POV-Ray (Debian's
//! `povray` package). Debian's ESyS 2.3.5 lacks this module (its POV-Ray part is not built), so
//! there is no ESyS output to match: the scene file is esys-rs's own, written from numbers only
//! (no string of the deck reaches POV-Ray but the output file name, passed as a separate
//! argument).
//!
//! The camera (esys-rs's own definition): `setPosn(p)` and `setLookAt(q)` place it; `setZoom(z)`
//! makes the view at the look-at point `|p - q| / z` wide (z = 1: as wide as the camera is far
//! away; a smaller zoom shows more). Spheres are white until `apply(Colors.X)`.

use super::sig::{opt, req, Args, Def, Ty::*};
use super::{native, Class, Host, LsmError, Method, Obj, Ret, Val};
use crate::math::{v3, Vec3};
use crate::sig;
use std::cell::{Cell, RefCell};
use std::fmt::Write as _;
use std::rc::Rc;

const M: &str = "esys.lsm.vis.povray";

/// An RGB colour in [0, 1].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Color(pub [f64; 3]);

const COLORS: &[(&str, [f64; 3])] = &[
    ("Red", [1.0, 0.0, 0.0]),
    ("Green", [0.0, 1.0, 0.0]),
    ("Blue", [0.0, 0.0, 1.0]),
    ("White", [1.0, 1.0, 1.0]),
    ("Black", [0.0, 0.0, 0.0]),
    ("Grey", [0.5, 0.5, 0.5]),
    ("Gray", [0.5, 0.5, 0.5]),
    ("Yellow", [1.0, 1.0, 0.0]),
    ("Cyan", [0.0, 1.0, 1.0]),
    ("Magenta", [1.0, 0.0, 1.0]),
    ("Orange", [1.0, 0.5, 0.0]),
];

/// `Colors.Red` and the rest.
pub fn color(name: &str) -> Option<Val> {
    COLORS
        .iter()
        .find(|c| c.0 == name)
        .map(|c| Val::Obj(Obj::Native(Rc::new(Color(c.1)))))
}

/// (a colour has no methods: `no_methods` is an empty table)
const NO_METHODS: &[Method<Color>] = &[];
native!(Color, |s| "Color", NO_METHODS);

/// A `Sphere(centre, radius)` of the scene, white until `apply(colour)`.
pub struct Sphere {
    centre: Vec3,
    radius: f64,
    color: Cell<[f64; 3]>,
}

const SPHERE_METHODS: &[Method<Sphere>] = &[Method {
    sig: sig!("apply"[req("color", Any)]),
    body: |s, a, _| {
        let c = native::<Color>(a.get("color")).ok_or_else(|| {
            LsmError::arg(
                0,
                format!(
                    "apply() takes a colour (Colors.Red, ...), found {}",
                    a.get("color").type_name()
                ),
            )
        })?;
        s.color.set(c.0);
        Ok(Val::None)
    },
}];

native!(Sphere, |s| "Sphere", SPHERE_METHODS);

/// The scene's camera.
pub struct Camera {
    posn: Cell<Vec3>,
    look_at: Cell<Vec3>,
    zoom: Cell<f64>,
}

const CAMERA_METHODS: &[Method<Camera>] = &[
    Method {
        sig: sig!("setPosn"[req("posn", Vec3)]),
        body: |c, a, _| {
            c.posn.set(a.vec3("posn"));
            Ok(Val::None)
        },
    },
    Method {
        sig: sig!("setLookAt"[req("lookAt", Vec3)]),
        body: |c, a, _| {
            c.look_at.set(a.vec3("lookAt"));
            Ok(Val::None)
        },
    },
    Method {
        sig: sig!("setZoom"[req("zoom", Float)]),
        body: |c, a, _| {
            let z = a.f64("zoom");
            if !(z > 0.0 && z.is_finite()) {
                return Err(LsmError::arg(
                    0,
                    format!("setZoom(): the zoom must be a positive number, found {z}"),
                ));
            }
            c.zoom.set(z);
            Ok(Val::None)
        },
    },
];

native!(Camera, |s| "Camera", CAMERA_METHODS);

/// A `Scene()`: spheres and a camera.
pub struct Scene {
    spheres: RefCell<Vec<(Vec3, f64, [f64; 3])>>,
    camera: Rc<Camera>,
}

/// The most spheres one scene renders (a POV-Ray file of about 100 MB).
const MAX_SCENE_SPHERES: usize = 1_000_000;

impl Scene {
    /// The POV-Ray scene: a camera, two lights, the spheres.
    pub fn pov(&self, aspect: f64) -> String {
        let c = &self.camera;
        let (p, q) = (c.posn.get(), c.look_at.get());
        let dist = (p - q).norm().max(f64::MIN_POSITIVE);
        let width = dist / c.zoom.get();
        let angle = 2.0 * (0.5 * width / dist).atan().to_degrees();
        let v = |x: Vec3| format!("<{:e}, {:e}, {:e}>", x.x, x.y, x.z);
        let mut s = String::new();
        // POV-Ray is left-handed: mirroring x keeps the deck's right-handed picture
        let _ = writeln!(s, "#version 3.7;\nglobal_settings {{ assumed_gamma 1.0 }}\nbackground {{ rgb <1, 1, 1> }}");
        let _ = writeln!(s, "camera {{ perspective location {} look_at {} right <-{aspect:e}, 0, 0> angle {angle:e} }}", v(p), v(q));
        let _ = writeln!(
            s,
            "light_source {{ {} rgb <1, 1, 1> }}",
            v(p + (p - q) * 0.5 + v3(0.0, dist, 0.0))
        );
        let _ = writeln!(
            s,
            "light_source {{ {} rgb <0.4, 0.4, 0.4> shadowless }}",
            v(p)
        );
        for (x, r, col) in self.spheres.borrow().iter() {
            let _ = writeln!(
                s,
                "sphere {{ {} {r:e} pigment {{ rgb <{:e}, {:e}, {:e}> }} finish {{ phong 0.3 }} }}",
                v(*x),
                col[0],
                col[1],
                col[2]
            );
        }
        s
    }
}

fn render(s: &Scene, a: &Args, host: &mut dyn Host) -> Ret {
    let file = a.string("fileName");
    let size: Vec<i64> = a
        .seq("size")
        .unwrap_or_default()
        .iter()
        .filter_map(Val::as_i64)
        .collect();
    let [w, h] = match size[..] {
        [w, h] if (1..=16384).contains(&w) && (1..=16384).contains(&h) => [w, h],
        _ => {
            return Err(LsmError::arg(
                0,
                "render(): size must be [width, height] in pixels, each 1 to 16384",
            ))
        }
    };
    if file.is_empty() || file.starts_with('-') || file.starts_with('+') {
        return Err(LsmError::arg(
            0,
            format!("render(): fileName '{file}' is not a file name POV-Ray can take"),
        ));
    }
    if host.check_only() {
        return Ok(Val::None);
    }
    let pov = std::path::PathBuf::from(format!("{file}.pov"));
    let text = s.pov(w as f64 / h as f64);
    let mut created = Vec::new();
    crate::output::write_whole(&pov, text.as_bytes(), &mut created).map_err(LsmError::Err)?;
    let out = std::process::Command::new("povray")
        .arg(format!("+I{}", pov.display()))
        .arg(format!("+O{file}"))
        .arg(format!("+W{w}"))
        .arg(format!("+H{h}"))
        .args(["+FN", "-D", "-P", "+A0.3", "-GA"])
        .output();
    let _ = std::fs::remove_file(&pov);
    match out {
        Ok(o) if o.status.success() => Ok(Val::None),
        Ok(o) => Err(LsmError::call(format!(
            "render(): POV-Ray failed on '{file}': {}",
            String::from_utf8_lossy(&o.stderr)
                .lines()
                .last()
                .unwrap_or("")
        ))),
        Err(e) => Err(LsmError::call(format!(
            "render(): cannot run POV-Ray ({e}); install it (Debian: apt-get install povray)"
        ))),
    }
}

const SCENE_METHODS: &[Method<Scene>] = &[
    Method {
        sig: sig!("add"[req("item", Any)]),
        body: |s, a, _| {
            let x = native::<Sphere>(a.get("item")).ok_or_else(|| {
                LsmError::arg(
                    0,
                    format!(
                        "add() takes a povray Sphere, found {}",
                        a.get("item").type_name()
                    ),
                )
            })?;
            let mut v = s.spheres.borrow_mut();
            if v.len() >= MAX_SCENE_SPHERES {
                return Err(LsmError::call(format!(
                    "a scene holds at most {MAX_SCENE_SPHERES} spheres"
                )));
            }
            v.push((x.centre, x.radius, x.color.get()));
            Ok(Val::None)
        },
    },
    Method {
        sig: sig!("getCamera" []),
        body: |s, _, _| Ok(Val::Obj(Obj::Native(s.camera.clone()))),
    },
    Method {
        sig: sig!("render" [opt("offScreen", Bool, Def::Bool(true)), opt("interactive", Bool, Def::Bool(false)), req("fileName", Str), opt("size", Seq, Def::Absent)]),
        body: |s, a, h| {
            if a.bool("interactive") || !a.bool("offScreen") {
                return Err(LsmError::call(
                    "render(): esys-rs renders off screen only (offScreen=True, interactive=False)",
                ));
            }
            render(s, a, h)
        },
    },
];

native!(Scene, |s| "Scene", SCENE_METHODS);

pub const CLASSES: &[Class] = &[
    Class {
        module: M,
        sig: sig!("Scene" []),
        new: |_, _| {
            let camera = Rc::new(Camera {
                posn: Cell::new(v3(0.0, 0.0, 20.0)),
                look_at: Cell::new(Vec3::zeros()),
                zoom: Cell::new(1.0),
            });
            Ok(Val::Obj(Obj::Native(Rc::new(Scene {
                spheres: RefCell::new(Vec::new()),
                camera,
            }))))
        },
    },
    Class {
        module: M,
        sig: sig!("Sphere" [req("centre", Vec3), req("radius", Float)]),
        new: |a, _| {
            let r = a.f64("radius");
            if !(r > 0.0 && r.is_finite() && a.vec3("centre").iter().all(|x| x.is_finite())) {
                return Err(LsmError::call(
                    "Sphere(): the centre must be finite and the radius positive",
                ));
            }
            Ok(Val::Obj(Obj::Native(Rc::new(Sphere {
                centre: a.vec3("centre"),
                radius: r,
                color: Cell::new([1.0; 3]),
            }))))
        },
    },
    // `Colors.Red` and so on (class attributes, [`color`])
    Class {
        module: M,
        sig: sig!("Colors" []),
        new: |_, _| {
            Err(LsmError::call(
                "Colors is a table of colours: use Colors.Red, Colors.Blue, ...",
            ))
        },
    },
];
