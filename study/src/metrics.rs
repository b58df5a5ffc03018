//! The per-run metrics of switching and force ([`SwitchMetrics`], the study's [`Hook`] into the
//! master), from probes of the product FMUs' outputs, read at every communication point
//! whether recorded or not. The controller is the first instance of `HybridController.fmu`,
//! the plant the first of `PandaEnvironment.fmu` (by modelIdentifier); every metric is `None`
//! (null) when the variables it needs are absent.
//!
//! With row k at t_k and h = step:
//! - `rms_p[i]`: sqrt(mean_k p_i(t_k)^2) over all rows (i = 1..6), p = x - x_ref (eq. 20).
//! - switches of DoF i: rows k >= 1 with adm_i(t_{k-1}) = false and adm_i(t_k) = true (the
//!   impedance-to-admittance switch happened during the step that ended at t_k).
//! - The switch's effect on the control force (section 3.1, eqs. 13-16), against the force
//!   the impedance law would have produced: the controller outputs its impedance candidate
//!   `F_imp` (eq. 4) at every tick, whatever the phase. Row k's command is computed from the
//!   plant's row k-1, which the impedance command of row k-2 drove; so in the master's
//!   one-step-delayed loop (Jacobi, no direct feedthrough) F_imp at rows k and k+1 is exactly
//!   the impedance counterfactual, computed on the same inputs as F_ctrl. With
//!   d_j = F_ctrl,i(t_{k+j}) - F_imp,i(t_{k+j}) over the first [`WINDOW`] = 2 admittance rows,
//!   `force_mismatch[i]` = max over the switches of max_j |d_j| (N or N.m) and
//!   `force_rate_mismatch[i]` = max over the switches of |d_1 - d_0| / h (N/s), the mismatch
//!   of the rate of F_ctrl after the switch against the rate of F_IMP.
//! - `model_rate_mismatch[i]`: max over the switches of |dF_jump_i(t_k)|, the controller's own
//!   F_ADM' - F_IMP' at the switch (e_d'' by eq. 8, x'' and F_IMP' its backward-difference
//!   estimates): what the initialisations minimise, in the controller's terms.
//! - The same for the measured contact force F_ext,i of the plant (the paper's aim (i)): row
//!   k+1 is the first the switch's command acts on, so the reference is the quadratic through
//!   rows k-2, k-1, k extrapolated to rows k+1 and k+2, P(j) = F(t_k) + j (F(t_k) -
//!   F(t_{k-1})) + j (j + 1) / 2 (F(t_k) - 2 F(t_{k-1}) + F(t_{k-2})); with r_0 = 0 and
//!   r_j = F_ext,i(t_{k+j}) - P(j) over the rows the window's admittance commands drove,
//!   `contact_force_mismatch[i]` = max over the switches of max_j |r_j| and
//!   `contact_force_rate_mismatch[i]` = max over the switches of max_j |r_j - r_{j-1}| / h.
//!   Its floor is the extrapolation's own error, of order h^3 times the third derivative.
//! - `force_overshoot`: of the plant's measured F_ext[3] (z) over its final value F_N:
//!   (max_k s F(t_k) - |F_N|) / |F_N| with s = sign(F_N), clamped at 0; null when
//!   |F_N| < 1e-9. `force_overshoot_abs` is the same in N.
//! - `torque_rate_saturations`: the increase of the controller's cumulative output
//!   `tau.rate_limited` (joint-ticks limited by tau.rate_max) over the run when it has one;
//!   otherwise the pairs (row k >= 1, joint j) with
//!   |tau_j(t_k) - tau_j(t_{k-1})| >= tau.rate_max * h * (1 - 1e-9), from the controller's
//!   `tau[j]` outputs and its `tau.rate_max` parameter (the run's start value, else the
//!   FMU's).

use std::collections::HashMap;
use std::sync::Arc;

use fmi2_slave::{Model, Scalar};
use orchestrator::description::Causality;
use orchestrator::fmu::Fmu;
use orchestrator::hook::{Hook, Probes, Series};
use orchestrator::plan::Plan;
use orchestrator::scenario::Scenario;
use serde::{Deserialize, Serialize};

