//! The bodies of a run: surfaces for ParaView (`bodies/<name>_NNNNN.vtp` and
//! `bodies/<name>.pvd`), a CSV per body, and the body state a checkpoint carries.

use std::io;
use std::path::{Path, PathBuf};

use crate::WriterError;
use nalgebra::{Quaternion, UnitQuaternion, Vector3};
use seawall_boundary::{Body, BodyDim, Boundary, Dim};
use seawall_vtk::{PvdCollection, Surface, write_vtp};

/// The CSV header of a body in `D` dimensions.
fn header(d: usize) -> String {
    let axes: &[&str] = if d == 2 {
        &["x", "y"]
    } else {
        &["x", "y", "z"]
    };
    let rot: Vec<String> = if d == 2 {
        vec!["angle_rad".into()]
    } else {
        ["rx", "ry", "rz"]
            .iter()
            .map(|a| format!("{a}_rad"))
            .collect()
    };
    let omega: Vec<String> = if d == 2 {
        vec!["omega_rad_per_s".into()]
    } else {
        ["wx", "wy", "wz"]
            .iter()
            .map(|a| format!("{a}_rad_per_s"))
            .collect()
    };
    let torque: Vec<String> = if d == 2 {
        vec!["fluid_torque_n_m".into()]
    } else {
        ["x", "y", "z"]
            .iter()
            .map(|a| format!("fluid_torque_{a}_n_m"))
            .collect()
    };
    let mut cols = vec!["time_s".to_string()];
    cols.extend(axes.iter().map(|a| format!("com_{a}_m")));
    cols.extend(rot);
    cols.extend(axes.iter().map(|a| format!("v_{a}_m_per_s")));
    cols.extend(omega);
    cols.extend(axes.iter().map(|a| format!("fluid_force_{a}_n")));
    cols.extend(torque);
    cols.join(",")
}

/// One CSV row of `body` at `time`.
fn row<const D: usize>(body: &Body<D>, time: f64) -> String
where
    Dim<D>: BodyDim<D>,
{
    let r = &body.rigid;
    let s = &r.state;
    let w = r.angular_velocity();
    let mut v = vec![time];
    v.extend(s.com.iter().take(D));
    v.extend(body.orientation());
    v.extend(s.velocity.iter().take(D));
    if D == 2 {
        v.push(w.z);
    } else {
        v.extend(w.iter());
    }
    v.extend(r.fluid_force.iter().take(D));
    if D == 2 {
        v.push(r.fluid_torque.z);
    } else {
        v.extend(r.fluid_torque.iter());
    }
    v.iter()
        .map(|x| format!("{x:e}"))
        .collect::<Vec<_>>()
        .join(",")
}

/// Writes the bodies of one run under `DIR/bodies/`.
pub struct BodyWriter {
    dir: PathBuf,
    pvds: Vec<PvdCollection>,
    /// CSV rows so far, per body (rewritten whole and atomically at each frame).
    pub rows: Vec<Vec<String>>,
}

impl BodyWriter {
    /// Create `dir/bodies/` for `names`, continuing from `rows` and `entries` (the
    /// `.pvd` entries per body) after a restart, or empty for a new run.
    pub fn new(
        dir: &Path,
        names: &[String],
        rows: Vec<Vec<String>>,
        entries: Vec<Vec<(f64, String)>>,
    ) -> io::Result<Self> {
        let dir = dir.join("bodies");
        if !names.is_empty() {
            std::fs::create_dir_all(&dir)
                .map_err(|e| io::Error::new(e.kind(), format!("{}: {e}", dir.display())))?;
        }
        let mut pvds = Vec::with_capacity(names.len());
        for (i, name) in names.iter().enumerate() {
            let path = dir.join(format!("{name}.pvd"));
            pvds.push(match entries.get(i) {
                Some(e) => PvdCollection::resume(path, e.clone())?,
                None => PvdCollection::new(path),
            });
        }
        let rows = if rows.len() == names.len() {
            rows
        } else {
            vec![Vec::new(); names.len()]
        };
        Ok(Self { dir, pvds, rows })
    }

