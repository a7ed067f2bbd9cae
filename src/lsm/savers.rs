//! What `createFieldSaver`, `createCheckPointer` and `createRestartCheckPointer` build from their
//! `*Prms` (dossier §3.3, §6.2, §6.3): the engine's savers, checkpointers, energy budget and
//! measurement planes, after checking field names, formats and schedules as ESyS would.

use super::lsmmpi::{fail, prms_arg};
use super::{Args, Host, LsmError, LsmMpi, Prms, Ret, Val, MAX_FLUX_ACCUMULATORS, MAX_FLUX_LAYERS};
use crate::math::Vec3;
use crate::output::checkpoint::{Checkpointer, RestartCheckpointer};
use crate::output::savers::{self, Format, Saver};
use crate::output::Schedule;
use crate::sim::Simulation;

pub fn create_field_saver(m: &LsmMpi, a: &Args, _: &mut dyn Host) -> Ret {
    let p = prms_arg(a, "a *FieldSaverPrms")?;
    let in_prms = |e: String| LsmError::arg(0, format!("{}: {e}", p.class));
    match p.class {
        "EnergyBudgetSaverPrms" => energy_budget(m, &p.args).map_err(in_prms)?,
        "FluxPlaneSaverPrms" => {
            let f = flux_planes(&p.args).map_err(in_prms)?;
            m.sim.borrow_mut().flux.push(f);
        }
        _ => {
            let mut saver = make_saver(&mut m.sim.borrow_mut(), &p).map_err(in_prms)?;
            if a.has("trigger") {
                saver.trigger = Some(trigger(a, &p)?);
            }
            m.sim.borrow_mut().savers.push(saver);
        }
    }
    Ok(Val::None)
}

/// `createFieldSaver(MaxTriggerPrms(on_value, off_value, buffer_size, tail_size), prms)`: ESyS
/// takes it with the particle vector savers only (measured, findings/helpers.md §1).
fn trigger(a: &Args, p: &Prms) -> Result<savers::Trigger, LsmError> {
    let t = match a.get("trigger") {
        Val::Obj(super::Obj::Prms(t)) if t.class == "MaxTriggerPrms" => t.clone(),
        other => {
            return Err(LsmError::arg(
                0,
                format!("expected a MaxTriggerPrms, found {}", other.type_name()),
            ))
        }
    };
    if !matches!(
        p.class,
        "ParticleVectorFieldSaverPrms" | "TaggedParticleVectorFieldSaverPrms"
    ) {
        return Err(LsmError::arg(1, format!("ESyS triggers only ParticleVectorFieldSaverPrms and TaggedParticleVectorFieldSaverPrms, not {}", p.class)));
    }
    let ta = &t.args;
    let (buffer, tail) = (ta.i64("buffer_size"), ta.i64("tail_size"));
    if !(0..=1_000_000).contains(&buffer) || !(0..=i64::MAX / 2).contains(&tail) {
        return Err(LsmError::arg(0, format!("MaxTriggerPrms: buffer_size must be 0 to 1000000 and tail_size >= 0, found {buffer} and {tail}")));
    }
    Ok(savers::Trigger::new(
        ta.f64("on_value"),
        ta.f64("off_value"),
        buffer as usize,
        tail as usize,
    ))
}

fn energy_budget(m: &LsmMpi, a: &Args) -> Result<(), String> {
    let mut s = m.sim.borrow_mut();
    if s.ledger.is_some() {
        return Err("a run keeps one energy budget; this deck creates a second".into());
    }
    s.ledger = Some(crate::output::energy::Ledger::new(
        a.string("fileName"),
        a.i64("beginTimeStep"),
        a.i64("endTimeStep"),
        a.i64("timeStepIncr"),
    ));
    Ok(())
}

