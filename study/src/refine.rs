//! The search of delta_opt(m) in two stages (issue 15, item 2: "a delta grid fine enough near
//! each optimum, and a check that the optimum is stable"), over the costs of eq. 19 of one
//! reading of eqs. 18-20:
//!
//! 1. on the coarse grid with N switching phases, eq. 21's sum per inertia gives a
//!    provisional optimum (the smallest sum) and the coarse grid's other local minima (the
//!    candidates: the sum is jagged, several minima compete);
//! 2. around the provisional optimum, the refined window ([`tuning::refined_window`]: the two
//!    neighbouring coarse intervals split into `splits` steps), and at the candidates, the
//!    costs are measured with 2N phases ([`tuning::doubled_phases`]).
//!
//! delta_opt is the minimiser of the 2N-phase sum over the window (refined by the parabola of
//! [`tuning::argmin`]) unless a candidate's 2N-phase sum is smaller (then that candidate). The
//! stability check doubles the phases (the same search with N phases) and the grid density
//! (the same with 2N phases on every other point of the window, `splits / 2` steps per
//! interval), and measures both moves in steps of the window's grid. Every sum over a part of
//! the grid weighs each group by its scale over the whole coarse grid with N phases
//! ([`tuning::weighted_sum`]), so that window, candidates and coarse grid are one function of
//! delta.

use std::collections::{BTreeMap, BTreeSet};

use super::tuning;

/// Quantised key of a swept value (ns for periods, 1e-9 for the other values).
pub(super) fn key(x: f64) -> i64 {
    (x * 1e9).round() as i64
}

pub(super) fn unkey(k: i64) -> f64 {
    k as f64 / 1e9
}

/// Costs of one reading: m -> (K, n) -> delta -> [(phase, J)].
pub(super) type Costs = BTreeMap<i64, BTreeMap<(i64, i64), BTreeMap<i64, Vec<(i64, f64)>>>>;

/// The costs of one inertia: (K, n) -> delta -> [(phase, J)].
type Groups = BTreeMap<(i64, i64), BTreeMap<i64, Vec<(i64, f64)>>>;

/// Whether a period can be realised at the controller's tick h with duty cycle n: both phases
/// last at least one tick, min(n, 1 - n) delta >= h (switch instants fall on ticks, so a
/// shorter phase is rounded to a tick or skipped: at h = 1 ms and delta = 2 ms, n = 0.75 never
/// enters admittance and n = 0.25 runs at n = 0.5).
pub fn realisable(h: f64, n: f64, delta: f64) -> bool {
    n.min(1.0 - n) * delta >= h * (1.0 - 1e-9)
}

/// What the search runs on: the coarse grid and the N phases of the first stage, the 2N
/// phases of the second, the split of a coarse interval, and the controller's tick.
#[derive(Clone, Debug)]
pub(super) struct Grids {
    pub coarse: Vec<i64>,
    pub phases: Vec<i64>,
    pub doubled: Vec<i64>,
    pub splits: usize,
    pub h: f64,
}

/// The phase-averaged cost curve of each group over `deltas`, from the phases `phases`: NaN
/// where the group's duty cycle cannot realise the period or a phase's cost is missing.
fn curves(groups: &Groups, deltas: &[i64], phases: &[i64], h: f64) -> Vec<Vec<f64>> {
    groups
        .iter()
        .map(|(&(_, n), by_delta)| {
            deltas
                .iter()
                .map(|d| {
                    if !realisable(h, unkey(n), unkey(*d)) {
                        return f64::NAN;
                    }
                    let js = by_delta.get(d).map_or(&[][..], Vec::as_slice);
                    let mut sum = 0.0;
                    for p in phases {
                        match js.iter().find(|(ph, _)| ph == p) {
                            Some(&(_, j)) => sum += j,
                            None => return f64::NAN,
                        }
                    }
                    sum / phases.len().max(1) as f64
                })
                .collect()
        })
        .collect()
}

