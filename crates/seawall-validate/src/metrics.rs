//! Error metrics between a simulated curve and a reference curve.
//!
//! The dam-break metric is the mean absolute relative error of the surge
//! front `Z` over the reference points with `T <= t_max`, optionally after
//! delaying the simulated curve by a time shift (the gate of the experiment
//! slows the early front, so many authors shift time by about 0.1–0.2 T).
//!
//! The wall-pressure metrics (Lobovsky et al. 2014) read a curve of `(t, value)` points
//! in time order as the piecewise-linear curve through them (a vertical jump, two points
//! at the same time, is allowed): [`first_crossing`], [`time_average`], [`peak`] and
//! [`mean_abs_error`].

/// Linear interpolation of `z(t)` at `x`; `t` must be sorted ascending.
///
/// Returns `None` if `x` lies outside `[t[0], t[last]]` (no extrapolation),
/// if the data are empty, or if the result is not finite. Uses the common
/// length of `t` and `z`.
pub fn interpolate(t: &[f64], z: &[f64], x: f64) -> Option<f64> {
    let n = t.len().min(z.len());
    if n == 0 || !x.is_finite() {
        return None;
    }
    let t = &t[..n];
    if x < t[0] || x > t[n - 1] {
        return None;
    }
    // First index with t > x; x >= t[0] guarantees hi >= 1.
    let hi = t.partition_point(|&ti| ti <= x);
    let value = if hi == n {
        // x == t[n - 1] (or a run of equal last times).
        z[n - 1]
    } else {
        let lo = hi - 1;
        let (t0, t1) = (t[lo], t[hi]);
        let w = (x - t0) / (t1 - t0);
        z[lo] + w * (z[hi] - z[lo])
    };
    value.is_finite().then_some(value)
}

/// Mean absolute relative error of a simulated curve against reference points.
///
/// For every reference point `(T, Zref)` with `T <= t_max`, the simulated
/// `Z` is interpolated linearly at `T - shift` (so the simulated curve is
/// delayed by `shift`), and the point contributes `|Zsim - Zref| / |Zref|`.
/// Points are skipped when `T - shift` lies outside the simulated time range,
/// or when `Zref` is zero or not finite. `sim_t` must be sorted ascending.
///
/// Returns the mean over the usable points, or `None` if none is usable.
pub fn mean_abs_rel_error(
    sim_t: &[f64],
    sim_z: &[f64],
    ref_t: &[f64],
    ref_z: &[f64],
    t_max: f64,
    shift: f64,
) -> Option<f64> {
    let mut sum = 0.0;
    let mut count = 0usize;
    for (&t, &z_ref) in ref_t.iter().zip(ref_z) {
        if t.is_nan() || t > t_max || !z_ref.is_finite() || z_ref == 0.0 {
            continue;
        }
        if let Some(z_sim) = interpolate(sim_t, sim_z, t - shift) {
            sum += (z_sim - z_ref).abs() / z_ref.abs();
            count += 1;
        }
    }
    (count > 0).then(|| sum / count as f64)
}

/// Scans time shifts `lo, lo + step, …` up to `hi` (inclusive, within
/// rounding) and returns `(shift, error)` for the shift with the smallest
/// [`mean_abs_rel_error`]. Ties go to the smaller shift.
///
/// If `step` is not positive or `hi < lo`, only `lo` is tried. If no shift
/// yields an error (no usable point), returns `(f64::NAN, f64::NAN)`.
#[allow(clippy::too_many_arguments)]
pub fn best_shift(
    sim_t: &[f64],
    sim_z: &[f64],
    ref_t: &[f64],
    ref_z: &[f64],
    t_max: f64,
    lo: f64,
    hi: f64,
    step: f64,
) -> (f64, f64) {
    let steps = if step > 0.0 && hi >= lo {
        // Tolerate rounding so that e.g. 0.3 / 0.005 still includes `hi`.
        ((hi - lo) / step + 1e-9).floor() as usize
    } else {
        0
    };
    let mut best = (f64::NAN, f64::NAN);
    for i in 0..=steps {
        let shift = lo + i as f64 * step;
        if let Some(err) = mean_abs_rel_error(sim_t, sim_z, ref_t, ref_z, t_max, shift)
            && (best.1.is_nan() || err < best.1)
        {
            best = (shift, err);
        }
    }
    best
}