/// The controller's modelIdentifier.
pub const CONTROLLER: &str = hybrid_controller::HybridController::MODEL_IDENTIFIER;
/// The plant's modelIdentifier.
pub const PLANT: &str = panda_environment::PandaEnvironment::MODEL_IDENTIFIER;

/// The Cartesian DoF z (0-based), the one the paper's task switches.
pub const Z: usize = 2;

/// The admittance rows after a switch on which F_imp is the exact impedance counterfactual
/// (the switch row and the next; see the module documentation).
pub const WINDOW: usize = 2;

/// The study's hook: probes of the controller and the plant, [`Metrics`] per run,
/// [`Summary`] columns per sweep run.
#[derive(Clone, Copy, Debug, Default)]
pub struct SwitchMetrics;

/// [`SwitchMetrics`] that also keeps the series of one variable (`instance.name`) in memory
/// ([`Metrics::kept`]), so that a consumer of many runs (the tuning study's eq. 19) needs no
/// results.csv of them. Its summary is [`SwitchMetrics`]'s.
#[derive(Clone, Debug)]
pub struct Keeping {
    pub variable: String,
}

impl Keeping {
    /// The instance (index into the scenario's instances) and variable name kept.
    fn target(&self, names: impl Iterator<Item = String>) -> Option<(usize, String)> {
        let (inst, var) = self.variable.split_once('.')?;
        let i = names.into_iter().position(|n| n == inst)?;
        Some((i, var.to_string()))
    }
}

impl Hook for Keeping {
    type Metrics = Metrics;
    type Summary = Summary;

    fn probes(&self, scenario: &Scenario, fmus: &[Arc<Fmu>]) -> Vec<(usize, String)> {
        let mut out = SwitchMetrics.probes(scenario, fmus);
        if let Some(t) = self.target(scenario.instances.iter().map(|i| i.name.clone()))
            && !out.contains(&t)
        {
            out.push(t);
        }
        out
    }

    fn metrics(&self, plan: &Plan, probes: &Probes<'_>) -> Metrics {
        let mut m = SwitchMetrics.metrics(plan, probes);
        m.kept = self
            .target(plan.instances.iter().map(|i| i.name.clone()))
            .and_then(|(i, var)| probes.series(i, &var));
        m
    }

    fn summary(&self, m: &Metrics) -> Summary {
        SwitchMetrics.summary(m)
    }
}

/// metrics.json's metrics of switching and force (see the module documentation); arrays are
/// per Cartesian DoF x, y, z, roll, pitch, yaw.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Metrics {
    pub rms_p: [Option<f64>; 6],
    pub switches: [Option<u64>; 6],
    pub force_mismatch: [Option<f64>; 6],
    pub force_rate_mismatch: [Option<f64>; 6],
    pub model_rate_mismatch: [Option<f64>; 6],
    pub contact_force_mismatch: [Option<f64>; 6],
    pub contact_force_rate_mismatch: [Option<f64>; 6],
    /// The largest of each array over the DoFs.
    pub force_mismatch_max: Option<f64>,
    pub force_rate_mismatch_max: Option<f64>,
    pub model_rate_mismatch_max: Option<f64>,
    pub contact_force_mismatch_max: Option<f64>,
    pub contact_force_rate_mismatch_max: Option<f64>,
    pub force_final: Option<f64>,
    pub force_overshoot: Option<f64>,
    pub force_overshoot_abs: Option<f64>,
    pub torque_rate_saturations: Option<u64>,
    /// The series of the variable a [`Keeping`] hook keeps (one value per communication
    /// point, the probes' values, equal to results.csv's column); not in metrics.json.
    #[serde(skip)]
    pub kept: Option<Vec<f64>>,
}

