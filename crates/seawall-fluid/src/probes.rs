//! Gauges' interpolation: pressure at a point and over a wall panel, and the free-surface
//! elevation on a vertical line, as kernel-weighted estimates over the fluid particles (not
//! a single particle).
//!
//! The functions are pure: they read particle arrays and a [`CellGrid`] built over the
//! positions `x` **in the grid's order** with a cell size of at least the kernel support
//! (as `CellGrid::build(&x, support)` followed by permuting every array with the order it
//! returns; a [`Simulation`]'s particles are so sorted after every step, and [`Snapshot`]
//! reads them in place). Query points may lie anywhere, also outside
//! the particles' bounding box: the grid clamps such a point to its border cell, and since
//! the grid keeps one empty cell of padding on each side, a clamped point is more than one
//! cell size from every particle along the clamped axis, so it correctly finds no neighbour
//! (tested in `grid.rs`).
//!
//! Both estimates rest on the kernel-weighted fluid fraction ("Shepard sum")
//! `S(r) = sum_b (m_b / rho_b) W(r - x_b)`, the SPH interpolant of the constant 1 ([Monaghan 2002,
//! eq. 5] with `A = 1`): about 1 inside the fluid, about 1/2 on a flat free surface or a flat
//! wall, 0 where no particle is within the support.

use crate::Vector;
use crate::eos::tait_pressure;
use crate::grid::CellGrid;
use crate::integrate::Simulation;
use crate::kernel::Kernel;
use crate::params::FluidParams;

/// The fluid fraction at which [`surface_elevation`] puts the free surface: half of the
/// full-support value 1, which is where the Shepard sum of a fluid with a flat surface
/// crosses (the kernel is symmetric).
pub const SURFACE_FRACTION: f64 = 0.5;

/// Sums `(m_b / rho_b) W(point - x_b)` and `(m_b / rho_b) W(point - x_b) f(b)` over the
/// particles within the support of `point`.
#[inline]
fn shepard_sums<K: Kernel, const D: usize>(
    kernel: K,
    grid: &CellGrid<D>,
    x: &[Vector<D>],
    mass: f64,
    rho: &[f64],
    point: &Vector<D>,
    f: impl Fn(usize) -> f64,
) -> (f64, f64) {
    let (mut s, mut sf) = (0.0, 0.0);
    grid.for_each_range(point, |range| {
        for b in range {
            // W is zero beyond the support, so no distance test is needed.
            let w = kernel.w((point - x[b]).norm());
            if w > 0.0 {
                let vw = mass / rho[b] * w;
                s += vw;
                sf += vw * f(b);
            }
        }
    });
    (s, sf)
}

/// The kernel-weighted fluid fraction `S = sum_b (m_b / rho_b) W(point - x_b)` ([Monaghan 2002,
/// eq. 5] applied to the constant 1): about 1 inside the fluid, 1/2 on a flat free surface
/// or next to a flat wall, 0 where no particle is within the support.
pub fn fluid_fraction<K: Kernel, const D: usize>(
    kernel: K,
    grid: &CellGrid<D>,
    x: &[Vector<D>],
    mass: f64,
    rho: &[f64],
    point: &Vector<D>,
) -> f64 {
    shepard_sums(kernel, grid, x, mass, rho, point, |_| 0.0).0
}

/// Pressure [Pa] at `point`, the Shepard-normalised kernel interpolation ([Monaghan 2002, eq. 5]
/// divided by the interpolant of 1):
///
/// `p(r) = sum_b (m_b / rho_b) p_b W(r - x_b) / sum_b (m_b / rho_b) W(r - x_b)`.
///
/// `None` where the denominator, the fluid fraction `S` (see [`fluid_fraction`]), is below
/// `min_fraction` (a dry or near-dry point), and always where no fluid particle is within
/// the support.
///
/// Walls: they hold no fluid particles, so near a wall (or in a corner) the sums are
/// truncated to the fluid side; the normalisation by `S` corrects for the missing volume,
/// which is how walls are handled here. The result is then the kernel-weighted average of
/// the fluid pressure on the fluid side: exact for a pressure that varies only along the
/// wall (hydrostatic pressure on a vertical wall), but for a point on the floor it is the
/// pressure at the weighted centroid of the half-support above it, too low by `rho g` times
/// about `h/2` (0.46 h to 0.60 h for the three kernels at `h = 1.3 dp`, tested). `S` is just
/// under 1/2 on a flat wall (the fluid starts `dp/2` off it) and about 1/4 where two walls
/// meet, so a sensor on a wall needs `min_fraction` below those (0.2, or 0.1 in a corner);
/// 0.5 suits a point in open fluid.
#[allow(clippy::too_many_arguments)]
pub fn pressure_at<K: Kernel, const D: usize>(
    kernel: K,
    grid: &CellGrid<D>,
    x: &[Vector<D>],
    mass: f64,
    rho: &[f64],
    p: impl Fn(usize) -> f64,
    point: &Vector<D>,
    min_fraction: f64,
) -> Option<f64> {
    let (s, sp) = shepard_sums(kernel, grid, x, mass, rho, point, p);
    (s > 0.0 && s >= min_fraction).then(|| sp / s)
}