/// One inertia's search plan: eq. 21's scales per group, the provisional optimum's index in
/// the coarse grid, the window around it and the other coarse local minima.
#[derive(Clone, Debug)]
pub(super) struct Plan {
    pub m: i64,
    scales: Vec<Option<f64>>,
    /// The first stage's delta_opt (coarse grid, N phases, with the parabola).
    pub provisional: f64,
    /// The first and last coarse periods with a finite sum.
    pub realisable: Option<(i64, i64)>,
    pub window: Vec<i64>,
    pub candidates: Vec<i64>,
}

impl Plan {
    /// Eq. 21's sum over `deltas` of the costs averaged over `phases`, with the first
    /// stage's scales.
    fn sum(&self, groups: &Groups, deltas: &[i64], phases: &[i64], h: f64) -> Vec<f64> {
        tuning::weighted_sum(&curves(groups, deltas, phases, h), &self.scales)
    }
}

/// The first stage for every inertia of `costs`: inertias whose coarse sum has no finite
/// value have no plan.
pub(super) fn plans(costs: &Costs, g: &Grids) -> Vec<Plan> {
    let grid: Vec<f64> = g.coarse.iter().map(|&d| unkey(d)).collect();
    costs
        .iter()
        .filter_map(|(&m, groups)| {
            let c = curves(groups, &g.coarse, &g.phases, g.h);
            let scales: Vec<Option<f64>> = c.iter().map(|c| tuning::scale(c)).collect();
            let sum = tuning::weighted_sum(&c, &scales);
            let provisional = tuning::argmin(&grid, &sum)?;
            let finite: Vec<usize> = (0..sum.len()).filter(|&i| sum[i].is_finite()).collect();
            let best = *finite.iter().min_by(|&&a, &&b| sum[a].total_cmp(&sum[b]))?;
            let window: Vec<i64> = tuning::refined_window(&grid, best, g.splits)
                .into_iter()
                .map(key)
                .collect();
            let (lo, hi) = (best.saturating_sub(1), best + 1);
            // Local minima of the finite sum (an end of the finite range counts when its one
            // neighbour is higher), outside the window.
            let candidates = finite
                .iter()
                .copied()
                .filter(|&i| i < lo || i > hi)
                .filter(|&i| {
                    let higher = |j: Option<usize>| {
                        j.and_then(|j| sum.get(j))
                            .is_none_or(|&s| !s.is_finite() || s >= sum[i])
                    };
                    higher(i.checked_sub(1)) && higher(Some(i + 1))
                })
                .map(|i| g.coarse[i])
                .collect();
            Some(Plan {
                m,
                scales,
                provisional,
                realisable: finite
                    .first()
                    .zip(finite.last())
                    .map(|(&a, &b)| (g.coarse[a], g.coarse[b])),
                window,
                candidates,
            })
        })
        .collect()
}

/// The runs the second stage adds at one inertia, as (group, delta, phase): the window's
/// and the candidates' periods that every group can realise, with the 2N phases, where
/// `groups` (the inertia's costs so far) has no cost yet.
pub(super) fn missing(plan: &Plan, groups: &Groups, g: &Grids) -> Vec<((i64, i64), i64, i64)> {
    let periods: BTreeSet<i64> = plan
        .window
        .iter()
        .chain(&plan.candidates)
        .copied()
        .filter(|&d| {
            groups
                .keys()
                .all(|&(_, n)| realisable(g.h, unkey(n), unkey(d)))
        })
        .collect();
    let mut out = Vec::new();
    for (&group, by_delta) in groups {
        for &d in &periods {
            let have = by_delta.get(&d).map_or(&[][..], Vec::as_slice);
            for &p in &g.doubled {
                if !have.iter().any(|(ph, _)| *ph == p) {
                    out.push((group, d, p));
                }
            }
        }
    }
    out
}