fn flux_planes(a: &Args) -> Result<crate::output::flux::FluxPlanes, String> {
    let mut positions = Vec::new();
    for v in a.seq("positions").unwrap_or_default() {
        positions.push(
            v.as_f64()
                .ok_or_else(|| format!("positions must be numbers, found {}", v.type_name()))?,
        );
    }
    let vec_or = |k: &str, d: Vec3| if a.omitted(k) { d } else { a.vec3(k) };
    let normal = vec_or("normal", Vec3::new(0.0, 0.0, 1.0));
    let up = vec_or("up", Vec3::new(0.0, 1.0, 0.0));
    if normal.norm() == 0.0 || up.norm() == 0.0 {
        return Err("normal and up must be non-zero vectors".into());
    }
    let layers = a.i64("layers");
    if layers < 1 || a.i64("timeStepIncr") < 1 {
        return Err("layers and timeStepIncr must be >= 1".into());
    }
    // each position keeps layers + 1 accumulators, allocated now
    if layers > MAX_FLUX_LAYERS
        || (layers as usize + 1).saturating_mul(positions.len()) > MAX_FLUX_ACCUMULATORS
    {
        return Err(format!(
            "layers = {layers} with {} positions is more than esys-rs keeps (at most {MAX_FLUX_LAYERS} layers and {MAX_FLUX_ACCUMULATORS} accumulators in all)",
            positions.len()
        ));
    }
    let band = a.f64("band");
    Ok(crate::output::flux::FluxPlanes::new(
        a.string("fileName"),
        positions,
        normal,
        up,
        a.f64("base"),
        layers as usize,
        (band > 0.0).then_some(band),
        (!a.omitted("tag")).then(|| (a.i64("tag"), a.i64("mask"))),
        a.i64("beginTimeStep"),
        a.i64("endTimeStep"),
        a.i64("timeStepIncr"),
    ))
}

/// The wall names of a wall saver: one name, or a list or tuple of names.
fn wall_names(v: &Val) -> Result<Vec<String>, String> {
    match v {
        Val::Str(s) => Ok(vec![s.to_string()]),
        other => other
            .items()
            .unwrap_or_default()
            .iter()
            .map(|w| match w {
                Val::Str(s) => Ok(s.to_string()),
                x => Err(format!(
                    "wall names must be strings, found {}",
                    x.type_name()
                )),
            })
            .collect(),
    }
}

/// Which values a field saver reads, after checking its field name against `list`.
fn source(s: &Simulation, p: &Prms, field: &str) -> Result<savers::Source, String> {
    let a = &p.args;
    let check_field = |list: &[&str]| -> Result<(), String> {
        if list.contains(&field) {
            Ok(())
        } else {
            Err(format!(
                "unknown fieldName '{field}'; valid: {}",
                list.join(", ")
            ))
        }
    };
    let tag = a.has("tag").then(|| (a.i64("tag"), a.i64("mask")));
    let field = field.to_string();
    Ok(match p.class {
        "ParticleScalarFieldSaverPrms" | "TaggedParticleScalarFieldSaverPrms" => {
            check_field(savers::PARTICLE_SCALARS)?;
            savers::Source::ParticleScalar { field, tag }
        }
        "ParticleVectorFieldSaverPrms" | "TaggedParticleVectorFieldSaverPrms" => {
            check_field(savers::PARTICLE_VECTORS)?;
            savers::Source::ParticleVector { field, tag }
        }
        "InteractionScalarFieldSaverPrms"
        | "CheckedInteractionScalarFieldSaverPrms"
        | "TaggedInteractionScalarFieldSaverPrms" => {
            check_field(savers::INTERACTION_SCALARS)?;
            let group = pair_group(s, &a.string("interactionName"))?;
            savers::Source::InteractionScalar { group, field, tag }
        }
        "InteractionVectorFieldSaverPrms" | "CheckedInteractionVectorFieldSaverPrms" => {
            check_field(savers::INTERACTION_VECTORS)?;
            let group = pair_group(s, &a.string("interactionName"))?;
            savers::Source::InteractionVector { group, field }
        }
        "WallVectorFieldSaverPrms" | "WallFieldSaverPrms" => {
            check_field(savers::WALL_FIELDS)?;
            let walls = wall_names(a.get("wallName"))?;
            if let Some(w) = walls.iter().find(|w| s.wall_index(w).is_none()) {
                return Err(format!(
                    "no wall named '{w}' (create it with createWall first)"
                ));
            }
            savers::Source::Wall { walls, field }
        }
        "FieldSaverPrms" | "ParticleFieldSaverPrms" | "InteractionFieldSaverPrms" => {
            return Err(format!("{} is the base class of ESyS's field savers and saves nothing; use one of its Scalar or Vector subclasses", p.class))
        }
        other => return Err(format!("{other} is not a field saver parameter object")),
    })
}

