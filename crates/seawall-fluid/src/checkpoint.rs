//! The fluid state as bytes, enough to continue a run bit for bit: step, time, time step,
//! every particle field in storage order, and the rates the next leapfrog kick uses.
//!
//! Layout (little endian): magic `SEAWALLCKPT\0`, format version `u32`, dimension `u32`,
//! settings hash `u64`, particle count `u64`, step `u64`, time, dt, dt floor (`f64`), then
//! the particle mass (`f64`, one for all since version 3), positions, velocities,
//! densities, ids (`u32`), accelerations, density rates, XSPH corrections, then (since
//! version 2) the variable viscosity `alpha` and the viscosity switches (Balsara's `f` and
//! `d alpha/dt` per particle), each as a count `u64` (0 when the run has none) and that
//! many values, then the caller's extra bytes (length-prefixed), then an FNV-1a checksum
//! `u64` of everything before it. [`write`] streams it to the caller's writer (its file)
//! and [`read`] from the caller's reader, without a copy of the state in memory.

use std::io::{self, Read, Write};

use crate::particles::Particles;
use crate::scheme::{Rates, Switch};
use crate::{FluidParams, Simulation, Vector};

const MAGIC: &[u8; 12] = b"SEAWALLCKPT\0";
/// Version of the layout above; bump it when the layout changes.
pub const FORMAT_VERSION: u32 = 3;

/// Why a checkpoint was refused.
#[derive(Clone, Debug, PartialEq)]
pub enum CheckpointError {
    /// The bytes do not start with the checkpoint magic.
    NotACheckpoint,
    /// Written by another format version.
    Version {
        /// The version found.
        found: u32,
    },
    /// Written by a case of another dimension.
    Dimension {
        /// The dimension found.
        found: u32,
    },
    /// Written by a run with other settings.
    OtherSettings,
    /// The file ends early or its checksum does not match.
    Corrupt,
}

impl std::fmt::Display for CheckpointError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::NotACheckpoint => write!(f, "not a seawall checkpoint"),
            Self::Version { found } => {
                write!(
                    f,
                    "checkpoint format version {found}, this seawall reads version {FORMAT_VERSION}"
                )
            }
            Self::Dimension { found } => write!(f, "checkpoint of a {found}D run"),
            Self::OtherSettings => write!(
                f,
                "checkpoint of a run with other settings (another case, or the case was changed)"
            ),
            Self::Corrupt => write!(f, "checkpoint truncated or corrupt (checksum mismatch)"),
        }
    }
}

impl std::error::Error for CheckpointError {}

/// FNV-1a, 64 bit.
pub fn fnv1a(bytes: &[u8]) -> u64 {
    fnv1a_continue(0xcbf2_9ce4_8422_2325, bytes)
}