/// The minimiser of the sum over the window and the candidates with `phases`, on every
/// `stride`-th point of the window: the window's parabola-refined minimiser unless a
/// candidate's sum is smaller than the window's smallest (None without a finite sum), and
/// the window's sum.
fn search(
    plan: &Plan,
    groups: &Groups,
    phases: &[i64],
    stride: usize,
    h: f64,
) -> (Option<f64>, Vec<f64>) {
    let window: Vec<i64> = plan.window.iter().step_by(stride).copied().collect();
    let sum = |deltas: &[i64]| plan.sum(groups, deltas, phases, h);
    let s = sum(&window);
    let grid: Vec<f64> = window.iter().map(|&d| unkey(d)).collect();
    let in_window = tuning::argmin(&grid, &s);
    let lowest = s
        .iter()
        .copied()
        .filter(|x| x.is_finite())
        .fold(f64::INFINITY, f64::min);
    let best_candidate = plan
        .candidates
        .iter()
        .map(|&d| (d, sum(&[d])[0]))
        .filter(|(_, s)| s.is_finite())
        .min_by(|a, b| a.1.total_cmp(&b.1));
    let best = match (in_window, best_candidate) {
        (_, Some((d, c))) if c < lowest => Some(unkey(d)),
        (w, _) => w,
    };
    (best, s)
}

/// delta_opt at one inertia with its stability check (all periods in s), as summary.json
/// writes it.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Refined {
    pub m: f64,
    /// The first stage's optimum (coarse grid, N phases).
    #[serde(rename = "delta_opt_coarse")]
    pub coarse: f64,
    /// The window's grid with N phases; the same with 2N phases (delta_opt); every other
    /// point of the window with 2N phases.
    #[serde(rename = "delta_opt_n_phases")]
    pub n_phases: f64,
    #[serde(rename = "delta_opt")]
    pub doubled: f64,
    #[serde(rename = "delta_opt_half_density")]
    pub half_density: f64,
    /// The ratio between neighbouring periods of the window's grid (its step).
    #[serde(rename = "step_ratio")]
    pub ratio: f64,
    /// The moves of delta_opt when the phases are halved and when the grid density is, in
    /// steps of the window's grid.
    #[serde(rename = "shift_phases_steps")]
    pub shift_phases: f64,
    #[serde(rename = "shift_grid_steps")]
    pub shift_grid: f64,
    /// How well the 2N-phase sum resolves its minimum: its relative phase-sampling error at
    /// the window point nearest delta_opt (the standard deviation of the one-phase sums over
    /// the 2N phases / sqrt(2N), over the sum), and the relative rise of the sum across the
    /// window ((largest - smallest) / smallest). A rise not well above the error is a plateau
    /// at that error: its minimiser is decided by the sampling of the phases. None where the
    /// smallest sum is 0 (eq. 20's literal reading at (m0, delta0)).
    pub phase_error: Option<f64>,
    pub window_rise: Option<f64>,
    /// The window's ends and how many other coarse local minima were measured with 2N phases.
    pub window: [f64; 2],
    pub candidates: usize,
    /// delta_opt is the first or last period of the coarse grid with a finite sum (the grid
    /// bounds it, not the cost).
    pub at_grid_end: bool,
    /// delta_opt is not inside its window: a candidate, or a window end that is no grid end
    /// (the 2N-phase minimum lies outside the refined interval).
    pub outside_window: bool,
}

