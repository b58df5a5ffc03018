//! The tuning study of the switching-period exponent a (paper section 3.2.1, eqs. 17-21) on
//! the 1-DoF point mass: for each inertia m the cost of eq. 19, the integrated squared
//! deviation of the hybrid response from the duty-cycle-weighted pure responses
//! n x_IMP + (1 - n) x_ADM (eq. 18, n the impedance share), over a grid of periods delta;
//! the optimal delta per m; and the fit of eq. 17, delta = delta0 (m / m0)^a, in log-log.

/// Eq. 19: J = integral of (x_hyb - (n x_imp + (1 - n) x_adm))^2 dt, rectangle rule with
/// step `h` over the common samples (the three runs share the time grid).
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
    pub delta0: f64,
    /// Coefficient of determination in log space (1: every point on the line).
    pub r2: f64,
    pub points: usize,
}

/// Fits eq. 17 to (m, delta_opt) points (both positive); None with fewer than two distinct
/// masses.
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
    if xy.len() < 2 || sxx <= 1e-12 {
        return None;
    }
    let sxy: f64 = xy.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    let syy: f64 = xy.iter().map(|p| (p.1 - my).powi(2)).sum();
    let a = sxy / sxx;
    let b = my - a * mx;
    let residual: f64 = xy.iter().map(|p| (p.1 - b - a * p.0).powi(2)).sum();
    Some(PowerLaw {
        a,
        delta0: b.exp(),
        r2: if syy > 0.0 { 1.0 - residual / syy } else { 1.0 },
        points: xy.len(),
    })
}

/// One exponent for several groups (environments, duty cycles), each with its own delta0:
/// the least-squares common slope of the groups' log-log points about their own means
/// (a fixed-effects fit); `delta0` is the geometric mean of the groups' fitted intercepts.
pub fn fit_common(m0: f64, groups: &[Vec<(f64, f64)>]) -> Option<PowerLaw> {
    let logs: Vec<Vec<(f64, f64)>> = groups
        .iter()
        .map(|g| {
            g.iter()
                .filter(|(m, d)| *m > 0.0 && *d > 0.0)
                .map(|(m, d)| ((m / m0).ln(), d.ln()))
                .collect::<Vec<_>>()
        })
        .filter(|g| g.len() >= 2)
        .collect();
    let means: Vec<(f64, f64)> = logs
        .iter()
        .map(|g| {
            let n = g.len() as f64;
            (
                g.iter().map(|p| p.0).sum::<f64>() / n,
                g.iter().map(|p| p.1).sum::<f64>() / n,
            )
        })
        .collect();
    let sum = |f: &dyn Fn((f64, f64), (f64, f64)) -> f64| -> f64 {
        logs.iter()
            .zip(&means)
            .map(|(g, &m)| g.iter().map(|&p| f(p, m)).sum::<f64>())
            .sum()
    };
    let sxx = sum(&|p, m| (p.0 - m.0).powi(2));
    if sxx <= 1e-12 {
        return None;
    }
    let a = sum(&|p, m| (p.0 - m.0) * (p.1 - m.1)) / sxx;
    let syy = sum(&|p, m| (p.1 - m.1).powi(2));
    let residual = sum(&|p, m| (p.1 - m.1 - a * (p.0 - m.0)).powi(2));
    let log_delta0 = means.iter().map(|m| m.1 - a * m.0).sum::<f64>() / means.len() as f64;
    Some(PowerLaw {
        a,
        delta0: log_delta0.exp(),
        r2: if syy > 0.0 { 1.0 - residual / syy } else { 1.0 },
        points: logs.iter().map(Vec::len).sum(),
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

    /// Two groups on the same exponent but different delta0 (10 and 40 ms): the common fit
    /// recovers a exactly, where one line through all points would not.
    #[test]
    fn common_fit_separates_the_groups_intercepts() {
        let group = |d0: f64| -> Vec<(f64, f64)> {
            [0.8, 1.0, 1.5]
                .iter()
                .map(|&m: &f64| (m, d0 * m.powf(0.68)))
                .collect()
        };
        let groups = [group(0.01), group(0.04)];
        let f = fit_common(1.0, &groups).unwrap();
        assert!(
            (f.a - 0.68).abs() < 1e-12 && (f.r2 - 1.0).abs() < 1e-12,
            "{f:?}"
        );
        assert!((f.delta0 - 0.02).abs() < 1e-12, "{f:?}");
        assert_eq!(f.points, 6);
        assert_eq!(fit_common(1.0, &[vec![(1.0, 0.02)]]), None);
    }
}
