//! Fluid particle storage as struct-of-arrays.

use crate::Vector;

/// The fluid particles: one `Vec` per field, all of the same length.
#[derive(Clone, Debug, Default)]
pub struct Particles<const D: usize> {
    /// Positions [m].
    pub x: Vec<Vector<D>>,
    /// Velocities [m/s].
    pub v: Vec<Vector<D>>,
    /// Densities [kg/m^3].
    pub rho: Vec<f64>,
    /// The mass of every particle [kg]: one for all, as every fill is on one lattice of one
    /// density (a per-particle array would hold the same number millions of times).
    pub mass: f64,
    /// Stable particle ids (the index in the initial fill); storage order changes as the
    /// particles are re-sorted by cell.
    pub id: Vec<u32>,
    /// Each particle's artificial viscosity coefficient with Morris & Monaghan's variable
    /// `alpha` (seed eq 34); empty otherwise ([`crate::Simulation::new`] fills it).
    pub alpha: Vec<f64>,
}

impl<const D: usize> Particles<D> {
    /// Particles at `x` with velocities `v`, all of density `rho0` and mass `mass`.
    pub fn new(x: Vec<Vector<D>>, v: Vec<Vector<D>>, rho0: f64, mass: f64) -> Self {
        assert_eq!(x.len(), v.len(), "one velocity per position");
        let n = x.len();
        Self {
            x,
            v,
            rho: vec![rho0; n],
            mass,
            id: (0..n as u32).collect(),
            alpha: Vec::new(),
        }
    }

    /// Number of particles.
    pub fn len(&self) -> usize {
        self.x.len()
    }

    /// Whether there are no particles.
    pub fn is_empty(&self) -> bool {
        self.x.is_empty()
    }

    /// Keep the particles `i` with `keep[i]`, in order (every field alike).
    pub fn retain(&mut self, keep: &[bool]) {
        retain(&mut self.x, keep);
        retain(&mut self.v, keep);
        retain(&mut self.rho, keep);
        retain(&mut self.id, keep);
        retain(&mut self.alpha, keep);
    }

    /// Re-order every field so that new index `k` holds old index `order[k]`.
    pub fn permute(&mut self, order: &[u32]) {
        permute(&mut self.x, order);
        permute(&mut self.v, order);
        permute(&mut self.rho, order);
        permute(&mut self.id, order);
        permute(&mut self.alpha, order);
    }
}

/// A copy of the particles in single precision: the positions and the fields a [`Kept`]
/// names, the others empty. A run keeps one of the state before each step for the frame it
/// writes when the step fails (a frame needs no more than single precision): half the memory
/// and half the copying of a double-precision copy.
#[derive(Clone, Debug, Default)]
pub struct Snapshot<const D: usize> {
    x: Vec<[f32; D]>,
    v: Vec<[f32; D]>,
    rho: Vec<f32>,
    mass: f64,
    id: Vec<u32>,
    alpha: Vec<f32>,
}

impl<const D: usize> Snapshot<D> {
    /// Number of particles.
    pub fn len(&self) -> usize {
        self.x.len()
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.x.is_empty()
    }

    /// Make `self` a copy of the positions of `p` and of the fields `kept` names (the
    /// others left empty), each copied by chunks in parallel.
    pub fn copy_from(&mut self, p: &Particles<D>, kept: Kept) {
        let vector = |v: &Vector<D>| std::array::from_fn(|d| v[d] as f32);
        let scalar = |s: &f64| *s as f32;
        copy(true, &mut self.x, &p.x, vector);
        copy(kept.velocity, &mut self.v, &p.v, vector);
        copy(kept.density, &mut self.rho, &p.rho, scalar);
        self.mass = p.mass;
        copy(kept.id, &mut self.id, &p.id, |&i| i);
        copy(kept.alpha, &mut self.alpha, &p.alpha, scalar);
    }

    /// The copy as particles in double precision (the fields not kept empty), made for the
    /// frame a failed step writes.
    pub fn to_particles(&self) -> Particles<D> {
        let vector = |v: &[f32; D]| Vector::<D>::from_fn(|d, _| f64::from(v[d]));
        let scalar = |s: &f32| f64::from(*s);
        Particles {
            x: self.x.iter().map(vector).collect(),
            v: self.v.iter().map(vector).collect(),
            rho: self.rho.iter().map(scalar).collect(),
            mass: self.mass,
            id: self.id.clone(),
            alpha: self.alpha.iter().map(scalar).collect(),
        }
    }
}

