//! Conserved quantities and the checks that stop a diverging run.
//!
//! The sums run over the particles in storage order on one thread, so that they are the
//! same for any number of threads; the checks find the first failing particle in storage
//! order, in parallel. Without dissipation (viscosity, XSPH, density diffusion, sponge) and
//! external forces, Monaghan's (2002) SPH equations conserve the total mass, linear and angular
//! momentum, and the energy of its Lagrangian, eq (11): kinetic plus elastic (section III);
//! gravity adds its potential energy and changes the momentum at the rate `M g`. In 2D the
//! particle masses are per metre of span, and so is every sum below.

use rayon::prelude::*;

use crate::eos::tait_elastic_energy;
use crate::grid::CellGrid;
use crate::{FluidParams, Particles, Vector, chunk_len};

/// The fewest particles per rayon task of the checks (a check is a few comparisons per
/// particle; [`chunk_len`]).
const MIN_SCAN_CHUNK: usize = 512;

/// The first index in `0..n` for which `fails` holds. Chunks of indices ([`chunk_len`]) are
/// searched in parallel and each one serially, so that the test costs no more than in a
/// serial loop (rayon's `position_first` consults shared state at every item).
pub fn first_failing(n: usize, fails: impl Fn(usize) -> bool + Sync) -> Option<usize> {
    let chunk = chunk_len(n, MIN_SCAN_CHUNK);
    (0..n.div_ceil(chunk))
        .into_par_iter()
        .find_map_first(|c| (c * chunk..n.min((c + 1) * chunk)).find(|&i| fails(i)))
}

/// Total mass `sum m` [kg].
pub fn total_mass<const D: usize>(p: &Particles<D>) -> f64 {
    p.mass * p.len() as f64
}

/// Total linear momentum `sum m v`.
pub fn linear_momentum<const D: usize>(p: &Particles<D>) -> Vector<D> {
    p.v.iter().fold(Vector::zeros(), |s, v| s + v * p.mass)
}

/// Total angular momentum about the origin, `sum m r x v`, as its 3 components
/// (in 2D only the z component is non-zero).
pub fn angular_momentum<const D: usize>(p: &Particles<D>) -> [f64; 3] {
    let (mut l, m) = ([0.0; 3], p.mass);
    for (x, v) in p.x.iter().zip(&p.v) {
        let r = lift(x);
        let u = lift(v);
        l[0] += m * (r[1] * u[2] - r[2] * u[1]);
        l[1] += m * (r[2] * u[0] - r[0] * u[2]);
        l[2] += m * (r[0] * u[1] - r[1] * u[0]);
    }
    l
}

/// Total kinetic energy `sum m v^2 / 2`.
pub fn kinetic_energy<const D: usize>(p: &Particles<D>) -> f64 {
    p.v.iter().map(|v| 0.5 * p.mass * v.norm_squared()).sum()
}

/// Gravitational potential energy `-sum m g . x` [J], zero at the origin, for the uniform
/// body force per unit mass `gravity`.
pub fn potential_energy<const D: usize>(p: &Particles<D>, gravity: &[f64; D]) -> f64 {
    let g = Vector::<D>::from(*gravity);
    -p.x.iter().map(|x| p.mass * g.dot(x)).sum::<f64>()
}

/// Elastic (internal) energy of the Tait EOS, `sum m u(rho)` [J], with `u` the energy per
/// unit mass of [`tait_elastic_energy`]: the thermal-energy term of Monaghan's (2002) Lagrangian,
/// eq (11), for the pressure of eq (35); zero when every density is `rho0`.
pub fn elastic_energy<const D: usize>(p: &Particles<D>, params: &FluidParams<D>) -> f64 {
    p.rho
        .iter()
        .map(|rho| p.mass * tait_elastic_energy(*rho, params.rho0, params.c0, params.gamma))
        .sum()
}

/// A vector of `D <= 3` components padded to 3D with zeros.
pub fn lift<const D: usize>(x: &Vector<D>) -> [f64; 3] {
    let mut r = [0.0; 3];
    for d in 0..D.min(3) {
        r[d] = x[d];
    }
    r
}

/// Mean number of neighbours within `support` of each of the points `x` (itself excluded),
/// stored in the order of `grid`, whose cells are at least `support` wide: the run's own
/// grid ([`crate::Simulation::mean_neighbours`]), so that counting them (`seawall bench`, at
/// its last step) holds no sort of its own.
pub fn mean_neighbours<const D: usize>(x: &[Vector<D>], grid: &CellGrid<D>, support: f64) -> f64 {
    let s2 = support * support;
    let mut pairs = 0usize;
    for p in x {
        grid.for_each_range(p, |range| {
            pairs += x[range]
                .iter()
                .filter(|q| (*q - p).norm_squared() < s2)
                .count();
        });
    }
    (pairs - x.len()) as f64 / x.len().max(1) as f64
}

