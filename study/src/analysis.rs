//! The study's numbers: one summary row per run (metrics along z and the duty cycle's
//! range from its trace), the initialisation methods' switch metrics, and the tuning study of
//! a over its sweeps (eqs. 17-21, the three readings of eqs. 18-20), with its tables and
//! figures.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::Path;

use anyhow::{Context, Result};
use serde::{Deserialize, Serialize};

use super::figures::{self, Drawn};
use super::metrics::Z;
use super::refine::{self, Costs, Grids, Refined, key, unkey};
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
    /// The switch metrics along z (`metrics.rs`): F_ctrl against the impedance candidate
    /// F_imp over the first admittance ticks (N, N/s), the controller's own F' mismatch
    /// (N/s), and the measured contact force against its extrapolated trend (N, N/s).
    pub force_mismatch_z: Option<f64>,
    pub force_rate_mismatch_z: Option<f64>,
    pub model_rate_mismatch_z: Option<f64>,
    pub contact_force_mismatch_z: Option<f64>,
    pub contact_force_rate_mismatch_z: Option<f64>,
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
        force_mismatch_z: m.force_mismatch[Z],
        force_rate_mismatch_z: m.force_rate_mismatch[Z],
        model_rate_mismatch_z: m.model_rate_mismatch[Z],
        contact_force_mismatch_z: m.contact_force_mismatch[Z],
        contact_force_rate_mismatch_z: m.contact_force_rate_mismatch[Z],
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

/// One initialisation method's switch metrics along z: the largest over its runs.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct MethodRow {
    /// `switch.init`.
    pub method: String,
    pub runs: usize,
    pub force_mismatch_z: Option<f64>,
    pub force_rate_mismatch_z: Option<f64>,
    pub model_rate_mismatch_z: Option<f64>,
    pub contact_force_mismatch_z: Option<f64>,
    pub contact_force_rate_mismatch_z: Option<f64>,
}

/// The methods' rows over `runs`, in the order of their first run.
pub fn method_rows<'a>(runs: impl IntoIterator<Item = &'a RunRow>) -> Vec<MethodRow> {
    fn up(acc: &mut Option<f64>, x: Option<f64>) {
        if let Some(x) = x {
            *acc = Some(acc.map_or(x, |a| a.max(x)));
        }
    }
    let mut rows: Vec<MethodRow> = Vec::new();
    for r in runs {
        let i = match rows.iter().position(|m| m.method == r.switch_init) {
            Some(i) => i,
            None => {
                rows.push(MethodRow {
                    method: r.switch_init.clone(),
                    ..MethodRow::default()
                });
                rows.len() - 1
            }
        };
        let m = &mut rows[i];
        m.runs += 1;
        up(&mut m.force_mismatch_z, r.force_mismatch_z);
        up(&mut m.force_rate_mismatch_z, r.force_rate_mismatch_z);
        up(&mut m.model_rate_mismatch_z, r.model_rate_mismatch_z);
        up(&mut m.contact_force_mismatch_z, r.contact_force_mismatch_z);
        up(
            &mut m.contact_force_rate_mismatch_z,
            r.contact_force_rate_mismatch_z,
        );
    }
    rows
}

/// The three readings of eqs. 18-20 (section 3.2.1): the reference response of eq. 19 is
/// eq. 18's blend n p_IMP + (1 - n) p_ADM of the pure responses at the *current* inertia m
/// or at the *nominal* m0, or eq. 20 read *literally*: the hybrid response at (m0, delta0).
pub const READINGS: [&str; 3] = ["current", "nominal", "literal"];

/// R^2 below this: the fit does not identify a (the verdict "not identifiable").
pub const GOOD_FIT_R2: f64 = 0.5;

/// A reading's verdict against the paper's a, computed from its fit: "not identifiable"
/// without a fit or with R^2 < [`GOOD_FIT_R2`], else "reproduced" when the 95 % interval
/// contains the paper's a, else "contradicted".
pub fn verdict(fit: Option<&PowerLaw>, a_paper: f64) -> &'static str {
    match fit {
        Some(f) if f.r2 >= GOOD_FIT_R2 => {
            if f.a_ci[0] <= a_paper && a_paper <= f.a_ci[1] {
                "reproduced"
            } else {
                "contradicted"
            }
        }
        _ => "not identifiable",
    }
}

