//! `resolution`, `kernel`, `gravity`, `fluid` and the terms of the fluid's equations:
//! `viscosity`, `artificial_stress`, `xsph`, `density`, `density_diffusion`.

use seawall_fluid::{DensityMode, KernelKind};

use super::Input;
use super::ctx::{R, in_range, non_negative, num, or_default, positive, vector};
use crate::defaults;
use crate::error::vec_text;
use crate::schema::{DensityChoice, DiffusionChoice, KernelChoice, ViscosityFormChoice};
use crate::settings::{FluidSettings, Sound, norm};

/// The fluid and its equations' terms, section by section.
pub(super) fn fluid(i: &Input, df: &mut Vec<(String, String)>) -> R<FluidSettings> {
    let (dp, h_factor) = resolution(i, df)?;
    let kernel = kernel(i, df);
    let gravity = gravity(i, df)?;
    let (rho0, sound, depth, gamma) = fluid_section(i, norm(&gravity), df)?;
    let (viscosity_form, alpha, beta, balsara, variable_alpha) = viscosity(i, df)?;
    let artificial_stress = artificial_stress(i, df)?;
    let xsph_eps = xsph(i, df)?;
    let density = density(i, df);
    let density_diffusion = density_diffusion(i, density, df)?;
    Ok(FluidSettings {
        dp,
        h_factor,
        kernel,
        rho0,
        sound,
        depth,
        gamma,
        viscosity_form,
        alpha,
        beta,
        balsara,
        variable_alpha,
        artificial_stress,
        xsph_eps,
        density,
        density_diffusion,
        gravity,
    })
}

/// `resolution:`: `dp` and `h_factor`.
fn resolution(i: &Input, df: &mut Vec<(String, String)>) -> R<(f64, f64)> {
    let (top, spec) = (&i.top, i.spec);
    let rc = top.key("resolution");
    let dp = positive(&rc.key("dp"), spec.resolution.dp)?;
    let h_factor = or_default(
        df,
        "resolution.h_factor",
        spec.resolution.h_factor,
        defaults::H_FACTOR,
        num,
    );
    let (lo, hi) = defaults::H_FACTOR_RANGE;
    in_range(
        &rc.key("h_factor"),
        h_factor,
        lo,
        hi,
        format_args!("a number in [{lo}, {hi}]"),
    )?;
    Ok((dp, h_factor))
}

/// `kernel:`.
fn kernel(i: &Input, df: &mut Vec<(String, String)>) -> KernelKind {
    let spec = i.spec;
    match or_default(df, "kernel", spec.kernel, defaults::KERNEL, |k| {
        kernel_name(*k).into()
    }) {
        KernelChoice::CubicSpline => KernelKind::CubicSpline,
        KernelChoice::WendlandC2 => KernelKind::WendlandC2,
        KernelChoice::Gaussian => KernelKind::Gaussian,
    }
}

/// `gravity:` (before `fluid:`: the `coef_sound` rule needs it).
fn gravity(i: &Input, df: &mut Vec<(String, String)>) -> R<Vec<f64>> {
    let (top, spec, d) = (&i.top, i.spec, i.d);
    let gravity = match &spec.gravity {
        Some(g) => vector(&top.key("gravity"), g, d)?,
        None => {
            let g = defaults::gravity(d);
            df.push(("gravity".into(), vec_text(&g)));
            g
        }
    };
    Ok(gravity)
}

/// `fluid:`: `rho0`, `c0` or its rule, `depth` and `gamma`; `g_abs` is the magnitude of
/// gravity.
fn fluid_section(
    i: &Input,
    g_abs: f64,
    df: &mut Vec<(String, String)>,
) -> R<(f64, Sound, Option<f64>, f64)> {
    let (top, spec) = (&i.top, i.spec);
    let fc = top.key("fluid");
    let fluid = spec.fluid.clone().unwrap_or(crate::schema::FluidSpec {
        rho0: None,
        c0: None,
        coef_sound: None,
        depth: None,
        gamma: None,
    });
    let rho0 = or_default(df, "fluid.rho0", fluid.rho0, defaults::RHO0, num);
    positive(&fc.key("rho0"), rho0)?;
    let sound = match (fluid.c0, fluid.coef_sound) {
        (Some(_), Some(_)) => {
            return Err(fc
                .key_token("coef_sound")
                .err("give either `c0` or `coef_sound`, not both"));
        }
        (Some(c0), None) => Sound::Given(positive(&fc.key("c0"), c0)?),
        (None, coef) => {
            let coef = or_default(df, "fluid.coef_sound", coef, defaults::COEF_SOUND, num);
            positive(&fc.key("coef_sound"), coef)?;
            if g_abs == 0.0 {
                // Point at the zero gravity when the fluid section does not exist.
                let mut c = fc.key("c0");
                if fc.node.is_none() {
                    c.at = top.key("gravity").at;
                }
                return Err(c.err(
                    "required when gravity is zero: the rule c0 = coef_sound * sqrt(|g| * depth) \
                     needs gravity",
                ));
            }
            Sound::Coef(coef)
        }
    };
    let depth = match fluid.depth {
        Some(h) => Some(positive(&fc.key("depth"), h)?),
        None => None,
    };
    let gamma = or_default(df, "fluid.gamma", fluid.gamma, defaults::GAMMA, num);
    let (lo, hi) = defaults::GAMMA_RANGE;
    in_range(
        &fc.key("gamma"),
        gamma,
        lo,
        hi,
        format_args!("a number in [{lo}, {hi}]"),
    )?;
    Ok((rho0, sound, depth, gamma))
}