/// Why a run stopped.
#[derive(Clone, Debug, PartialEq)]
pub enum Criterion {
    /// A position, velocity or density is NaN or infinite.
    NonFinite,
    /// The density left `[rho0 / band, rho0 * band]`.
    DensityBand {
        /// The offending density.
        rho: f64,
        /// The band factor.
        band: f64,
    },
    /// A particle left the domain box.
    OutsideDomain {
        /// Lower corner of the domain (padded to 3D).
        lo: [f64; 3],
        /// Upper corner.
        hi: [f64; 3],
    },
    /// A particle crossed a wall or entered a body.
    Penetration {
        /// What it crossed.
        boundary: String,
    },
    /// The time step fell below the floor.
    TimeStepFloor {
        /// The step size that was computed.
        dt: f64,
        /// The floor.
        floor: f64,
    },
}

impl std::fmt::Display for Criterion {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Criterion::NonFinite => write!(f, "non-finite position, velocity or density"),
            Criterion::DensityBand { rho, band } => {
                write!(
                    f,
                    "density {rho:.6e} kg/m^3 outside the band rho0/{band}..rho0*{band}"
                )
            }
            Criterion::OutsideDomain { lo, hi } => write!(
                f,
                "outside the domain ({:.4}, {:.4}, {:.4})..({:.4}, {:.4}, {:.4})",
                lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]
            ),
            Criterion::Penetration { boundary } => write!(f, "crossed {boundary}"),
            Criterion::TimeStepFloor { dt, floor } => {
                write!(f, "time step {dt:.3e} s below the floor {floor:.3e} s")
            }
        }
    }
}

/// What a particle must satisfy after each step: finite values, a density within
/// `rho0 / band .. rho0 * band`, and a position inside `domain` (if given).
#[derive(Clone, Copy, Debug)]
pub struct Validity<'a, const D: usize> {
    /// The reference density [kg/m^3].
    pub rho0: f64,
    /// The density band's factor.
    pub band: f64,
    /// The domain's lower and upper corner, if the run has one.
    pub domain: Option<&'a ([f64; D], [f64; D])>,
}

impl<'a, const D: usize> Validity<'a, D> {
    /// The checks of a run with `params` in `domain`.
    pub fn of(params: &FluidParams<D>, domain: Option<&'a ([f64; D], [f64; D])>) -> Self {
        Self {
            rho0: params.rho0,
            band: params.density_band,
            domain,
        }
    }

    /// The first check a particle at `x` with velocity `v` and density `rho` fails, in the
    /// order: non-finite values, density band, domain.
    #[inline]
    pub fn failure(&self, x: &Vector<D>, v: &Vector<D>, rho: f64) -> Option<Criterion> {
        let finite =
            x.iter().all(|c| c.is_finite()) && v.iter().all(|c| c.is_finite()) && rho.is_finite();
        if !finite {
            return Some(Criterion::NonFinite);
        }
        if rho < self.rho0 / self.band || rho > self.rho0 * self.band {
            return Some(Criterion::DensityBand {
                rho,
                band: self.band,
            });
        }
        if let Some((a, b)) = self.domain
            && (0..D).any(|d| x[d] < a[d] || x[d] > b[d])
        {
            let pad = |c: &[f64; D]| lift(&Vector::<D>::from(*c));
            return Some(Criterion::OutsideDomain {
                lo: pad(a),
                hi: pad(b),
            });
        }
        None
    }

    /// The criterion particle `i` of `p` fails, if any.
    pub fn failure_of(&self, p: &Particles<D>, i: usize) -> Option<Criterion> {
        self.failure(&p.x[i], &p.v[i], p.rho[i])
    }
}

