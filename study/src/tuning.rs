//! The tuning study of the switching-period exponent a (paper section 3.2.1, eqs. 17-21) on
//! the 1-DoF point mass, as pure functions: the cost of eq. 19 (the integrated squared
//! deviation of the hybrid response from a reference response: eq. 18's duty-cycle-weighted
//! pure responses n p_IMP + (1 - n) p_ADM, n the impedance share, or eq. 20's nominal
//! hybrid), eq. 21's normalised sum over environments and duty cycles, its minimiser over a
//! grid of periods, and the fit of eq. 17, delta = delta0 (m / m0)^a, in log-log with a 95 %
//! confidence interval of a.

/// Eq. 19 with eq. 18's reference: J = integral of (p_hyb - (n p_imp + (1 - n) p_adm))^2 dt,
/// rectangle rule with step `h` over the common samples (the runs share the time grid).
pub fn cost(h: f64, n: f64, hybrid: &[f64], imp: &[f64], adm: &[f64]) -> f64 {
    hybrid
        .iter()
        .zip(imp)
        .zip(adm)
        .map(|((x, i), a)| {
            let e = x - (n * i + (1.0 - n) * a);
            e * e
        })
        .sum::<f64>()
        * h
}

/// Eq. 19 with eq. 20's literal reference: J = integral of (p_hyb - p_ref)^2 dt.
pub fn cost_to(h: f64, hybrid: &[f64], reference: &[f64]) -> f64 {
    cost(h, 1.0, hybrid, reference, reference)
}

/// A group's scale in eq. 21 (our reading of its normalisation): the mean of its finite
/// costs over the delta grid, None unless finite and positive. Each group's curve divided by
/// its scale ([`weighted_sum`]) weighs the same whatever its magnitude; a group without a
/// scale is left out.
pub fn scale(curve: &[f64]) -> Option<f64> {
    let finite: Vec<f64> = curve.iter().copied().filter(|x| x.is_finite()).collect();
    let mean = finite.iter().sum::<f64>() / finite.len().max(1) as f64;
    (mean.is_finite() && mean > 0.0).then_some(mean)
}

/// Eq. 21's sum with given scales: sum over the groups of curve / scale, leaving out the
/// groups without a scale (so that curves over a part of the grid, a refined window, weigh
/// as they do over the whole grid). Every curve has the length of the first.
pub fn weighted_sum(curves: &[Vec<f64>], scales: &[Option<f64>]) -> Vec<f64> {
    let len = curves.first().map_or(0, Vec::len);
    let mut sum = vec![0.0; len];
    for (c, s) in curves.iter().zip(scales) {
        let Some(s) = s else { continue };
        for (acc, x) in sum.iter_mut().zip(c) {
            *acc += x / s;
        }
    }
    sum
}

/// The two-sided 95 % quantile of Student's t with `dof` degrees of freedom (table to 30,
/// then the normal quantile's Cornish-Fisher expansion); None for 0.
pub fn t_975(dof: usize) -> Option<f64> {
    const TABLE: [f64; 30] = [
        12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179, 2.160,
        2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064, 2.060, 2.056,
        2.052, 2.048, 2.045, 2.042,
    ];
    match dof {
        0 => None,
        d if d <= 30 => Some(TABLE[d - 1]),
        d => {
            let (z, v): (f64, f64) = (1.959964, d as f64);
            Some(
                z + (z.powi(3) + z) / (4.0 * v)
                    + (5.0 * z.powi(5) + 16.0 * z.powi(3) + 3.0 * z) / (96.0 * v * v),
            )
        }
    }
}

/// Eq. 17 in log-log with delta0 fixed (eq. 20's literal reading, where delta(m0) = delta0
/// holds by construction): the least-squares slope through the origin of
/// log(delta / delta0) against log(m / m0). R^2 is against the mean of log(delta / delta0);
/// the 95 % interval is the regression's, with N - 1 degrees of freedom. None with fewer
/// than two usable points.
pub fn fit_through(m0: f64, delta0: f64, points: &[(f64, f64)]) -> Option<PowerLaw> {
    let xy: Vec<(f64, f64)> = points
        .iter()
        .filter(|(m, d)| *m > 0.0 && *d > 0.0 && (m / m0).ln().abs() > 1e-12)
        .map(|(m, d)| ((m / m0).ln(), (d / delta0).ln()))
        .collect();
    let sxx: f64 = xy.iter().map(|p| p.0 * p.0).sum();
    if xy.len() < 2 || sxx <= 1e-12 {
        return None;
    }
    let a = xy.iter().map(|p| p.0 * p.1).sum::<f64>() / sxx;
    let my = xy.iter().map(|p| p.1).sum::<f64>() / xy.len() as f64;
    let syy: f64 = xy.iter().map(|p| (p.1 - my).powi(2)).sum();
    let residual: f64 = xy.iter().map(|p| (p.1 - a * p.0).powi(2)).sum();
    let dof = xy.len() - 1;
    let half = t_975(dof)? * (residual / dof as f64 / sxx).sqrt();
    Some(PowerLaw {
        a,
        a_ci: [a - half, a + half],
        delta0,
        r2: if syy > 0.0 { 1.0 - residual / syy } else { 1.0 },
        points: xy.len(),
    })
}