/// The deterministic scalar metrics of a sweep's summary.csv (no timings), in column order.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Summary {
    #[serde(rename = "rms_p[1]")]
    pub rms_p_1: Option<f64>,
    #[serde(rename = "rms_p[2]")]
    pub rms_p_2: Option<f64>,
    #[serde(rename = "rms_p[3]")]
    pub rms_p_3: Option<f64>,
    #[serde(rename = "rms_p[4]")]
    pub rms_p_4: Option<f64>,
    #[serde(rename = "rms_p[5]")]
    pub rms_p_5: Option<f64>,
    #[serde(rename = "rms_p[6]")]
    pub rms_p_6: Option<f64>,
    /// Switches over all DoFs.
    pub switches: Option<u64>,
    pub force_mismatch_max: Option<f64>,
    pub force_rate_mismatch_max: Option<f64>,
    pub model_rate_mismatch_max: Option<f64>,
    pub contact_force_mismatch_max: Option<f64>,
    pub contact_force_rate_mismatch_max: Option<f64>,
    pub force_overshoot: Option<f64>,
    pub torque_rate_saturations: Option<u64>,
}

/// The first instance of `model_identifier`.
fn instance_of(fmus: &[Arc<Fmu>], model_identifier: &str) -> Option<usize> {
    fmus.iter()
        .position(|f| f.description.model_identifier == model_identifier)
}

fn has_output(fmu: &Fmu, name: &str) -> bool {
    fmu.description
        .variable(name)
        .is_some_and(|v| v.causality == Causality::Output)
}

/// The controller outputs the metrics read: `p`, `adm`, `F_ctrl`, `F_imp`, `dF_jump`, and
/// `tau.rate_limited` when the controller counts its rate-limited ticks, else `tau` (from
/// which [`evaluate`] counts them).
fn controller_probes(fmu: &Fmu) -> Vec<String> {
    let mut out = Vec::new();
    let counted = has_output(fmu, "tau.rate_limited");
    if counted {
        out.push("tau.rate_limited".to_string());
    }
    let tau = if counted { 0 } else { 7 };
    for (base, n) in [
        ("p", 6),
        ("adm", 6),
        ("F_ctrl", 6),
        ("F_imp", 6),
        ("dF_jump", 6),
        ("tau", tau),
    ] {
        for i in 1..=n {
            let name = format!("{base}[{i}]");
            if has_output(fmu, &name) {
                out.push(name);
            }
        }
    }
    out
}

/// The controller's `tau.rate_max`: the run's start value, else the FMU's.
fn rate_max(plan: &Plan, controller: usize) -> Option<f64> {
    let inst = &plan.instances[controller];
    let started = inst.starts.iter().find(|s| s.name == "tau.rate_max");
    match started.map(|s| &s.value) {
        Some(Scalar::Real(x)) => Some(*x),
        Some(_) => None,
        None => match inst.fmu.description.variable("tau.rate_max")?.start {
            Some(Scalar::Real(x)) => Some(x),
            _ => None,
        },
    }
}

/// The probed series a run's metrics are computed from, by variable name (views of the run's
/// probes, [`Series`]).
#[derive(Clone, Debug, Default)]
pub struct Signals<'a> {
    /// The communication step h.
    pub step: f64,
    /// Controller outputs (`p[1]`, `adm[1]`, `F_ctrl[1]`, `F_imp[1]`, `dF_jump[1]`,
    /// `tau[1]`, `tau.rate_limited`).
    pub controller: HashMap<&'a str, Series<'a>>,
    /// The plant's `F_ext[1..6]` (None where it has no such output).
    pub plant_f_ext: [Option<Series<'a>>; 6],
    /// The controller's `tau.rate_max`.
    pub rate_max: Option<f64>,
}

impl Hook for SwitchMetrics {
    type Metrics = Metrics;
    type Summary = Summary;

    fn probes(&self, _: &Scenario, fmus: &[Arc<Fmu>]) -> Vec<(usize, String)> {
        let mut out = Vec::new();
        if let Some(c) = instance_of(fmus, CONTROLLER) {
            out.extend(controller_probes(&fmus[c]).into_iter().map(|n| (c, n)));
        }
        if let Some(p) = instance_of(fmus, PLANT) {
            for i in 1..=6 {
                let name = format!("F_ext[{i}]");
                if has_output(&fmus[p], &name) {
                    out.push((p, name));
                }
            }
        }
        out
    }