/// FNV-1a, 64 bit, continuing from the hash `h` of the bytes before.
pub fn fnv1a_continue(h: u64, bytes: &[u8]) -> u64 {
    bytes.iter().fold(h, |h, &b| {
        (h ^ b as u64).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// A writer that passes the bytes on and keeps their FNV-1a hash.
struct Hashing<W> {
    inner: W,
    hash: u64,
}

impl<W: Write> Write for Hashing<W> {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        let n = self.inner.write(buf)?;
        self.hash = fnv1a_continue(self.hash, &buf[..n]);
        Ok(n)
    }

    fn flush(&mut self) -> io::Result<()> {
        self.inner.flush()
    }
}

/// Write the checkpoint of `sim` with the caller's `settings_hash` and `extra` bytes to
/// `w`, field by field (a buffered writer on the file: the state is not copied in memory).
pub fn write<const D: usize>(
    w: &mut impl Write,
    sim: &Simulation<D>,
    settings_hash: u64,
    extra: &[u8],
) -> io::Result<()> {
    // Every field by name, so that a new one does not compile until the layout has it (or
    // says why not: the rest of the rates are evaluated anew after a restart).
    let Particles {
        x,
        v,
        rho,
        mass,
        id,
        alpha,
    } = &sim.particles;
    let Rates {
        acc,
        drho,
        xsph,
        switch,
        signal: _,
        p_rho2: _,
        alpha_eff: _,
    } = &sim.rates;
    let n = x.len();
    let mut out = Hashing {
        inner: &mut *w,
        hash: fnv1a(&[]),
    };
    out.write_all(MAGIC)?;
    out.write_all(&FORMAT_VERSION.to_le_bytes())?;
    out.write_all(&(D as u32).to_le_bytes())?;
    out.write_all(&settings_hash.to_le_bytes())?;
    out.write_all(&(n as u64).to_le_bytes())?;
    out.write_all(&sim.step.to_le_bytes())?;
    for t in [sim.time, sim.dt, sim.dt_floor, *mass] {
        out.write_all(&t.to_le_bytes())?;
    }
    let vectors = |out: &mut Hashing<_>, a: &[Vector<D>]| {
        a.iter()
            .flat_map(|v| v.iter())
            .try_for_each(|c| out.write_all(&c.to_le_bytes()))
    };
    let scalars = |out: &mut Hashing<_>, a: &[f64]| {
        a.iter().try_for_each(|c| out.write_all(&c.to_le_bytes()))
    };
    vectors(&mut out, x)?;
    vectors(&mut out, v)?;
    scalars(&mut out, rho)?;
    id.iter()
        .try_for_each(|i| out.write_all(&i.to_le_bytes()))?;
    vectors(&mut out, acc)?;
    scalars(&mut out, drho)?;
    // With XSPH off there are no corrections: zeros, so that the format does not change.
    if xsph.is_empty() {
        let zero = 0.0f64.to_le_bytes();
        (0..n * D).try_for_each(|_| out.write_all(&zero))?;
    } else {
        vectors(&mut out, xsph)?;
    }
    out.write_all(&(alpha.len() as u64).to_le_bytes())?;
    scalars(&mut out, alpha)?;
    out.write_all(&(switch.len() as u64).to_le_bytes())?;
    for s in switch {
        scalars(&mut out, &[s.balsara, s.dalpha])?;
    }
    out.write_all(&(extra.len() as u64).to_le_bytes())?;
    out.write_all(extra)?;
    let sum = out.hash;
    w.write_all(&sum.to_le_bytes())
}

/// A reader of the checkpoint that keeps the FNV-1a hash of what it has read; running
/// past the end is [`CheckpointError::Corrupt`].
struct Reader<R> {
    inner: R,
    hash: u64,
}

impl<R: Read> Reader<R> {
    /// Fill `b` from the checkpoint and hash it.
    fn fill(&mut self, b: &mut [u8]) -> Result<(), CheckpointError> {
        self.inner
            .read_exact(b)
            .map_err(|_| CheckpointError::Corrupt)?;
        self.hash = fnv1a_continue(self.hash, b);
        Ok(())
    }
    fn bytes<const N: usize>(&mut self) -> Result<[u8; N], CheckpointError> {
        let mut b = [0; N];
        self.fill(&mut b)?;
        Ok(b)
    }
    fn vec(&mut self, n: usize) -> Result<Vec<u8>, CheckpointError> {
        let mut b = vec![0; n];
        self.fill(&mut b)?;
        Ok(b)
    }
    fn u32(&mut self) -> Result<u32, CheckpointError> {
        Ok(u32::from_le_bytes(self.bytes()?))
    }
    fn u64(&mut self) -> Result<u64, CheckpointError> {
        Ok(u64::from_le_bytes(self.bytes()?))
    }
    fn f64(&mut self) -> Result<f64, CheckpointError> {
        Ok(f64::from_bits(self.u64()?))
    }
    fn scalars(&mut self, n: usize) -> Result<Vec<f64>, CheckpointError> {
        (0..n).map(|_| self.f64()).collect()
    }
    fn vectors<const D: usize>(&mut self, n: usize) -> Result<Vec<Vector<D>>, CheckpointError> {
        (0..n)
            .map(|_| {
                let mut v = Vector::<D>::zeros();
                for c in v.iter_mut() {
                    *c = self.f64()?;
                }
                Ok(v)
            })
            .collect()
    }
}

/// Decode the checkpoint `bytes` written by [`write`]: [`read`] over a slice.
pub fn decode<const D: usize>(
    bytes: &[u8],
    params: FluidParams<D>,
    settings_hash: u64,
) -> Result<(Simulation<D>, Vec<u8>), CheckpointError> {
    read(&mut &bytes[..], bytes.len() as u64, params, settings_hash)
}

/// Read a checkpoint of `len` bytes written by [`write`] for a run with `params` and
/// `settings_hash` from `r` (a buffered reader on its file: the file is not held in memory
/// beside the state it decodes to). Returns the simulation, ready to take its next step,
/// and the caller's extra bytes; the checksum is checked at the end.
pub fn read<const D: usize>(
    r: &mut impl Read,
    len: u64,
    params: FluidParams<D>,
    settings_hash: u64,
) -> Result<(Simulation<D>, Vec<u8>), CheckpointError> {
    let mut rd = Reader {
        inner: r,
        hash: fnv1a(&[]),
    };
    if rd.bytes::<12>().ok().as_ref() != Some(MAGIC) {
        return Err(CheckpointError::NotACheckpoint);
    }
    let version = rd.u32()?;
    if version != FORMAT_VERSION {
        return Err(CheckpointError::Version { found: version });
    }
    let dim = rd.u32()?;
    if dim as usize != D {
        return Err(CheckpointError::Dimension { found: dim });
    }
    if rd.u64()? != settings_hash {
        return Err(CheckpointError::OtherSettings);
    }
    let n = usize::try_from(rd.u64()?).map_err(|_| CheckpointError::Corrupt)?;
    // Every particle takes at least this many bytes: refuse absurd counts before allocating.
    if (n as u64).saturating_mul(8 * (4 * D as u64 + 2) + 4) > len {
        return Err(CheckpointError::Corrupt);
    }
    let step = rd.u64()?;
    let (time, dt, dt_floor, mass) = (rd.f64()?, rd.f64()?, rd.f64()?, rd.f64()?);
    let x = rd.vectors::<D>(n)?;
    let v = rd.vectors::<D>(n)?;
    let rho = rd.scalars(n)?;
    let id = (0..n).map(|_| rd.u32()).collect::<Result<Vec<_>, _>>()?;
    let acc = rd.vectors::<D>(n)?;
    let drho = rd.scalars(n)?;
    let xsph = rd.vectors::<D>(n)?;
    // Optional per-particle arrays: none, or one entry per particle.
    let count = |rd: &mut Reader<_>| -> Result<usize, CheckpointError> {
        match rd.u64()? {
            0 => Ok(0),
            c if c == n as u64 => Ok(n),
            _ => Err(CheckpointError::Corrupt),
        }
    };
    let alpha_n = count(&mut rd)?;
    let alpha = rd.scalars(alpha_n)?;
    let switch_n = count(&mut rd)?;
    let switch = (0..switch_n)
        .map(|_| {
            Ok(Switch {
                balsara: rd.f64()?,
                dalpha: rd.f64()?,
            })
        })
        .collect::<Result<Vec<_>, _>>()?;
    let extra_len = rd.u64()?;
    if extra_len > len {
        return Err(CheckpointError::Corrupt);
    }
    let extra = rd.vec(extra_len as usize)?;
    let sum = rd.hash;
    // The checksum, and nothing after it.
    if u64::from_le_bytes(rd.bytes()?) != sum || rd.inner.read(&mut [0]).ok() != Some(0) {
        return Err(CheckpointError::Corrupt);
    }
    if (alpha_n > 0) != params.variable_alpha.is_some()
        || (switch_n > 0) != params.per_particle_alpha()
    {
        return Err(CheckpointError::OtherSettings);
    }
    let particles = Particles {
        x,
        v,
        rho,
        mass,
        id,
        alpha,
    };
    let sim = Simulation::restore(
        params,
        particles,
        [acc, xsph],
        drho,
        switch,
        (step, time, dt, dt_floor),
    );
    Ok((sim, extra))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::NoExternalForces;

    /// The checkpoint bytes of `sim`.
    fn encode<const D: usize>(sim: &Simulation<D>, hash: u64, extra: &[u8]) -> Vec<u8> {
        let mut bytes = Vec::new();
        write(&mut bytes, sim, hash, extra).unwrap();
        bytes
    }

    fn sim() -> Simulation<2> {
        let params = FluidParams {
            xsph_eps: 0.5,
            gravity: [0.0, -9.81],
            ..FluidParams::test_water()
        };
        let x: Vec<_> = (0..400)
            .map(|i| Vector::<2>::new((i % 20) as f64 * 0.01, (i / 20) as f64 * 0.01))
            .collect();
        let v = x.iter().map(|p| Vector::<2>::new(-p[1], p[0])).collect();
        Simulation::new(params, Particles::new(x, v, 1000.0, 0.1))
    }

    #[test]
    fn a_restarted_run_is_bit_identical_to_an_uninterrupted_one() {
        let mut straight = sim();
        for _ in 0..40 {
            straight.step(&mut NoExternalForces).unwrap();
        }
        let mut first = sim();
        for _ in 0..20 {
            first.step(&mut NoExternalForces).unwrap();
        }
        let bytes = encode(&first, 42, b"extra");
        let (mut second, extra) = decode::<2>(&bytes, first.params.clone(), 42).unwrap();
        assert_eq!(extra, b"extra");
        for _ in 0..20 {
            second.step(&mut NoExternalForces).unwrap();
        }
        assert_eq!(
            (second.step, second.time.to_bits(), second.dt.to_bits()),
            (
                straight.step,
                straight.time.to_bits(),
                straight.dt.to_bits()
            )
        );
        assert_eq!(second.particles.x, straight.particles.x);
        assert_eq!(second.particles.v, straight.particles.v);
        assert_eq!(second.particles.rho, straight.particles.rho);
        assert_eq!(second.particles.id, straight.particles.id);
    }

    #[test]
    fn a_restart_with_the_viscosity_switches_and_artificial_stress_is_bit_identical() {
        let with_terms = || {
            let mut s = sim();
            s.params.balsara = true;
            s.params.variable_alpha = Some(crate::VariableAlpha {
                alpha_min: 0.1,
                alpha_max: 1.0,
                decay: 0.2,
            });
            s.params.artificial_stress = Some(crate::ArtificialStress { epsilon: 0.2, n: 4 });
            // Squeezed as well as spun, so that alpha rises.
            let mut particles = s.particles.clone();
            for (v, x) in particles.v.iter_mut().zip(&particles.x) {
                let d = x - Vector::<2>::new(0.1, 0.1);
                *v = Vector::<2>::new(-d[1] - d[0], d[0] - d[1]);
            }
            Simulation::new(s.params.clone(), particles)
        };
        for integrator in [
            crate::IntegratorKind::Leapfrog,
            crate::IntegratorKind::PredictorCorrector,
        ] {
            let start = || {
                let mut s = with_terms();
                s.params.integrator = integrator;
                s
            };
            let mut straight = start();
            for _ in 0..40 {
                straight.step(&mut NoExternalForces).unwrap();
            }
            let mut first = start();
            for _ in 0..20 {
                first.step(&mut NoExternalForces).unwrap();
            }
            let bytes = encode(&first, 42, &[]);
            let (mut second, _) = decode::<2>(&bytes, first.params.clone(), 42).unwrap();
            for _ in 0..20 {
                second.step(&mut NoExternalForces).unwrap();
            }
            assert_eq!(second.time.to_bits(), straight.time.to_bits());
            assert_eq!(second.particles.x, straight.particles.x, "{integrator:?}");
            assert_eq!(second.particles.v, straight.particles.v);
            assert_eq!(second.particles.rho, straight.particles.rho);
            assert_eq!(second.particles.alpha, straight.particles.alpha);
            assert_eq!(second.rates.switch, straight.rates.switch);
            // The alphas did change: the test is not vacuous.
            assert!(straight.particles.alpha.iter().any(|&a| a > 0.1 + 1e-6));
            // A run without the variable alpha does not read this checkpoint.
            let mut other = first.params.clone();
            other.variable_alpha = None;
            assert_eq!(
                decode::<2>(&bytes, other, 42).err(),
                Some(CheckpointError::OtherSettings)
            );
        }
    }

    #[test]
    fn bad_checkpoints_are_refused_with_the_reason() {
        let s = sim();
        let bytes = encode(&s, 7, &[]);
        let p = || s.params.clone();
        assert_eq!(
            decode::<2>(&bytes[..bytes.len() - 1], p(), 7).err(),
            Some(CheckpointError::Corrupt)
        );
        assert_eq!(
            decode::<2>(&bytes[..100], p(), 7).err(),
            Some(CheckpointError::Corrupt)
        );
        assert_eq!(
            decode::<2>(&bytes, p(), 8).err(),
            Some(CheckpointError::OtherSettings)
        );
        assert_eq!(
            decode::<2>(b"hello", p(), 7).err(),
            Some(CheckpointError::NotACheckpoint)
        );
        let mut other = bytes.clone();
        other[12] = 9;
        assert_eq!(
            decode::<2>(&other, p(), 7).err(),
            Some(CheckpointError::Version { found: 9 })
        );
        let mut longer = bytes.clone();
        longer.push(0);
        assert_eq!(
            decode::<2>(&longer, p(), 7).err(),
            Some(CheckpointError::Corrupt)
        );
        let mut flipped = bytes.clone();
        let mid = flipped.len() / 2;
        flipped[mid] ^= 1;
        assert_eq!(
            decode::<2>(&flipped, p(), 7).err(),
            Some(CheckpointError::Corrupt)
        );
        let p3 = FluidParams::<3>::test_water();
        assert_eq!(
            decode::<3>(&bytes, p3, 7).err(),
            Some(CheckpointError::Dimension { found: 2 })
        );
    }
}
