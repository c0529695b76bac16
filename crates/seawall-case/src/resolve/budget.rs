//! The size of the fill, estimated from the fluid regions' volumes and checked before
//! anything is allocated for it (or for the gauges, which sample at fractions of `dp`).

use super::Input;
use super::ctx::R;
use crate::defaults;
use crate::settings::{FluidSettings, Limits, Region, TimeSettings};

/// An error at `resolution.dp` if the fluid regions hold more than
/// [`defaults::MAX_LATTICE_POINTS`] particles at `dp`, estimated as the sum of their
/// volumes ([`crate::settings::Shape::volume`]) over `dp^D`, with the memory a run of
/// that many would take ([`seawall_fluid::memory::bytes_per_particle`]). The count is
/// kept as its logarithm, so that no `dp` overflows it.
pub(super) fn particle_budget(
    i: &Input,
    fluid: &FluidSettings,
    (time, limits, relaxation): (&TimeSettings, &Limits, bool),
    regions: &[Region],
) -> R<()> {
    let volume: f64 = regions.iter().map(|r| r.shape.volume()).sum();
    let log_count = volume.log10() - i.d as f64 * fluid.dp.log10();
    let cap = defaults::MAX_LATTICE_POINTS;
    if log_count.is_nan() || log_count <= cap.log10() {
        return Ok(());
    }
    // c0 is not known yet, and the memory does not depend on it.
    let bytes = match i.d {
        2 => seawall_fluid::memory::bytes_per_particle(
            &fluid.params::<2>(1.0, time, limits),
            relaxation,
        ),
        _ => seawall_fluid::memory::bytes_per_particle(
            &fluid.params::<3>(1.0, time, limits),
            relaxation,
        ),
    };
    let log_gb = log_count + (bytes as f64).log10() - 9.0;
    Err(i.top.key("resolution").key("dp").err(format!(
        "expected a spacing that gives at most {cap:.0e} fluid particles (the guard against \
         a mistyped dp, not a limit of the solver); this one gives about {} in the fluid \
         regions' {volume:.2e} m^{} (about {} GB of memory)",
        power_of_ten(log_count),
        i.d,
        power_of_ten(log_gb)
    )))
}

/// `10^e` with two significant digits, `6.5e15`, however large `e` is.
fn power_of_ten(e: f64) -> String {
    if !e.is_finite() {
        return format!("10^{e}");
    }
    let mut exponent = e.floor();
    let mut mantissa = 10f64.powf(e - exponent);
    if mantissa >= 9.95 {
        mantissa /= 10.0;
        exponent += 1.0;
    }
    format!("{mantissa:.1}e{exponent}")
}
