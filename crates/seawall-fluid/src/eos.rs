//! The Tait equation of state, [Monaghan 2002, eq. 35], and its elastic energy.

/// The stiffness `B = rho0 c0^2 / gamma` [Pa] of the Tait EOS, [Monaghan 2002, eq. 35]:
/// `P = B ((rho/rho0)^gamma - 1)`.
#[inline(always)]
pub fn tait_stiffness(rho0: f64, c0: f64, gamma: f64) -> f64 {
    rho0 * c0 * c0 / gamma
}

/// Tait pressure, [Monaghan 2002, eq. 35]: `P = rho0 c0^2 / gamma ((rho/rho0)^gamma - 1)`.
#[inline(always)]
pub fn tait_pressure(rho: f64, rho0: f64, c0: f64, gamma: f64) -> f64 {
    tait_stiffness(rho0, c0, gamma) * ((rho / rho0).powf(gamma) - 1.0)
}

/// The elastic energy per unit mass [J/kg] stored in fluid compressed (or stretched) from
/// `rho0` to `rho` under the Tait EOS, [Monaghan 2002, eq. 35]: the thermal energy `u(rho, s)` of the
/// Lagrangian of [Monaghan 2002, eqs. 10–11], at constant entropy, where the first law gives
/// `du = P / rho^2 drho` (the step from eq 14 to eq 15). With `B` = [`tait_stiffness`] and
/// zero at `rho0`:
/// ```text
/// u(rho) = int_rho0^rho P(r) / r^2 dr
///        = B / rho0 [ ((rho/rho0)^(gamma-1) - 1) / (gamma - 1) + rho0/rho - 1 ]
/// ```
/// (`ln(rho/rho0)` in place of the fraction for `gamma = 1`). It is never negative, with its
/// minimum at `rho0`, and about `c0^2 / 2 (rho/rho0 - 1)^2` near it. Evaluated from
/// `delta = rho/rho0 - 1` with `ln_1p` and `exp_m1`, so that the two terms of order `delta`
/// cancel without losing the `delta^2` that remains.
pub fn tait_elastic_energy(rho: f64, rho0: f64, c0: f64, gamma: f64) -> f64 {
    let delta = (rho - rho0) / rho0;
    let ln_ratio = delta.ln_1p();
    let k = gamma - 1.0;
    // ((rho/rho0)^k - 1) / k, tending to ln(rho/rho0) as k -> 0.
    let power_term = if k == 0.0 {
        ln_ratio
    } else {
        (k * ln_ratio).exp_m1() / k
    };
    // rho0/rho - 1 = -delta / (1 + delta).
    tait_stiffness(rho0, c0, gamma) / rho0 * (power_term - delta / (1.0 + delta))
}

/// Speed of sound of the Tait EOS, `c = sqrt(dP/drho) = c0 (rho/rho0)^((gamma-1)/2)`.
#[inline(always)]
pub fn tait_sound_speed(rho: f64, rho0: f64, c0: f64, gamma: f64) -> f64 {
    c0 * (rho / rho0).powf(0.5 * (gamma - 1.0))
}

/// The Tait EOS of the fluid, [Monaghan 2002, eq. 35], as the fluid pass evaluates it per particle:
/// for water's exponent `gamma = 7` from products alone (`x^7 = (x^3)^2 x` and `c = c0 x^3`
/// with `x = rho/rho0`, within a few units in the last place of [`tait_pressure`] and
/// [`tait_sound_speed`], with no `powf`, so that loops over particles vectorise); for any
/// other exponent from those two.
#[derive(Clone, Copy, Debug)]
pub struct Tait {
    /// Reference density `rho0` [kg/m^3].
    pub rho0: f64,
    /// Reference speed of sound `c0` [m/s].
    pub c0: f64,
    /// The exponent `gamma`.
    pub gamma: f64,
}

impl Tait {
    /// Whether the exponent is water's 7 (the products' form).
    #[inline(always)]
    pub fn is_water(&self) -> bool {
        self.gamma == 7.0
    }

    /// `P / rho^2` [m^5/(kg s^2)] for `gamma = 7`: `B ((rho/rho0)^7 - 1) / rho^2`.
    #[inline(always)]
    pub fn water_pressure_over_density_squared(&self, rho: f64) -> f64 {
        let x = rho / self.rho0;
        let x3 = x * x * x;
        tait_stiffness(self.rho0, self.c0, 7.0) * (x3 * x3 * x - 1.0) / (rho * rho)
    }

    /// `P / rho^2` [m^5/(kg s^2)], with `P` from [Monaghan 2002, eq. 35].
    #[inline(always)]
    pub fn pressure_over_density_squared(&self, rho: f64) -> f64 {
        if self.is_water() {
            self.water_pressure_over_density_squared(rho)
        } else {
            tait_pressure(rho, self.rho0, self.c0, self.gamma) / (rho * rho)
        }
    }

    /// The speed of sound [m/s] for `gamma = 7`: `c0 (rho/rho0)^3`.
    #[inline(always)]
    pub fn water_sound_speed(&self, rho: f64) -> f64 {
        let x = rho / self.rho0;
        self.c0 * (x * x * x)
    }

    /// The speed of sound [m/s], [`tait_sound_speed`].
    #[inline(always)]
    pub fn sound_speed(&self, rho: f64) -> f64 {
        if self.is_water() {
            self.water_sound_speed(rho)
        } else {
            tait_sound_speed(rho, self.rho0, self.c0, self.gamma)
        }
    }
}