/// One reading of the tuning study.
pub(super) struct Reading {
    pub(super) name: &'static str,
    /// delta_opt per inertia with its stability check ([`refine`]): `doubled` is delta_opt.
    pub(super) refined: Vec<Refined>,
    /// (m, delta_opt) per inertia, what eq. 17 is fitted to.
    pub(super) optimum: Vec<(f64, f64)>,
    /// The largest moves of delta_opt over the inertias when the phases are halved and when
    /// the grid density is, in steps of the refined grid (None without an inertia).
    pub(super) shift_phases: Option<f64>,
    pub(super) shift_grid: Option<f64>,
    /// Eq. 17 fitted to `optimum` (delta0 fixed for the literal reading).
    pub(super) fit: Option<PowerLaw>,
    /// How many optima sit at an end of the realisable periods of the grid (the grid bounds
    /// them, not the cost), and how many outside their refined window.
    pub(super) at_edge: usize,
    pub(super) outside_window: usize,
    pub(super) verdict: &'static str,
}

/// The tuning study's outcome.
#[derive(Default)]
pub(super) struct Tuning {
    pub(super) readings: Vec<Reading>,
    /// Phases averaged in the first stage (N) and the second (2N), periods in the coarse
    /// grid, steps per coarse interval in the refined one, runs of the second stage.
    pub(super) phases: usize,
    pub(super) phases_refined: usize,
    pub(super) deltas: usize,
    pub(super) splits: usize,
    pub(super) refined_runs: usize,
    pub(super) drawn: Vec<Drawn>,
}

/// The response of eq. 19 of a tuning run: the series its hook kept in memory
/// ([`super::metrics::Keeping`]), else the column of its results.csv (the same values: ryu's
/// shortest round trip reads back exactly).
fn response(t: &TuningSpec, r: &RunOutcome) -> Result<Vec<f64>> {
    if let Some(kept) = &r.metrics.metrics.kept {
        return Ok(kept.clone());
    }
    let tr = Trace::read(&r.dir.join("results.csv"))
        .with_context(|| format!("tuning run {}: no kept `{}`", r.name, t.response))?;
    Ok(tr.col(&t.response)?.to_vec())
}

/// The swept value `k` of a tuning run.
fn need(r: &RunOutcome, k: &str) -> Result<f64> {
    r.value(k)
        .with_context(|| format!("tuning run {}: no swept `{k}`", r.name))
}

/// The switching phase of a tuning run (0 when the study sweeps none).
fn phase_of(t: &TuningSpec, r: &RunOutcome) -> Result<f64> {
    match &t.phase {
        Some(p) => need(r, p),
        None => Ok(0.0),
    }
}