    fn metrics(&self, plan: &Plan, probes: &Probes<'_>) -> Metrics {
        let ids = || {
            plan.instances
                .iter()
                .map(|i| i.fmu.description.model_identifier.as_str())
        };
        let mut s = Signals {
            step: probes.step(),
            ..Signals::default()
        };
        if let Some(c) = ids().position(|id| id == CONTROLLER) {
            s.controller = probes.views_of(c).collect();
            s.rate_max = rate_max(plan, c);
        }
        if let Some(p) = ids().position(|id| id == PLANT) {
            s.plant_f_ext = std::array::from_fn(|i| probes.find(p, &format!("F_ext[{}]", i + 1)));
        }
        evaluate(&s)
    }

    fn summary(&self, m: &Metrics) -> Summary {
        let switches = m.switches.iter().flatten().copied().reduce(|a, b| a + b);
        Summary {
            rms_p_1: m.rms_p[0],
            rms_p_2: m.rms_p[1],
            rms_p_3: m.rms_p[2],
            rms_p_4: m.rms_p[3],
            rms_p_5: m.rms_p[4],
            rms_p_6: m.rms_p[5],
            switches,
            force_mismatch_max: m.force_mismatch_max,
            force_rate_mismatch_max: m.force_rate_mismatch_max,
            model_rate_mismatch_max: m.model_rate_mismatch_max,
            contact_force_mismatch_max: m.contact_force_mismatch_max,
            contact_force_rate_mismatch_max: m.contact_force_rate_mismatch_max,
            force_overshoot: m.force_overshoot,
            torque_rate_saturations: m.torque_rate_saturations,
        }
    }
}

fn finite(x: Option<f64>) -> Option<f64> {
    x.filter(|v| v.is_finite())
}

/// Raises `acc` to the largest of `values` (None stays None when `values` is empty).
fn worst(acc: &mut Option<f64>, values: impl Iterator<Item = f64>) {
    for v in values {
        *acc = Some(acc.map_or(v, |a: f64| a.max(v)));
    }
}

