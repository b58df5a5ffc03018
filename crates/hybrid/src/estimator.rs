//! On-line contact-stiffness estimator for the n law (beyond the paper, which only cites
//! estimators): recursive least squares with exponential forgetting, one per DoF.
//!
//! Contact model (our sign convention, a passive spring-damper): `F_env = K (x_s - x) - D x'`,
//! so K > 0 and D > 0 for a physical surface whatever side it is on (pressing down on a floor:
//! x < x_s, F_env > 0). To condition the regression the position is taken relative to the
//! position x_c at contact onset: `F_env = -K (x - x_c) + K (x_s - x_c) - D x'`, i.e.
//! `F = phi^T theta`, `phi = [-(x - x_c), 1, -x']`, `theta = [K, K (x_s - x_c), D]`.
//! - contact detection: |F_env| > f_on enters contact, |F_env| < f_off leaves it (hysteresis);
//!   at each onset the covariance is reset to P0 and theta warm-starts from the held K;
//! - no update out of contact: the estimate is held;
//! - anti-windup: the covariance is scaled down whenever a diagonal element exceeds P0's
//!   (forgetting with poor excitation would otherwise blow it up);
//! - the output is clamped to \[k_lo, k_hi\].

use nalgebra::{Matrix3, Vector3};
use serde::{Deserialize, Serialize};

/// Settings of one DoF's estimator.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EstimatorSettings {
    /// Forgetting factor lambda in (0, 1].
    pub lambda: f64,
    /// Contact-on threshold on |F_env|.
    pub f_on: f64,
    /// Contact-off threshold on |F_env| (<= f_on).
    pub f_off: f64,
    /// Initial / maximal covariance diagonal.
    pub p0: Vector3<f64>,
    /// Output bounds.
    pub k_lo: f64,
    /// See `k_lo`.
    pub k_hi: f64,
}

/// Recursive least squares on the contact model of one DoF.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct StiffnessEstimator {
    theta: Vector3<f64>,
    p: Matrix3<f64>,
    x_c: f64,
    in_contact: bool,
    k_hat: f64,
}

impl StiffnessEstimator {
    /// An estimator holding `k_init` until the first contact.
    pub fn new(k_init: f64) -> Self {
        StiffnessEstimator {
            theta: Vector3::new(k_init, 0.0, 0.0),
            p: Matrix3::zeros(),
            x_c: 0.0,
            in_contact: false,
            k_hat: k_init,
        }
    }

    /// The estimate (clamped).
    pub fn k_hat(&self) -> f64 {
        self.k_hat
    }

    /// Whether the DoF is detected in contact.
    pub fn in_contact(&self) -> bool {
        self.in_contact
    }

    /// Estimated damping D (diagnostic).
    pub fn d_hat(&self) -> f64 {
        self.theta[2]
    }