/// The costs of eq. 19 per reading of every run of `runs` (failed runs: NaN), and their rows
/// of `tuning_cost.csv`: against the pure runs of `pure` (eq. 18, by m, K and n in {0, 1}),
/// and against the runs of `runs` at (m0, delta0), by K, n and phase (eq. 20 literally).
fn costs_of(
    t: &TuningSpec,
    pure: &Experiment,
    runs: &[&RunOutcome],
    h: f64,
) -> Result<([Costs; 3], String)> {
    let response = |r: &RunOutcome| response(t, r);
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
    let pure_of = |m: f64, k: f64, n: f64| {
        pures.get(&(key(m), key(k), key(n))).with_context(|| {
            format!("no pure run (m = {m}, K = {k}, n = {n}) for the tuning study")
        })
    };
    let mut nominal: BTreeMap<(i64, i64, i64), Vec<f64>> = BTreeMap::new();
    for r in runs.iter().filter(|r| r.ok) {
        if key(need(r, &t.mass)?) == key(t.m0) && key(need(r, &t.period)?) == key(t.delta0) {
            let k = (
                key(need(r, &t.stiffness)?),
                key(need(r, &t.duty)?),
                key(phase_of(t, r)?),
            );
            nominal.insert(k, response(r)?);
        }
    }
    let mut costs: [Costs; 3] = Default::default();
    let mut csv = String::new();
    for r in runs {
        let (m, k, n, d, ph) = (
            need(r, &t.mass)?,
            need(r, &t.stiffness)?,
            need(r, &t.duty)?,
            need(r, &t.period)?,
            phase_of(t, r)?,
        );
        let j = if r.ok {
            let p = response(r)?;
            let literal = nominal
                .get(&(key(k), key(n), key(ph)))
                .with_context(|| format!("no hybrid run at (m0 = {}, delta0 = {}) for K = {k}, n = {n}, phase = {ph} (eq. 20's reference)", t.m0, t.delta0))?;
            [
                tuning::cost(h, n, &p, pure_of(m, k, 1.0)?, pure_of(m, k, 0.0)?),
                tuning::cost(h, n, &p, pure_of(t.m0, k, 1.0)?, pure_of(t.m0, k, 0.0)?),
                tuning::cost_to(h, &p, literal),
            ]
        } else {
            [f64::NAN; 3]
        };
        let _ = writeln!(csv, "{k},{n},{m},{d},{ph},{},{},{}", j[0], j[1], j[2]);
        for (c, j) in costs.iter_mut().zip(j) {
            c.entry(key(m))
                .or_default()
                .entry((key(k), key(n)))
                .or_default()
                .entry(key(d))
                .or_default()
                .push((key(ph), j));
        }
    }
    Ok((costs, csv))
}

/// The search's grids ([`refine::Grids`]): the periods and phases of the first stage's
/// hybrid sweep, the doubled phases, and `t.refine` steps per coarse interval.
fn grids(t: &TuningSpec, hybrid: &Experiment) -> Result<Grids> {
    let (mut coarse, mut phases) = (Vec::new(), Vec::new());
    for r in &hybrid.runs {
        coarse.push(key(need(r, &t.period)?));
        phases.push(key(phase_of(t, r)?));
    }
    for v in [&mut coarse, &mut phases] {
        v.sort_unstable();
        v.dedup();
    }
    let doubled = tuning::doubled_phases(&phases.iter().map(|&p| unkey(p)).collect::<Vec<_>>())
        .with_context(|| {
            format!(
                "the tuning sweep's phases {:?} are not k / N (k = 0..N): the second stage cannot double them",
                phases.iter().map(|&p| unkey(p)).collect::<Vec<_>>()
            )
        })?;
    Ok(Grids {
        coarse,
        phases,
        doubled: doubled.into_iter().map(key).collect(),
        splits: t.refine,
        h: hybrid.scenario.step,
    })
}

/// The tuning study's second stage ([`refine`]), chosen from the first stage's costs: for
/// every reading and inertia, the refined window around the provisional optimum and the
/// coarse grid's other local minima with 2N phases, and eq. 20's references (m0, delta0)
/// at the new phases; as a `design = "list"` sweep of the hybrid scenario (None: nothing to
/// add).
pub(super) fn refinement(
    t: &TuningSpec,
    hybrid: &Experiment,
    pure: &Experiment,
) -> Result<Option<toml::Table>> {
    let Some(phase) = &t.phase else {
        anyhow::bail!(
            "the tuning study's second stage doubles the switching phases: [tuning] needs `phase`"
        );
    };
    let g = grids(t, hybrid)?;
    let runs: Vec<&RunOutcome> = hybrid.runs.iter().collect();
    let (costs, _) = costs_of(t, pure, &runs, g.h)?;
    // (m, (K, n), delta, phase) of every run to add.
    let mut add = std::collections::BTreeSet::new();
    for c in &costs {
        for plan in refine::plans(c, &g) {
            for (group, d, p) in refine::missing(&plan, &c[&plan.m], &g) {
                add.insert((plan.m, group, d, p));
            }
        }
    }
    if let Some(groups) = costs[0].get(&key(t.m0)) {
        for (&group, by_delta) in groups {
            let have = by_delta.get(&key(t.delta0)).map_or(&[][..], Vec::as_slice);
            for &p in &g.doubled {
                if !have.iter().any(|(ph, _)| *ph == p) {
                    add.insert((key(t.m0), group, key(t.delta0), p));
                }
            }
        }
    }
    if add.is_empty() {
        return Ok(None);
    }
    let runs: Vec<toml::Value> = add
        .into_iter()
        .map(|(m, (k, n), d, p)| {
            let mut run = toml::Table::new();
            for (name, v) in [
                (&t.mass, m),
                (&t.stiffness, k),
                (&t.duty, n),
                (phase, p),
                (&t.period, d),
            ] {
                run.insert(name.clone(), toml::Value::Float(unkey(v)));
            }
            toml::Value::Table(run)
        })
        .collect();
    let mut sweep = toml::Table::new();
    sweep.insert("design".into(), "list".into());
    sweep.insert("runs".into(), toml::Value::Array(runs));
    Ok(Some(sweep))
}

