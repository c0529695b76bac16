//! Every default of the case format, and every rule that derives a value the case may leave
//! out, in this one place. `seawall check` echoes the ones a case used (see
//! [`crate::Scene::defaults_applied`]). Equation numbers refer to Monaghan,
//! "Smoothed Particle Hydrodynamics Code Basics" (2002).

use crate::schema::{
    BoundaryMethod, DensityChoice, DiffusionChoice, IntegratorChoice, KernelChoice, OutputField,
    ViscosityFormChoice,
};

/// The only schema version this crate reads.
pub const VERSION: u32 = 1;

/// `resolution.h_factor = h / dp`: 1.3, a common choice in WCSPH free-surface work (SPHysics
/// takes `h = 0.92 sqrt(2) dp ~ 1.3 dp` in 2D); with the `2h` support about 20 neighbours in
/// 2D. The shipped cases state it anyway.
pub const H_FACTOR: f64 = 1.3;

/// Accepted range of `resolution.h_factor`: below 1 the kernel sees too few neighbours, above
/// 3 the cost grows as `h_factor^D` for no gain in accuracy.
pub const H_FACTOR_RANGE: (f64, f64) = (1.0, 3.0);

/// Accepted range of `fluid.gamma` (7 for water; 1 is isothermal).
pub const GAMMA_RANGE: (f64, f64) = (1.0, 20.0);

/// Accepted range of `xsph.eps` (0.5 is usual when XSPH is on).
pub const XSPH_EPS_RANGE: (f64, f64) = (0.0, 1.0);

/// Accepted range of `boundary.spacing_ratio`.
pub const SPACING_RATIO_RANGE: (f64, f64) = (0.1, 10.0);

/// A fluid region's `velocity` when absent: at rest (every component zero).
pub const VELOCITY: f64 = 0.0;

/// `kernel`: the cubic spline, the default of Monaghan (2002), after Monaghan (1992).
pub const KERNEL: KernelChoice = KernelChoice::CubicSpline;

/// `fluid.rho0` \[kg/m^3\]: fresh water.
pub const RHO0: f64 = 1000.0;

/// `fluid.coef_sound`, used when `fluid.c0` is absent: Monaghan (2002, after eq. 35) takes the speed
/// of sound "~10 times the largest speeds expected", and the largest speed of a free-surface
/// flow of depth `H` scales as `sqrt(g H)` (Monaghan 1994), so density varies by about 1%.
pub const COEF_SOUND: f64 = 10.0;

/// `fluid.gamma`: 7 for water, [Monaghan 2002, eq. 35] (Monaghan 1994, after Batchelor).
pub const GAMMA: f64 = 7.0;

/// `viscosity.form`: the signal-velocity form of [Monaghan 2002, eqs. 29–31].
pub const VISCOSITY_FORM: ViscosityFormChoice = ViscosityFormChoice::SignalVelocity;

/// `viscosity.alpha` with `form: monaghan_1992`: 0.01, DualSPHysics' value for free-surface
/// water [Crespo et al. 2015] (PySPH's WCSPH dam break takes 0.1 [PySPH dam_break_2d]).
/// Its shear viscosity is a twenty-first of the default form's at `alpha` 0.1 (2D, cubic
/// spline; docs/method.md).
pub const MONAGHAN_1992_ALPHA: f64 = 0.01;

/// `viscosity.beta` with `form: monaghan_1992`: 0, no quadratic (von Neumann–Richtmyer) term,
/// as in DualSPHysics and PySPH's dam break: water has no shocks to capture.
pub const MONAGHAN_1992_BETA: f64 = 0.0;

/// `viscosity.alpha`: 0.1, the reference value `alpha_0 ~ 0.1` of Morris & Monaghan quoted in
/// Monaghan (2002) after eq. 34.
pub const ALPHA: f64 = 0.1;

/// `viscosity.beta`: 2, the factor of `|v_ab . j|` in the signal velocity, [Monaghan 2002, eq. 31].
pub const BETA: f64 = 2.0;

/// `viscosity.balsara`: false, Balsara's switch ([Monaghan 2002, eq. 33]) off.
pub const BALSARA: bool = false;

/// `viscosity.variable.alpha_min`: 0.1, the reference value `alpha_0 ~ 0.1` that Morris &
/// Monaghan (1997) take, as Monaghan (2002) quotes after eq. 34.
pub const VARIABLE_ALPHA_MIN: f64 = 0.1;