/// The first time the piecewise-linear curve through `pts` (in time order) reaches
/// `threshold`: linear between the last point below it and the first at or above it (the
/// first point's time if that is already at or above it); `None` if no point reaches it.
pub fn first_crossing(pts: &[(f64, f64)], threshold: f64) -> Option<f64> {
    let i = pts.iter().position(|&(_, v)| v >= threshold)?;
    if i == 0 {
        return Some(pts[0].0);
    }
    let ((t0, v0), (t1, v1)) = (pts[i - 1], pts[i]);
    Some(t0 + (t1 - t0) * (threshold - v0) / (v1 - v0))
}

/// The time average over `[a, b]` of the piecewise-linear curve through `pts` (in time
/// order): its integral over the window (the trapezoidal rule on every segment, cut at
/// `a` and `b`) over `b - a`. `None` unless the points span the window and `a < b`.
pub fn time_average(pts: &[(f64, f64)], a: f64, b: f64) -> Option<f64> {
    let (first, last) = (pts.first()?.0, pts.last()?.0);
    if !(a < b && first <= a && last >= b) {
        return None;
    }
    let mut integral = 0.0;
    for w in pts.windows(2) {
        let ((t0, v0), (t1, v1)) = (w[0], w[1]);
        let (lo, hi) = (t0.max(a), t1.min(b));
        if hi <= lo {
            continue;
        }
        let at = |t: f64| v0 + (v1 - v0) * (t - t0) / (t1 - t0);
        integral += 0.5 * (at(lo) + at(hi)) * (hi - lo);
    }
    Some(integral / (b - a))
}

/// The largest value of the points with time at most `t_max`, and its time (the first,
/// if it repeats); `None` if there is none.
pub fn peak(pts: &[(f64, f64)], t_max: f64) -> Option<(f64, f64)> {
    pts.iter()
        .filter(|(t, v)| *t <= t_max && v.is_finite())
        .fold(None, |best: Option<(f64, f64)>, &(t, v)| match best {
            Some((_, bv)) if bv >= v => best,
            _ => Some((t, v)),
        })
}

