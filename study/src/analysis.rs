//! The study's numbers: one summary row per run (metrics along z and the duty cycle's
//! range from its trace) and the tuning study of a over its sweeps (eqs. 18-21, both
//! readings of eq. 18), with its tables and figures.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::Path;

use anyhow::{Context, Result};
use serde::{Deserialize, Serialize};

use super::figures::{self, Drawn};
use super::metrics::Z;
use super::trace::Trace;
use super::tuning::{self, PowerLaw};
use super::{Experiment, RunOutcome, TuningSpec};

/// A contact force above this (N) counts as touching the surface.
const CONTACT_FORCE: f64 = 5.0;

/// One row of summary.json's `runs`: a run's metrics along z, its controller modes and swept
/// values, and what its trace shows.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct RunRow {
    /// `experiment/run`.
    pub name: String,
    pub experiment: String,
    /// "ok" or "failed".
    pub status: String,
    pub max_force_jump_z: Option<f64>,
    pub max_force_rate_jump_z: Option<f64>,
    pub rms_p_z: Option<f64>,
    pub switches_z: Option<u64>,
    pub force_overshoot: Option<f64>,
    pub torque_rate_saturations: Option<u64>,
    /// The run's wall time (s).
    pub wall_s: f64,
    /// The controller's effective modes (items of `switch.init` and the three below).
    #[serde(rename = "switch.init")]
    pub switch_init: String,
    #[serde(rename = "delta.mode")]
    pub delta_mode: String,
    #[serde(rename = "n.mode")]
    pub n_mode: String,
    #[serde(rename = "n.stiffness")]
    pub n_stiffness: String,
    /// The range of n_z from the first tick on (row 0 holds the outputs before it), and the
    /// fraction of ticks strictly between 0 and 1; absent without a trace.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub n_z_min: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub n_z_max: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub n_z_intermediate_fraction: Option<f64>,
    /// The smallest contact force after the first touch (0: the robot bounced off; null: it
    /// never touched).
    pub min_force_after_contact_z: Option<f64>,
    /// The other swept values, by parameter (`controller.delta0[3]` = "0.3").
    #[serde(flatten)]
    pub values: BTreeMap<String, String>,
}

/// The summary row of one run.
pub(super) fn run_row(run: &RunOutcome) -> RunRow {
    let m = &run.metrics.metrics;
    let mode = |k: &str| run.mode(k).to_string();
    let mut row = RunRow {
        name: format!("{}/{}", run.experiment, run.name),
        experiment: run.experiment.clone(),
        status: if run.ok { "ok" } else { "failed" }.to_string(),
        max_force_jump_z: m.force_jump[Z],
        max_force_rate_jump_z: m.force_rate_jump[Z],
        rms_p_z: m.rms_p[Z],
        switches_z: m.switches[Z],
        force_overshoot: m.force_overshoot,
        torque_rate_saturations: m.torque_rate_saturations,
        wall_s: run.metrics.wall_time,
        switch_init: mode("switch.init"),
        delta_mode: mode("delta.mode"),
        n_mode: mode("n.mode"),
        n_stiffness: mode("n.stiffness"),
        ..RunRow::default()
    };
    for (k, v) in &run.values {
        let is_mode = k
            .split_once('.')
            .is_some_and(|(_, local)| super::MODES.contains(&local));
        if !is_mode {
            row.values.insert(k.clone(), orchestrator::batch::show(v));
        }
    }
    if let Ok(tr) = Trace::read(&run.dir.join("results.csv")) {
        // The duty cycle's range along z: the claim that n reaches 0, intermediate levels
        // and 1 (from the first tick on: row 0 holds the outputs before it).
        if let Ok(n) = tr.col("controller.n[3]").map(|n| &n[1.min(n.len())..]) {
            let lo = n.iter().copied().fold(f64::INFINITY, f64::min);
            let hi = n.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            let mid = n.iter().filter(|&&x| x > 1e-6 && x < 1.0 - 1e-6).count();
            row.n_z_min = Some(lo);
            row.n_z_max = Some(hi);
            row.n_z_intermediate_fraction = Some(mid as f64 / n.len().max(1) as f64);
        }
        // The smallest contact force after the first touch (0: the robot bounced off).
        if let Ok(f) = tr.col("plant.F_ext[3]") {
            let touch = f.iter().position(|&x| x > CONTACT_FORCE);
            row.min_force_after_contact_z =
                touch.map(|k| f[k..].iter().copied().fold(f64::INFINITY, f64::min));
        }
    }
    row
}

