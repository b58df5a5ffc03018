//! The force/torque sensor: the true contact wrench plus seeded white noise, through a
//! first-order low-pass filter, sampled once per communication step.

use nalgebra::Vector6;
use serde::{Deserialize, Serialize};

use crate::{ContactError, Rng};

/// A 6-axis wrench sensor. With `noise = 0` and `cutoff = 0` it returns the true wrench.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ForceSensor {
    /// Standard deviation of the additive white noise on each axis [N, N m].
    noise: f64,
    /// Cut-off frequency of the first-order low-pass [Hz]; 0 disables the filter.
    cutoff: f64,
    rng: Rng,
    filtered: Option<Vector6<f64>>,
}

impl ForceSensor {
    /// Errors name `sensor.noise` or `sensor.cutoff`.
    pub fn new(noise: f64, seed: u64, cutoff: f64) -> Result<Self, ContactError> {
        if !(noise.is_finite() && noise >= 0.0) {
            return Err(ContactError::invalid(
                "sensor.noise",
                noise,
                "must be finite and >= 0",
            ));
        }
        if !(cutoff.is_finite() && cutoff >= 0.0) {
            return Err(ContactError::invalid(
                "sensor.cutoff",
                cutoff,
                "must be finite and >= 0",
            ));
        }
        Ok(Self {
            noise,
            cutoff,
            rng: Rng::new(seed),
            filtered: None,
        })
    }

    /// One sample of the measured wrench after a sampling interval `dt`. The filter is the
    /// exact zero-order-hold discretisation of tau y' + y = u, tau = 1 / (2 pi f_c):
    /// y_k = y_{k-1} + (1 - exp(-dt / tau)) (u_k - y_{k-1}); it starts at its first input.
    pub fn sample(&mut self, wrench: &Vector6<f64>, dt: f64) -> Vector6<f64> {
        let mut u = *wrench;
        if self.noise > 0.0 {
            for ui in u.iter_mut() {
                *ui += self.noise * self.rng.normal();
            }
        }
        let y = match self.filtered {
            Some(prev) if self.cutoff > 0.0 => {
                let alpha = 1.0 - (-std::f64::consts::TAU * self.cutoff * dt).exp();
                prev + alpha * (u - prev)
            }
            _ => u,
        };
        self.filtered = Some(y);
        y
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ideal_sensor_is_transparent() {
        let mut s = ForceSensor::new(0.0, 1, 0.0).unwrap();
        let w = Vector6::new(1.0, -2.0, 3.5, 0.1, 0.0, -0.2);
        assert_eq!(s.sample(&w, 1e-3), w);
        assert_eq!(s.sample(&(2.0 * w), 1e-3), 2.0 * w);
    }

    /// Step response of the filter against the closed form 1 - exp(-t/tau) of the continuous
    /// first-order system, which the ZOH discretisation matches exactly at the samples.
    #[test]
    fn low_pass_step_response_matches_closed_form() {
        let (fc, dt) = (50.0, 1e-3);
        let mut s = ForceSensor::new(0.0, 1, fc).unwrap();
        s.sample(&Vector6::zeros(), dt);
        let step = Vector6::repeat(10.0);
        let tau = 1.0 / (std::f64::consts::TAU * fc);
        for k in 1..=100 {
            let y = s.sample(&step, dt);
            let expected = 10.0 * (1.0 - (-(k as f64) * dt / tau).exp());
            assert!(
                (y[2] - expected).abs() < 1e-12,
                "k={k}: {} vs {expected}",
                y[2]
            );
        }
    }

    /// Same seed, same noise; noise of the requested standard deviation; different seeds differ.
    #[test]
    fn noise_is_seeded_and_scaled() {
        let w = Vector6::zeros();
        let mut a = ForceSensor::new(0.5, 42, 0.0).unwrap();
        let mut b = ForceSensor::new(0.5, 42, 0.0).unwrap();
        let mut c = ForceSensor::new(0.5, 43, 0.0).unwrap();
        let mut sum2 = 0.0;
        let n = 20_000;
        let mut differs = false;
        for _ in 0..n {
            let (ya, yb, yc) = (a.sample(&w, 1e-3), b.sample(&w, 1e-3), c.sample(&w, 1e-3));
            assert_eq!(ya, yb);
            differs |= ya != yc;
            sum2 += ya.norm_squared();
        }
        assert!(differs);
        let std = (sum2 / (6 * n) as f64).sqrt();
        assert!((std - 0.5).abs() < 0.01, "std {std}");
    }

    #[test]
    fn rejects_bad_parameters_by_name() {
        assert!(
            ForceSensor::new(-1.0, 0, 0.0)
                .unwrap_err()
                .to_string()
                .starts_with("sensor.noise")
        );
        assert!(
            ForceSensor::new(0.0, 0, f64::INFINITY)
                .unwrap_err()
                .to_string()
                .starts_with("sensor.cutoff")
        );
    }
}