/// The points where a wall panel's pressure is read: the panel is the segment (2D) or the
/// disc (3D) of diameter `width` centred at `centre` (on the wall) across the unit inward
/// normal `normal`, and the points, moved `offset` along `normal` into the fluid, are the
/// centres of `n` equal cells along the segment, or of the `n x n` square cells of its
/// bounding square that lie in the disc, with `n = ceil(width / spacing)` (at least 1).
pub fn panel_points<const D: usize>(
    centre: &Vector<D>,
    normal: &Vector<D>,
    width: f64,
    offset: f64,
    spacing: f64,
) -> Vec<Vector<D>> {
    let n = ((width / spacing).ceil() as usize).max(1);
    let base = centre + offset * normal;
    // Cell centres across the panel, in units of the width: -1/2 + (k + 1/2) / n.
    let u = |k: usize| width * (-0.5 + (k as f64 + 0.5) / n as f64);
    let mut t1 = Vector::<D>::zeros();
    if D == 2 {
        t1[0] = -normal[1];
        t1[1] = normal[0];
        return (0..n).map(|k| base + u(k) * t1).collect();
    }
    // 3D: t1 across the normal and the axis least aligned with it, t2 = normal x t1.
    let axis = (0..3)
        .min_by(|&a, &b| normal[a].abs().total_cmp(&normal[b].abs()))
        .unwrap_or(0);
    let (a, b) = ((axis + 1) % 3, (axis + 2) % 3);
    // t1 = normal x e_axis, normalised.
    t1[a] = normal[b];
    t1[b] = -normal[a];
    t1 /= t1.norm();
    let mut t2 = Vector::<D>::zeros();
    for i in 0..3 {
        let (j, k) = ((i + 1) % 3, (i + 2) % 3);
        t2[i] = normal[j] * t1[k] - normal[k] * t1[j];
    }
    let r2 = 0.25 * width * width;
    let mut points = Vec::new();
    for i in 0..n {
        for j in 0..n {
            let (s, t) = (u(i), u(j));
            if s * s + t * t <= r2 {
                points.push(base + s * t1 + t * t2);
            }
        }
    }
    points
}

