//! Validation of a parsed case and resolution of its defaults into [`Settings`], the
//! dimension-agnostic, checked form that [`crate::Case::build`] turns into a scene.
//!
//! Locations for semantic errors come from the located tree: [`Ctx`] walks the tree alongside
//! the typed spec, so an error about `fluid_regions[0].radius` points at that value (or, when
//! the value is absent, at the mapping that should hold it).
//!
//! One module per topic, each checking its sections of the case file in the order
//! [`resolve`] calls them (the order errors and defaults are reported in): [`fluid`]
//! (`resolution` to `density_diffusion`), [`run`] (`time`, `output`, `limits`,
//! `relaxation`, `checkpoint`, `diagnostics`), [`walls`] (`boundary`, `walls`, `sponge`),
//! [`bodies`], [`regions`] and [`gauges`], with the fill's size checked between the last
//! two ([`budget`]); [`ctx`] holds the cursor and the checks of single values they share.

mod bodies;
mod budget;
mod ctx;
mod fluid;
mod gauges;
mod regions;
mod run;
mod walls;

use std::path::{Path, PathBuf};

use crate::schema::CaseSpec;
use crate::settings::Settings;
use crate::tree::Node;
use ctx::{Ctx, R, file_name};

/// What every section's checks read: the cursor at the document's root, the case as
/// written, its dimension, the case file's label and the folder its geometry files are
/// relative to.
struct Input<'a> {
    top: Ctx<'a>,
    spec: &'a CaseSpec,
    d: usize,
    file: &'a str,
    base: PathBuf,
}

/// Checks `spec` (deserialized from `root`) and resolves its defaults.
pub(crate) fn resolve(spec: &CaseSpec, root: &Node, file: &str) -> R<Settings> {
    let top = Ctx::root(file, root);
    let mut defaults = Vec::new();
    let df = &mut defaults;

    let dc = top.key("dimension");
    let d = dimension(&dc, spec)?;
    let base = Path::new(file)
        .parent()
        .map(Path::to_path_buf)
        .unwrap_or_default();
    let i = Input {
        top,
        spec,
        d,
        file,
        base,
    };
    let name = name(&i, df)?;
    let fluid = fluid::fluid(&i, df)?;
    let time = run::time(&i, df)?;
    let output = run::output(&i, time.end, df)?;
    let limits = run::limits(&i, df)?;
    let boundary = walls::boundary(&i, fluid.density, df)?;
    let walls = walls::walls(&i, df)?;
    let bodies = bodies::bodies(&i, &walls, &fluid, df)?;
    let relaxation = run::relaxation(&i, df)?;
    let checkpoint = run::checkpoint(&i, df)?;
    let regions = regions::regions(&i, &fluid, df)?;
    let memory_settings = (&time, &limits, relaxation.is_some());
    budget::particle_budget(&i, &fluid, memory_settings, &regions)?;
    let (interval, end) = (output.interval, time.end);
    let gauges = gauges::gauges(
        &i,
        (&walls, &regions, &bodies),
        fluid.dp,
        (interval, end),
        df,
    )?;
    let diagnostics = run::diagnostics(&i, &gauges, (interval, end), df)?;
    let sponge = walls::sponge(&i, df)?;
    Ok(Settings {
        name,
        description: spec.description.clone(),
        dimension: d,
        dimension_place: dc.place(),
        fluid,
        time,
        output,
        limits,
        boundary,
        walls,
        bodies,
        relaxation,
        checkpoint,
        regions,
        gauges,
        diagnostics,
        sponge,
        defaults,
    })
}

/// The dimension a case file says it has; `version` was checked before deserialization.
fn dimension(c: &Ctx, spec: &CaseSpec) -> R<usize> {
    match spec.dimension {
        2 => Ok(2),
        3 => Ok(3),
        d => Err(c.err(format!("expected 2 or 3, found {d}"))),
    }
}

/// `name:`, or the file stem.
fn name(i: &Input, df: &mut Vec<(String, String)>) -> R<String> {
    let (top, spec, file) = (&i.top, i.spec, i.file);
    Ok(match &spec.name {
        Some(n) => file_name(&top.key("name"), n)?,
        None => {
            let stem = std::path::Path::new(file)
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .filter(|s| !s.is_empty())
                .unwrap_or_else(|| "case".to_owned());
            df.push(("name".into(), format!("{stem} (the file stem)")));
            stem
        }
    })
}
