//! Adaptive time step (Monaghan & Kos 1999, as in Monaghan 1992 sec. 10):
//! `dt = CFL * min(dt_f, dt_cv)` with the force condition `dt_f = min_a sqrt(h / |a_a|)`
//! and the combined sound/viscous condition
//! `dt_cv = min_a h / (c_a + max_b h |v_ab . r_ab| / (r_ab^2 + 0.01 h^2))`.

use rayon::prelude::*;

use crate::{Vector, chunk_len};

/// The fewest particles per rayon task of the reduction ([`chunk_len`]).
const MIN_CHUNK: usize = 512;

/// The largest `|a|^2` over the accelerations `acc` (0 for none).
pub fn largest_squared<const D: usize>(acc: &[Vector<D>]) -> f64 {
    acc.par_iter()
        .with_min_len(chunk_len(acc.len(), MIN_CHUNK))
        .map(|a| a.norm_squared())
        .reduce(|| 0.0, f64::max)
}

/// The stable time step from the largest `|a|^2`, `a2` ([`largest_squared`]), and the signal
/// speeds `signal` (maxima of the sound speed plus the viscous rate `c_a + max_b h |v_ab .
/// r_ab| / (r_ab^2 + 0.01 h^2)`, over any grouping of the particles): `dt_f =
/// sqrt(h / sqrt(a2))` and `dt_cv = h / max(signal)`, the same value as the smallest
/// `h / (c + vis)`, since a rounded division falls as its divisor grows (a maximum does not
/// depend on the order, so neither on the thread count).
pub fn stable_dt_of_maxima(h: f64, cfl: f64, a2: f64, signal: &[f64]) -> f64 {
    let amax = a2.sqrt();
    let dt_f = if amax > 0.0 {
        (h / amax).sqrt()
    } else {
        f64::INFINITY
    };
    let signal = signal.iter().fold(0.0, |m: f64, &s| m.max(s));
    let dt_cv = if signal > 0.0 {
        h / signal
    } else {
        f64::INFINITY
    };
    cfl * dt_f.min(dt_cv)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `h / max(c + vis)` is the smallest `h / (c + vis)`, bit for bit.
    #[test]
    fn the_time_step_is_the_smallest_over_the_particles() {
        let n = 10_000;
        let mut s = 0x2545_f491_4f6c_dd1d_u64;
        let mut next = || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64
        };
        let c: Vec<f64> = (0..n).map(|_| 20.0 + next()).collect();
        let vis: Vec<f64> = (0..n).map(|_| 5.0 * next()).collect();
        let acc: Vec<Vector<2>> = (0..n)
            .map(|_| Vector::<2>::new(next() - 0.5, -9.81 + next()))
            .collect();
        let (h, cfl) = (0.0013, 0.2);
        // The signal speeds as the pass gives them: the largest of each chunk of 7.
        let signal: Vec<f64> = c
            .chunks(7)
            .zip(vis.chunks(7))
            .map(|(c, v)| c.iter().zip(v).map(|(c, v)| c + v).fold(0.0, f64::max))
            .collect();
        let dt_f = acc
            .iter()
            .map(|a| (h / a.norm()).sqrt())
            .fold(f64::INFINITY, f64::min);
        let dt_cv = c
            .iter()
            .zip(&vis)
            .map(|(c, m)| h / (c + m))
            .fold(f64::INFINITY, f64::min);
        assert_eq!(
            stable_dt_of_maxima(h, cfl, largest_squared(&acc), &signal).to_bits(),
            (cfl * dt_f.min(dt_cv)).to_bits()
        );
    }
}
