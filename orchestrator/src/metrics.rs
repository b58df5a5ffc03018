//! Metrics of a run (metrics.json and the batch summary), computed from "probes": controller
//! and plant outputs the master reads at every communication point whether or not they are
//! recorded. Every metric is `null` when the variables it needs are absent.
//!
//! The controller is the first instance with an output `p[1]`, `adm[1]` or `F_ctrl[1]`; the
//! plant is the first other instance with an output `F_ext[3]`. With row k at t_k and
//! h = step:
//! - `rms_p[i]`: sqrt(mean_k p_i(t_k)^2) over all rows (i = 1..6).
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
//! - timings (s): `wall_time` (instantiation to metrics, everything), `loop_time` (the
//!   stepping loop: exchange, sources, recording into memory, the FMUs' steps), `write_time`
//!   (formatting and writing results.csv, after the loop); `real_time_factor` =
//!   (stop - start) / loop_time (the co-simulation's), `wall_real_time_factor` =
//!   (stop - start) / wall_time (the whole run's), `steps_per_second` = steps / loop_time.

use std::collections::HashMap;
use std::sync::Arc;

use serde_json::{Value as Json, json};

use crate::description::{Causality, ModelDescription, Scalar};
use crate::fmu::Fmu;
use crate::plan::Plan;

fn output(md: &ModelDescription, name: &str) -> bool {
    md.variable(name)
        .is_some_and(|v| v.causality == Causality::Output)
}

fn controller(mds: &[&ModelDescription]) -> Option<usize> {
    mds.iter().position(|md| {
        ["p[1]", "adm[1]", "F_ctrl[1]"]
            .iter()
            .any(|n| output(md, n))
    })
}

fn plant(mds: &[&ModelDescription]) -> Option<usize> {
    let c = controller(mds);
    mds.iter()
        .enumerate()
        .position(|(k, md)| Some(k) != c && output(md, "F_ext[3]"))
}

/// The (instance index, variable) pairs the metrics read, for `plan::build`.
pub fn probes(fmus: &[Arc<Fmu>]) -> Vec<(usize, String)> {
    let mds: Vec<&ModelDescription> = fmus.iter().map(|f| &f.description).collect();
    let mut out = Vec::new();
    if let Some(c) = controller(&mds) {
        if output(mds[c], "tau.rate_limited") {
            out.push((c, "tau.rate_limited".to_string()));
        }
        for (base, n) in [("p", 6), ("adm", 6), ("F_ctrl", 6), ("tau", 7)] {
            for i in 1..=n {
                let name = format!("{base}[{i}]");
                if output(mds[c], &name) {
                    out.push((c, name));
                }
            }
        }
    }
    if let Some(p) = plant(&mds) {
        out.push((p, "F_ext[3]".into()));
    }
    out
}

/// Timings of a run.
#[derive(Clone, Copy, Debug, Default)]
pub struct Timing {
    pub wall_time: f64,
    pub loop_time: f64,
    pub write_time: f64,
}

/// The probed series a run's metrics are computed from, by local variable name.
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

impl Signals {
    /// Splits the probe data of a run (row-major, `plan.probes.len()` per row).
    pub fn from_probes(plan: &Plan, data: &[f64]) -> Signals {
        let width = plan.probes.len();
        let column = |k: usize| -> Vec<f64> {
            if width == 0 {
                Vec::new()
            } else {
                data.chunks_exact(width).map(|row| row[k]).collect()
            }
        };
        let mut s = Signals {
            step: plan.step,
            ..Signals::default()
        };
        let mds: Vec<&ModelDescription> =
            plan.instances.iter().map(|i| &i.fmu.description).collect();
        let c = controller(&mds);
        let pl = plant(&mds);
        for (k, (_, slot)) in plan.probes.iter().enumerate() {
            let inst = &plan.instances[slot.instance];
            let local = inst.reads.name(slot.kind, slot.index).to_string();
            if Some(slot.instance) == c {
                s.controller.insert(local, column(k));
            } else if Some(slot.instance) == pl && local == "F_ext[3]" {
                s.plant_fz = Some(column(k));
            }
        }
        if let Some(ci) = c {
            let inst = &plan.instances[ci];
            s.rate_max = inst
                .starts
                .iter()
                .find(|s| s.name == "tau.rate_max")
                .and_then(|s| {
                    if let Scalar::Real(x) = s.value {
                        Some(x)
                    } else {
                        None
                    }
                })
                .or_else(|| {
                    match inst
                        .fmu
                        .description
                        .variable("tau.rate_max")
                        .and_then(|v| v.start.clone())
                    {
                        Some(Scalar::Real(x)) => Some(x),
                        _ => None,
                    }
                });
        }
        s
    }
}

fn opt(x: Option<f64>) -> Json {
    x.filter(|v| v.is_finite()).map_or(Json::Null, |v| json!(v))
}