/// The resolved `viscosity:` section: form, `alpha`, `beta`, Balsara's switch, variable `alpha`.
type Viscosity = (
    seawall_fluid::ViscosityForm,
    f64,
    f64,
    bool,
    Option<seawall_fluid::VariableAlpha>,
);

/// `viscosity:`: the form, `alpha`, `beta`, Balsara's switch and the variable `alpha`.
fn viscosity(i: &Input, df: &mut Vec<(String, String)>) -> R<Viscosity> {
    let (top, spec) = (&i.top, i.spec);
    let vc = top.key("viscosity");
    let (form, alpha, beta, balsara, variable) = match &spec.viscosity {
        Some(v) => (v.form, v.alpha, v.beta, v.balsara, v.variable.as_ref()),
        None => (None, None, None, None, None),
    };
    let form = or_default(df, "viscosity.form", form, defaults::VISCOSITY_FORM, |f| {
        viscosity_form_name(*f).into()
    });
    let (alpha_default, beta_default, form) = match form {
        ViscosityFormChoice::SignalVelocity => (
            defaults::ALPHA,
            defaults::BETA,
            seawall_fluid::ViscosityForm::SignalVelocity,
        ),
        ViscosityFormChoice::Monaghan1992 => (
            defaults::MONAGHAN_1992_ALPHA,
            defaults::MONAGHAN_1992_BETA,
            seawall_fluid::ViscosityForm::Monaghan1992,
        ),
    };
    let variable_alpha = match variable {
        None => {
            df.push((
                "viscosity.variable".into(),
                "off (one alpha for all)".into(),
            ));
            None
        }
        Some(va) => {
            let c = vc.key("variable");
            if alpha.is_some() {
                return Err(vc.key_token("alpha").err(
                    "with `variable`, each particle carries its own alpha between alpha_min \
                     and alpha_max: give those instead",
                ));
            }
            let lo = or_default(
                df,
                "viscosity.variable.alpha_min",
                va.alpha_min,
                defaults::VARIABLE_ALPHA_MIN,
                num,
            );
            non_negative(&c.key("alpha_min"), lo)?;
            let hi = or_default(
                df,
                "viscosity.variable.alpha_max",
                va.alpha_max,
                defaults::VARIABLE_ALPHA_MAX,
                num,
            );
            positive(&c.key("alpha_max"), hi)?;
            if lo > hi {
                // Point at whichever of the two the case wrote (alpha_max if both).
                let at = if va.alpha_max.is_some() {
                    "alpha_max"
                } else {
                    "alpha_min"
                };
                return Err(c.key(at).err(format!(
                    "expected alpha_min <= alpha_max, found alpha_min = {lo}, alpha_max = {hi}"
                )));
            }
            df.push((
                "viscosity.variable decay l".into(),
                format!(
                    "{} (tau = h / (l c), Morris & Monaghan 1997)",
                    defaults::VARIABLE_ALPHA_DECAY
                ),
            ));
            Some(seawall_fluid::VariableAlpha {
                alpha_min: lo,
                alpha_max: hi,
                decay: defaults::VARIABLE_ALPHA_DECAY,
            })
        }
    };
    let alpha = if variable_alpha.is_some() {
        alpha_default // unused: each particle carries its own
    } else {
        or_default(df, "viscosity.alpha", alpha, alpha_default, num)
    };
    non_negative(&vc.key("alpha"), alpha)?;
    let beta = or_default(df, "viscosity.beta", beta, beta_default, num);
    non_negative(&vc.key("beta"), beta)?;
    let balsara = or_default(df, "viscosity.balsara", balsara, defaults::BALSARA, |b| {
        b.to_string()
    });
    let switched = balsara || variable_alpha.is_some();
    if form == seawall_fluid::ViscosityForm::Monaghan1992 && beta > 0.0 && switched {
        return Err(vc.key("beta").err(
            "with `form: monaghan_1992`, Balsara's switch and the variable alpha scale the \
             linear term only: give beta = 0 or leave the switches off",
        ));
    }
    Ok((form, alpha, beta, balsara, variable_alpha))
}