    /// One sample: position x, velocity dx, measured F_env.
    pub fn update(&mut self, x: f64, dx: f64, f: f64, s: &EstimatorSettings) -> f64 {
        if !self.in_contact {
            if f.abs() > s.f_on {
                self.in_contact = true;
                self.x_c = x;
                self.p = Matrix3::from_diagonal(&s.p0);
                self.theta = Vector3::new(self.k_hat, f + self.theta[2] * dx, self.theta[2]);
            } else {
                return self.k_hat;
            }
        } else if f.abs() < s.f_off {
            self.in_contact = false;
            return self.k_hat;
        }
        let phi = Vector3::new(-(x - self.x_c), 1.0, -dx);
        let pphi = self.p * phi;
        let den = s.lambda + phi.dot(&pphi);
        let gain = pphi / den;
        let err = f - phi.dot(&self.theta);
        let theta = self.theta + gain * err;
        let mut p = (self.p - gain * pphi.transpose()) / s.lambda;
        p = (p + p.transpose()) * 0.5;
        let mut scale = 1.0f64;
        for i in 0..3 {
            if p[(i, i)] > s.p0[i] {
                scale = scale.min(s.p0[i] / p[(i, i)]);
            }
        }
        if scale < 1.0 {
            p *= scale;
        }
        p.apply(|v| *v = crate::zoh::flush(*v));
        if theta.iter().all(|v| v.is_finite()) && p.iter().all(|v| v.is_finite()) {
            self.theta = theta;
            self.p = p;
        } else {
            // numerically lost: restart from the held estimate
            self.p = Matrix3::from_diagonal(&s.p0);
        }
        self.k_hat = self.theta[0].clamp(s.k_lo, s.k_hi);
        self.k_hat
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Tiny deterministic PRNG (xorshift64*) and Box-Muller normal samples.
    struct Rng(u64);
    impl Rng {
        fn uniform(&mut self) -> f64 {
            self.0 ^= self.0 >> 12;
            self.0 ^= self.0 << 25;
            self.0 ^= self.0 >> 27;
            ((self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 + 0.5) / (1u64 << 53) as f64
        }
        fn normal(&mut self) -> f64 {
            let (u1, u2) = (self.uniform(), self.uniform());
            (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
        }
    }

    fn settings() -> EstimatorSettings {
        let p = crate::Params::default();
        EstimatorSettings {
            lambda: p.est_lambda,
            f_on: p.est_f_on[2],
            f_off: p.est_f_off[2],
            p0: p.est_p0,
            k_lo: p.est_k_lo,
            k_hi: p.est_k_hi,
        }
    }

    /// Reference: the true K of a synthetic spring-damper contact (K = 2000 N/m, D = 30 N s/m,
    /// surface at 0.4 m), penetration 5 mm +- 3 mm at 1.3 Hz, force noise sigma = 0.5 N
    /// (seeded); the estimate is within 2 % after 3 s and stays there; out of contact it is held.
    #[test]
    fn converges_and_holds() {
        let (k, d, xs) = (2000.0, 30.0, 0.4);
        let s = settings();
        let mut est = StiffnessEstimator::new(0.0);
        let mut rng = Rng(0x1234_5678_9abc_def1);
        let dt = 1e-3;
        let w = 2.0 * std::f64::consts::PI * 1.3;
        // approach from free space
        for i in 0..200 {
            let x = xs + 0.01 - 0.01 * i as f64 / 200.0;
            est.update(x, -0.05, 0.0 + 0.1 * rng.normal(), &s);
        }
        assert!(!est.in_contact());
        let mut worst_after_3s = 0.0f64;
        for i in 0..6000 {
            let t = i as f64 * dt;
            let pen = 0.005 * (1.0 - (-t / 0.05).exp()) + 0.003 * (w * t).sin();
            let dpen = 0.005 / 0.05 * (-t / 0.05).exp() + 0.003 * w * (w * t).cos();
            let x = xs - pen;
            let dx = -dpen;
            let f = k * (xs - x) - d * dx + 0.5 * rng.normal();
            let kh = est.update(x, dx, f, &s);
            if t >= 3.0 {
                worst_after_3s = worst_after_3s.max((kh - k).abs() / k);
            }
        }
        assert!(est.in_contact());
        println!("worst relative error of K_hat after 3 s: {worst_after_3s:.2e}");
        assert!(worst_after_3s < 0.02, "relative error {worst_after_3s}");
        let held = est.k_hat();
        // leave contact: force below f_off; estimate held exactly for 2 s
        for i in 0..2000 {
            let x = xs + 0.001 * i as f64;
            assert_eq!(
                est.update(x, 0.1, 0.3 * rng.normal().clamp(-1.0, 1.0) * 0.5, &s),
                held
            );
        }
        assert!(!est.in_contact());
    }

    /// Bounded output and no windup without excitation (constant contact).
    #[test]
    fn bounded_without_excitation() {
        let mut s = settings();
        s.k_hi = 5000.0;
        let mut est = StiffnessEstimator::new(100.0);
        for _ in 0..20_000 {
            est.update(0.3, 0.0, 10.0, &s);
        }
        assert!(est.k_hat().is_finite() && est.k_hat() <= 5000.0 && est.k_hat() >= 0.0);
        assert!(est.p.iter().all(|v| v.is_finite()));
        for i in 0..3 {
            assert!(est.p[(i, i)] <= s.p0[i] * (1.0 + 1e-12));
        }
    }
}