    /// The `.pvd` entries of every body.
    pub fn entries(&self) -> Vec<Vec<(f64, String)>> {
        self.pvds.iter().map(|p| p.entries().to_vec()).collect()
    }

    /// Write every body's surface and CSV at `time`.
    pub fn write<const D: usize>(&mut self, boundary: &Boundary<D>, time: f64) -> io::Result<()>
    where
        Dim<D>: BodyDim<D>,
    {
        for (i, body) in boundary.bodies.iter().enumerate() {
            let pvd = &mut self.pvds[i];
            let file = format!("{}_{:05}.vtp", body.name, pvd.entries().len());
            let (lines, polygons) = if D == 2 {
                (body.outline.cells.clone(), Vec::new())
            } else {
                (Vec::new(), body.outline.cells.clone())
            };
            let surface = Surface {
                points: body.world_outline(),
                lines,
                polygons,
            };
            write_vtp(&self.dir.join(&file), &surface)?;
            pvd.push(time, &file)?;
            self.rows[i].push(row(body, time));
            let mut text = header(D);
            text.push('\n');
            for r in &self.rows[i] {
                text.push_str(r);
                text.push('\n');
            }
            seawall_vtk::write_atomic(
                &self.dir.join(format!("{}.csv", body.name)),
                text.as_bytes(),
            )?;
        }
        Ok(())
    }
}

/// A body's state and last forces, as a checkpoint stores them (exact f64 values).
#[derive(Clone, Debug, Default, serde::Serialize, serde::Deserialize)]
pub struct SavedBody {
    com: [f64; 3],
    rotation: [f64; 4],
    velocity: [f64; 3],
    angular_momentum: [f64; 3],
    time: f64,
    forces: [[f64; 3]; 4],
}

fn arr(v: &Vector3<f64>) -> [f64; 3] {
    [v.x, v.y, v.z]
}

/// The bodies' state, for a checkpoint.
pub fn save<const D: usize>(boundary: &Boundary<D>) -> Vec<SavedBody>
where
    Dim<D>: BodyDim<D>,
{
    boundary
        .bodies
        .iter()
        .map(|b| {
            let r = &b.rigid;
            let s = &r.state;
            let q = s.rotation.quaternion();
            SavedBody {
                com: arr(&s.com),
                rotation: [q.w, q.i, q.j, q.k],
                velocity: arr(&s.velocity),
                angular_momentum: arr(&s.angular_momentum),
                time: s.time,
                forces: [
                    arr(&r.fluid_force),
                    arr(&r.fluid_torque),
                    arr(&r.contact_force),
                    arr(&r.contact_torque),
                ],
            }
        })
        .collect()
}

/// Put the saved state back into the bodies; an error if the counts differ.
pub fn restore<const D: usize>(
    boundary: &mut Boundary<D>,
    saved: &[SavedBody],
) -> Result<(), WriterError>
where
    Dim<D>: BodyDim<D>,
{
    if saved.len() != boundary.bodies.len() {
        return Err(WriterError::Bodies {
            saved: saved.len(),
            case: boundary.bodies.len(),
        });
    }
    for (b, s) in boundary.bodies.iter_mut().zip(saved) {
        let r = &mut b.rigid;
        let v = |a: [f64; 3]| Vector3::new(a[0], a[1], a[2]);
        let [w, i, j, k] = s.rotation;
        r.state.com = v(s.com);
        r.state.rotation = UnitQuaternion::new_unchecked(Quaternion::new(w, i, j, k));
        r.state.velocity = v(s.velocity);
        r.state.angular_momentum = v(s.angular_momentum);
        r.state.time = s.time;
        [
            r.fluid_force,
            r.fluid_torque,
            r.contact_force,
            r.contact_torque,
        ] = s.forces.map(v);
    }
    Ok(())
}