/// How many grid steps (of a geometric grid with `ratio` between neighbours) lie between
/// two periods.
pub fn grid_steps(ratio: f64, a: f64, b: f64) -> f64 {
    (a / b).ln().abs() / ratio.ln().abs()
}

/// The locally refined grid of periods around `grid[i]` (increasing, positive): the two
/// neighbouring intervals of the coarse grid, [grid[i - 1], grid[i]] and [grid[i], grid[i + 1]]
/// (one of them at an end of the grid), each split geometrically into `splits` equal steps
/// in log(delta). It holds the coarse points themselves, exactly; every other point of it is
/// the grid with `splits / 2` steps per interval (the grid density halved). Empty for an index
/// outside the grid or no split.
pub fn refined_window(grid: &[f64], i: usize, splits: usize) -> Vec<f64> {
    if i >= grid.len() || splits == 0 {
        return Vec::new();
    }
    let (lo, hi) = (i.saturating_sub(1), (i + 1).min(grid.len() - 1));
    let mut out = vec![grid[lo]];
    for w in grid[lo..=hi].windows(2) {
        let r = (w[1] / w[0]).ln() / splits as f64;
        out.extend((1..splits).map(|k| w[0] * (r * k as f64).exp()));
        out.push(w[1]);
    }
    out
}

/// The switching phases doubled: for N phases k / N (k = 0..N, in any order), the 2N phases
/// k / (2N), which hold the N given ones; None when the phases are not k / N.
pub fn doubled_phases(phases: &[f64]) -> Option<Vec<f64>> {
    let n = phases.len();
    let mut k: Vec<usize> = phases
        .iter()
        .map(|p| {
            let k = (p * n as f64).round();
            ((p * n as f64 - k).abs() < 1e-9 && k >= 0.0).then_some(k as usize)
        })
        .collect::<Option<_>>()?;
    k.sort_unstable();
    k.dedup();
    if n == 0 || k != (0..n).collect::<Vec<_>>() {
        return None;
    }
    Some((0..2 * n).map(|j| j as f64 / (2 * n) as f64).collect())
}

/// The minimiser of `cost` over the grid `deltas` (increasing, positive), refined by the
/// vertex of the parabola through the smallest cost and its two neighbours in log(delta)
/// (the grid is geometric); the grid point itself at either end of the grid. Non-finite
/// costs (a diverged run) are never the minimum. None when no cost is finite.
pub fn argmin(deltas: &[f64], costs: &[f64]) -> Option<f64> {
    let i = (0..costs.len())
        .filter(|&i| costs[i].is_finite())
        .min_by(|&a, &b| costs[a].total_cmp(&costs[b]))?;
    if i == 0 || i + 1 >= costs.len() || !costs[i - 1].is_finite() || !costs[i + 1].is_finite() {
        return Some(deltas[i]);
    }
    let (x0, x1, x2) = (deltas[i - 1].ln(), deltas[i].ln(), deltas[i + 1].ln());
    let (y0, y1, y2) = (costs[i - 1], costs[i], costs[i + 1]);
    // Vertex of the interpolating parabola (divided differences).
    let d01 = (y1 - y0) / (x1 - x0);
    let d12 = (y2 - y1) / (x2 - x1);
    let curvature = (d12 - d01) / (x2 - x0);
    if curvature <= 0.0 {
        return Some(deltas[i]);
    }
    let vertex = 0.5 * (x0 + x1) - d01 / (2.0 * curvature);
    Some(vertex.clamp(x0, x2).exp())
}

/// A least-squares line log(delta) = log(delta0_fit) + a log(m / m0).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct PowerLaw {
    pub a: f64,
    /// The 95 % confidence interval of a (the regression's, Student's t).
    pub a_ci: [f64; 2],
    pub delta0: f64,
    /// Coefficient of determination in log space (1: every point on the line).
    pub r2: f64,
    pub points: usize,
}