/// The case-file name of a viscosity form.
fn viscosity_form_name(f: ViscosityFormChoice) -> &'static str {
    match f {
        ViscosityFormChoice::SignalVelocity => "signal_velocity",
        ViscosityFormChoice::Monaghan1992 => "monaghan_1992",
    }
}

/// `artificial_stress:`.
fn artificial_stress(
    i: &Input,
    df: &mut Vec<(String, String)>,
) -> R<Option<seawall_fluid::ArtificialStress>> {
    let (top, spec) = (&i.top, i.spec);
    let artificial_stress = match &spec.artificial_stress {
        None => {
            df.push(("artificial_stress".into(), "off".into()));
            None
        }
        Some(st) => {
            let c = top.key("artificial_stress");
            let epsilon = or_default(
                df,
                "artificial_stress.epsilon",
                st.epsilon,
                defaults::ARTIFICIAL_STRESS_EPSILON,
                num,
            );
            positive(&c.key("epsilon"), epsilon)?;
            let n = or_default(
                df,
                "artificial_stress.exponent",
                st.exponent,
                defaults::ARTIFICIAL_STRESS_N,
                num,
            );
            if !(n.is_finite() && (1.0..=16.0).contains(&n) && n.fract() == 0.0) {
                return Err(c
                    .key("exponent")
                    .err(format!("expected an integer in [1, 16], found {n}")));
            }
            Some(seawall_fluid::ArtificialStress {
                epsilon,
                n: n as i32,
            })
        }
    };
    Ok(artificial_stress)
}

/// `xsph:`: its `eps`.
fn xsph(i: &Input, df: &mut Vec<(String, String)>) -> R<f64> {
    let (top, spec) = (&i.top, i.spec);
    let eps = spec.xsph.as_ref().and_then(|x| x.eps);
    let xsph_eps = or_default(df, "xsph.eps", eps, defaults::XSPH_EPS, num);
    let (lo, hi) = defaults::XSPH_EPS_RANGE;
    in_range(
        &top.key("xsph").key("eps"),
        xsph_eps,
        lo,
        hi,
        format_args!("a number in [{lo}, {hi}]"),
    )?;
    Ok(xsph_eps)
}

/// `density:`.
fn density(i: &Input, df: &mut Vec<(String, String)>) -> DensityMode {
    let spec = i.spec;
    match or_default(df, "density", spec.density, defaults::DENSITY, |d| {
        match d {
            DensityChoice::Continuity => "continuity",
            DensityChoice::Summation => "summation",
        }
        .into()
    }) {
        DensityChoice::Continuity => DensityMode::Continuity,
        DensityChoice::Summation => DensityMode::Summation,
    }
}

/// `density_diffusion:`, which needs `density`.
fn density_diffusion(
    i: &Input,
    density: DensityMode,
    df: &mut Vec<(String, String)>,
) -> R<Option<seawall_fluid::DensityDiffusion>> {
    let (top, spec) = (&i.top, i.spec);
    let dc = top.key("density_diffusion");
    let (method, delta) = match &spec.density_diffusion {
        Some(d) => (d.method, d.delta),
        // With summation there is no continuity equation to diffuse.
        None if density == DensityMode::Summation => return Ok(None),
        None => (
            or_default(
                df,
                "density_diffusion.method",
                None,
                defaults::DIFFUSION_METHOD,
                |m| diffusion_name(*m).into(),
            ),
            None,
        ),
    };
    if method == DiffusionChoice::None {
        if delta.is_some() {
            return Err(dc
                .key("delta")
                .err("`method: none` has no coefficient: leave `delta` out"));
        }
        return Ok(None);
    }
    if density == DensityMode::Summation {
        return Err(dc.err(
            "density diffusion acts on the continuity equation; with `density: \
             summation` it would do nothing",
        ));
    }
    let delta = or_default(
        df,
        "density_diffusion.delta",
        delta,
        defaults::DIFFUSION_DELTA,
        num,
    );
    let (lo, hi) = defaults::DIFFUSION_DELTA_RANGE;
    if !(delta > lo && delta <= hi) {
        return Err(dc
            .key("delta")
            .err(format!("expected a number in ({lo}, {hi}], found {delta}")));
    }
    let density_diffusion = Some(seawall_fluid::DensityDiffusion {
        delta,
        hydrostatic: method == DiffusionChoice::Fourtakas,
    });
    Ok(density_diffusion)
}

/// The case-file name of a `density_diffusion.method`.
fn diffusion_name(m: DiffusionChoice) -> &'static str {
    match m {
        DiffusionChoice::MolteniColagrossi => "molteni_colagrossi",
        DiffusionChoice::Fourtakas => "fourtakas",
        DiffusionChoice::None => "none",
    }
}

/// The case-file name of a kernel.
fn kernel_name(k: KernelChoice) -> &'static str {
    match k {
        KernelChoice::CubicSpline => "cubic_spline",
        KernelChoice::WendlandC2 => "wendland_c2",
        KernelChoice::Gaussian => "gaussian",
    }
}