/// The optima of one (K, n) group of the tuning study.
pub(super) struct Group {
    pub(super) k: f64,
    pub(super) n: f64,
    /// (m, delta_opt) per inertia.
    pub(super) optimum: Vec<(f64, f64)>,
    pub(super) fit: Option<PowerLaw>,
    /// How many optima sit at an end of the delta grid (the grid bounds them, not the cost).
    pub(super) at_edge: usize,
}

/// The tuning study's result for one reading of eq. 18.
pub(super) struct Reading {
    pub(super) name: &'static str,
    pub(super) groups: Vec<Group>,
    pub(super) pooled: Option<PowerLaw>,
}

/// The tuning study's outcome.
#[derive(Default)]
pub(super) struct Tuning {
    pub(super) readings: Vec<Reading>,
    /// Per stiffness: the largest |x_IMP - x_ADM| over the inertias (how different the two
    /// pure behaviours that eq. 18 averages are).
    pub(super) gaps: Vec<(f64, f64)>,
    /// Fig. 9's case: the smallest delta and the RMS distance of that hybrid response to the
    /// pure impedance and the pure admittance response.
    pub(super) smallest: Option<(f64, f64, f64)>,
    pub(super) drawn: Vec<Drawn>,
}

fn rms_distance(a: &[f64], b: &[f64]) -> f64 {
    (a.iter().zip(b).map(|(x, y)| (x - y).powi(2)).sum::<f64>() / a.len().max(1) as f64).sqrt()
}

