//! Exact zero-order-hold discretisation of the target impedance (eq. 1)
//! `M e'' + D e' + K e = F`, shared by the admittance virtual state (eq. 8) and the ideal
//! reference x_ref (eq. 20).
//!
//! With F held constant over a tick of length h, the state s = (e, e') evolves exactly as
//! `s(t+h) = s_ss + Phi (s(t) - s_ss)`, `s_ss = (F/K, 0)`, `Phi = exp(A h)`,
//! `A = [[0, 1], [-K/M, -D/M]]`. Phi is computed in closed form for 2x2 matrices:
//! `exp(A h) = e^{sigma h} (c I + s (A - sigma I))`, sigma = tr(A)/2, q = sigma^2 - det(A),
//! c = cosh(sqrt(q) h), s = sinh(sqrt(q) h)/sqrt(q) (cos/sin for q < 0, a Taylor series near
//! q h^2 = 0, which covers the critically damped hd = 1 of the paper exactly).
//! Unconditionally stable (|eig(Phi)| = e^{Re(lambda) h} < 1 for M, D, K > 0) and exact.

use serde::{Deserialize, Serialize};

/// `exp(A h)` of `A = [[0, 1], [-k/m, -d/m]]`, row-major.
pub fn second_order_phi(m: f64, d: f64, k: f64, h: f64) -> [[f64; 2]; 2] {
    let a10 = -k / m;
    let a11 = -d / m;
    let sigma = 0.5 * a11;
    let det = -a10; // det(A) = 0*a11 - 1*a10
    let q = sigma * sigma - det;
    let x = q * h * h;
    let (c, s) = if x.abs() < 1e-3 {
        // cosh(sqrt(x)) and sinh(sqrt(x))/sqrt(x) by their series (error < x^4/40320).
        let c = 1.0 + x / 2.0 + x * x / 24.0 + x * x * x / 720.0;
        let s = h * (1.0 + x / 6.0 + x * x / 120.0 + x * x * x / 5040.0);
        (c, s)
    } else if q > 0.0 {
        let r = q.sqrt();
        ((r * h).cosh(), (r * h).sinh() / r)
    } else {
        let r = (-q).sqrt();
        ((r * h).cos(), (r * h).sin() / r)
    };
    let g = (sigma * h).exp();
    // B = A - sigma I = [[-sigma, 1], [a10, a11 - sigma]]
    [
        [g * (c - s * sigma), g * s],
        [g * s * a10, g * (c + s * (a11 - sigma))],
    ]
}

/// Cached discretisation of one DoF of eq. 1; recomputed only when (m, d, k, h) change.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Zoh2 {
    key: [f64; 4],
    phi: [[f64; 2]; 2],
    /// Cache of `exp(-lambda h)` for [`Zoh2::first_order`]: (lambda, h, decay).
    first: [f64; 3],
}

impl Default for Zoh2 {
    fn default() -> Self {
        Zoh2 {
            key: [0.0; 4], // m = 0 never matches (Md > 0): recomputed at first use
            phi: [[1.0, 0.0], [0.0, 1.0]],
            first: [0.0, 0.0, 1.0],
        }
    }
}

impl Zoh2 {
    /// Updates the cache for the given coefficients and tick.
    pub fn update(&mut self, m: f64, d: f64, k: f64, h: f64) {
        let key = [m, d, k, h];
        if key != self.key {
            self.key = key;
            self.phi = second_order_phi(m, d, k, h);
        }
    }

    /// [`first_order_step`] with `exp(-lambda h)` cached.
    pub fn first_order(&mut self, y: f64, u: f64, lambda: f64, h: f64) -> f64 {
        if self.first[0] != lambda || self.first[1] != h {
            self.first = [lambda, h, (-lambda * h).exp()];
        }
        let yss = u / lambda;
        flush(yss + self.first[2] * (y - yss))
    }

    /// One exact step of `m e'' + d e' + k e = f` with f constant over the tick
    /// (coefficients as last given to [`Zoh2::update`]).
    pub fn step(&self, e: f64, de: f64, f: f64) -> (f64, f64) {
        let k = self.key[2];
        let ess = f / k;
        let y0 = e - ess;
        let p = &self.phi;
        (
            flush(ess + p[0][0] * y0 + p[0][1] * de),
            flush(p[1][0] * y0 + p[1][1] * de),
        )
    }
}

/// One exact step of the first-order system `y' = u - lambda y` with u constant, lambda > 0
/// (used by the differential initialisation, eq. 15).
pub fn first_order_step(y: f64, u: f64, lambda: f64, h: f64) -> f64 {
    let yss = u / lambda;
    flush(yss + (-lambda * h).exp() * (y - yss))
}

/// Values below 1e-200 in magnitude are set to 0: states decaying towards zero (free space, at
/// rest) would otherwise become subnormal numbers, which are up to 100x slower to compute with.
pub fn flush(x: f64) -> f64 {
    if x.abs() < 1e-200 { 0.0 } else { x }
}

/// Smoothing coefficient of a first-order low-pass with cutoff `fc` \[Hz\] sampled at `h`
/// (exact discretisation: alpha = 1 - exp(-2 pi fc h)); `fc = 0` means no filter (alpha = 1).
pub fn lowpass_alpha(fc: f64, h: f64) -> f64 {
    if fc <= 0.0 {
        1.0
    } else {
        1.0 - (-2.0 * std::f64::consts::PI * fc * h).exp()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Reference: a fine RK4 integration (1e5 sub-steps) of the same ODE.
    fn rk4(m: f64, d: f64, k: f64, f: f64, mut e: f64, mut v: f64, h: f64) -> (f64, f64) {
        let n = 100_000;
        let dt = h / n as f64;
        let acc = |e: f64, v: f64| (f - d * v - k * e) / m;
        for _ in 0..n {
            let (k1e, k1v) = (v, acc(e, v));
            let (k2e, k2v) = (
                v + 0.5 * dt * k1v,
                acc(e + 0.5 * dt * k1e, v + 0.5 * dt * k1v),
            );
            let (k3e, k3v) = (
                v + 0.5 * dt * k2v,
                acc(e + 0.5 * dt * k2e, v + 0.5 * dt * k2v),
            );
            let (k4e, k4v) = (v + dt * k3v, acc(e + dt * k3e, v + dt * k3v));
            e += dt / 6.0 * (k1e + 2.0 * k2e + 2.0 * k3e + k4e);
            v += dt / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
        }
        (e, v)
    }

    /// Under-, critically and over-damped cases against RK4 over a long step (0.3 s).
    #[test]
    fn zoh_matches_fine_integration() {
        for &(m, k, hd) in &[
            (10.0f64, 500.0f64, 1.0f64),
            (10.0, 500.0, 0.3),
            (2.0, 50.0, 2.5),
            (10.0, 500.0, 1.0 + 1e-6),
        ] {
            let d = 2.0 * hd * (k * m).sqrt();
            let mut z = Zoh2::default();
            z.update(m, d, k, 0.3);
            let (e, v) = z.step(0.01, -0.2, 7.0);
            let (er, vr) = rk4(m, d, k, 7.0, 0.01, -0.2, 0.3);
            assert!(
                (e - er).abs() < 1e-12 && (v - vr).abs() < 1e-11,
                "{m} {k} {hd}: {e} {er} {v} {vr}"
            );
        }
    }

    /// Closed form of y' = u - lambda y.
    #[test]
    fn first_order_exact() {
        let y = first_order_step(1.0, 3.0, 2.0, 0.5);
        let exact = 1.5 + (1.0 - 1.5) * (-1.0f64).exp();
        assert!((y - exact).abs() < 1e-15);
    }
}