/// Eqs. 18-21 over the tuning sweeps: the costs of eq. 19 per run and reading (phase by phase
/// in `tuning_cost.csv`), eq. 21's normalised sum over environments and duty cycles of the
/// phase-averaged costs, delta_opt per inertia by the two-stage search of [`refine`] over the
/// first stage's runs (`hybrid`) and the second's (`refined`) with its stability check
/// (`tuning_optimum.csv`), eq. 17's fit with its 95 % interval and the verdict per reading;
/// Figs. 7-9.
pub(super) fn tuning_study(
    t: &TuningSpec,
    hybrid: &Experiment,
    refined: Option<&Experiment>,
    pure: &Experiment,
    out: &Path,
) -> Result<Tuning> {
    let g = grids(t, hybrid)?;
    let runs: Vec<&RunOutcome> = hybrid
        .runs
        .iter()
        .chain(refined.into_iter().flat_map(|e| &e.runs))
        .collect();
    let (costs, rows) = costs_of(t, pure, &runs, g.h)?;
    std::fs::write(
        out.join("tuning_cost.csv"),
        format!("K,n,m,delta,phase,J_current,J_nominal,J_literal\n{rows}"),
    )
    .context("cannot write tuning_cost.csv")?;

    let mut readings = Vec::new();
    let mut optimum_csv = String::from(
        "reading,m,delta_opt_coarse,delta_opt_n_phases,delta_opt,delta_opt_half_density,step_ratio,shift_phases_steps,shift_grid_steps,phase_error,window_rise,window_low,window_high,candidates,at_grid_end,outside_window\n",
    );
    for (name, c) in READINGS.into_iter().zip(&costs) {
        let refined: Vec<Refined> = refine::plans(c, &g)
            .iter()
            .filter_map(|p| refine::refine(p, c, &g))
            .collect();
        for r in &refined {
            let _ = writeln!(
                optimum_csv,
                "{name},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
                r.m,
                r.coarse,
                r.n_phases,
                r.doubled,
                r.half_density,
                r.ratio,
                r.shift_phases,
                r.shift_grid,
                r.phase_error.map_or(String::new(), |x| x.to_string()),
                r.window_rise.map_or(String::new(), |x| x.to_string()),
                r.window[0],
                r.window[1],
                r.candidates,
                r.at_grid_end,
                r.outside_window
            );
        }
        let optimum: Vec<(f64, f64)> = refined.iter().map(|r| (r.m, r.doubled)).collect();
        let fit = if name == "literal" {
            tuning::fit_through(t.m0, t.delta0, &optimum)
        } else {
            tuning::fit(t.m0, &optimum)
        };
        let largest = |f: fn(&Refined) -> f64| refined.iter().map(f).reduce(f64::max);
        readings.push(Reading {
            name,
            shift_phases: largest(|r| r.shift_phases),
            shift_grid: largest(|r| r.shift_grid),
            at_edge: refined.iter().filter(|r| r.at_grid_end).count(),
            outside_window: refined.iter().filter(|r| r.outside_window).count(),
            verdict: verdict(fit.as_ref(), t.a_paper),
            fit,
            optimum,
            refined,
        });
    }
    std::fs::write(out.join("tuning_optimum.csv"), optimum_csv)
        .context("cannot write tuning_optimum.csv")?;

    let mut drawn = Vec::new();
    // Fig. 7: the first stage's phase-averaged costs (coarse grid, N phases) of the middle
    // (K, n) group, current reading.
    let groups: Vec<(i64, i64)> = costs[0]
        .values()
        .flat_map(|g| g.keys().copied())
        .collect::<std::collections::BTreeSet<_>>()
        .into_iter()
        .collect();
    if let Some(&(k, n)) = groups.get(groups.len() / 2) {
        let every = costs[0].len().div_ceil(super::figure::PALETTE.len()).max(1);
        let lines: Vec<(String, Vec<f64>, Vec<f64>)> = costs[0]
            .iter()
            .step_by(every)
            .filter_map(|(&m, gr)| {
                let by_delta = gr.get(&(k, n))?;
                let (ds, js): (Vec<f64>, Vec<f64>) = g
                    .coarse
                    .iter()
                    .filter_map(|d| {
                        let js: Vec<f64> = by_delta
                            .get(d)?
                            .iter()
                            .filter(|(ph, _)| g.phases.contains(ph))
                            .map(|p| p.1)
                            .collect();
                        Some((unkey(*d), js.iter().sum::<f64>() / js.len().max(1) as f64))
                    })
                    .unzip();
                Some((format!("m = {:.2} kg", unkey(m)), ds, js))
            })
            .collect();
        let title = format!(
            "K = {} N/m, n = {}, mean over {} phases",
            unkey(k),
            unkey(n),
            g.phases.len()
        );
        drawn.push(figures::tuning_cost(out, &title, &lines)?);
        if let Some(d) = fig9(t, hybrid, pure, &readings[0], (k, n), g.phases[0], out)? {
            drawn.push(d);
        }
    }
    for r in &readings {
        let at = |f: fn(&Refined) -> f64| r.refined.iter().map(|x| (x.m, f(x))).collect();
        let series = vec![
            (
                format!("delta_opt, {} phases", g.doubled.len()),
                r.optimum.clone(),
            ),
            (format!("{} phases", g.phases.len()), at(|x| x.n_phases)),
            (
                format!("{} phases, half the grid density", g.doubled.len()),
                at(|x| x.half_density),
            ),
        ];
        let panel = ("eq. 21 sum over K and n".to_string(), series);
        drawn.push(figures::tuning_optimum(out, r.name, &[panel], r.fit, t)?);
    }
    Ok(Tuning {
        readings,
        phases: g.phases.len(),
        phases_refined: g.doubled.len(),
        deltas: g.coarse.len(),
        splits: g.splits,
        refined_runs: refined.map_or(0, |e| e.runs.len()),
        drawn,
    })
}