/// `viscosity.variable.alpha_max`: 1, Monaghan's (2002) "`alpha ~ 1` near shocks" after eq (34)
/// (the value of the standard artificial viscosity of shock-capturing SPH, towards which
/// Morris & Monaghan's source term drives `alpha`).
pub const VARIABLE_ALPHA_MAX: f64 = 1.0;

/// The decay constant `l` of the variable `alpha`'s `tau = h / (l c)`: 0.2, Morris &
/// Monaghan's (1997) value (Monaghan 2002, after eq. 34, gives only `tau ~ h / c`), so that
/// `alpha` relaxes over about five sound-crossing times of `h`. Not a case key.
pub const VARIABLE_ALPHA_DECAY: f64 = 0.2;

/// `artificial_stress.epsilon`: 0.2, the value Monaghan (2000, J. Comput. Phys. 159, 290)
/// recommends for the coefficient of `R_a = epsilon |P_a| / rho_a^2`.
pub const ARTIFICIAL_STRESS_EPSILON: f64 = 0.2;

/// `artificial_stress.exponent`: 4, the exponent `n` of `f_ab^n = (W(r_ab) / W(dp))^n` in
/// Monaghan (2000). The stress acts on negative pressures only (`R_a = 0` where
/// `P_a >= 0`), so a flow that stays in compression is unchanged by it.
pub const ARTIFICIAL_STRESS_N: f64 = 4.0;

/// `density_diffusion.method`: delta-SPH with the hydrostatic part of the density difference
/// taken out (Fourtakas et al. 2019), the density diffusion of DualSPHysics since version 5:
/// it smooths the pressure noise of impacts and keeps water at rest hydrostatic (Molteni &
/// Colagrossi's term diffuses the hydrostatic density gradient itself). `none` switches it
/// off; with `density: summation` there is none.
pub const DIFFUSION_METHOD: DiffusionChoice = DiffusionChoice::Fourtakas;

/// `density_diffusion.delta`: 0.1 (Molteni & Colagrossi 2009; the value DualSPHysics and
/// most delta-SPH studies use).
pub const DIFFUSION_DELTA: f64 = 0.1;
/// Accepted range of `density_diffusion.delta`.
pub const DIFFUSION_DELTA_RANGE: (f64, f64) = (0.0, 1.0);

/// `xsph.eps`: 0, XSPH off (Monaghan's (2002) momentum equation reduces to eq 15 plus viscosity).
pub const XSPH_EPS: f64 = 0.0;

/// `density`: the continuity equation, [Monaghan 2002, eq. 9] (Monaghan's 2002 remark after it; it works with
/// free surfaces where summation, eq 6, underestimates density).
pub const DENSITY: DensityChoice = DensityChoice::Continuity;

/// `gravity` in 2D \[m/s^2\]: standard gravity, rounded, along `-y`.
pub const GRAVITY_2D: [f64; 2] = [0.0, -9.81];

/// `gravity` in 3D \[m/s^2\]: standard gravity, rounded, along `-z`.
pub const GRAVITY_3D: [f64; 3] = [0.0, 0.0, -9.81];

/// `time.cfl`: 0.2, a conservative Courant number for explicit WCSPH schemes (values of
/// 0.2-0.4 are usual); the margin covers the force condition and the stiff boundary forces.
pub const CFL: f64 = 0.2;

/// `time.integrator`: leapfrog, one force evaluation per step.
pub const INTEGRATOR: IntegratorChoice = IntegratorChoice::Leapfrog;

/// `output.interval` is `time.end / OUTPUT_FRAMES` when absent: 50 frames per run.
pub const OUTPUT_FRAMES: f64 = 50.0;

/// `output.fields`: what a ParaView user wants to see first.
pub const OUTPUT_FIELDS: [OutputField; 3] = [
    OutputField::Velocity,
    OutputField::Density,
    OutputField::Pressure,
];

/// `limits.density_band`: 2. A weakly-compressible run keeps `rho` within about 1% of `rho0`
/// (see [`COEF_SOUND`]); a factor 2 either way only happens when the run has blown up.
pub const DENSITY_BAND: f64 = 2.0;

/// `limits.stop_on_penetration`: true. A fluid particle beyond a wall is a failure of the
/// boundary force: it falls freely outside the tank or sits inside a body, and every
/// result after it is suspect.
pub const STOP_ON_PENETRATION: bool = true;

/// `boundary.method`: Adami, Hu & Adams (2012) wall particles, for every wall and body in 2D
/// and 3D. Measured against the repulsive walls on every validation, the stability study and
/// the still tanks (docs/method.md, "The wall models measured side by side"), they alone let
/// no fluid through anywhere, hold the first row at dp/2 with no gap, and read the hydrostatic
/// pressure on a still tank's floor without the repulsive rows' overshoot.
pub const BOUNDARY_METHOD: BoundaryMethod = BoundaryMethod::Adami;