/// The free-surface elevation [m] on the vertical line through `column` (its last
/// coordinate, the vertical one, is ignored: `column` is `(x, _)` in 2D, `(x, y, _)` in 3D).
///
/// The fluid fraction `S` (see [`fluid_fraction`]) is sampled at `z = z_lo + k dz` for
/// `k = 0, 1, ...` up to `z_hi`, from the bottom up; the result is the top of the lowest wet
/// stretch: the first `z` where `S` falls below [`SURFACE_FRACTION`] (1/2) after a sample
/// where it was at least 1/2, with linear interpolation between the two samples that
/// bracket 1/2: a kernel-weighted estimate of the surface, not the position of one particle.
/// Fluid above an air gap (spray, a jet or a sheet thrown off a wall or a body) is not the
/// surface of the water under it; this is the rule of DualSPHysics's water-level gauge
/// (`JGaugeSwl`: the first change from fluid to empty going up from its lowest point). If
/// the samples are wet up to `z_hi`, the surface is at or above `z_hi`, and `z_hi`'s sample
/// is returned; `None` if no sample is wet. On a flat surface the error of the
/// interpolation is below 0.05 dp for `dz <= dp` and up to about dp/4 for `dz = 2 dp`
/// (tested), so `dz` of dp/2 or so is a good choice.
///
/// `S` is truncated near walls like the pressure sums (see [`pressure_at`]): within a
/// support of a vertical wall it is below 1/2 even under water, so a column needs to be a
/// support away from walls; and water shallower than about a support (a thin run-up tongue)
/// never reaches `S = 1/2`, so reads as dry.
///
/// # Panics
/// If `dz` is not positive or `z_range` is not increasing.
#[allow(clippy::too_many_arguments)]
pub fn surface_elevation<K: Kernel, const D: usize>(
    kernel: K,
    grid: &CellGrid<D>,
    x: &[Vector<D>],
    mass: f64,
    rho: &[f64],
    column: &Vector<D>,
    z_range: (f64, f64),
    dz: f64,
) -> Option<f64> {
    let (z_lo, z_hi) = z_range;
    assert!(dz > 0.0, "surface_elevation: dz must be positive, got {dz}");
    assert!(
        z_hi >= z_lo,
        "surface_elevation: z_range must be increasing, got {z_range:?}"
    );
    let n = ((z_hi - z_lo) / dz).floor() as usize;
    let at = |k: usize| {
        let mut r = *column;
        r[D - 1] = z_lo + k as f64 * dz;
        fluid_fraction(kernel, grid, x, mass, rho, &r)
    };
    // `S` at the last wet sample below, once one has been met.
    let mut wet_below = None;
    for k in 0..=n {
        let s = at(k);
        if s >= SURFACE_FRACTION {
            wet_below = Some(s);
        } else if let Some(s_wet) = wet_below {
            let z = z_lo + (k - 1) as f64 * dz;
            return Some(z + dz * (s_wet - SURFACE_FRACTION) / (s_wet - s));
        }
    }
    wet_below.map(|_| z_lo + n as f64 * dz)
}

/// The fluid at one instant, as gauges read it: the positions, masses and densities of a
/// [`Simulation`]'s particles in the [`CellGrid`] of its last sort (cell size the kernel
/// support), borrowed, not copied; pressures from the densities by the Tait equation ([Monaghan 2002,
/// eq. 35]). The methods call [`fluid_fraction`], [`pressure_at`] and
/// [`surface_elevation`] with the case's kernel.
#[derive(Clone, Copy, Debug)]
pub struct Snapshot<'a, const D: usize> {
    grid: &'a CellGrid<D>,
    x: &'a [Vector<D>],
    mass: f64,
    rho: &'a [f64],
    params: &'a FluidParams<D>,
}

impl<'a, const D: usize> Snapshot<'a, D> {
    /// The fluid of `sim` as its last step (or its initialisation) left it.
    pub fn of(sim: &'a Simulation<D>) -> Self {
        let p = &sim.particles;
        debug_assert_eq!(
            sim.grid().len(),
            p.len(),
            "particles sorted since the last change"
        );
        Self {
            grid: sim.grid(),
            x: &p.x,
            mass: p.mass,
            rho: &p.rho,
            params: &sim.params,
        }
    }

    /// Particle `b`'s pressure, [Monaghan 2002, eq. 35].
    fn pressure(&self, b: usize) -> f64 {
        let p = self.params;
        tait_pressure(self.rho[b], p.rho0, p.c0, p.gamma)
    }

    /// [`fluid_fraction`] with this snapshot's kernel.
    pub fn fluid_fraction(&self, point: &Vector<D>) -> f64 {
        let s = self;
        crate::with_kernel!(s.params.kernel, K => {
            fluid_fraction(K::new(D, s.params.h), s.grid, s.x, s.mass, s.rho, point)
        })
    }

    /// [`pressure_at`] with this snapshot's kernel.
    pub fn pressure_at(&self, point: &Vector<D>, min_fraction: f64) -> Option<f64> {
        let s = self;
        let p = |b| s.pressure(b);
        crate::with_kernel!(s.params.kernel, K => {
            let k = K::new(D, s.params.h);
            pressure_at(k, s.grid, s.x, s.mass, s.rho, p, point, min_fraction)
        })
    }

    /// Whether a fluid particle lies within `radius` of `point` (`radius` at most the
    /// kernel support, the grid's cell size).
    pub fn any_within(&self, point: &Vector<D>, radius: f64) -> bool {
        let mut found = false;
        self.grid.for_each_range(point, |range| {
            found = found || self.x[range].iter().any(|x| (x - point).norm() <= radius);
        });
        found
    }