/// The metrics of [`Signals`] (see the module documentation).
pub fn evaluate(sig: &Signals) -> Json {
    let h = sig.step;
    let get = |base: &str, i: usize| {
        sig.controller
            .get(&format!("{base}[{i}]"))
            .filter(|v| !v.is_empty())
    };

    let rms: Vec<Json> = (1..=6)
        .map(|i| {
            get("p", i).map_or(Json::Null, |p| {
                json!((p.iter().map(|x| x * x).sum::<f64>() / p.len() as f64).sqrt())
            })
        })
        .collect();

    let mut switches = Vec::new();
    let mut jumps = Vec::new();
    let mut rate_jumps = Vec::new();
    for i in 1..=6 {
        let (Some(adm), Some(f)) = (get("adm", i), get("F_ctrl", i)) else {
            switches.push(Json::Null);
            jumps.push(Json::Null);
            rate_jumps.push(Json::Null);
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
        switches.push(json!(count));
        jumps.push(opt(jump));
        rate_jumps.push(opt(rate));
    }
    let max_of = |v: &[Json]| v.iter().filter_map(Json::as_f64).reduce(f64::max);

    let (mut overshoot, mut overshoot_abs, mut final_force) = (None, None, None);
    if let Some(&last) = sig.plant_fz.as_ref().and_then(|f| f.last()) {
        final_force = Some(last);
        if last.abs() >= 1e-9 {
            let s = last.signum();
            let peak = sig
                .plant_fz
                .as_ref()
                .unwrap()
                .iter()
                .map(|x| s * x)
                .fold(f64::NEG_INFINITY, f64::max);
            let abs = (peak - last.abs()).max(0.0);
            overshoot_abs = Some(abs);
            overshoot = Some(abs / last.abs());
        }
    }

    let mut saturations = None;
    if let Some(counter) = sig
        .controller
        .get("tau.rate_limited")
        .filter(|v| !v.is_empty())
    {
        // The controller counts rate-limited joint-ticks itself (cumulative output).
        saturations = Some((counter[counter.len() - 1] - counter[0]) as u64);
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
            saturations = Some(n as u64);
        }
    }

    json!({
        "rms_p": rms,
        "switches": switches,
        "force_jump": jumps,
        "force_rate_jump": rate_jumps,
        "force_jump_max": opt(max_of(&jumps)),
        "force_rate_jump_max": opt(max_of(&rate_jumps)),
        "force_final": opt(final_force),
        "force_overshoot": opt(overshoot),
        "force_overshoot_abs": opt(overshoot_abs),
        "torque_rate_saturations": saturations,
    })
}

/// metrics.json of a run from its probe data and timings.
pub fn compute(plan: &Plan, data: &[f64], timing: Timing, completed: bool) -> Json {
    let mut m = evaluate(&Signals::from_probes(plan, data));
    let sim = plan.stop - plan.start;
    m["completed"] = json!(completed);
    m["steps"] = json!(plan.steps);
    m["wall_time"] = json!(timing.wall_time);
    m["loop_time"] = json!(timing.loop_time);
    m["write_time"] = json!(timing.write_time);
    m["real_time_factor"] = opt(Some(sim / timing.loop_time));
    m["wall_real_time_factor"] = opt(Some(sim / timing.wall_time));
    m["steps_per_second"] = opt(Some(plan.steps as f64 / timing.loop_time));
    m
}

/// The deterministic scalar metrics of the batch summary (no timings), in column order.
pub const SUMMARY: &[&str] = &[
    "rms_p[1]",
    "rms_p[2]",
    "rms_p[3]",
    "rms_p[4]",
    "rms_p[5]",
    "rms_p[6]",
    "switches",
    "force_jump_max",
    "force_rate_jump_max",
    "force_overshoot",
    "torque_rate_saturations",
];

/// The summary values of a metrics.json (empty strings for null).
pub fn summary_values(m: &Json) -> Vec<String> {
    let fmt = |v: &Json| match v {
        Json::Null => String::new(),
        Json::Number(n) => match n.as_f64() {
            Some(x) if n.is_f64() => ryu::Buffer::new().format(x).to_string(),
            _ => n.to_string(),
        },
        other => other.to_string(),
    };
    let mut out = Vec::new();
    for i in 0..6 {
        out.push(fmt(&m["rms_p"][i]));
    }
    let switches: Option<u64> = m["switches"].as_array().and_then(|a| {
        let v: Vec<u64> = a.iter().filter_map(Json::as_u64).collect();
        (!v.is_empty()).then(|| v.iter().sum())
    });
    out.push(switches.map_or(String::new(), |s| s.to_string()));
    for k in [
        "force_jump_max",
        "force_rate_jump_max",
        "force_overshoot",
        "torque_rate_saturations",
    ] {
        out.push(fmt(&m[k]));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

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

    #[test]
    fn everything_is_null_without_the_variables() {
        let m = evaluate(&Signals {
            step: 0.1,
            ..Signals::default()
        });
        assert!(m["rms_p"].as_array().unwrap().iter().all(Json::is_null));
        assert!(m["switches"][0].is_null() && m["force_jump_max"].is_null());
        assert!(m["force_overshoot"].is_null() && m["torque_rate_saturations"].is_null());
        assert_eq!(summary_values(&m), vec![String::new(); SUMMARY.len()]);
    }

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
        assert_eq!(m["rms_p"][0], json!((25.0f64 / 4.0).sqrt()));
        assert!(m["rms_p"][1].is_null());
        assert_eq!(m["switches"][2], 2);
        // Jumps: |4 - 1| = 3 at k = 2, |8 - 5| = 3 at k = 5; rates: |(3 - 1)/h| = 4, |(3 - 1)/h| = 4.
        assert_eq!(m["force_jump"][2], 3.0);
        assert_eq!(m["force_rate_jump"][2], 4.0);
        assert_eq!(m["force_jump_max"], 3.0);
        assert_eq!(m["force_overshoot_abs"], 2.0);
        assert_eq!(m["force_overshoot"], 0.2);
        assert_eq!(m["torque_rate_saturations"], 3, "tau[1] twice, tau[2] once");
        let row = summary_values(&m);
        assert_eq!(row[0], "2.5");
        assert_eq!(row[6], "2");
        // The controller's own counter wins when it exists.
        s.controller
            .insert("tau.rate_limited".into(), vec![0.0, 0.0, 4.0, 7.0]);
        assert_eq!(evaluate(&s)["torque_rate_saturations"], 7);
    }
}