/// The metrics of [`Signals`] (see the module documentation).
pub fn evaluate(sig: &Signals) -> Metrics {
    let h = sig.step;
    let get = |base: &str, i: usize| {
        sig.controller
            .get(format!("{base}[{i}]").as_str())
            .copied()
            .filter(|v| !v.is_empty())
    };
    let mut m = Metrics::default();
    for i in 0..6 {
        m.rms_p[i] =
            get("p", i + 1).map(|p| (p.iter().map(|x| x * x).sum::<f64>() / p.len() as f64).sqrt());
        let Some(adm) = get("adm", i + 1) else {
            continue;
        };
        let switch_rows: Vec<usize> = (1..adm.len())
            .filter(|&k| adm[k - 1] == 0.0 && adm[k] != 0.0)
            .collect();
        m.switches[i] = Some(switch_rows.len() as u64);
        // The window's admittance rows after the switch at row k: k, k + 1, ...
        let window = |k: usize| {
            (k..(k + WINDOW).min(adm.len()))
                .take_while(|&j| adm[j] != 0.0)
                .count()
        };
        if let (Some(f), Some(imp)) = (get("F_ctrl", i + 1), get("F_imp", i + 1)) {
            let (mut force, mut rate) = (None, None);
            for &k in &switch_rows {
                let d: Vec<f64> = (k..k + window(k))
                    .take_while(|&j| j < f.len().min(imp.len()))
                    .map(|j| f[j] - imp[j])
                    .collect();
                worst(&mut force, d.iter().map(|x| x.abs()));
                worst(&mut rate, d.windows(2).map(|w| (w[1] - w[0]).abs() / h));
            }
            m.force_mismatch[i] = finite(force);
            m.force_rate_mismatch[i] = finite(rate);
        }
        if let Some(df) = get("dF_jump", i + 1) {
            let mut model = None;
            worst(
                &mut model,
                switch_rows.iter().filter_map(|&k| df.get(k)).map(f64::abs),
            );
            m.model_rate_mismatch[i] = finite(model);
        }
        if let Some(fe) = sig.plant_f_ext[i].filter(|v| !v.is_empty()) {
            let (mut force, mut rate) = (None, None);
            for &k in switch_rows.iter().filter(|&&k| k >= 2 && k < fe.len()) {
                // Rows k + 1 ..= k + window: driven by the window's admittance commands.
                let (f0, f1, f2) = (fe[k], fe[k - 1], fe[k - 2]);
                let extrapolated = |j: usize| {
                    let s = (j - k) as f64;
                    f0 + s * (f0 - f1) + 0.5 * s * (s + 1.0) * (f0 - 2.0 * f1 + f2)
                };
                let r: Vec<f64> = std::iter::once(0.0)
                    .chain(
                        (k + 1..=k + window(k))
                            .take_while(|&j| j < fe.len())
                            .map(|j| fe[j] - extrapolated(j)),
                    )
                    .collect();
                worst(&mut force, r[1..].iter().map(|x| x.abs()));
                worst(&mut rate, r.windows(2).map(|w| (w[1] - w[0]).abs() / h));
            }
            m.contact_force_mismatch[i] = finite(force);
            m.contact_force_rate_mismatch[i] = finite(rate);
        }
    }
    let max_of = |v: &[Option<f64>; 6]| finite(v.iter().flatten().copied().reduce(f64::max));
    m.force_mismatch_max = max_of(&m.force_mismatch);
    m.force_rate_mismatch_max = max_of(&m.force_rate_mismatch);
    m.model_rate_mismatch_max = max_of(&m.model_rate_mismatch);
    m.contact_force_mismatch_max = max_of(&m.contact_force_mismatch);
    m.contact_force_rate_mismatch_max = max_of(&m.contact_force_rate_mismatch);

    if let Some(fz) = sig.plant_f_ext[Z]
        && let Some(last) = fz.last()
    {
        m.force_final = finite(Some(last));
        if last.abs() >= 1e-9 {
            let s = last.signum();
            let peak = fz.iter().map(|x| s * x).fold(f64::NEG_INFINITY, f64::max);
            let abs = (peak - last.abs()).max(0.0);
            m.force_overshoot_abs = finite(Some(abs));
            m.force_overshoot = finite(Some(abs / last.abs()));
        }
    }

    if let Some(counter) = sig
        .controller
        .get("tau.rate_limited")
        .copied()
        .filter(|v| !v.is_empty())
    {
        // The controller counts rate-limited joint-ticks itself (cumulative output).
        m.torque_rate_saturations = Some((counter[counter.len() - 1] - counter[0]) as u64);
    } else if let Some(rmax) = sig.rate_max {
        let taus: Vec<Series> = (1..=7).filter_map(|j| get("tau", j)).collect();
        if !taus.is_empty() {
            let limit = rmax * h * (1.0 - 1e-9);
            let n: usize = taus
                .iter()
                .map(|t| {
                    t.iter()
                        .zip(t.iter().skip(1))
                        .filter(|(a, b)| (b - a).abs() >= limit)
                        .count()
                })
                .sum();
            m.torque_rate_saturations = Some(n as u64);
        }
    }
    m
}

#[cfg(test)]
mod tests {
    use super::*;
    use orchestrator::hook::summary_fields;