    /// The mean pressure [Pa] over a wall panel's `points` (see [`panel_points`]): the
    /// mean of [`pressure_at`] over the points, with a dry point (fluid fraction below
    /// `min_fraction`) counted as zero (atmospheric) pressure, as a sensor's face reads
    /// the force on its wetted part over its whole area; `None` if every point is dry.
    pub fn panel_pressure(&self, points: &[Vector<D>], min_fraction: f64) -> Option<f64> {
        let mut wet = false;
        let sum: f64 = points
            .iter()
            .filter_map(|r| self.pressure_at(r, min_fraction))
            .inspect(|_| wet = true)
            .sum();
        wet.then(|| sum / points.len() as f64)
    }

    /// [`surface_elevation`] with this snapshot's kernel.
    pub fn surface_elevation(
        &self,
        column: &Vector<D>,
        z_range: (f64, f64),
        dz: f64,
    ) -> Option<f64> {
        let s = self;
        crate::with_kernel!(s.params.kernel, K => {
            let k = K::new(D, s.params.h);
            surface_elevation(k, s.grid, s.x, s.mass, s.rho, column, z_range, dz)
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::KernelKind;
    use crate::eos::tait_density;
    use crate::particles::Particles;

    const G: f64 = 9.81;
    const RHO0: f64 = 1000.0;

    /// The points of the lattice of spacing `dp` filling `[0, width]^(D-1) x [z0, z1]`, the
    /// first `dp/2` in from each face (as the case fill does).
    fn lattice<const D: usize>(width: f64, (z0, z1): (f64, f64), dp: f64) -> Vec<Vector<D>> {
        let nw = (width / dp).round() as usize;
        let nd = ((z1 - z0) / dp).round() as usize;
        (0..nw.pow(D as u32 - 1) * nd)
            .map(|i| {
                let mut r = Vector::<D>::zeros();
                let mut rem = i;
                for d in 0..D - 1 {
                    r[d] = ((rem % nw) as f64 + 0.5) * dp;
                    rem /= nw;
                }
                r[D - 1] = z0 + (rem as f64 + 0.5) * dp;
                r
            })
            .collect()
    }

    /// A tank at rest: a block `[0, width]^(D-1) x [0, depth]` filled on the [`lattice`],
    /// mass `rho0 dp^D`, hydrostatic pressure `rho0 g (depth - z)` and the Tait density of
    /// that pressure (c0 = 10 sqrt(g depth), the default), so `p` is what the EOS gives back;
    /// and, if `slab` is given, a slab of still water (density `rho0`) filling
    /// `[0, width]^(D-1) x slab` on the lattice as well.
    fn tank<const D: usize>(
        width: f64,
        depth: f64,
        dp: f64,
        kernel: KernelKind,
        slab: Option<(f64, f64)>,
    ) -> Tank<D> {
        let c0 = 10.0 * (G * depth).sqrt();
        let mut x = lattice::<D>(width, (0.0, depth), dp);
        let rho: Vec<f64> = x
            .iter()
            .map(|x| tait_density(RHO0 * G * (depth - x[D - 1]), RHO0, c0, 7.0))
            .collect();
        if let Some(z) = slab {
            x.extend(lattice::<D>(width, z, dp));
        }
        let v = vec![Vector::<D>::zeros(); x.len()];
        let mut particles = Particles::new(x, v, RHO0, RHO0 * dp.powi(D as i32));
        particles.rho[..rho.len()].copy_from_slice(&rho);
        let mut gravity = [0.0; D];
        gravity[D - 1] = -G;
        let params = FluidParams {
            kernel,
            gravity,
            ..FluidParams::new(dp, 1.3 * dp, RHO0, c0)
        };
        let support = params.kernel.support_factor() * params.h;
        let (grid, order) = CellGrid::build(&particles.x, support);
        particles.permute(&order);
        Tank {
            grid,
            particles,
            params,
        }
    }

    /// The particles of [`tank`] sorted into their grid, as a run leaves them.
    struct Tank<const D: usize> {
        grid: CellGrid<D>,
        particles: Particles<D>,
        params: FluidParams<D>,
    }

    impl<const D: usize> Tank<D> {
        fn snapshot(&self) -> Snapshot<'_, D> {
            let p = &self.particles;
            Snapshot {
                grid: &self.grid,
                x: &p.x,
                mass: p.mass,
                rho: &p.rho,
                params: &self.params,
            }
        }
    }

    /// A point at horizontal position `a` in every horizontal axis, height `z`.
    fn at<const D: usize>(a: f64, z: f64) -> Vector<D> {
        let mut r = Vector::<D>::repeat(a);
        r[D - 1] = z;
        r
    }

    const KERNELS: [KernelKind; 3] = [
        KernelKind::CubicSpline,
        KernelKind::WendlandC2,
        KernelKind::Gaussian,
    ];

    /// The tank at rest, in `D` dimensions, for every kernel.
    ///
    /// Tolerances, and why:
    /// - Surface: 0.5 dp (the resolution of a particle method). The lattice filled to
    ///   `depth` is symmetric about `z = depth` (particles at `depth - dp/2`, `depth - 3dp/2`,
    ///   ...), so `S` crosses 1/2 there up to the lattice-sum error of the kernel
    ///   normalisation and the ~1 % Tait compression at the bottom, which are far smaller
    ///   (measured: at most 0.006 dp); the test also asserts 0.05 dp, to notice a regression.
    /// - Pressure: 1 % of `rho0 g depth`. A Shepard average of a linear field is exact at
    ///   points where the lattice is symmetric; elsewhere it is off by the lattice-sum
    ///   error, and the ~1 % spread of `m/rho` with depth shifts the weights; both are far
    ///   below 1 % (measured: at most 0.03 %); the test also asserts 0.1 %.
    fn tank_at_rest<const D: usize>(width: f64, depth: f64, dp: f64) {
        for kernel in KERNELS {
            let t = tank::<D>(width, depth, dp, kernel, None);
            let s = t.snapshot();
            let h = 1.3 * dp;
            let support = kernel.support_factor() * h;
            let mid = 0.5 * width;
            // Columns at the centre and off the lattice's symmetry lines, a support from
            // the sides.
            for a in [mid, mid + 0.37 * dp, support + 0.1 * dp] {
                let eta = s
                    .surface_elevation(&at::<D>(a, 0.0), (0.0, 2.0 * depth), 0.25 * dp)
                    .expect("wet column");
                let err = (eta - depth).abs();
                assert!(err < 0.5 * dp, "{kernel:?} D={D} a={a}: eta {eta}");
                assert!(err < 0.05 * dp, "{kernel:?} D={D} a={a}: eta {eta}");
            }
            let scale = RHO0 * G * depth;
            for z in [0.5 * depth, 0.2 * depth, 0.2 * depth + 0.29 * dp] {
                for a in [mid, mid + 0.37 * dp] {
                    let p = s.pressure_at(&at::<D>(a, z), 0.5).expect("wet point");
                    let exact = RHO0 * G * (depth - z);
                    let err = (p - exact).abs() / scale;
                    assert!(err < 0.01, "{kernel:?} D={D} z={z}: {p} vs {exact}");
                    assert!(err < 0.001, "{kernel:?} D={D} z={z}: {p} vs {exact}");
                }
            }
            // The side of the block stands for a wall (in 3D the point is on the vertical
            // edge where two sides meet): S is about 1/2 (1/4) there, and the Shepard
            // normalisation gives the hydrostatic pressure along it (measured: within
            // 0.004 % of rho0 g depth).
            let wall = at::<D>(0.0, 0.5 * depth);
            let f = s.fluid_fraction(&wall);
            let expected = 0.5f64.powi(D as i32 - 1);
            assert!((f - expected).abs() < 0.1, "{kernel:?} D={D}: wall S {f}");
            let p = s.pressure_at(&wall, 0.2).expect("wall point");
            assert!(
                (p - 0.5 * scale).abs() < 0.01 * scale,
                "{kernel:?} D={D} wall: {p}"
            );
            // On the floor S is just under 1/2 (0.49-0.50: the first row is dp/2 up), and
            // the estimate is the pressure at the weighted centroid of the fluid above it:
            // low by rho0 g times 0.46 h to 0.60 h (measured, for the three kernels).
            let floor = at::<D>(mid, 0.0);
            let f = s.fluid_fraction(&floor);
            assert!(f > 0.48 && f < 0.5, "{kernel:?} D={D}: floor S {f}");
            assert_eq!(s.pressure_at(&floor, 0.5), None);
            let p = s.pressure_at(&floor, 0.2).expect("floor point");
            let deficit = (scale - p) / (RHO0 * G * h);
            assert!(
                deficit > 0.4 && deficit < 0.7,
                "{kernel:?} D={D}: {deficit}"
            );
            // Above the water: near-dry within the support, and no fluid at all beyond.
            let above = depth + 0.6 * h;
            assert_eq!(s.pressure_at(&at::<D>(mid, above), 0.5), None);
            let dry = depth + support + dp;
            assert_eq!(s.pressure_at(&at::<D>(mid, dry), 0.0), None);
            // Far outside the fluid's box, in every direction.
            assert_eq!(s.pressure_at(&at::<D>(-10.0, 0.5 * depth), 0.0), None);
            assert_eq!(s.pressure_at(&at::<D>(width + 3.0 * dp, -1.0), 0.0), None);
            // A column outside the block, and a range that starts above the water.
            let outside = at::<D>(width + support + dp, 0.0);
            assert_eq!(s.surface_elevation(&outside, (0.0, 2.0 * depth), dp), None);
            let high = (depth + support, 2.0 * depth);
            assert_eq!(s.surface_elevation(&at::<D>(mid, 0.0), high, dp), None);
            // A range whose top is under water returns its top.
            let low = (0.0, 0.5 * depth);
            let top = s.surface_elevation(&at::<D>(mid, 0.0), low, dp).unwrap();
            assert!((top - 0.5 * depth).abs() <= dp, "{top}");
        }
    }

    #[test]
    fn tank_at_rest_2d() {
        tank_at_rest::<2>(1.0, 0.5, 0.02);
    }

    #[test]
    fn tank_at_rest_3d() {
        tank_at_rest::<3>(0.4, 0.3, 0.02);
    }

    /// A panel's points: `n = ceil(width / spacing)` cell centres on the segment (2D), the
    /// cell centres in the disc (3D), all `offset` into the fluid along the normal.
    #[test]
    fn panel_points_cover_the_segment_and_the_disc() {
        let c = Vector::<2>::new(1.0, 0.1);
        let n = Vector::<2>::new(-1.0, 0.0);
        let pts = panel_points(&c, &n, 0.01, 0.002, 0.0025);
        let z: Vec<f64> = pts.iter().map(|p| p[1]).collect();
        assert_eq!(pts.len(), 4);
        assert!(pts.iter().all(|p| (p[0] - 0.998).abs() < 1e-15), "{pts:?}");
        for (z, want) in z.iter().zip([0.10375, 0.10125, 0.09875, 0.09625]) {
            assert!((z - want).abs() < 1e-12, "{z} {want}");
        }
        // (The tangent is the normal turned a quarter counter-clockwise: here -z.)
        // Narrower than the spacing: the centre only.
        assert_eq!(panel_points(&c, &n, 0.001, 0.0, 0.0025), vec![c]);
        // 3D, a tilted normal: every point in the disc's plane, within its radius; the
        // points are symmetric about the centre.
        let c = Vector::<3>::new(0.5, 0.2, 0.1);
        let n = Vector::<3>::new(0.0, 0.6, -0.8);
        let (w, off) = (0.04, 0.001);
        let pts = panel_points(&c, &n, w, off, 0.005);
        assert_eq!(pts.len(), 52, "8 x 8 cells, 52 centres inside the disc");
        let base = c + off * n;
        let mut mean = Vector::<3>::zeros();
        for p in &pts {
            let r = p - base;
            assert!(r.dot(&n).abs() < 1e-15, "{r:?}");
            assert!(r.norm() <= 0.5 * w, "{r:?}");
            mean += r / pts.len() as f64;
        }
        assert!(mean.norm() < 1e-15, "{mean:?}");
    }

    /// A panel on the side of the tank at rest reads the hydrostatic pressure at its
    /// centre (linear along the wall, so the mean over the points is the centre's value),
    /// within 1 % of `rho0 g depth` as the point gauge on the wall (measured: within
    /// 0.0013 %; the test also asserts 0.1 %); a panel reaching above the water counts its
    /// dry points as zero, and one wholly above reads `None`.
    #[test]
    fn a_wall_panel_reads_the_hydrostatic_pressure_at_its_centre() {
        let (depth, dp) = (0.5, 0.02);
        let scale = RHO0 * G * depth;
        for kernel in KERNELS {
            let t = tank::<2>(1.0, depth, dp, kernel, None);
            let s = t.snapshot();
            let n = Vector::<2>::new(1.0, 0.0);
            for (z, w) in [(0.5 * depth, 2.0 * dp), (0.3 * depth, 5.3 * dp)] {
                let pts = panel_points(&at::<2>(0.0, z), &n, w, 0.5 * dp, 0.25 * dp);
                let p = s.panel_pressure(&pts, 0.2).expect("wet panel");
                let exact = RHO0 * G * (depth - z);
                let err = (p - exact).abs() / scale;
                assert!(err < 0.01, "{kernel:?} z={z}: {p} vs {exact}");
                assert!(err < 0.001, "{kernel:?} z={z}: {p} vs {exact}");
            }
            // Straddling the surface: below the mean of its wet points.
            let pts = panel_points(&at::<2>(0.0, depth), &n, 8.0 * dp, 0.5 * dp, 0.25 * dp);
            let p = s.panel_pressure(&pts, 0.5).expect("partly wet");
            let wet: Vec<f64> = pts.iter().filter_map(|r| s.pressure_at(r, 0.5)).collect();
            assert!(!wet.is_empty() && wet.len() < pts.len(), "{}", wet.len());
            let wet_mean = wet.iter().sum::<f64>() / wet.len() as f64;
            assert!(p > 0.0 && p < wet_mean, "{p} {wet_mean}");
            // Wholly above the water, and no points at all.
            let high = at::<2>(0.0, depth + 3.0 * dp);
            let pts = panel_points(&high, &n, 2.0 * dp, 0.5 * dp, 0.25 * dp);
            assert_eq!(s.panel_pressure(&pts, 0.2), None);
            assert_eq!(s.panel_pressure(&[], 0.2), None);
        }
    }

    /// The surface between samples comes from linear interpolation of `S`: with
    /// `dz <= dp` it is within 0.05 dp of the exact level (measured: at most 0.045 dp), with
    /// `dz = 2 dp` (close to the support) within 0.3 dp (measured: 0.24 dp), wherever the
    /// samples start.
    #[test]
    fn the_surface_is_interpolated_between_samples() {
        let (depth, dp) = (0.5, 0.02);
        for kernel in KERNELS {
            let t = tank::<2>(1.0, depth, dp, kernel, None);
            let s = t.snapshot();
            for (f, tol) in [(0.25, 0.05), (0.5, 0.05), (1.0, 0.05), (2.0, 0.3)] {
                for z0 in [0.0, 0.011, 0.029, 0.0437] {
                    let eta = s
                        .surface_elevation(&at::<2>(0.5, 0.0), (z0, 1.0), f * dp)
                        .unwrap();
                    let err = (eta - depth).abs() / dp;
                    assert!(err < tol, "{kernel:?} dz={f}dp z0={z0}: {err} dp");
                }
            }
        }
    }

    /// Fluid above an air gap is not the surface. Over the tank at rest, a slab of still
    /// water `6 dp` thick (thicker than every kernel's support, so its top is a flat surface
    /// too) a support above the water leaves the reading at the water's surface, within
    /// 0.05 dp as at rest (measured: at most 0.006 dp); a line starting in the gap reads the
    /// slab's top, within 0.05 dp (measured: at most 0.005 dp), in 2D and 3D.
    #[test]
    fn fluid_above_an_air_gap_is_not_the_surface() {
        fn check<const D: usize>(width: f64, depth: f64, dp: f64) {
            for kernel in KERNELS {
                let support = kernel.support_factor() * 1.3 * dp;
                let slab = (depth + support, depth + support + 6.0 * dp);
                let t = tank::<D>(width, depth, dp, kernel, Some(slab));
                let s = t.snapshot();
                let column = at::<D>(0.5 * width, 0.0);
                let eta = s
                    .surface_elevation(&column, (0.0, 2.0 * slab.1), 0.25 * dp)
                    .expect("wet column");
                let err = (eta - depth).abs() / dp;
                assert!(err < 0.05, "{kernel:?} D={D}: eta {eta}, water at {depth}");
                let gap = 0.5 * (depth + slab.0);
                let top = s
                    .surface_elevation(&column, (gap, 2.0 * slab.1), 0.25 * dp)
                    .expect("the slab");
                let err = (top - slab.1).abs() / dp;
                assert!(
                    err < 0.05,
                    "{kernel:?} D={D}: top {top}, slab to {}",
                    slab.1
                );
            }
        }
        check::<2>(1.0, 0.5, 0.02);
        check::<3>(0.4, 0.3, 0.02);
    }
}
