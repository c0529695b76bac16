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
    /// `alpha` ([Monaghan 2002, eq. 34]); empty otherwise ([`crate::Simulation::new`] fills it).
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

    /// Apply `f` to every per-particle array (not `mass`, one number for all): the list of
    /// them that [`Self::retain`] and [`Self::permute`] go through. The pattern names every
    /// field, so that a new one does not compile until it is listed here (the checkpoint and
    /// the leapfrog's sort, which treat each field its own way, name them the same way).
    pub(crate) fn for_each_field_mut(&mut self, f: &mut impl FieldFn) {
        let Self {
            x,
            v,
            rho,
            mass: _,
            id,
            alpha,
        } = self;
        f.apply(x);
        f.apply(v);
        f.apply(rho);
        f.apply(id);
        f.apply(alpha);
    }

    /// Keep the particles `i` with `keep[i]`, in order (every field alike).
    pub fn retain(&mut self, keep: &[bool]) {
        self.for_each_field_mut(&mut Retain(keep));
    }

    /// Re-order every field so that new index `k` holds old index `order[k]`.
    pub fn permute(&mut self, order: &[u32]) {
        self.for_each_field_mut(&mut Permute(order));
    }
}

/// What is done to each per-particle array alike, whatever its element type
/// ([`Particles::for_each_field_mut`], [`crate::scheme::Rates::for_each_particle_field_mut`]).
pub(crate) trait FieldFn {
    /// Act on one array.
    fn apply<T: Copy + Send + Sync>(&mut self, field: &mut Vec<T>);
}

/// [`retain`] with these flags.
pub(crate) struct Retain<'a>(pub &'a [bool]);

impl FieldFn for Retain<'_> {
    fn apply<T: Copy + Send + Sync>(&mut self, field: &mut Vec<T>) {
        retain(field, self.0);
    }
}

/// [`permute`] through this order.
struct Permute<'a>(&'a [u32]);

impl FieldFn for Permute<'_> {
    fn apply<T: Copy + Send + Sync>(&mut self, field: &mut Vec<T>) {
        permute(field, self.0);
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