    fn signals<'a>(pairs: &'a [(&'a str, Vec<f64>)]) -> Signals<'a> {
        Signals {
            step: 0.5,
            controller: pairs
                .iter()
                .map(|(k, v)| (*k, v.as_slice().into()))
                .collect(),
            ..Signals::default()
        }
    }

    /// Without the variables every metric is None and every summary field empty.
    #[test]
    fn everything_is_none_without_the_variables() {
        let m = evaluate(&Signals {
            step: 0.1,
            ..Signals::default()
        });
        assert_eq!(m, Metrics::default());
        let (header, row) = summary_fields(&SwitchMetrics.summary(&m)).unwrap();
        assert_eq!(header.len(), 14);
        assert_eq!(header[0], "rms_p[1]");
        assert_eq!(row, vec![String::new(); 14]);
    }

    /// Hand-computed series (the module documentation's definitions).
    #[test]
    fn rms_switch_mismatches_overshoot_and_saturations() {
        let pairs = [
            ("p[1]", vec![3.0, -4.0, 0.0, 0.0]),
            // Switches at rows 2 and 5; the second has one admittance row only.
            ("adm[3]", vec![0.0, 0.0, 1.0, 1.0, 0.0, 1.0]),
            ("F_ctrl[3]", vec![0.0, 1.0, 4.0, 4.0, 5.0, 8.0]),
            ("F_imp[3]", vec![0.0, 1.0, 2.0, 3.0, 5.0, 6.0]),
            ("dF_jump[3]", vec![0.0, 0.0, -7.0, -7.0, -7.0, 3.0]),
            ("tau[1]", vec![0.0, 1.0, 1.5, 2.5]),
            ("tau[2]", vec![0.0, 0.0, 1.0, 1.0]),
        ];
        let mut s = signals(&pairs);
        s.rate_max = Some(2.0); // limit per step: 2 * 0.5 = 1
        let fz = [0.0, 6.0, 10.0, 12.0, 8.0];
        s.plant_f_ext[Z] = Some(fz.as_slice().into());
        let m = evaluate(&s);
        assert_eq!(m.rms_p[0], Some((25.0f64 / 4.0).sqrt()));
        assert_eq!(m.rms_p[1], None);
        assert_eq!(m.switches[Z], Some(2));
        // Row 2: d = (4 - 2, 4 - 3) = (2, 1), rate |1 - 2| / h = 2; row 5: d = (2), no rate.
        assert_eq!(m.force_mismatch[Z], Some(2.0));
        assert_eq!(m.force_rate_mismatch[Z], Some(2.0));
        assert_eq!(m.model_rate_mismatch[Z], Some(7.0));
        // F_ext at the switch of row 2: the quadratic through (0, 6, 10) extrapolates to 12
        // and 12 at rows 3 and 4: r = (0, 0, -4), rate 4 / h = 8. Row 5 has no F_ext.
        assert_eq!(m.contact_force_mismatch[Z], Some(4.0));
        assert_eq!(m.contact_force_rate_mismatch[Z], Some(8.0));
        assert_eq!(m.force_mismatch_max, Some(2.0));
        assert_eq!(m.contact_force_rate_mismatch_max, Some(8.0));
        assert_eq!(m.force_overshoot_abs, Some(4.0));
        assert_eq!(m.force_overshoot, Some(0.5));
        assert_eq!(
            m.torque_rate_saturations,
            Some(3),
            "tau[1] twice, tau[2] once"
        );
        let (_, row) = summary_fields(&SwitchMetrics.summary(&m)).unwrap();
        assert_eq!(row[0], "2.5");
        assert_eq!(row[6], "2");
        assert_eq!(row[9], "7.0");
        // The controller's own counter wins when it exists.
        let counter = [0.0, 0.0, 4.0, 7.0];
        s.controller
            .insert("tau.rate_limited", counter.as_slice().into());
        assert_eq!(evaluate(&s).torque_rate_saturations, Some(7));
    }

    /// Without F_imp there is no force mismatch (F_ctrl alone cannot say what impedance would
    /// have done), while the switches are still counted.
    #[test]
    fn no_mismatch_without_the_impedance_candidate() {
        let pairs = [
            ("adm[3]", vec![0.0, 1.0, 1.0]),
            ("F_ctrl[3]", vec![0.0, 1.0, 4.0]),
        ];
        let s = signals(&pairs);
        let m = evaluate(&s);
        assert_eq!(m.switches[Z], Some(1));
        assert_eq!(
            (m.force_mismatch[Z], m.force_rate_mismatch[Z]),
            (None, None)
        );
    }

    /// metrics.json round trip: what the run writes, the study reads back unchanged.
    #[test]
    fn metrics_round_trip_through_json() {
        let mut m = Metrics::default();
        m.rms_p[2] = Some(0.125);
        m.switches[2] = Some(7);
        m.force_overshoot = Some(0.5);
        let text = serde_json::to_string(&m).unwrap();
        assert_eq!(serde_json::from_str::<Metrics>(&text).unwrap(), m);
    }
}
