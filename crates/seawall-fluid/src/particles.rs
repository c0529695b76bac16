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
    /// Masses [kg].
    pub mass: Vec<f64>,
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
            mass: vec![mass; n],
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

    /// Make `self` a copy of the positions of `other` and of the fields `kept` names (the
    /// others left empty), each copied by chunks in parallel (the step keeps the last good
    /// state this way; `clone_from` copies on one thread).
    pub fn copy_from(&mut self, other: &Self, kept: Kept) {
        copy(&mut self.x, &other.x);
        copy_if(kept.velocity, &mut self.v, &other.v);
        copy_if(kept.density, &mut self.rho, &other.rho);
        copy_if(kept.mass, &mut self.mass, &other.mass);
        copy_if(kept.id, &mut self.id, &other.id);
        copy_if(kept.alpha, &mut self.alpha, &other.alpha);
    }

    /// Keep the particles `i` with `keep[i]`, in order (every field alike).
    pub fn retain(&mut self, keep: &[bool]) {
        retain(&mut self.x, keep);
        retain(&mut self.v, keep);
        retain(&mut self.rho, keep);
        retain(&mut self.mass, keep);
        retain(&mut self.id, keep);
        retain(&mut self.alpha, keep);
    }

    /// Re-order every field so that new index `k` holds old index `order[k]`.
    pub fn permute(&mut self, order: &[u32]) {
        permute(&mut self.x, order);
        permute(&mut self.v, order);
        permute(&mut self.rho, order);
        permute(&mut self.mass, order);
        permute(&mut self.id, order);
        permute(&mut self.alpha, order);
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

/// Which fields beside the positions a copy of the particles keeps ([`Particles::copy_from`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Kept {
    /// [`Particles::v`].
    pub velocity: bool,
    /// [`Particles::rho`].
    pub density: bool,
    /// [`Particles::mass`].
    pub mass: bool,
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
        mass: true,
        id: true,
        alpha: true,
    };

    /// Bytes per particle of a copy in `dim` dimensions (`alpha` counted where kept and
    /// carried: `with_alpha`).
    pub fn bytes_per_particle(self, dim: usize, with_alpha: bool) -> usize {
        let f = |kept: bool, bytes: usize| if kept { bytes } else { 0 };
        8 * dim
            + f(self.velocity, 8 * dim)
            + f(self.density, 8)
            + f(self.mass, 8)
            + f(self.id, 4)
            + f(self.alpha && with_alpha, 8)
    }
}

/// [`copy`] where `kept`, else `dst` emptied.
fn copy_if<T: Copy + Send + Sync>(kept: bool, dst: &mut Vec<T>, src: &[T]) {
    if kept {
        copy(dst, src);
    } else {
        *dst = Vec::new();
    }
}

/// `dst <- src`, by chunks in parallel once `dst` has the length of `src`.
fn copy<T: Copy + Send + Sync>(dst: &mut Vec<T>, src: &[T]) {
    use rayon::prelude::*;
    const CHUNK: usize = 16384;
    if dst.len() != src.len() {
        dst.clear();
        dst.extend_from_slice(src);
        return;
    }
    dst.par_chunks_mut(CHUNK)
        .zip(src.par_chunks(CHUNK))
        .for_each(|(d, s)| d.copy_from_slice(s));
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

    /// A copy keeps the positions and the fields named, leaves the others empty, and holds
    /// the bytes [`Kept::bytes_per_particle`] counts.
    #[test]
    fn a_copy_keeps_only_the_fields_named() {
        let x: Vec<Vector<3>> = (0..5).map(|i| Vector::repeat(i as f64)).collect();
        let v = x.iter().map(|x| x * 2.0).collect();
        let mut all = Particles::new(x, v, 1000.0, 0.1);
        all.alpha = vec![0.1; 5];
        let kept = Kept {
            velocity: false,
            density: true,
            mass: false,
            id: true,
            alpha: false,
        };
        let mut copy = Particles::default();
        copy.copy_from(&all, Kept::ALL);
        copy.copy_from(&all, kept);
        assert_eq!(
            (copy.x, copy.rho, copy.id),
            (all.x.clone(), all.rho.clone(), all.id.clone())
        );
        assert!(copy.v.is_empty() && copy.mass.is_empty() && copy.alpha.is_empty());
        assert_eq!(kept.bytes_per_particle(3, true), 24 + 8 + 4);
        assert_eq!(Kept::ALL.bytes_per_particle(3, true), 16 * 3 + 20 + 8);
    }
}