/// The second stage at one inertia (None when a search finds no finite sum).
pub(super) fn refine(plan: &Plan, costs: &Costs, g: &Grids) -> Option<Refined> {
    let groups = costs.get(&plan.m)?;
    let (first, last) = (*plan.window.first()?, *plan.window.last()?);
    let ratio = (unkey(last) / unkey(first)).powf(1.0 / (plan.window.len() - 1).max(1) as f64);
    let n_phases = search(plan, groups, &g.phases, 1, g.h).0?;
    let (doubled, window_sum) = search(plan, groups, &g.doubled, 1, g.h);
    let doubled = doubled?;
    let half_density = search(plan, groups, &g.doubled, 2, g.h).0?;
    let sum = |deltas: &[i64], phases: &[i64]| plan.sum(groups, deltas, phases, g.h);
    let window_sum: Vec<f64> = window_sum.into_iter().filter(|s| s.is_finite()).collect();
    let lowest = window_sum.iter().copied().fold(f64::INFINITY, f64::min);
    let highest = window_sum.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let nearest = *plan.window.iter().min_by(|a, b| {
        let off = |d: i64| (unkey(d) / doubled).ln().abs();
        off(**a).total_cmp(&off(**b))
    })?;
    let one_phase: Vec<f64> = g
        .doubled
        .iter()
        .map(|&p| sum(&[nearest], &[p])[0])
        .collect();
    let mean = one_phase.iter().sum::<f64>() / one_phase.len() as f64;
    let var = one_phase.iter().map(|x| (x - mean).powi(2)).sum::<f64>()
        / (one_phase.len().max(2) - 1) as f64;
    let is = |d: f64, k: i64| key(d) == k;
    let at_grid_end = plan
        .realisable
        .is_some_and(|(a, b)| is(doubled, a) || is(doubled, b));
    let outside_window = !at_grid_end
        && (is(doubled, first)
            || is(doubled, last)
            || doubled < unkey(first)
            || doubled > unkey(last));
    Some(Refined {
        m: unkey(plan.m),
        coarse: plan.provisional,
        n_phases,
        doubled,
        half_density,
        ratio,
        shift_phases: tuning::grid_steps(ratio, doubled, n_phases),
        shift_grid: tuning::grid_steps(ratio, doubled, half_density),
        phase_error: Some((var / one_phase.len() as f64).sqrt() / mean).filter(|x| x.is_finite()),
        window_rise: Some((highest - lowest) / lowest).filter(|x| x.is_finite()),
        window: [unkey(first), unkey(last)],
        candidates: plan.candidates.len(),
        at_grid_end,
        outside_window,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn put(costs: &mut Costs, m: f64, group: (f64, f64), d: f64, ph: f64, j: f64) {
        costs
            .entry(key(m))
            .or_default()
            .entry((key(group.0), key(group.1)))
            .or_default()
            .entry(key(d))
            .or_default()
            .push((key(ph), j));
    }

    fn grids(coarse: &[f64], phases: &[f64], splits: usize) -> Grids {
        Grids {
            coarse: coarse.iter().map(|&d| key(d)).collect(),
            phases: phases.iter().map(|&p| key(p)).collect(),
            doubled: tuning::doubled_phases(phases)
                .unwrap()
                .into_iter()
                .map(key)
                .collect(),
            splits,
            h: 1e-3,
        }
    }

    /// A cost with two dips in log(delta): a broad one at 20 ms and a narrow one at 37 ms,
    /// shallower than the broad one with N phases, deeper with the 2N (a phase-dependent term
    /// that the N phases do not average out). The first stage picks the broad dip's window
    /// and lists the 37 ms coarse point as a candidate; the second stage's 2N phases move
    /// delta_opt there, and the check reports that move (in window steps, closed form)
    /// instead of hiding it. One group at n = 0.5.
    #[test]
    fn a_candidate_that_wins_with_more_phases_is_a_move() {
        let coarse: Vec<f64> = (0..12).map(|k| 0.005 * 1.25f64.powi(k)).collect();
        let g = grids(&coarse, &[0.0, 0.5], 4);
        let broad = |d: f64| 1.0 + 0.2 * (d / 0.02).ln().powi(2);
        let narrow =
            |d: f64, ph: f64| match ((d / coarse[9]).ln().abs() < 1e-6, ph == 0.0 || ph == 0.5) {
                (false, _) => 0.0,
                (true, true) => -0.06,
                (true, false) => -0.9,
            };
        let group = (300.0, 0.5);
        let mut costs = Costs::new();
        for &d in &coarse {
            for ph in [0.0, 0.5] {
                put(&mut costs, 1.0, group, d, ph, broad(d) + narrow(d, ph));
            }
        }
        let plan = plans(&costs, &g).pop().unwrap();
        assert!((plan.provisional / 0.02 - 1.0).abs() < 1e-9, "{plan:?}");
        assert_eq!(plan.window.len(), 9);
        assert_eq!(plan.candidates, [key(coarse[9])], "{plan:?}");
        let need = missing(&plan, &costs[&key(1.0)], &g);
        // The window's 6 new points at the 4 phases, its 3 coarse points and the candidate at
        // the 2 new phases.
        assert_eq!(need.len(), 6 * 4 + 4 * 2, "{need:?}");
        for (_, d, p) in need {
            let (d, p) = (unkey(d), unkey(p));
            put(&mut costs, 1.0, group, d, p, broad(d) + narrow(d, p));
        }
        let r = refine(&plan, &costs, &g).unwrap();
        assert!((r.n_phases / 0.02 - 1.0).abs() < 1e-6, "{r:?}");
        assert_eq!(key(r.doubled), key(coarse[9]), "{r:?}");
        assert!(r.outside_window && !r.at_grid_end, "{r:?}");
        let expected = (coarse[9] / r.n_phases).ln() / 1.25f64.powf(0.25).ln();
        assert!(
            (r.shift_phases - expected).abs() < 1e-6 && r.shift_phases > 10.0,
            "{r:?}"
        );
    }

    /// The coarse sum's other local minima are the candidates wherever they lie outside the
    /// window (coarse points best - 1 ..= best + 1): a sum, one group and one phase, with its
    /// smallest value at index 5 and two more local minima two points below and two above
    /// it (indices 3 and 7, each next to the window), and one at the grid's end (index 11,
    /// its one neighbour higher): all three are candidates, on both sides alike.
    #[test]
    fn candidates_are_the_local_minima_on_both_sides_of_the_window() {
        let coarse: Vec<f64> = (0..12).map(|k| 0.005 * 1.25f64.powi(k)).collect();
        let g = grids(&coarse, &[0.0], 4);
        let sum = [5.0, 4.0, 3.0, 1.5, 2.0, 1.0, 2.0, 1.5, 3.0, 4.0, 3.0, 2.5];
        let mut costs = Costs::new();
        for (&d, &j) in coarse.iter().zip(&sum) {
            put(&mut costs, 1.0, (300.0, 0.5), d, 0.0, j);
        }
        let plan = plans(&costs, &g).pop().unwrap();
        assert_eq!(
            (plan.window.first(), plan.window.last()),
            (Some(&key(coarse[4])), Some(&key(coarse[6]))),
            "{plan:?}"
        );
        assert_eq!(
            plan.candidates,
            [key(coarse[3]), key(coarse[7]), key(coarse[11])],
            "{plan:?}"
        );
    }

    /// A smooth cost, quadratic in log(delta) about 23 ms, the same for every phase: the
    /// window's parabola recovers 23 ms exactly (closed form) at N and 2N phases and at both
    /// densities, so every move is zero; the window's step is the coarse one split in 8.
    #[test]
    fn a_smooth_cost_is_stable() {
        let coarse: Vec<f64> = (0..12).map(|k| 0.005 * 1.25f64.powi(k)).collect();
        let g = grids(&coarse, &[0.0], 8);
        let j = |d: f64| 2.0 + (d / 0.023).ln().powi(2);
        let group = (10.0, 0.25);
        let mut costs = Costs::new();
        for &d in &coarse {
            put(&mut costs, 1.2, group, d, 0.0, j(d));
        }
        let plan = plans(&costs, &g).pop().unwrap();
        assert!(plan.candidates.is_empty(), "{plan:?}");
        for (_, d, p) in missing(&plan, &costs[&key(1.2)], &g) {
            put(&mut costs, 1.2, group, unkey(d), unkey(p), j(unkey(d)));
        }
        let r = refine(&plan, &costs, &g).unwrap();
        for d in [r.n_phases, r.doubled, r.half_density, r.coarse] {
            assert!((d / 0.023 - 1.0).abs() < 1e-6, "{r:?}");
        }
        assert!(
            r.shift_phases < 1e-6 && r.shift_grid < 1e-6 && !r.outside_window,
            "{r:?}"
        );
        assert!((r.ratio - 1.25f64.powf(1.0 / 8.0)).abs() < 1e-6, "{r:?}");
        // Every phase alike: no sampling error; the rise is the cost's over the window's
        // points, (largest - smallest) / smallest.
        assert_eq!(r.phase_error, Some(0.0), "{r:?}");
        let js: Vec<f64> = plan.window.iter().map(|&d| j(unkey(d))).collect();
        let lowest = js.iter().copied().fold(f64::INFINITY, f64::min);
        let rise = (js.iter().copied().fold(0.0, f64::max) - lowest) / lowest;
        assert!(
            (r.window_rise.unwrap() - rise).abs() < 1e-6,
            "{r:?} vs {rise}"
        );
    }
}
