//! Piecewise-linear stiffness profile K(s), s being time or the TCP's x position.

use serde::{Deserialize, Serialize};

use crate::ContactError;

/// The most breakpoints a profile holds (the FMU's `env.s[1..16]`, `env.K[1..16]`).
pub const MAX_POINTS: usize = 16;

/// K(s) through the breakpoints (s_j, K_j), j < `points`: linear between breakpoints, constant
/// beyond the first and the last. Abscissas are non-decreasing; two equal abscissas make a
/// step, and the profile is right-continuous there (K(s_j) is the later value).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct StiffnessProfile {
    points: usize,
    s: [f64; MAX_POINTS],
    k: [f64; MAX_POINTS],
}

impl StiffnessProfile {
    /// A constant stiffness.
    pub fn constant(k: f64) -> Result<Self, ContactError> {
        Self::new(&[0.0], &[k])
    }

    /// The profile through `(s[j], k[j])`; errors name `env.points`, `env.s[j]` or `env.K[j]`
    /// (1-based, as the FMU variables).
    pub fn new(s: &[f64], k: &[f64]) -> Result<Self, ContactError> {
        let points = s.len();
        if points == 0 || points > MAX_POINTS || k.len() != points {
            return Err(ContactError::invalid(
                "env.points",
                points as f64,
                "a profile needs 1 to 16 breakpoints, with as many K as s values",
            ));
        }
        let mut profile = Self {
            points,
            s: [0.0; MAX_POINTS],
            k: [0.0; MAX_POINTS],
        };
        profile.s[..points].copy_from_slice(s);
        profile.k[..points].copy_from_slice(k);
        for j in 0..points {
            let (sj, kj) = (s[j], k[j]);
            if !sj.is_finite() {
                return Err(ContactError::invalid(
                    format!("env.s[{}]", j + 1),
                    sj,
                    "not finite",
                ));
            }
            if j > 0 && sj < s[j - 1] {
                return Err(ContactError::invalid(
                    format!("env.s[{}]", j + 1),
                    sj,
                    "breakpoints must be non-decreasing",
                ));
            }
            if !(kj.is_finite() && kj >= 0.0) {
                return Err(ContactError::invalid(
                    format!("env.K[{}]", j + 1),
                    kj,
                    "stiffness must be finite and >= 0",
                ));
            }
        }
        Ok(profile)
    }

    /// Number of breakpoints in use.
    pub fn points(&self) -> usize {
        self.points
    }

    /// K(s).
    pub fn stiffness(&self, s: f64) -> f64 {
        let (s_pts, k_pts) = (&self.s[..self.points], &self.k[..self.points]);
        // Last breakpoint at or before s (right-continuous at steps).
        let Some(j) = s_pts.iter().rposition(|&sj| sj <= s) else {
            return k_pts[0];
        };
        if j + 1 == self.points {
            return k_pts[j];
        }
        let w = (s - s_pts[j]) / (s_pts[j + 1] - s_pts[j]);
        k_pts[j] + w * (k_pts[j + 1] - k_pts[j])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The defining values of a piecewise-linear function: breakpoints, midpoints, ends.
    #[test]
    fn interpolates_holds_and_steps() {
        let p =
            StiffnessProfile::new(&[1.0, 2.0, 2.0, 4.0], &[3000.0, 1000.0, 500.0, 100.0]).unwrap();
        assert_eq!(p.stiffness(-5.0), 3000.0);
        assert_eq!(p.stiffness(1.0), 3000.0);
        assert_eq!(p.stiffness(1.5), 2000.0);
        assert!(
            (p.stiffness(1.999_999) - 1000.002).abs() < 1e-9,
            "just before the step"
        );
        assert_eq!(p.stiffness(2.0), 500.0, "right-continuous at a step");
        assert_eq!(p.stiffness(3.0), 300.0);
        assert_eq!(p.stiffness(4.0), 100.0);
        assert_eq!(p.stiffness(1e9), 100.0);
        assert_eq!(
            StiffnessProfile::constant(42.0).unwrap().stiffness(7.0),
            42.0
        );
    }

    #[test]
    fn rejects_bad_breakpoints_by_name() {
        let e = StiffnessProfile::new(&[0.0, 2.0, 1.0], &[1.0, 1.0, 1.0]).unwrap_err();
        assert!(e.to_string().starts_with("env.s[3] = 1"), "{e}");
        let e = StiffnessProfile::new(&[0.0, 1.0], &[1.0, -2.0]).unwrap_err();
        assert!(e.to_string().starts_with("env.K[2] = -2"), "{e}");
        let e = StiffnessProfile::new(&[0.0, f64::NAN], &[1.0, 1.0]).unwrap_err();
        assert!(e.to_string().starts_with("env.s[2] = NaN"), "{e}");
        assert!(StiffnessProfile::new(&[], &[]).is_err());
        assert!(StiffnessProfile::new(&[0.0; 17], &[1.0; 17]).is_err());
    }

    proptest::proptest! {
        /// Between two breakpoints K(s) stays within their values (no overshoot), and the
        /// profile is continuous where the abscissas are distinct.
        #[test]
        fn bounded_and_continuous(k in proptest::collection::vec(0.0..5000.0f64, 2..16), s in 0.0..1.0f64) {
            let xs: Vec<f64> = (0..k.len()).map(|j| j as f64).collect();
            let p = StiffnessProfile::new(&xs, &k).unwrap();
            let x = s * (k.len() - 1) as f64;
            let j = (x.floor() as usize).min(k.len() - 2);
            let v = p.stiffness(x);
            proptest::prop_assert!(v >= k[j].min(k[j + 1]) - 1e-9 && v <= k[j].max(k[j + 1]) + 1e-9);
            let h = 1e-9;
            proptest::prop_assert!((p.stiffness(x + h) - v).abs() <= 5000.0 * h * 2.0 + 1e-9);
        }
    }
}