/// Density at which the Tait EOS gives pressure `p` (the inverse of [`tait_pressure`]).
pub fn tait_density(p: f64, rho0: f64, c0: f64, gamma: f64) -> f64 {
    rho0 * (1.0 + gamma * p / (rho0 * c0 * c0)).powf(1.0 / gamma)
}

/// The density [kg/m^3] of fluid at rest `depth` below its free surface under gravity `g`
/// [m/s^2]: the hydrostatic pressure `p = rho0 g depth` through the Tait EOS inverted,
/// [Monaghan 2002, eq. 35]: `rho = rho0 (1 + p / B)^(1/gamma)`, `B = rho0 c0^2 / gamma`.
pub fn hydrostatic_tait_density(depth: f64, g: f64, rho0: f64, c0: f64, gamma: f64) -> f64 {
    tait_density(rho0 * g * depth, rho0, c0, gamma)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tait_is_zero_at_rest_and_inverts() {
        assert_eq!(tait_pressure(1000.0, 1000.0, 20.0, 7.0), 0.0);
        let p = tait_pressure(1010.0, 1000.0, 20.0, 7.0);
        // Linearised: P ~ c0^2 (rho - rho0) for small compressions.
        assert!((p - 400.0 * 10.0).abs() / p < 0.04, "{p}");
        assert!((tait_density(p, 1000.0, 20.0, 7.0) - 1010.0).abs() < 1e-9);
        // c^2 = dP/drho.
        let e = 1e-4;
        let dpdrho = (tait_pressure(1010.0 + e, 1000.0, 20.0, 7.0)
            - tait_pressure(1010.0 - e, 1000.0, 20.0, 7.0))
            / (2.0 * e);
        let c = tait_sound_speed(1010.0, 1000.0, 20.0, 7.0);
        assert!((c * c - dpdrho).abs() / dpdrho < 1e-8);
        // The products' form for water agrees to rounding, compressed and stretched.
        let water = Tait {
            rho0: 1000.0,
            c0: 20.0,
            gamma: 7.0,
        };
        for rho in [940.0, 1000.0, 1010.0, 1300.0] {
            let (p0, c0) = (
                tait_pressure(rho, 1000.0, 20.0, 7.0),
                tait_sound_speed(rho, 1000.0, 20.0, 7.0),
            );
            let p7 = water.pressure_over_density_squared(rho) * rho * rho;
            assert!(
                (p7 - p0).abs() <= 1e-12 * p0.abs().max(1.0),
                "{rho}: {p7} {p0}"
            );
            let c7 = water.sound_speed(rho);
            assert!((c7 - c0).abs() <= 1e-14 * c0, "{rho}: {c7} {c0}");
        }
    }

    /// The closed form of the elastic energy evaluated as written (fine away from `rho0`).
    fn elastic_direct(rho: f64, rho0: f64, c0: f64, gamma: f64) -> f64 {
        let b = rho0 * c0 * c0 / gamma;
        let x = rho / rho0;
        let power = if gamma == 1.0 {
            x.ln()
        } else {
            (x.powf(gamma - 1.0) - 1.0) / (gamma - 1.0)
        };
        b / rho0 * (power + 1.0 / x - 1.0)
    }

    #[test]
    fn the_elastic_energy_is_zero_at_rest_and_its_slope_is_p_over_rho_squared() {
        let (rho0, c0) = (1000.0, 20.0);
        for gamma in [7.0, 1.0, 1.4] {
            assert_eq!(tait_elastic_energy(rho0, rho0, c0, gamma), 0.0);
            for rho in [800.0, 990.0, 1000.5, 1010.0, 1200.0] {
                // du/drho = P / rho^2, by a central difference.
                let e = 1e-3;
                let slope = (tait_elastic_energy(rho + e, rho0, c0, gamma)
                    - tait_elastic_energy(rho - e, rho0, c0, gamma))
                    / (2.0 * e);
                let want = tait_pressure(rho, rho0, c0, gamma) / (rho * rho);
                assert!(
                    (slope - want).abs() <= 1e-6 * want.abs(),
                    "gamma {gamma}, rho {rho}: du/drho {slope} against P/rho^2 {want}"
                );
                let u = tait_elastic_energy(rho, rho0, c0, gamma);
                assert!(u > 0.0, "gamma {gamma}, rho {rho}: {u}");
                let direct = elastic_direct(rho, rho0, c0, gamma);
                assert!(
                    (u - direct).abs() <= 1e-8 * direct,
                    "gamma {gamma}, rho {rho}: {u} against {direct}"
                );
            }
        }
    }

    #[test]
    fn near_rest_the_elastic_energy_is_that_of_a_linear_spring() {
        // u ~ c0^2 delta^2 / 2 for small delta = rho/rho0 - 1, to relative order delta.
        let (rho0, c0, gamma) = (1000.0, 20.0, 7.0);
        for delta in [1e-6, -1e-5, 1e-4] {
            let u = tait_elastic_energy(rho0 * (1.0 + delta), rho0, c0, gamma);
            let spring = 0.5 * c0 * c0 * delta * delta;
            assert!(
                (u - spring).abs() <= 10.0 * delta.abs() * spring,
                "delta {delta}: {u} against {spring}"
            );
        }
    }
}
