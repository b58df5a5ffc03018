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
//! - `wall_time` (s, instantiation to termination), `loop_time` (the stepping loop),
//!   `real_time_factor` = (stop - start) / wall_time, `steps_per_second` = steps / loop_time.

use serde_json::{Value as Json, json};

use crate::description::{Causality, Start};
use crate::plan::{Plan, PlannedInstance, Value};

fn output(inst: &PlannedInstance, name: &str) -> bool {
    inst.fmu
        .description
        .variable(name)
        .is_some_and(|v| v.causality == Causality::Output)
}

fn controller(instances: &[PlannedInstance]) -> Option<usize> {
    instances
        .iter()
        .position(|i| ["p[1]", "adm[1]", "F_ctrl[1]"].iter().any(|n| output(i, n)))
}

fn plant(instances: &[PlannedInstance]) -> Option<usize> {
    let c = controller(instances);
    instances
        .iter()
        .enumerate()
        .position(|(k, i)| Some(k) != c && output(i, "F_ext[3]"))
}

/// The (instance, variable) pairs the metrics read.
pub fn probes(instances: &[PlannedInstance]) -> Vec<(usize, String)> {
    let mut out = Vec::new();
    if let Some(c) = controller(instances) {
        if output(&instances[c], "tau.rate_limited") {
            out.push((c, "tau.rate_limited".to_string()));
        }
        for (base, n) in [("p", 6), ("adm", 6), ("F_ctrl", 6), ("tau", 7)] {
            for i in 1..=n {
                let name = format!("{base}[{i}]");
                if output(&instances[c], &name) {
                    out.push((c, name));
                }
            }
        }
    }
    if let Some(p) = plant(instances) {
        out.push((p, "F_ext[3]".into()));
    }
    out
}

/// Timings of a run.
#[derive(Clone, Copy, Debug, Default)]
pub struct Timing {
    pub wall_time: f64,
    pub loop_time: f64,
}

/// The series of probe `name` (instance.variable), if probed.
fn series<'a>(
    plan: &Plan,
    data: &'a [f64],
    name: &str,
) -> Option<impl Iterator<Item = f64> + use<'a>> {
    let width = plan.probes.len();
    let col = plan.probes.iter().position(|(n, _)| n == name)?;
    Some(data.chunks_exact(width).map(move |row| row[col]))
}

fn opt(x: Option<f64>) -> Json {
    x.filter(|v| v.is_finite()).map_or(Json::Null, |v| json!(v))
}

/// metrics.json of a run with `rows` rows of probe data.
pub fn compute(plan: &Plan, data: &[f64], timing: Timing, completed: bool) -> Json {
    let h = plan.step;
    let c = controller(&plan.instances).map(|i| plan.instances[i].name.clone());
    let name = |base: &str, i: usize| {
        c.as_ref()
            .map(|c| format!("{c}.{base}[{i}]"))
            .unwrap_or_default()
    };

    let rms: Vec<Json> = (1..=6)
        .map(|i| {
            series(plan, data, &name("p", i)).map_or(Json::Null, |s| {
                let (sum, n) = s.fold((0.0, 0usize), |(a, n), x| (a + x * x, n + 1));
                if n == 0 {
                    Json::Null
                } else {
                    json!((sum / n as f64).sqrt())
                }
            })
        })
        .collect();

    let mut switches = Vec::new();
    let mut jumps = Vec::new();
    let mut rate_jumps = Vec::new();
    for i in 1..=6 {
        let (Some(adm), Some(f)) = (
            series(plan, data, &name("adm", i)),
            series(plan, data, &name("F_ctrl", i)),
        ) else {
            switches.push(Json::Null);
            jumps.push(Json::Null);
            rate_jumps.push(Json::Null);
            continue;
        };
        let adm: Vec<f64> = adm.collect();
        let f: Vec<f64> = f.collect();
        let (mut count, mut jump, mut rate): (u64, Option<f64>, Option<f64>) = (0, None, None);
        for k in 1..adm.len() {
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
    if let Some(pl) = plant(&plan.instances) {
        let fz: Vec<f64> = series(plan, data, &format!("{}.F_ext[3]", plan.instances[pl].name))
            .unwrap()
            .collect();
        if let Some(&last) = fz.last() {
            final_force = Some(last);
            if last.abs() >= 1e-9 {
                let s = last.signum();
                let peak = fz.iter().map(|x| s * x).fold(f64::NEG_INFINITY, f64::max);
                let abs = (peak - last.abs()).max(0.0);
                overshoot_abs = Some(abs);
                overshoot = Some(abs / last.abs());
            }
        }
    }

    let mut saturations = None;
    let counter = c.as_ref().and_then(|c| series(plan, data, &format!("{c}.tau.rate_limited")));
    if let Some(counter) = counter {
        // The controller counts rate-limited joint-ticks itself (cumulative output).
        let v: Vec<f64> = counter.collect();
        if let (Some(first), Some(last)) = (v.first(), v.last()) {
            saturations = Some((last - first) as usize);
        }
    } else if let Some(ci) = controller(&plan.instances) {
        let inst = &plan.instances[ci];
        let rate_max = inst
            .starts
            .iter()
            .find(|s| s.name == "tau.rate_max")
            .and_then(|s| {
                if let Value::Real(x) = s.value {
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
                    Some(Start::Real(x)) => Some(x),
                    _ => None,
                }
            });
        let taus: Vec<Vec<f64>> = (1..=7)
            .filter_map(|j| series(plan, data, &name("tau", j)))
            .map(Iterator::collect)
            .collect();
        if let (Some(rmax), false) = (rate_max, taus.is_empty()) {
            let limit = rmax * h * (1.0 - 1e-9);
            let n: usize = taus
                .iter()
                .map(|t| {
                    t.windows(2)
                        .filter(|w| (w[1] - w[0]).abs() >= limit)
                        .count()
                })
                .sum();
            saturations = Some(n);
        }
    }

    let sim = plan.stop - plan.start;
    json!({
        "completed": completed,
        "steps": plan.steps,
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
        "wall_time": timing.wall_time,
        "loop_time": timing.loop_time,
        "real_time_factor": opt(Some(sim / timing.wall_time)),
        "steps_per_second": opt(Some(plan.steps as f64 / timing.loop_time)),
    })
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