/// Fig. 9: at m0 and phase `phase`, the hybrid at the current reading's optimal and at the
/// smallest delta of the grid against eq. 18's weighted pure responses, for group (K, n).
fn fig9(
    t: &TuningSpec,
    hybrid: &Experiment,
    pure: &Experiment,
    reading: &Reading,
    (k, n): (i64, i64),
    phase: i64,
    out: &Path,
) -> Result<Option<Drawn>> {
    let at = |r: &&RunOutcome| {
        r.ok && r.value(&t.mass).map(key) == Some(key(t.m0))
            && r.value(&t.stiffness).map(key) == Some(k)
            && r.value(&t.duty).map(key) == Some(n)
            && t.phase
                .as_ref()
                .is_none_or(|p| r.value(p).map(key) == Some(phase))
    };
    let candidates: Vec<&RunOutcome> = hybrid.runs.iter().filter(at).collect();
    let period = |r: &RunOutcome| r.value(&t.period).unwrap_or(f64::NAN);
    let optimum = reading
        .optimum
        .iter()
        .find(|p| key(p.0) == key(t.m0))
        .map(|p| p.1);
    let nearest = |d: f64| {
        candidates.iter().copied().min_by(|a, b| {
            let off = |r: &RunOutcome| (period(r) / d).ln().abs();
            off(a).total_cmp(&off(b))
        })
    };
    let smallest = candidates
        .iter()
        .copied()
        .min_by(|a, b| period(a).total_cmp(&period(b)));
    let pure_at = |duty: f64| -> Result<Option<Vec<f64>>> {
        pure.runs
            .iter()
            .find(|r| {
                r.ok && r.value(&t.mass).map(key) == Some(key(t.m0))
                    && r.value(&t.stiffness).map(key) == Some(k)
                    && r.value(&t.duty).map(key) == Some(key(duty))
            })
            .map(|r| response(t, r))
            .transpose()
    };
    let (imp, adm) = (pure_at(1.0)?, pure_at(0.0)?);
    let (Some(d), Some(small), Some(imp), Some(adm)) = (optimum, smallest, imp, adm) else {
        return Ok(None);
    };
    let Some(best) = nearest(d) else {
        return Ok(None);
    };
    let nn = unkey(n);
    let expected: Vec<f64> = imp
        .iter()
        .zip(&adm)
        .map(|(i, a)| nn * i + (1.0 - nn) * a)
        .collect();
    let mut lines = vec![("n p_IMP + (1 - n) p_ADM (eq. 18)".to_string(), expected)];
    for r in [best, small] {
        lines.push((
            format!("hybrid, delta = {:.1} ms", period(r) * 1e3),
            response(t, r)?,
        ));
    }
    let samples = imp.len();
    lines.push(("pure impedance (n = 1)".into(), imp));
    lines.push(("pure admittance (n = 0)".into(), adm));
    let h = hybrid.scenario.step;
    let time: Vec<f64> = (0..samples)
        .map(|i| hybrid.scenario.start + i as f64 * h)
        .collect();
    let title = format!(
        "m = m0 = {} kg, K = {} N/m, n = {nn}, phase {}",
        t.m0,
        unkey(k),
        unkey(phase)
    );
    Ok(Some(figures::tuning_responses(
        out,
        &title,
        &t.response,
        &time,
        &lines,
    )?))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// At the 1 ms tick (the paper task's and the tuning study's): a 2 ms period realises
    /// n = 0.5 (one tick each) but not n = 0.25 or 0.75 (a half-tick phase); 4 ms realises
    /// n = 0.25 (the controller's clock: `hybrid::switching`, first tick at or after the
    /// nominal instant).
    #[test]
    fn realisable_periods_have_phases_of_a_tick_at_least() {
        let h = 1e-3;
        use refine::realisable;
        assert!(realisable(h, 0.5, 0.002));
        assert!(!realisable(h, 0.25, 0.002) && !realisable(h, 0.75, 0.002));
        assert!(realisable(h, 0.25, 0.004) && realisable(h, 0.75, 0.004));
        assert!(!realisable(h, 0.25, 0.00356));
    }

    /// The verdict's rule: a poor fit is not identifiable whatever its interval; a good one
    /// reproduces when the interval contains the paper's a, else contradicts.
    #[test]
    fn verdict_follows_the_interval_and_r2() {
        let law = |ci: [f64; 2], r2: f64| PowerLaw {
            a: 0.5 * (ci[0] + ci[1]),
            a_ci: ci,
            delta0: 0.02,
            r2,
            points: 8,
        };
        assert_eq!(verdict(Some(&law([0.5, 0.9], 0.9)), 0.68), "reproduced");
        assert_eq!(verdict(Some(&law([0.1, 0.3], 0.9)), 0.68), "contradicted");
        assert_eq!(
            verdict(Some(&law([-5.0, 5.0], 0.1)), 0.68),
            "not identifiable"
        );
        assert_eq!(verdict(None, 0.68), "not identifiable");
    }
}
