//! Colored sensor noise as LpzRobots adds it (docs/design.md §5.1).
//!
//! Per channel, every sample: `m ← m + √τ·U(−1,1)·σ − τ·m`, and the sensor reads `x + m`, with
//! τ = 0.1. The state (RNG and the per-channel means) is serde-serializable so it is part of an FMU
//! state snapshot and a restored copy continues bit-identically.

use rand_pcg::rand_core::{RngCore, SeedableRng};
use rand_pcg::Pcg64;
use serde::{Deserialize, Serialize};

/// Time constant τ of LpzRobots' `ColorUniformNoise` as used by the paper's setup.
pub const DEFAULT_TAU: f64 = 0.1;

/// Seeded colored (low-pass filtered uniform) noise for a fixed number of channels.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct ColoredNoise {
    rng: Pcg64,
    /// Current per-channel offset `m`.
    mean: Vec<f64>,
    /// Noise amplitude σ (LpzRobots' `noise` strength).
    sigma: f64,
    tau: f64,
}

impl ColoredNoise {
    /// `channels` independent channels, amplitude `sigma`, τ = 0.1, RNG seeded from `seed`.
    pub fn new(channels: usize, sigma: f64, seed: u64) -> Self {
        Self::with_tau(channels, sigma, DEFAULT_TAU, seed)
    }

    /// Like [`ColoredNoise::new`] with an explicit τ in (0, 1].
    pub fn with_tau(channels: usize, sigma: f64, tau: f64, seed: u64) -> Self {
        Self {
            rng: Pcg64::seed_from_u64(seed),
            mean: vec![0.0; channels],
            sigma,
            tau,
        }
    }

    /// Number of channels.
    /// Checks a generator decoded from untrusted bytes: `channels` finite offsets, the
    /// amplitude `sigma`, a time constant in (0, 1].
    pub fn check(&self, channels: usize, sigma: f64) -> Result<(), String> {
        if self.mean.len() != channels
            || !self.mean.iter().all(|m| m.is_finite())
            || self.sigma != sigma
            || !(self.tau > 0.0 && self.tau <= 1.0)
        {
            return Err("the sensor-noise state is inconsistent".into());
        }
        Ok(())
    }

    pub fn channels(&self) -> usize {
        self.mean.len()
    }

    /// Current amplitude σ.
    pub fn sigma(&self) -> f64 {
        self.sigma
    }

    /// Change σ (e.g. a tunable `noise` parameter); the current offsets are kept.
    pub fn set_sigma(&mut self, sigma: f64) {
        self.sigma = sigma;
    }

    /// Current offsets without advancing.
    pub fn offsets(&self) -> &[f64] {
        &self.mean
    }

    /// Uniform sample in [−1, 1) from the top 53 bits of one `u64`; done by hand (not through a
    /// `rand` distribution) so the bits cannot change with a `rand` upgrade.
    fn uniform(&mut self) -> f64 {
        let u = (self.rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64);
        2.0 * u - 1.0
    }

    /// Advance every channel by one sample and return the new offsets. The RNG is drawn once per
    /// channel in channel order even when σ = 0, so the stream does not depend on σ.
    pub fn step(&mut self) -> &[f64] {
        let sqrt_tau = self.tau.sqrt();
        for i in 0..self.mean.len() {
            let u = self.uniform();
            let m = self.mean[i];
            self.mean[i] = m + sqrt_tau * u * self.sigma - self.tau * m;
        }
        &self.mean
    }

    /// Advance one sample and add the offsets to `values` (`values.len()` must equal `channels()`).
    pub fn apply(&mut self, values: &mut [f64]) {
        assert_eq!(
            values.len(),
            self.mean.len(),
            "ColoredNoise::apply: channel count"
        );
        self.step();
        for (v, m) in values.iter_mut().zip(&self.mean) {
            *v += *m;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn same_seed_same_bits_other_seed_differs() {
        let mut a = ColoredNoise::new(3, 0.05, 7);
        let mut b = ColoredNoise::new(3, 0.05, 7);
        let mut c = ColoredNoise::new(3, 0.05, 8);
        let mut differs = false;
        for _ in 0..100 {
            let (x, y, z) = (a.step().to_vec(), b.step().to_vec(), c.step().to_vec());
            assert_eq!(x, y);
            differs |= x != z;
        }
        assert!(differs);
    }

    #[test]
    fn zero_sigma_is_silent_and_amplitude_is_bounded() {
        let mut n = ColoredNoise::new(2, 0.0, 1);
        let mut v = [0.5, -0.25];
        n.apply(&mut v);
        assert_eq!(v, [0.5, -0.25]);
        // Stationary bound: |m| ≤ √τ·σ/τ = σ/√τ; the empirical std is about σ·√(τ/3)/√(2τ−τ²).
        let mut n = ColoredNoise::new(1, 0.05, 3);
        let (mut s2, k) = (0.0, 20000);
        for _ in 0..k {
            let m = n.step()[0];
            assert!(m.abs() <= 0.05 / 0.1f64.sqrt() + 1e-12);
            s2 += m * m;
        }
        let std = (s2 / k as f64).sqrt();
        let expected = 0.05 * (0.1f64 / 3.0).sqrt() / (0.2f64 - 0.01).sqrt();
        assert!(
            (std / expected - 1.0).abs() < 0.15,
            "std {std} vs {expected}"
        );
    }
}