/// The first particle (in storage order) that fails a check of `validity`, with the
/// criterion.
pub fn first_invalid<const D: usize>(
    p: &Particles<D>,
    validity: &Validity<'_, D>,
) -> Option<(usize, Criterion)> {
    first_failing(p.len(), |i| validity.failure_of(p, i).is_some())
        .and_then(|i| validity.failure_of(p, i).map(|c| (i, c)))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Three particles of 2 kg at (1, 0), (0, 2) and (-1, -1) m with
    /// velocities (0, 1), (1, 0) and (2, -1) m/s and densities rho0, 1.01 rho0 and
    /// 0.99 rho0.
    fn three() -> Particles<2> {
        let x = vec![
            Vector::<2>::new(1.0, 0.0),
            Vector::<2>::new(0.0, 2.0),
            Vector::<2>::new(-1.0, -1.0),
        ];
        let v = vec![
            Vector::<2>::new(0.0, 1.0),
            Vector::<2>::new(1.0, 0.0),
            Vector::<2>::new(2.0, -1.0),
        ];
        let mut p = Particles::new(x, v, 1000.0, 2.0);
        p.rho = vec![1000.0, 1010.0, 990.0];
        p
    }

    #[test]
    fn mass_momentum_and_kinetic_energy_of_a_hand_made_set() {
        let p = three();
        assert_eq!(total_mass(&p), 6.0);
        // 2 (0 + 1 + 2, 1 + 0 - 1).
        assert_eq!(linear_momentum(&p), Vector::<2>::new(6.0, 0.0));
        // m (x v_y - y v_x): 2 ((1*1 - 0) + (0 - 2*1) + ((-1)(-1) - (-1)(2))) = 2 (1 - 2 + 3).
        assert_eq!(angular_momentum(&p), [0.0, 0.0, 4.0]);
        // 2 (1 + 1 + 5) / 2.
        assert_eq!(kinetic_energy(&p), 7.0);
    }

    #[test]
    fn the_potential_energy_is_minus_m_g_dot_x() {
        let p = three();
        // Gravity along -y: m g y summed, 2 * 9.81 (0 + 2 - 1).
        let e = potential_energy(&p, &[0.0, -9.81]);
        assert!((e - 19.62).abs() < 1e-12, "{e}");
        // Along +x: -m g (1 + 0 - 1) = 0; along +y: -2 * 2 (0 + 2 - 1).
        assert_eq!(potential_energy(&p, &[2.0, 0.0]), 0.0);
        let e = potential_energy(&p, &[0.0, 2.0]);
        assert!((e + 4.0).abs() < 1e-12, "{e}");
        assert_eq!(potential_energy(&p, &[0.0, 0.0]), 0.0);
    }

    #[test]
    fn the_elastic_energy_sums_mass_times_the_tait_energy() {
        let p = three();
        let params = FluidParams::<2>::test_water();
        let (rho0, c0, gamma) = (params.rho0, params.c0, params.gamma);
        let want = 2.0 * tait_elastic_energy(1010.0, rho0, c0, gamma)
            + 2.0 * tait_elastic_energy(990.0, rho0, c0, gamma);
        assert!((elastic_energy(&p, &params) - want).abs() <= 1e-15 * want);
        // About c0^2 / 2 (2 * 0.01^2 + 2 * 0.01^2) = 0.02 J at c0 = 10 m/s, to order 1 %.
        assert!((want - 0.02).abs() < 0.01 * 0.02, "{want}");
        // At rho0 everywhere: none.
        let mut rest = p.clone();
        rest.rho = vec![rho0; 3];
        assert_eq!(elastic_energy(&rest, &params), 0.0);
    }

    #[test]
    fn the_first_failing_index_is_found_across_chunks() {
        let n = 3 * 4096 + 17;
        let chunk = chunk_len(n, MIN_SCAN_CHUNK);
        for first in [0, 5, chunk - 1, chunk, 2 * chunk + 3, n - 1] {
            // Every index from `first` on fails, and one more in the last chunk.
            let fails = |i: usize| i >= first || i == n - 2;
            assert_eq!(first_failing(n, fails), Some(first.min(n - 2)));
        }
        assert_eq!(first_failing(n, |_| false), None);
        assert_eq!(first_failing(0, |_| true), None);
    }

    #[test]
    fn first_invalid_names_each_criterion_and_the_first_offender() {
        let p = three();
        let check = |band, domain| Validity {
            rho0: 1000.0,
            band,
            domain,
        };
        let domain = ([-2.0, -2.0], [2.0, 3.0]);
        assert_eq!(first_invalid(&p, &check(2.0, Some(&domain))), None);
        let mut nan = p.clone();
        nan.v[2][0] = f64::NAN;
        nan.rho[1] = f64::INFINITY;
        assert_eq!(
            first_invalid(&nan, &check(2.0, None)),
            Some((1, Criterion::NonFinite))
        );
        // A band of 1.005 holds rho0 but not 1.01 rho0.
        assert!(matches!(
            first_invalid(&p, &check(1.005, None)),
            Some((1, Criterion::DensityBand { .. }))
        ));
        let narrow = ([-2.0, -2.0], [2.0, 1.0]);
        assert!(matches!(
            first_invalid(&p, &check(2.0, Some(&narrow))),
            Some((1, Criterion::OutsideDomain { .. }))
        ));
    }

    #[test]
    fn neighbours_are_counted_within_the_support_without_self() {
        let x: Vec<Vector<2>> = [2.0, 0.0, 1.0].map(|a| Vector::<2>::new(a, 0.0)).to_vec();
        let count = |support: f64| {
            let (grid, order) = CellGrid::build(&x, support);
            let sorted: Vec<_> = order.iter().map(|&o| x[o as usize]).collect();
            mean_neighbours(&sorted, &grid, support)
        };
        assert!((count(1.5) - 4.0 / 3.0).abs() < 1e-12);
        assert_eq!(count(0.5), 0.0);
    }
}