/// Eqs. 18-21 over the tuning sweeps: cost curves, optima, fits; writes the CSV tables and
/// Figs. 7-9.
pub(super) fn tuning_study(
    t: &TuningSpec,
    hybrid: &Experiment,
    pure: &Experiment,
    out: &Path,
) -> Result<Tuning> {
    let key = |x: f64| (x * 1e9).round() as i64;
    let response = |r: &RunOutcome| -> Result<Vec<f64>> {
        let tr = Trace::read(&r.dir.join("results.csv"))?;
        Ok(tr.col(&t.response)?.to_vec())
    };
    let need = |r: &RunOutcome, k: &str| {
        r.value(k)
            .with_context(|| format!("tuning run {}: no swept `{k}`", r.name))
    };
    // Pure responses by (m, K, n in {0, 1}).
    let mut pures: BTreeMap<(i64, i64, i64), Vec<f64>> = BTreeMap::new();
    for r in pure.runs.iter().filter(|r| r.ok) {
        pures.insert(
            (
                key(need(r, &t.mass)?),
                key(need(r, &t.stiffness)?),
                key(need(r, &t.duty)?),
            ),
            response(r)?,
        );
    }
    // Hybrid costs by (K, n) -> m -> [(delta, J current, J nominal)].
    type Curves = BTreeMap<(i64, i64), BTreeMap<i64, Vec<(f64, f64, f64)>>>;
    let mut curves: Curves = BTreeMap::new();
    let h = hybrid.scenario.step;
    let mut csv = String::from("K,n,m,delta,J_current,J_nominal\n");
    for r in &hybrid.runs {
        let (m, k, n, d) = (
            need(r, &t.mass)?,
            need(r, &t.stiffness)?,
            need(r, &t.duty)?,
            need(r, &t.period)?,
        );
        let (jc, jn) = if r.ok {
            let x = response(r)?;
            let j = |mm: f64| -> Result<f64> {
                let get = |nn: f64| {
                    pures.get(&(key(mm), key(k), key(nn))).with_context(|| {
                        format!("no pure run (m = {mm}, K = {k}, n = {nn}) for the tuning study")
                    })
                };
                Ok(tuning::cost(h, n, &x, get(1.0)?, get(0.0)?))
            };
            (j(m)?, j(t.m0)?)
        } else {
            (f64::NAN, f64::NAN)
        };
        let _ = writeln!(csv, "{k},{n},{m},{d},{jc},{jn}");
        curves
            .entry((key(k), key(n)))
            .or_default()
            .entry(key(m))
            .or_default()
            .push((d, jc, jn));
    }
    std::fs::write(out.join("tuning_cost.csv"), csv).context("cannot write tuning_cost.csv")?;
    let mut gaps: BTreeMap<i64, f64> = BTreeMap::new();
    for (&(m, k, n), imp) in &pures {
        if let (true, Some(adm)) = (n == key(1.0), pures.get(&(m, k, key(0.0)))) {
            let gap = imp
                .iter()
                .zip(adm)
                .map(|(i, a)| (i - a).abs())
                .fold(0.0, f64::max);
            let g = gaps.entry(k).or_insert(0.0);
            *g = g.max(gap);
        }
    }

    let mut readings = Vec::new();
    let mut optimum = String::from("reading,K,n,m,delta_opt\n");
    for (ri, name) in ["current", "nominal"].into_iter().enumerate() {
        let mut groups = Vec::new();
        for (&(k, n), by_m) in &curves {
            let mut pts = Vec::new();
            let mut at_edge = 0;
            for (&m, samples) in by_m {
                let mut s = samples.clone();
                s.sort_by(|a, b| a.0.total_cmp(&b.0));
                let deltas: Vec<f64> = s.iter().map(|p| p.0).collect();
                let costs: Vec<f64> = s.iter().map(|p| if ri == 0 { p.1 } else { p.2 }).collect();
                if let Some(d) = tuning::argmin(&deltas, &costs) {
                    at_edge += usize::from(d == deltas[0] || d == deltas[deltas.len() - 1]);
                    let m = m as f64 * 1e-9;
                    pts.push((m, d));
                    let _ = writeln!(
                        optimum,
                        "{name},{},{},{m},{d}",
                        k as f64 * 1e-9,
                        n as f64 * 1e-9
                    );
                }
            }
            groups.push(Group {
                k: k as f64 * 1e-9,
                n: n as f64 * 1e-9,
                fit: tuning::fit(t.m0, &pts),
                optimum: pts,
                at_edge,
            });
        }
        let points: Vec<Vec<(f64, f64)>> = groups.iter().map(|g| g.optimum.clone()).collect();
        readings.push(Reading {
            name,
            groups,
            pooled: tuning::fit_common(t.m0, &points),
        });
    }
    std::fs::write(out.join("tuning_optimum.csv"), optimum)
        .context("cannot write tuning_optimum.csv")?;

    let mut drawn = Vec::new();
    let mut smallest_case = None;
    // Figs. 7 and 9 for the middle (K, n) group, current reading.
    if let Some((&(k, n), by_m)) = curves.iter().nth(curves.len() / 2) {
        // At most one curve per palette colour, evenly spread over the inertias.
        let every = by_m.len().div_ceil(super::figure::PALETTE.len()).max(1);
        let lines: Vec<(String, Vec<f64>, Vec<f64>)> = by_m
            .iter()
            .step_by(every)
            .map(|(&m, s)| {
                let mut s = s.clone();
                s.sort_by(|a, b| a.0.total_cmp(&b.0));
                (
                    format!("m = {:.2} kg", m as f64 * 1e-9),
                    s.iter().map(|p| p.0).collect(),
                    s.iter().map(|p| p.1).collect(),
                )
            })
            .collect();
        let title = format!("K = {} N/m, n = {}", k as f64 * 1e-9, n as f64 * 1e-9);
        drawn.push(figures::tuning_cost(out, &title, &lines)?);

        // Fig. 9: at m0, the hybrid at the optimal and at the smallest delta of the grid
        // against eq. 18's weighted pure responses.
        let at = |r: &&RunOutcome| {
            r.ok && r.value(&t.mass).map(key) == Some(key(t.m0))
                && r.value(&t.stiffness).map(key) == Some(k)
                && r.value(&t.duty).map(key) == Some(n)
        };
        let optimum = readings[0]
            .groups
            .iter()
            .find(|g| key(g.k) == k && key(g.n) == n)
            .and_then(|g| g.optimum.iter().find(|p| key(p.0) == key(t.m0)))
            .map(|p| p.1);
        let candidates: Vec<&RunOutcome> = hybrid.runs.iter().filter(at).collect();
        let nearest = |d: f64| {
            candidates.iter().copied().min_by(|a, b| {
                let off = |r: &RunOutcome| (r.value(&t.period).unwrap_or(f64::NAN) / d).ln().abs();
                off(a).total_cmp(&off(b))
            })
        };
        let smallest = candidates.iter().copied().min_by(|a, b| {
            a.value(&t.period)
                .unwrap_or(f64::NAN)
                .total_cmp(&b.value(&t.period).unwrap_or(f64::NAN))
        });
        let (imp, adm) = (
            pures.get(&(key(t.m0), k, key(1.0))),
            pures.get(&(key(t.m0), k, key(0.0))),
        );
        if let (Some(d), Some(small), Some(imp), Some(adm)) = (optimum, smallest, imp, adm)
            && let Some(best) = nearest(d)
        {
            let nn = n as f64 * 1e-9;
            let expected: Vec<f64> = imp
                .iter()
                .zip(adm)
                .map(|(i, a)| nn * i + (1.0 - nn) * a)
                .collect();
            let mut lines = vec![("n x_IMP + (1 - n) x_ADM (eq. 18)".to_string(), expected)];
            for r in [best, small] {
                let d = r.value(&t.period).unwrap_or(f64::NAN);
                lines.push((format!("hybrid, delta = {:.1} ms", d * 1e3), response(r)?));
            }
            let x_small = &lines[2].1;
            smallest_case = small
                .value(&t.period)
                .map(|d| (d, rms_distance(x_small, imp), rms_distance(x_small, adm)));
            lines.push(("pure impedance (n = 1)".into(), imp.clone()));
            lines.push(("pure admittance (n = 0)".into(), adm.clone()));
            let time: Vec<f64> = (0..imp.len())
                .map(|i| hybrid.scenario.start + i as f64 * h)
                .collect();
            drawn.push(figures::tuning_responses(
                out,
                &format!("m = m0 = {} kg, {title}", t.m0),
                &t.response,
                &time,
                &lines,
            )?);
        }
    }
    for r in &readings {
        // One panel per environment, one series per duty cycle.
        let mut by_k: Vec<figures::OptimaPanel> = Vec::new();
        for g in &r.groups {
            let series = (format!("n = {}", g.n), g.optimum.clone());
            match by_k.iter_mut().find(|(k, _)| *k == g.k) {
                Some((_, list)) => list.push(series),
                None => by_k.push((g.k, vec![series])),
            }
        }
        drawn.push(figures::tuning_optimum(out, r.name, &by_k, r.pooled, t)?);
    }
    Ok(Tuning {
        smallest: smallest_case,
        readings,
        gaps: gaps
            .into_iter()
            .map(|(k, g)| (k as f64 * 1e-9, g))
            .collect(),
        drawn,
    })
}