fn make_saver(s: &mut Simulation, p: &Prms) -> Result<Saver, String> {
    let a = &p.args;
    let fmt_s = a.string("fileFormat");
    let format = Format::parse(&fmt_s).ok_or_else(|| format!("unknown fileFormat '{fmt_s}'; esys-rs writes SUM, MAX, RAW_SERIES, RAW, RAW2, RAW_WITH_ID, RAW_WITH_POS_ID, DX"))?;
    let field = a.string("fieldName");
    let source = source(s, p, &field)?;
    savers::check_format(&source, format)
        .map_err(|m| format!("fileFormat '{fmt_s}' for field '{field}': {m}"))?;
    if format == Format::Max && matches!(source, savers::Source::InteractionScalar { .. }) {
        s.warn(format!(
            "{}: real ESyS-Particle 2.3.5 crashes (segfault) on an interaction-scalar MAX saver (measured); esys-rs writes it",
            a.string("fileName")
        ));
    }
    let (b, e, i) = (
        a.i64("beginTimeStep"),
        a.i64("endTimeStep"),
        a.i64("timeStepIncr"),
    );
    if i <= 0 {
        return Err(format!("timeStepIncr must be > 0, found {i}"));
    }
    Ok(Saver::new(source, a.string("fileName"), format, b, e, i))
}

fn pair_group(s: &Simulation, g: &str) -> Result<String, String> {
    if s.pairs.iter().any(|x| x.name == g) {
        return Ok(g.to_string());
    }
    let names: Vec<&str> = s.pairs.iter().map(|x| x.name.as_str()).collect();
    Err(format!(
        "no pair interaction group named '{g}' (groups: {})",
        if names.is_empty() {
            "none".to_string()
        } else {
            names.join(", ")
        }
    ))
}

/// `createCheckPointer` and `createCheckPointerWriteThroughMaster` (snapshots), and
/// `createRestartCheckPointer` (restartable, `Precision` digits, default 12).
pub fn create_checkpointer(m: &LsmMpi, a: &Args, _: &mut dyn Host) -> Ret {
    // ESyS takes a RestartCheckPointPrms wherever a CheckPointPrms goes (its subclass), and
    // only a RestartCheckPointPrms in createRestartCheckPointer and the write-through-master
    // one (measured: Boost.Python's ArgumentError for a CheckPointPrms in either)
    let expected = match a.name() {
        "createCheckPointer" => "CheckPointPrms",
        _ => "RestartCheckPointPrms",
    };
    let p = prms_arg(a, expected)?;
    if !(p.class == "RestartCheckPointPrms" || p.class == expected) {
        return Err(fail(a, format!("expected {expected}, found {}", p.class)));
    }
    let pa = &p.args;
    let (prefix, begin, end, incr) = (
        pa.string("fileNamePrefix"),
        pa.i64("beginTimeStep"),
        pa.i64("endTimeStep"),
        pa.i64("timeStepIncr"),
    );
    if incr <= 0 {
        return Err(fail(a, format!("timeStepIncr must be > 0, found {incr}")));
    }
    if a.name() != "createRestartCheckPointer" {
        // one snapshot checkpointer: the last one created replaces the others (measured: of
        // createCheckPointerWriteThroughMaster, createCheckPointer, createCheckPointer only the
        // last one's files appear; restart checkpointers add up; findings/restart.md §8)
        let mut sim = m.sim.borrow_mut();
        sim.checkpoints.clear();
        sim.checkpoints.push(Checkpointer {
            prefix,
            when: Schedule::new(begin, end, incr),
        });
        return Ok(Val::None);
    }
    let precision = if pa.has("Precision") {
        pa.i64("Precision")
    } else {
        12
    };
    if !(1..=17).contains(&precision) {
        return Err(fail(
            a,
            format!("Precision must be 1 to 17 digits, found {precision}"),
        ));
    }
    m.sim.borrow_mut().restarts.push(RestartCheckpointer {
        prefix,
        when: Schedule::new(begin, end, incr),
        precision: precision as usize,
    });
    Ok(Val::None)
}