/// `boundary.wall_viscosity` (Adami et al. walls): on. The artificial viscosity of eqs
/// (29)-(31) acts between fluid and wall particles as between fluid particles, with the wall
/// particle's velocity the free-slip mirror image of the fluid particle's, the treatment of
/// mirrored ghost particles (Colagrossi & Landrini 2003): an approach to the wall is damped
/// as one to another fluid particle, a slide along it not at all.
pub const WALL_VISCOSITY: bool = true;

/// `boundary.spacing_ratio`: 2 boundary particles per fluid spacing, as in Monaghan & Kajtar
/// (2009), whose boundary particles are spaced more finely than the fluid so that the wall
/// force varies little along the wall.
pub const SPACING_RATIO: f64 = 2.0;

/// `walls[i].open_top` of a tank: open, as in dam-break and wave-tank experiments.
pub const OPEN_TOP: bool = true;

/// `bodies[i].law.direction` of a wave maker: along +x, the usual flume with its paddle at
/// the lower-x end.
pub const WAVE_DIRECTION_X: f64 = 1.0;

/// `bodies[i].law.ramp_periods` of a regular-wave paddle: 2, the paddle's amplitude rises
/// from 0 over two wave periods (a raised cosine, so it starts at rest).
pub const RAMP_PERIODS: f64 = 2.0;

/// `sponge.sigma_max` \[1/s\]: 10, the default maximum reduction (`redumax`) of the damping
/// zone of DualSPHysics (its `JDamping`; Altomare et al. 2017, Coastal Engineering 127),
/// whose quadratic profile the sponge follows.
pub const SPONGE_SIGMA_MAX: f64 = 10.0;

/// `relaxation.duration` is `RELAXATION_CROSSINGS * depth / c0` when absent: ten acoustic
/// crossing times `H / c0` of the depth. Dam-break front error at `a / dp = 40` with 10 and
/// 20 crossings: 9.22 % and 9.12 % (2.75 % and 2.80 % after the shift); at the coarse
/// `a / dp = 20` it still depends on the duration (8.46, 7.42, 5.34, 5.82 % for 5, 10, 20,
/// 40 crossings): `seawall validate dam_break_2d [--quick] --set relaxation.duration=T`.
pub const RELAXATION_CROSSINGS: f64 = 10.0;

/// `relaxation.damping_time` is `RELAXATION_DAMPING_CROSSINGS * depth / c0` when absent: one
/// acoustic crossing time `H / c0`, the time a pressure wave takes to cross the depth, so
/// the default duration spans ten damping times (the damping alone reduces a velocity by a
/// factor `e^10` over it).
pub const RELAXATION_DAMPING_CROSSINGS: f64 = 1.0;

/// `checkpoint.every_steps`: none, no checkpoint by step count; the wall-time rule
/// [`CHECKPOINT_EVERY_MINUTES`] decides alone.
pub const CHECKPOINT_EVERY_STEPS: Option<u64> = None;

/// `checkpoint.every_minutes`: 10, so a long run loses at most ten minutes of work; a
/// checkpoint costs about the time of writing one frame, negligible at this interval.
pub const CHECKPOINT_EVERY_MINUTES: f64 = 10.0;

/// `gauges[i].min_fraction` of a pressure gauge: 0.2. The gauge reads the fluid's pressure
/// where the kernel-weighted fluid fraction `S` (see `seawall_fluid::probes`) is at least
/// this: `S` is just under 1/2 on a flat wall and about 1/4 where two walls meet, so 0.2
/// suits a sensor on a wall (take 0.1 in a corner, 0.5 for a point in open water, where a
/// lower value would report a point just above the free surface as wet).
pub const GAUGE_MIN_FRACTION: f64 = 0.2;

/// `gauges[i].offset` of a panel gauge, in units of dp: 1/2. The panel's pressure is read
/// this far into the fluid from the wall, where the fill puts the first row of particles
/// (the kernel sums near a wall are truncated to the fluid side and Shepard-normalised,
/// see `seawall_fluid::probes::pressure_at`, so the reading at the wall itself differs
/// little).
pub const GAUGE_PANEL_OFFSET_PER_DP: f64 = 0.5;

/// A panel gauge reads the pressure at points every `GAUGE_PANEL_SPACING_PER_DP * dp` (or
/// closer) across the panel: dp/4, well under the kernel's smoothing length, so the mean
/// over the points is the mean over the panel of the kernel-interpolated pressure.
pub const GAUGE_PANEL_SPACING_PER_DP: f64 = 0.25;

