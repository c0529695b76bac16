//! The run directory: VTK frames with their `.pvd`, the walls, and `summary.json`.

use std::fs;
use std::io;
use std::path::{Path, PathBuf};

use seawall_case::OutputField;
use seawall_fluid::diagnostics::lift;
use seawall_fluid::eos::tait_pressure;
use seawall_fluid::{FluidParams, Particles, Vector};
use seawall_vtk::{ArrayData, PointArray, PvdCollection, write_vtu};
use std::borrow::Cow;

/// Writes the frames of one run under `DIR/frames/`.
pub struct FrameWriter {
    dir: PathBuf,
    pvd: PvdCollection,
    fields: Vec<OutputField>,
}

impl FrameWriter {
    /// Create `dir/frames/` (emptying old frames) for frames with `fields`.
    pub fn new(dir: &Path, fields: &[OutputField]) -> io::Result<Self> {
        let frames = dir.join("frames");
        if frames.exists() {
            for e in fs::read_dir(&frames).map_err(at(&frames))? {
                let p = e?.path();
                if matches!(
                    p.extension().and_then(|e| e.to_str()),
                    Some("vtu" | "pvd" | "tmp")
                ) {
                    fs::remove_file(p)?;
                }
            }
        }
        fs::create_dir_all(&frames).map_err(at(&frames))?;
        Ok(Self {
            pvd: PvdCollection::new(frames.join("run.pvd")),
            dir: frames,
            fields: fields.to_vec(),
        })
    }

    /// Continue the frames of a restarted run in `dir/frames/`: the `.pvd` keeps exactly
    /// `entries`, and frame files beyond them (written after the checkpoint) are removed.
    pub fn resume(
        dir: &Path,
        fields: &[OutputField],
        entries: Vec<(f64, String)>,
    ) -> io::Result<Self> {
        let frames = dir.join("frames");
        fs::create_dir_all(&frames).map_err(at(&frames))?;
        let keep: std::collections::HashSet<&str> =
            entries.iter().map(|(_, f)| f.as_str()).collect();
        for e in fs::read_dir(&frames).map_err(at(&frames))? {
            let p = e?.path();
            let name = p.file_name().and_then(|n| n.to_str()).unwrap_or_default();
            if name.starts_with("frame_") && !keep.contains(name) {
                fs::remove_file(&p)?;
            }
        }
        let pvd = PvdCollection::resume(frames.join("run.pvd"), entries)?;
        Ok(Self {
            pvd,
            dir: frames,
            fields: fields.to_vec(),
        })
    }

    /// The `.pvd` entries so far, as (time, file).
    pub fn entries(&self) -> &[(f64, String)] {
        self.pvd.entries()
    }

    /// Number of frames written.
    pub fn count(&self) -> usize {
        self.pvd.entries().len()
    }

    /// Write the particles as the next frame at physical time `time`.
    pub fn write<const D: usize>(
        &mut self,
        p: &Particles<D>,
        params: &FluidParams<D>,
        time: f64,
    ) -> io::Result<()> {
        let name = format!("frame_{:05}.vtu", self.count());
        // The particles' arrays are streamed to the file, the vectors padded to 3D and the
        // pressures computed point by point as they are written; only the ids, when asked
        // for, are copied (as Int64).
        let n = p.x.len();
        let point = |i: usize| lift(&p.x[i]);
        let velocity = |i: usize| lift(&p.v[i]);
        let pressure = |i: usize| tait_pressure(p.rho[i], params.rho0, params.c0, params.gamma);
        let mass = |_: usize| p.mass;
        let arrays: Vec<PointArray<'_>> = self
            .fields
            .iter()
            .map(|f| {
                let data = match f {
                    OutputField::Velocity => ArrayData::Vectors3Of(n, &velocity),
                    OutputField::Density => ArrayData::Scalars(Cow::Borrowed(&p.rho)),
                    OutputField::Pressure => ArrayData::ScalarsOf(n, &pressure),
                    OutputField::Mass => ArrayData::ScalarsOf(n, &mass),
                    OutputField::Id => {
                        ArrayData::Ints(Cow::Owned(p.id.iter().map(|&i| i as i64).collect()))
                    }
                };
                PointArray {
                    name: f.name(),
                    data,
                }
            })
            .collect();
        write_vtu(
            &self.dir.join(&name),
            ArrayData::Vectors3Of(n, &point),
            arrays,
        )?;
        self.pvd.push(time, &name)
    }
}

/// Put `path` into an I/O error's message.
fn at(path: &Path) -> impl FnOnce(io::Error) -> io::Error + '_ {
    move |e| io::Error::new(e.kind(), format!("{}: {e}", path.display()))
}

/// Write the boundary particles of the walls as `dir/walls.vtu`.
pub fn write_walls<const D: usize>(dir: &Path, x: &[Vector<D>]) -> io::Result<()> {
    let point = |i: usize| lift(&x[i]);
    write_vtu(
        &dir.join("walls.vtu"),
        ArrayData::Vectors3Of(x.len(), &point),
        Vec::new(),
    )
}

/// Write `value` as pretty JSON to `path`, atomically.
pub fn write_json(path: &Path, value: &serde_json::Value) -> io::Result<()> {
    let mut text = serde_json::to_string_pretty(value).map_err(io::Error::other)?;
    text.push('\n');
    seawall_vtk::write_atomic(path, text.as_bytes())
}
