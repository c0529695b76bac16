//! Checkpoints of a run: what they carry besides the fluid state, when they are due, and
//! how they are written; the fluid state itself is `seawall_fluid::checkpoint`.

use std::path::{Path, PathBuf};

use seawall_case::{CheckpointPolicy, Scene};
use seawall_fluid::{Simulation, checkpoint};

use seawall_boundary::{BodyDim, Boundary, Dim};

use crate::body_output::BodyWriter;
use crate::diagnostics::{DiagnosticsWriter, SavedDiagnostics};
use crate::error::RunError;
use crate::frames::FrameWriter;
use crate::gauges::{GaugeWriter, SavedGauge};

/// The bookkeeping of a run that a checkpoint carries besides the fluid state.
#[derive(Clone, Debug, Default, serde::Serialize, serde::Deserialize)]
pub struct Progress {
    /// `.pvd` entries: (time, file).
    pub frames: Vec<(f64, String)>,
    /// Time of the next frame [s].
    pub next_frame: f64,
    /// Time of the last frame written [s].
    pub last_frame_time: f64,
    /// Most particles outside their tank at any frame so far.
    pub escaped: usize,
    /// Particles taken out after they spilled over an open tank's wall, so far.
    #[serde(default)]
    pub spilled: usize,
    /// Wall time of the step loop so far [s].
    pub wall_seconds: f64,
    /// Wall time of output so far [s].
    pub output_seconds: f64,
    /// Steps of the relaxation before t = 0 (so far, while `relaxing`).
    pub relaxation_steps: u64,
    /// Wall time of the relaxation [s] (so far, while `relaxing`).
    pub relaxation_seconds: f64,
    /// Written during the relaxation: the state is the settling fluid's, its clock the
    /// relaxation's, and nothing has been written for t >= 0 yet.
    #[serde(default)]
    pub relaxing: bool,
    /// The bodies' state and last forces.
    #[serde(default)]
    pub bodies: Vec<crate::body_output::SavedBody>,
    /// The bodies' CSV rows so far.
    #[serde(default)]
    pub body_rows: Vec<Vec<String>>,
    /// The bodies' `.pvd` entries so far.
    #[serde(default)]
    pub body_frames: Vec<Vec<(f64, String)>>,
    /// The gauges' next sample and rows so far (their number).
    #[serde(default)]
    pub gauges: Vec<SavedGauge>,
    /// The conservation diagnostics' next sample and rows so far (their number; none in a
    /// checkpoint written before they existed: the rows then start at the restart).
    #[serde(default)]
    pub diagnostics: Option<SavedDiagnostics>,
}

/// A hash of everything that determines the physics of `scene` (not its end time or
/// output), so that a checkpoint is only continued by the run that wrote it.
pub fn settings_hash<const D: usize>(scene: &Scene<D>) -> u64 {
    let mut text = format!(
        "{:?}|{:?}|{:?}|{:?}|{:?}|{:?}",
        scene.params, scene.walls, scene.bodies, scene.boundary, scene.relaxation, scene.mass
    );
    // Only when there is one, so that checkpoints of cases without a sponge keep their hash.
    if let Some(s) = &scene.sponge {
        text.push_str(&format!("|{s:?}"));
    }
    let h = checkpoint::fnv1a(text.as_bytes());
    let values = scene.positions.iter().flatten();
    values.fold(h, |h, c| checkpoint::fnv1a_continue(h, &c.to_le_bytes()))
}

/// The checkpoint file of a run directory.
pub fn checkpoint_path(dir: &Path) -> PathBuf {
    dir.join("checkpoint")
}

/// Whether a checkpoint is due after `steps` steps and `seconds` of wall time since the last.
pub fn checkpoint_due(policy: &CheckpointPolicy, steps: u64, seconds: f64) -> bool {
    policy.every_steps.is_some_and(|n| steps >= n)
        || policy.every_minutes.is_some_and(|m| seconds >= 60.0 * m)
}

/// The writers whose state a checkpoint carries, with the walls and bodies.
pub type Writers<'a, const D: usize> = (
    &'a FrameWriter,
    &'a Boundary<D>,
    &'a BodyWriter,
    &'a mut GaugeWriter<D>,
    &'a mut DiagnosticsWriter,
);

/// Write the checkpoint of the current state, atomically (temp file, fsync, rename), after
/// the gauges' and the diagnostics' rows so far (whose number it keeps).
pub fn write_checkpoint<const D: usize>(
    dir: &Path,
    sim: &Simulation<D>,
    hash: u64,
    prog: &mut Progress,
    (frames, boundary, bodies, gauges, diagnostics): Writers<'_, D>,
) -> Result<(), RunError>
where
    Dim<D>: BodyDim<D>,
{
    prog.frames = frames.entries().to_vec();
    prog.bodies = crate::body_output::save(boundary);
    prog.body_rows = bodies.rows.clone();
    prog.body_frames = bodies.entries();
    gauges.flush()?;
    diagnostics.flush()?;
    prog.gauges = gauges.saved();
    prog.diagnostics = Some(diagnostics.saved());
    let extra = serde_json::to_vec(prog).map_err(std::io::Error::other)?;
    seawall_vtk::write_atomic_with(&checkpoint_path(dir), |w| {
        checkpoint::write(w, sim, hash, &extra)
    })?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_run_state_survives_the_checkpoint_json_exactly() {
        // A value serde_json's default, best-effort float parser reads one ulp off.
        let x = -0.028135982991443598;
        let prog = Progress {
            next_frame: x,
            wall_seconds: 0.1 + 0.2,
            ..Progress::default()
        };
        let back: Progress = serde_json::from_slice(&serde_json::to_vec(&prog).unwrap()).unwrap();
        assert_eq!(back.next_frame.to_bits(), x.to_bits());
        assert_eq!(back.wall_seconds.to_bits(), (0.1f64 + 0.2).to_bits());
    }
}