/// An elevation gauge samples the fluid fraction every `GAUGE_DZ_PER_DP * dp` up its
/// vertical line: dp/4, where the interpolated surface is within 0.05 dp of a flat one
/// (`seawall_fluid::probes::surface_elevation`), at `4 (top - bottom) / dp` evaluations of
/// the fluid fraction at most per sample.
pub const GAUGE_DZ_PER_DP: f64 = 0.25;

/// Divisor of `c0^2` in the `boundary.k: auto` rule when gravity is zero, see [`boundary_k`].
pub const K_NO_GRAVITY_DIVISOR: f64 = 100.0;

/// At most this many lattice points are scanned per region (and kept in all), and at most
/// this many fluid particles (estimated from the regions' volumes, before anything is
/// allocated) or run-up gauge samples may a case's `dp` give: a guard against a typo in
/// `dp` exhausting memory, not a limit of the solver. A fixed number rather than the memory
/// of this machine, so that a case checks the same on every machine (it is often checked
/// on one and run on another); `2e8` particles take some 25 GB in 2D, 30 GB in 3D.
pub const MAX_LATTICE_POINTS: f64 = 2.0e8;

/// `gravity` for a dimension (2 or 3).
pub fn gravity(dimension: usize) -> Vec<f64> {
    if dimension == 2 {
        GRAVITY_2D.to_vec()
    } else {
        GRAVITY_3D.to_vec()
    }
}

/// `bodies[i].law.direction` for a dimension: [`WAVE_DIRECTION_X`] along x, 0 along the
/// other axes.
pub fn wave_direction(dimension: usize) -> Vec<f64> {
    (0..dimension)
        .map(|a| if a == 0 { WAVE_DIRECTION_X } else { 0.0 })
        .collect()
}

/// `fluid.depth` when absent: the vertical extent (along the last axis) of the initial fluid,
/// from the lowest to the highest particle plus one spacing (particles sit `dp/2` inside).
pub fn depth(lowest: f64, highest: f64, dp: f64) -> f64 {
    highest - lowest + dp
}

/// `fluid.c0` when absent: `coef_sound * sqrt(|g| * depth)` ([Monaghan 2002, eq. 35] and remark).
pub fn sound_speed(coef_sound: f64, g_abs: f64, depth: f64) -> f64 {
    coef_sound * (g_abs * depth).sqrt()
}

/// `output.interval` when absent: `end / OUTPUT_FRAMES`.
pub fn output_interval(end: f64) -> f64 {
    end / OUTPUT_FRAMES
}

/// `diagnostics.interval` when absent: the smallest `gauges[i].interval` if the case has
/// gauges, so that the conservation sums can be read beside the finest gauge record, else
/// `output.interval`, a sample per frame. Returns the interval and the rule that gave it.
pub fn diagnostics_interval(gauge_intervals: &[f64], output_interval: f64) -> (f64, &'static str) {
    match gauge_intervals.iter().copied().reduce(f64::min) {
        Some(i) => (i, "the smallest gauges[i].interval"),
        None => (output_interval, "output.interval"),
    }
}

/// `relaxation.duration` when absent: `RELAXATION_CROSSINGS * depth / c0`.
pub fn relaxation_duration(depth: f64, c0: f64) -> f64 {
    RELAXATION_CROSSINGS * depth / c0
}

/// `relaxation.damping_time` when absent: `RELAXATION_DAMPING_CROSSINGS * depth / c0`.
pub fn relaxation_damping_time(depth: f64, c0: f64) -> f64 {
    RELAXATION_DAMPING_CROSSINGS * depth / c0
}

/// `boundary.k: auto` (also when absent): `K = |g| * H`, the square of the long-wave speed,
/// i.e. of the flow speeds expected in a gravity-driven flow, the scale Monaghan & Kajtar
/// (2009) relate `K` to; with zero gravity
/// `K = c0^2 / K_NO_GRAVITY_DIVISOR`, i.e. `(c0 / 10)^2`, the largest flow speed that
/// [`COEF_SOUND`] allows for.
pub fn boundary_k(g_abs: f64, depth: f64, c0: f64) -> f64 {
    if g_abs > 0.0 {
        g_abs * depth
    } else {
        c0 * c0 / K_NO_GRAVITY_DIVISOR
    }
}

/// Spacing of the sample points along a run-up gauge's beach, in units of `dp`.
pub const RUNUP_SAMPLE_PER_DP: f64 = 0.25;