/// `dst[i] <- convert(src[i])` where `kept`, by chunks in parallel once `dst` has the length
/// of `src`; else `dst` emptied.
fn copy<S: Sync, T: Send>(
    kept: bool,
    dst: &mut Vec<T>,
    src: &[S],
    convert: impl Fn(&S) -> T + Sync,
) {
    use rayon::prelude::*;
    let chunk = crate::chunk_len(src.len(), 1024);
    if !kept {
        *dst = Vec::new();
    } else if dst.len() != src.len() {
        *dst = src.iter().map(convert).collect();
    } else {
        dst.par_chunks_mut(chunk)
            .zip(src.par_chunks(chunk))
            .for_each(|(d, s)| {
                for (d, s) in d.iter_mut().zip(s) {
                    *d = convert(s);
                }
            });
    }
}

/// Keep the entries `i` of `v` with `keep[i]`, in order; an empty `v` (a field the run does
/// not carry) stays empty.
pub(crate) fn retain<T>(v: &mut Vec<T>, keep: &[bool]) {
    if v.is_empty() {
        return;
    }
    let mut i = 0;
    v.retain(|_| {
        i += 1;
        keep[i - 1]
    });
}

/// Which fields beside the positions a [`Snapshot`] keeps ([`Snapshot::copy_from`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Kept {
    /// [`Particles::v`].
    pub velocity: bool,
    /// [`Particles::rho`].
    pub density: bool,
    /// [`Particles::id`].
    pub id: bool,
    /// [`Particles::alpha`].
    pub alpha: bool,
}

impl Kept {
    /// Every field.
    pub const ALL: Self = Self {
        velocity: true,
        density: true,
        id: true,
        alpha: true,
    };

    /// Bytes per particle of a [`Snapshot`] in `dim` dimensions (`alpha` counted where
    /// kept and carried: `with_alpha`).
    pub fn bytes_per_particle(self, dim: usize, with_alpha: bool) -> usize {
        let f = |kept: bool, bytes: usize| if kept { bytes } else { 0 };
        4 * dim
            + f(self.velocity, 4 * dim)
            + f(self.density, 4)
            + f(self.id, 4)
            + f(self.alpha && with_alpha, 4)
    }
}

/// Gather `data` through `order` into `buffer`, then swap the two: `data[k] <- data[order[k]]`,
/// and `buffer` is left holding the old `data`. A buffer the caller refills after the sort
/// anyway serves as the gather's storage, in place of a new array per field.
pub fn permute_via<T: Copy + Send + Sync>(data: &mut Vec<T>, order: &[u32], buffer: &mut Vec<T>) {
    use rayon::prelude::*;
    if data.is_empty() {
        return;
    }
    order
        .par_iter()
        .map(|&o| data[o as usize])
        .collect_into_vec(buffer);
    std::mem::swap(data, buffer);
}

/// Gather `data` through `order`: `data[k] <- data[order[k]]`.
pub fn permute<T: Copy + Send + Sync>(data: &mut Vec<T>, order: &[u32]) {
    use rayon::prelude::*;
    if data.is_empty() {
        return;
    }
    let out: Vec<T> = order.par_iter().map(|&o| data[o as usize]).collect();
    *data = out;
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A snapshot keeps the positions and the fields named in single precision, leaves
    /// the others empty, and holds the bytes [`Kept::bytes_per_particle`] counts.
    #[test]
    fn a_snapshot_keeps_only_the_fields_named_in_single_precision() {
        let x: Vec<Vector<3>> = (0..5).map(|i| Vector::repeat(0.1 * i as f64)).collect();
        let v = x.iter().map(|x| x * 2.0).collect();
        let mut all = Particles::new(x, v, 1000.3, 0.1);
        all.alpha = vec![0.1; 5];
        let kept = Kept {
            velocity: false,
            density: true,
            id: true,
            alpha: false,
        };
        let mut snap = Snapshot::default();
        snap.copy_from(&all, Kept::ALL);
        assert_eq!(snap.to_particles().alpha.len(), 5);
        all.rho[2] = 999.7;
        snap.copy_from(&all, kept);
        let single = |s: f64| f64::from(s as f32);
        let copy = snap.to_particles();
        let want_x: Vec<Vector<3>> = all.x.iter().map(|x| x.map(single)).collect();
        let want_rho: Vec<f64> = all.rho.iter().map(|&r| single(r)).collect();
        assert_eq!(
            (copy.x, copy.rho, copy.id),
            (want_x, want_rho, all.id.clone())
        );
        assert!(copy.v.is_empty() && copy.alpha.is_empty());
        assert_eq!(copy.mass, all.mass);
        let bytes = 4 * (snap.x.len() * 3 + snap.rho.len() + snap.id.len());
        assert_eq!(kept.bytes_per_particle(3, true) * 5, bytes);
        assert_eq!(Kept::ALL.bytes_per_particle(3, true), 4 * (3 + 3 + 3));
    }
}
