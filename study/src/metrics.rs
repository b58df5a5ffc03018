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
//! - `force_jump[i]` = max over the switches of |F_i(t_k) - F_i(t_{k-1})| (N or N.m), with
//!   F = the controller output `F_ctrl`; `force_rate_jump[i]` = max over the switches (k >= 2)
//!   of |(F_i(t_k) - F_i(t_{k-1}))/h - (F_i(t_{k-1}) - F_i(t_{k-2}))/h| (N/s). For a force
//!   continuous across the switch the jump is O(h dF/dt), for a continuous rate O(h d2F/dt2).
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
use orchestrator::hook::{Hook, Probes};
use orchestrator::plan::Plan;
use orchestrator::scenario::Scenario;
use serde::{Deserialize, Serialize};

/// The controller's modelIdentifier.
pub const CONTROLLER: &str = hybrid_controller::HybridController::MODEL_IDENTIFIER;
/// The plant's modelIdentifier.
pub const PLANT: &str = panda_environment::PandaEnvironment::MODEL_IDENTIFIER;

/// The Cartesian DoF z (0-based), the one the paper's task switches.
pub const Z: usize = 2;

/// The study's hook: probes of the controller and the plant, [`Metrics`] per run,
/// [`Summary`] columns per sweep run.
#[derive(Clone, Copy, Debug, Default)]
pub struct SwitchMetrics;

/// metrics.json's metrics of switching and force (see the module documentation); arrays are
/// per Cartesian DoF x, y, z, roll, pitch, yaw.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Metrics {
    pub rms_p: [Option<f64>; 6],
    pub switches: [Option<u64>; 6],
    pub force_jump: [Option<f64>; 6],
    pub force_rate_jump: [Option<f64>; 6],
    pub force_jump_max: Option<f64>,
    pub force_rate_jump_max: Option<f64>,
    pub force_final: Option<f64>,
    pub force_overshoot: Option<f64>,
    pub force_overshoot_abs: Option<f64>,
    pub torque_rate_saturations: Option<u64>,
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
    pub force_jump_max: Option<f64>,
    pub force_rate_jump_max: Option<f64>,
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