/// Fits eq. 17 to (m, delta_opt) points (both positive), slope and intercept free, with the
/// regression's 95 % interval of a (N - 2 degrees of freedom); None with fewer than three
/// distinct masses.
pub fn fit(m0: f64, points: &[(f64, f64)]) -> Option<PowerLaw> {
    let xy: Vec<(f64, f64)> = points
        .iter()
        .filter(|(m, d)| *m > 0.0 && *d > 0.0)
        .map(|(m, d)| ((m / m0).ln(), d.ln()))
        .collect();
    let n = xy.len() as f64;
    let (mx, my) = (
        xy.iter().map(|p| p.0).sum::<f64>() / n,
        xy.iter().map(|p| p.1).sum::<f64>() / n,
    );
    let sxx: f64 = xy.iter().map(|p| (p.0 - mx).powi(2)).sum();
    if xy.len() < 3 || sxx <= 1e-12 {
        return None;
    }
    let sxy: f64 = xy.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    let syy: f64 = xy.iter().map(|p| (p.1 - my).powi(2)).sum();
    let a = sxy / sxx;
    let b = my - a * mx;
    let residual: f64 = xy.iter().map(|p| (p.1 - b - a * p.0).powi(2)).sum();
    let dof = xy.len() - 2;
    let half = t_975(dof)? * (residual / dof as f64 / sxx).sqrt();
    Some(PowerLaw {
        a,
        a_ci: [a - half, a + half],
        delta0: b.exp(),
        r2: if syy > 0.0 { 1.0 - residual / syy } else { 1.0 },
        points: xy.len(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Eq. 19 against a hand computation: constant deviation e over N samples gives N h e^2.
    #[test]
    fn cost_is_the_integrated_squared_deviation() {
        let (imp, adm) = (vec![1.0; 4], vec![3.0; 4]);
        // n = 0.25: expected 0.25 * 1 + 0.75 * 3 = 2.5; hybrid 2.0 deviates by 0.5.
        let j = cost(0.001, 0.25, &[2.0; 4], &imp, &adm);
        assert!((j - 4.0 * 0.001 * 0.25).abs() < 1e-15, "{j}");
        assert_eq!(cost(0.001, 1.0, &imp, &imp, &adm), 0.0);
    }

    /// A cost exactly quadratic in log(delta) has its vertex recovered exactly (closed form),
    /// and the ends of the grid and non-finite costs are handled.
    #[test]
    fn argmin_refines_a_log_parabola() {
        let deltas: Vec<f64> = (0..12).map(|k| 0.002 * 1.3f64.powi(k)).collect();
        let best = 0.0137f64;
        let costs: Vec<f64> = deltas
            .iter()
            .map(|d| 2.0 + (d.ln() - best.ln()).powi(2))
            .collect();
        let d = argmin(&deltas, &costs).unwrap();
        assert!((d / best - 1.0).abs() < 1e-12, "{d}");
        let rising: Vec<f64> = deltas.iter().map(|d| d * d).collect();
        assert_eq!(argmin(&deltas, &rising), Some(deltas[0]));
        let mut diverged = costs.clone();
        diverged[7] = f64::NAN;
        diverged[8] = f64::INFINITY;
        assert!(argmin(&deltas, &diverged).is_some());
        assert_eq!(argmin(&deltas, &[f64::NAN; 12]), None);
    }

    /// Points on delta = 0.02 (m / 1)^0.68 give a = 0.68, delta0 = 0.02 and r2 = 1; two
    /// points at the same mass are no fit.
    #[test]
    fn fit_recovers_a_power_law() {
        let pts: Vec<(f64, f64)> = [0.8, 1.0, 1.2, 1.5]
            .iter()
            .map(|&m: &f64| (m, 0.02 * m.powf(0.68)))
            .collect();
        let f = fit(1.0, &pts).unwrap();
        assert!(
            (f.a - 0.68).abs() < 1e-12 && (f.delta0 - 0.02).abs() < 1e-14,
            "{f:?}"
        );
        assert!((f.r2 - 1.0).abs() < 1e-12 && f.points == 4);
        assert_eq!(fit(1.0, &[(1.0, 0.02), (1.0, 0.03)]), None);
    }

    /// Points off the law by +-e alternately: the interval is the textbook one,
    /// a +- t(N - 2) sqrt(RSS / (N - 2) / Sxx) (closed form), and it contains the true a.
    #[test]
    fn fit_interval_is_the_regressions() {
        let ms = [0.8, 0.9, 1.0, 1.2, 1.5];
        let pts: Vec<(f64, f64)> = ms
            .iter()
            .enumerate()
            .map(|(i, &m): (usize, &f64)| {
                (
                    m,
                    0.02 * m.powf(0.68) * if i % 2 == 0 { 1.05 } else { 0.95 },
                )
            })
            .collect();
        let f = fit(1.0, &pts).unwrap();
        let x: Vec<f64> = ms.iter().map(|m| m.ln()).collect();
        let y: Vec<f64> = pts.iter().map(|p| p.1.ln()).collect();
        let mx = x.iter().sum::<f64>() / 5.0;
        let sxx: f64 = x.iter().map(|v| (v - mx).powi(2)).sum();
        let b = y.iter().sum::<f64>() / 5.0 - f.a * mx;
        let rss: f64 = x
            .iter()
            .zip(&y)
            .map(|(x, y)| (y - b - f.a * x).powi(2))
            .sum();
        let half = 3.182 * (rss / 3.0 / sxx).sqrt();
        assert!((f.a_ci[1] - f.a - half).abs() < 1e-12 && (f.a - f.a_ci[0] - half).abs() < 1e-12);
        assert!(f.a_ci[0] < 0.68 && 0.68 < f.a_ci[1], "{f:?}");
        assert!(f.r2 < 1.0 && f.r2 > 0.5, "{f:?}");
    }

    /// Through (m0, delta0): exact points give a and a zero-width interval; m0 itself carries
    /// no information and is left out; two points are the least.
    #[test]
    fn fit_through_the_nominal_point() {
        let pts: Vec<(f64, f64)> = [0.8, 1.0, 1.2, 1.5]
            .iter()
            .map(|&m: &f64| (m, 0.02 * m.powf(0.68)))
            .collect();
        let f = fit_through(1.0, 0.02, &pts).unwrap();
        assert!((f.a - 0.68).abs() < 1e-12 && f.points == 3, "{f:?}");
        assert!((f.a_ci[1] - f.a_ci[0]).abs() < 1e-9 && (f.r2 - 1.0).abs() < 1e-12);
        assert_eq!(fit_through(1.0, 0.02, &pts[..2]), None);
    }

    /// The refined window splits each neighbouring coarse interval geometrically (closed
    /// form: constant ratio (b / a)^(1 / splits)) and holds the coarse points; at the ends of
    /// the grid it is one-sided.
    #[test]
    fn refined_window_is_geometric_and_holds_the_coarse_points() {
        let grid = [0.01, 0.02, 0.05, 0.06];
        let w = refined_window(&grid, 1, 4);
        assert_eq!(w.len(), 9);
        assert_eq!((w[0], w[4], w[8]), (0.01, 0.02, 0.05));
        for (k, pair) in w.windows(2).enumerate() {
            let expect = if k < 4 { 2f64 } else { 2.5 }.powf(0.25);
            assert!((pair[1] / pair[0] - expect).abs() < 1e-12, "{w:?}");
        }
        let end = refined_window(&grid, 3, 2);
        assert_eq!(end.len(), 3);
        assert!((end[1] - (0.05f64 * 0.06).sqrt()).abs() < 1e-15 && end[2] == 0.06);
        let start = refined_window(&grid, 0, 2);
        assert_eq!(start.len(), 3);
        assert!((start[1] - (0.01f64 * 0.02).sqrt()).abs() < 1e-15 && start[0] == 0.01);
        assert!(refined_window(&grid, 4, 2).is_empty());
    }

    /// Doubling k / N gives k / 2N, which holds the given phases; phases that are not k / N
    /// are refused.
    #[test]
    fn doubled_phases_interleave_the_given_ones() {
        let d = doubled_phases(&[0.5, 0.0, 0.25, 0.75]).unwrap();
        assert_eq!(d, [0.0, 0.125, 0.25, 0.375, 0.5, 0.625, 0.75, 0.875]);
        assert_eq!(doubled_phases(&[0.0]).unwrap(), [0.0, 0.5]);
        assert_eq!(doubled_phases(&[0.0, 0.3]), None);
        assert_eq!(doubled_phases(&[0.0, 0.0]), None);
        assert_eq!(doubled_phases(&[]), None);
    }

    /// Eq. 21: two groups of different scale weigh the same after normalisation by their
    /// means (hand computation); a non-finite cost stays non-finite.
    #[test]
    fn normalised_sum_weighs_groups_equally() {
        let normalised_sum =
            |c: &[Vec<f64>]| weighted_sum(c, &c.iter().map(|c| scale(c)).collect::<Vec<_>>());
        let s = normalised_sum(&[vec![1.0, 2.0, 3.0], vec![300.0, 200.0, 100.0]]);
        assert_eq!(s, vec![0.5 + 1.5, 1.0 + 1.0, 1.5 + 0.5]);
        let s = normalised_sum(&[vec![1.0, f64::NAN, 3.0]]);
        assert!(s[1].is_nan() && s[0] == 0.5);
        assert_eq!(t_975(8), Some(2.306));
        assert!((t_975(1000).unwrap() - 1.9623).abs() < 1e-3);
        assert!(
            (grid_steps(10f64.powf(1.0 / 16.0), 0.02, 0.02 * 10f64.powf(2.0 / 16.0)) - 2.0).abs()
                < 1e-12
        );
    }
}