/// Mean absolute error of a simulated curve `sim` (sorted by time) against the reference
/// points with time at most `t_max`: the mean of `|sim(t) - value|`, the simulated curve
/// interpolated linearly at each reference time it spans. With the number of points used;
/// `None` if none is.
pub fn mean_abs_error(
    sim: &[(f64, f64)],
    reference: &[(f64, f64)],
    t_max: f64,
) -> Option<(f64, usize)> {
    let (st, sv): (Vec<f64>, Vec<f64>) = sim.iter().copied().unzip();
    let errors: Vec<f64> = reference
        .iter()
        .filter(|(t, v)| *t <= t_max && v.is_finite())
        .filter_map(|&(t, v)| interpolate(&st, &sv, t).map(|s| (s - v).abs()))
        .collect();
    (!errors.is_empty()).then(|| {
        (
            errors.iter().sum::<f64>() / errors.len() as f64,
            errors.len(),
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn linspace(a: f64, b: f64, n: usize) -> Vec<f64> {
        (0..n)
            .map(|i| a + (b - a) * i as f64 / (n - 1) as f64)
            .collect()
    }

    #[test]
    fn the_first_crossing_is_interpolated_and_takes_vertical_jumps() {
        let pts = [(0.0, 0.0), (1.0, 0.2), (2.0, 1.0), (3.0, 0.0)];
        assert!((first_crossing(&pts, 0.6).unwrap() - 1.5).abs() < 1e-15);
        assert_eq!(first_crossing(&pts, 0.2), Some(1.0));
        assert_eq!(first_crossing(&pts, 1.5), None);
        assert_eq!(first_crossing(&pts, -1.0), Some(0.0));
        assert_eq!(first_crossing(&[], 0.0), None);
        // A digitized jump: two points at one time.
        let jump = [(2.0, 0.1), (2.5, 0.3), (2.5, 2.0)];
        assert_eq!(first_crossing(&jump, 0.5), Some(2.5));
    }

    #[test]
    fn the_time_average_integrates_the_cut_segments() {
        // v = t on [0, 4]: the mean over [1, 3] is 2, over [0.5, 1.5] is 1.
        let pts = [(0.0, 0.0), (2.0, 2.0), (4.0, 4.0)];
        assert!((time_average(&pts, 1.0, 3.0).unwrap() - 2.0).abs() < 1e-15);
        assert!((time_average(&pts, 0.5, 1.5).unwrap() - 1.0).abs() < 1e-15);
        // A step made of a vertical jump: 1 on [0, 1], 3 on [1, 2].
        let step = [(0.0, 1.0), (1.0, 1.0), (1.0, 3.0), (2.0, 3.0)];
        assert!((time_average(&step, 0.0, 2.0).unwrap() - 2.0).abs() < 1e-15);
        // The window must lie within the record, and be a window.
        assert_eq!(time_average(&pts, 3.0, 5.0), None);
        assert_eq!(time_average(&pts, -1.0, 1.0), None);
        assert_eq!(time_average(&pts, 2.0, 2.0), None);
        assert_eq!(time_average(&[], 0.0, 1.0), None);
    }

    #[test]
    fn the_peak_is_the_first_largest_value_up_to_t_max() {
        let pts = [
            (0.0, 1.0),
            (1.0, 3.0),
            (2.0, 3.0),
            (3.0, 5.0),
            (4.0, f64::NAN),
        ];
        assert_eq!(peak(&pts, 2.5), Some((1.0, 3.0)));
        assert_eq!(peak(&pts, 10.0), Some((3.0, 5.0)));
        assert_eq!(peak(&pts, -1.0), None);
    }

    #[test]
    fn the_mean_absolute_error_uses_the_reference_points_the_curve_spans() {
        let sim = [(0.0, 0.0), (4.0, 4.0)];
        // At t = 1 the simulation is 1 (error 0.5), at t = 2 it is 2 (error 1); t = 3 is
        // past t_max and t = 5 past the simulation.
        let reference = [(1.0, 1.5), (2.0, 1.0), (3.0, 9.0), (5.0, 0.0)];
        let (e, n) = mean_abs_error(&sim, &reference, 2.5).unwrap();
        assert_eq!(n, 2);
        assert!((e - 0.75).abs() < 1e-15, "{e}");
        assert_eq!(mean_abs_error(&sim, &[(5.0, 1.0)], 10.0), None);
    }

    #[test]
    fn interpolation_is_linear_and_bounded() {
        let t = [0.0, 1.0, 3.0];
        let z = [1.0, 2.0, 6.0];
        assert_eq!(interpolate(&t, &z, 0.0), Some(1.0));
        assert_eq!(interpolate(&t, &z, 0.5), Some(1.5));
        assert_eq!(interpolate(&t, &z, 1.0), Some(2.0));
        assert_eq!(interpolate(&t, &z, 2.0), Some(4.0));
        assert_eq!(interpolate(&t, &z, 3.0), Some(6.0));
        assert_eq!(interpolate(&t, &z, -0.1), None);
        assert_eq!(interpolate(&t, &z, 3.1), None);
        assert_eq!(interpolate(&[], &[], 0.0), None);
        assert_eq!(interpolate(&[2.0], &[5.0], 2.0), Some(5.0));
    }

    #[test]
    fn identical_data_gives_zero_error() {
        let t = linspace(0.0, 3.0, 31);
        let z: Vec<f64> = t.iter().map(|t| 1.0 + t * t).collect();
        let e = mean_abs_rel_error(&t, &z, &t, &z, 3.0, 0.0).unwrap();
        assert!(e.abs() < 1e-15, "{e}");
        let (s, e) = best_shift(&t, &z, &t, &z, 3.0, 0.0, 0.3, 0.005);
        assert_eq!(s, 0.0);
        assert!(e.abs() < 1e-15);
    }

    #[test]
    fn constant_offset_gives_known_relative_error() {
        // Zsim = 1.1 * Zref everywhere -> 10 % error.
        let t = linspace(0.0, 3.0, 31);
        let zr: Vec<f64> = t.iter().map(|t| 1.0 + t).collect();
        let zs: Vec<f64> = zr.iter().map(|z| 1.1 * z).collect();
        let e = mean_abs_rel_error(&t, &zs, &t, &zr, 3.0, 0.0).unwrap();
        assert!((e - 0.1).abs() < 1e-12, "{e}");
    }

    #[test]
    fn t_max_and_range_filter_points() {
        let sim_t = [0.0, 2.0];
        let sim_z = [1.0, 1.0];
        // Point at T=1 matches; T=1.5 would be 100 % off but T > t_max;
        // T=5 is outside the simulated range.
        let ref_t = [1.0, 1.5, 5.0];
        let ref_z = [1.0, 0.5, 7.0];
        let e = mean_abs_rel_error(&sim_t, &sim_z, &ref_t, &ref_z, 1.2, 0.0).unwrap();
        assert_eq!(e, 0.0);
        assert_eq!(
            mean_abs_rel_error(&sim_t, &sim_z, &[5.0], &[1.0], 10.0, 0.0),
            None
        );
        // A shift moves T - shift out of range at the start.
        assert_eq!(
            mean_abs_rel_error(&sim_t, &sim_z, &[0.1], &[1.0], 1.0, 0.2),
            None
        );
    }

    #[test]
    fn shifted_line_recovers_shift() {
        // Reference is the simulated curve delayed by 0.17: Zref(T) = Zsim(T - 0.17).
        let f = |t: f64| 1.0 + 0.8 * t + 0.3 * t * t;
        let sim_t = linspace(0.0, 4.0, 401);
        let sim_z: Vec<f64> = sim_t.iter().map(|&t| f(t)).collect();
        let ref_t = linspace(0.4, 3.3, 15);
        let ref_z: Vec<f64> = ref_t.iter().map(|&t| f(t - 0.17)).collect();
        let unshifted = mean_abs_rel_error(&sim_t, &sim_z, &ref_t, &ref_z, 3.0, 0.0).unwrap();
        assert!(unshifted > 0.02, "{unshifted}");
        let (s, e) = best_shift(&sim_t, &sim_z, &ref_t, &ref_z, 3.0, 0.0, 0.3, 0.005);
        assert!((s - 0.17).abs() < 1e-9, "shift {s}");
        assert!(e < 1e-4, "error {e}");
    }

    #[test]
    fn linear_curve_shift() {
        // Straight line: Zsim = 1 + T, Zref = 1 + (T - 0.1).
        let sim_t = [0.0, 10.0];
        let sim_z = [1.0, 11.0];
        let ref_t = linspace(0.5, 3.0, 6);
        let ref_z: Vec<f64> = ref_t.iter().map(|t| 0.9 + t).collect();
        let (s, e) = best_shift(&sim_t, &sim_z, &ref_t, &ref_z, 3.0, 0.0, 0.3, 0.005);
        assert!((s - 0.1).abs() < 1e-9, "shift {s}");
        assert!(e < 1e-12, "error {e}");
    }

    #[test]
    fn scan_includes_upper_end_and_handles_degenerate_input() {
        let f = |t: f64| 1.0 + t;
        let sim_t = linspace(0.0, 4.0, 41);
        let sim_z: Vec<f64> = sim_t.iter().map(|&t| f(t)).collect();
        let ref_t = [1.0, 2.0];
        let ref_z: Vec<f64> = ref_t.iter().map(|&t| f(t - 0.3)).collect();
        let (s, e) = best_shift(&sim_t, &sim_z, &ref_t, &ref_z, 3.0, 0.0, 0.3, 0.005);
        assert!((s - 0.3).abs() < 1e-9 && e < 1e-12, "{s} {e}");
        let (s, _) = best_shift(&sim_t, &sim_z, &ref_t, &ref_z, 3.0, 0.1, 0.3, 0.0);
        assert_eq!(s, 0.1);
        let (s, e) = best_shift(&sim_t, &sim_z, &[9.0], &[1.0], 10.0, 0.0, 0.3, 0.005);
        assert!(s.is_nan() && e.is_nan());
    }
}