/// The controller outputs the metrics read: `tau.rate_limited`, `p`, `adm`, `F_ctrl`, `tau`.
fn controller_probes(fmu: &Fmu) -> Vec<String> {
    let mut out = Vec::new();
    if has_output(fmu, "tau.rate_limited") {
        out.push("tau.rate_limited".to_string());
    }
    for (base, n) in [("p", 6), ("adm", 6), ("F_ctrl", 6), ("tau", 7)] {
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

/// The probed series a run's metrics are computed from, by variable name.
#[derive(Clone, Debug, Default)]
pub struct Signals {
    /// The communication step h.
    pub step: f64,
    /// Controller outputs (`p[1]`, `adm[1]`, `F_ctrl[1]`, `tau[1]`, `tau.rate_limited`).
    pub controller: HashMap<String, Vec<f64>>,
    /// The plant's `F_ext[3]`.
    pub plant_fz: Option<Vec<f64>>,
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
        if let Some(p) = instance_of(fmus, PLANT)
            && has_output(&fmus[p], "F_ext[3]")
        {
            out.push((p, "F_ext[3]".to_string()));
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
            s.controller = probes.of(c).map(|(n, v)| (n.to_string(), v)).collect();
            s.rate_max = rate_max(plan, c);
        }
        if let Some(p) = ids().position(|id| id == PLANT) {
            s.plant_fz = probes.series(p, "F_ext[3]");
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
            force_jump_max: m.force_jump_max,
            force_rate_jump_max: m.force_rate_jump_max,
            force_overshoot: m.force_overshoot,
            torque_rate_saturations: m.torque_rate_saturations,
        }
    }
}

fn finite(x: Option<f64>) -> Option<f64> {
    x.filter(|v| v.is_finite())
}

/// The metrics of [`Signals`] (see the module documentation).
pub fn evaluate(sig: &Signals) -> Metrics {
    let h = sig.step;
    let get = |base: &str, i: usize| {
        sig.controller
            .get(&format!("{base}[{i}]"))
            .filter(|v| !v.is_empty())
    };
    let mut m = Metrics::default();
    for i in 0..6 {
        m.rms_p[i] =
            get("p", i + 1).map(|p| (p.iter().map(|x| x * x).sum::<f64>() / p.len() as f64).sqrt());
        let (Some(adm), Some(f)) = (get("adm", i + 1), get("F_ctrl", i + 1)) else {
            continue;
        };
        let (mut count, mut jump, mut rate): (u64, Option<f64>, Option<f64>) = (0, None, None);
        for k in 1..adm.len().min(f.len()) {
            if adm[k - 1] == 0.0 && adm[k] != 0.0 {
                count += 1;
                let j = (f[k] - f[k - 1]).abs();
                jump = Some(jump.map_or(j, |m: f64| m.max(j)));
                if k >= 2 {
                    let r = ((f[k] - f[k - 1]) / h - (f[k - 1] - f[k - 2]) / h).abs();
                    rate = Some(rate.map_or(r, |m: f64| m.max(r)));
                }
            }
        }
        m.switches[i] = Some(count);
        m.force_jump[i] = finite(jump);
        m.force_rate_jump[i] = finite(rate);
    }
    let max_of = |v: &[Option<f64>; 6]| v.iter().flatten().copied().reduce(f64::max);
    m.force_jump_max = finite(max_of(&m.force_jump));
    m.force_rate_jump_max = finite(max_of(&m.force_rate_jump));

    if let Some(fz) = &sig.plant_fz
        && let Some(&last) = fz.last()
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
        .filter(|v| !v.is_empty())
    {
        // The controller counts rate-limited joint-ticks itself (cumulative output).
        m.torque_rate_saturations = Some((counter[counter.len() - 1] - counter[0]) as u64);
    } else if let Some(rmax) = sig.rate_max {
        let taus: Vec<&Vec<f64>> = (1..=7).filter_map(|j| get("tau", j)).collect();
        if !taus.is_empty() {
            let limit = rmax * h * (1.0 - 1e-9);
            let n: usize = taus
                .iter()
                .map(|t| {
                    t.windows(2)
                        .filter(|w| (w[1] - w[0]).abs() >= limit)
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

    fn signals(pairs: &[(&str, Vec<f64>)]) -> Signals {
        Signals {
            step: 0.5,
            controller: pairs
                .iter()
                .map(|(k, v)| (k.to_string(), v.clone()))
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
        assert_eq!(header.len(), 11);
        assert_eq!(header[0], "rms_p[1]");
        assert_eq!(row, vec![String::new(); 11]);
    }

    /// Hand-computed series (the module documentation's definitions).
    #[test]
    fn rms_switch_jumps_overshoot_and_saturations() {
        let mut s = signals(&[
            ("p[1]", vec![3.0, -4.0, 0.0, 0.0]),
            ("adm[3]", vec![0.0, 0.0, 1.0, 1.0, 0.0, 1.0]),
            // F: ramp 0, 1, then +3 at the first switch (k = 2), then 4, 5, 8 at k = 5.
            ("F_ctrl[3]", vec![0.0, 1.0, 4.0, 4.0, 5.0, 8.0]),
            ("tau[1]", vec![0.0, 1.0, 1.5, 2.5]),
            ("tau[2]", vec![0.0, 0.0, 1.0, 1.0]),
        ]);
        s.rate_max = Some(2.0); // limit per step: 2 * 0.5 = 1
        s.plant_fz = Some(vec![0.0, 6.0, 12.0, 9.0, 10.0]);
        let m = evaluate(&s);
        assert_eq!(m.rms_p[0], Some((25.0f64 / 4.0).sqrt()));
        assert_eq!(m.rms_p[1], None);
        assert_eq!(m.switches[Z], Some(2));
        // Jumps: |4 - 1| = 3 at k = 2, |8 - 5| = 3 at k = 5; rates: |(3 - 1)/h| = 4, |(3 - 1)/h| = 4.
        assert_eq!(m.force_jump[Z], Some(3.0));
        assert_eq!(m.force_rate_jump[Z], Some(4.0));
        assert_eq!(m.force_jump_max, Some(3.0));
        assert_eq!(m.force_overshoot_abs, Some(2.0));
        assert_eq!(m.force_overshoot, Some(0.2));
        assert_eq!(
            m.torque_rate_saturations,
            Some(3),
            "tau[1] twice, tau[2] once"
        );
        let (_, row) = summary_fields(&SwitchMetrics.summary(&m)).unwrap();
        assert_eq!(row[0], "2.5");
        assert_eq!(row[6], "2");
        // The controller's own counter wins when it exists.
        s.controller
            .insert("tau.rate_limited".into(), vec![0.0, 0.0, 4.0, 7.0]);
        assert_eq!(evaluate(&s).torque_rate_saturations, Some(7));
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
