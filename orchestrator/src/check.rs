//! Pass/fail checks of a run (`[[checks]]` in a scenario): what must hold, so that a CI
//! pipeline can fail on a bad run.
//!
//! A check names a recorded-or-not variable (`lag.y`, `lag.e[1..2]`: every element must
//! pass) or a metric of metrics.json (`rows`, a hook's `overshoot[3]`), and a
//! condition: bounds (`min`, `max`) over the samples in a time window (`after`, `before`,
//! inclusive; variables only), or a final value within a band (`final` +- `tol`); or a
//! reference CSV (`reference`), whose every column must stay inside the FMI Cross-Check's
//! band ([`crate::verify`]). Checks are
//! deterministic: timings (wall time, real-time factor, ...) cannot be checked. The plan
//! resolves a check's variables to probes ([`crate::plan::Plan::checks`]); after the run
//! [`evaluate`] gives each check a [`Verdict`] that metrics.json carries and that a sweep's
//! summary.csv shows as a `check.<name>` column (`pass`/`fail`).

use std::path::Path;
use std::sync::Arc;

use serde::{Deserialize, Serialize};
use serde_json::Value as Json;

use crate::verify::{BandRule, Trajectories, band};

/// A check as written in the scenario.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CheckSpec {
    /// Unique; letters, digits, `_`, `-` and `.` (it names a summary.csv column).
    pub name: String,
    /// `instance.variable[range]`.
    #[serde(default)]
    pub variable: Option<String>,
    /// A key of metrics.json, `name` or `name[i]` (i from 1) for an element of an array.
    #[serde(default)]
    pub metric: Option<String>,
    #[serde(default)]
    pub min: Option<f64>,
    #[serde(default)]
    pub max: Option<f64>,
    /// The value at the last communication point reached, within `tol`.
    #[serde(default, rename = "final")]
    pub final_value: Option<f64>,
    #[serde(default)]
    pub tol: Option<f64>,
    /// The window of a variable's bounds or of a reference's band (s, inclusive); default:
    /// the whole run (the reference's time span).
    #[serde(default)]
    pub after: Option<f64>,
    #[serde(default)]
    pub before: Option<f64>,
    /// A reference result: a CSV in the FMI Cross-Check format (time first, columns named
    /// `instance.variable` as in results.csv), relative to the file the check is written in.
    /// The run passes when every column stays inside the band rule of [`crate::verify`].
    #[serde(default)]
    pub reference: Option<String>,
    /// The band rule's share of samples allowed outside (default fmpy's 0.1).
    #[serde(default)]
    pub max_outside: Option<f64>,
}

/// What must hold.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Condition {
    /// min <= v <= max (either bound may be absent) at every sample of the window.
    Bounds { min: Option<f64>, max: Option<f64> },
    /// |v(t_end) - value| <= tol.
    Final { value: f64, tol: f64 },
    /// Inside the band around a reference (the FMI Cross-Check's rule), with at most
    /// `max_outside` of the samples outside.
    Band { max_outside: f64 },
}

/// What a check looks at.
#[derive(Clone, Debug, PartialEq)]
pub enum Target {
    /// Variables (`instance.variable` names) by their index in the plan's probes.
    Variables(Vec<(String, usize)>),
    /// A metric: its key in metrics.json and, for an array, the element (from 0).
    Metric { key: String, element: Option<usize> },
    /// A reference CSV (its path as written) and the probes of its columns.
    Reference {
        path: String,
        reference: Arc<Trajectories>,
        variables: Vec<(String, usize)>,
    },
}

/// A resolved check.
#[derive(Clone, Debug, PartialEq)]
pub struct Check {
    pub name: String,
    /// `file:line` of the check in the scenario.
    pub at: String,
    pub target: Target,
    pub condition: Condition,
    /// Samples with after <= t <= before.
    pub after: f64,
    pub before: f64,
}

/// The outcome of one check.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Verdict {
    pub name: String,
    pub passed: bool,
    /// The deciding value: the worst sample (with its variable and time) or the metric.
    pub detail: String,
}

/// The metrics of metrics.json that depend on timing, not on the simulation.
const TIMINGS: [&str; 7] = [
    "wall_time",
    "loop_time",
    "write_time",
    "real_time_factor",
    "wall_real_time_factor",
    "steps_per_second",
    "profile",
];

/// How many checks a scenario may have (each is a summary.csv column).
pub const MAX_CHECKS: usize = 1000;

fn finite(what: &str, x: Option<f64>) -> Result<Option<f64>, String> {
    match x {
        Some(v) if !v.is_finite() => Err(format!("`{what}` = {v} is not a finite number")),
        _ => Ok(x),
    }
}

/// Validates a check on its own (names, keys, numbers), before its variables are resolved:
/// the condition, the window, and the metric key split into key and element.
pub fn parse(spec: &CheckSpec) -> Result<(Condition, f64, f64, Option<Target>), String> {
    let name = &spec.name;
    if spec.reference.is_some() {
        check_name(name)?;
        return parse_reference(spec);
    }
    if spec.max_outside.is_some() {
        return Err("`max_outside` goes with `reference`".into());
    }
    check_name(name)?;
    let (min, max) = (finite("min", spec.min)?, finite("max", spec.max)?);
    let (value, tol) = (finite("final", spec.final_value)?, finite("tol", spec.tol)?);
    let (after, before) = (finite("after", spec.after)?, finite("before", spec.before)?);
    let condition = match (min.or(max), value, tol) {
        (Some(_), None, None) => {
            if let (Some(a), Some(b)) = (min, max)
                && a > b
            {
                return Err(format!("`min` = {a} is above `max` = {b}"));
            }
            Condition::Bounds { min, max }
        }
        (None, Some(value), Some(tol)) if tol >= 0.0 => Condition::Final { value, tol },
        (None, Some(_), Some(tol)) => return Err(format!("`tol` = {tol} is negative")),
        (None, Some(_), None) => return Err("`final` needs `tol` (the band's half-width)".into()),
        (None, None, Some(_)) => return Err("`tol` needs `final`".into()),
        (None, None, None) => {
            return Err("no condition: give `min` and/or `max`, or `final` with `tol`".into());
        }
        (Some(_), _, _) => {
            return Err("give `min`/`max` or `final` with `tol`, not both".into());
        }
    };
    let target = match (&spec.variable, &spec.metric) {
        (Some(_), None) => None,
        (None, Some(m)) => {
            if after.is_some() || before.is_some() {
                return Err("`after` and `before` apply to a variable, not to a metric".into());
            }
            Some(metric_key(m)?)
        }
        (Some(_), Some(_)) => return Err("give `variable` or `metric`, not both".into()),
        (None, None) => return Err("give `variable` or `metric`".into()),
    };
    if matches!(condition, Condition::Final { .. }) && (after.is_some() || before.is_some()) {
        return Err("`final` is the value at the end: it takes no `after` or `before`".into());
    }
    let (after, before) = (
        after.unwrap_or(f64::NEG_INFINITY),
        before.unwrap_or(f64::INFINITY),
    );
    if after > before {
        return Err(format!("`after` = {after} is past `before` = {before}"));
    }
    Ok((condition, after, before, target))
}

fn check_name(name: &str) -> Result<(), String> {
    if name.is_empty()
        || !name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || matches!(c, '_' | '-' | '.'))
    {
        return Err(format!(
            "`name` = {name:?}: use letters, digits, `_`, `-` and `.` (it names the summary.csv column check.<name>)"
        ));
    }
    Ok(())
}

/// A reference check: no other condition or target; an optional window and `max_outside`.
fn parse_reference(spec: &CheckSpec) -> Result<(Condition, f64, f64, Option<Target>), String> {
    let others = [
        ("variable", spec.variable.is_some()),
        ("metric", spec.metric.is_some()),
        ("min", spec.min.is_some()),
        ("max", spec.max.is_some()),
        ("final", spec.final_value.is_some()),
        ("tol", spec.tol.is_some()),
    ];
    if let Some((key, _)) = others.iter().find(|(_, given)| *given) {
        return Err(format!(
            "`{key}` does not go with `reference` (the reference's columns are the variables, its band the condition)"
        ));
    }
    let max_outside = finite("max_outside", spec.max_outside)?.unwrap_or(0.1);
    if !(0.0..=1.0).contains(&max_outside) {
        return Err(format!(
            "`max_outside` = {max_outside}: a share from 0 to 1"
        ));
    }
    let (after, before) = (finite("after", spec.after)?, finite("before", spec.before)?);
    let (after, before) = (
        after.unwrap_or(f64::NEG_INFINITY),
        before.unwrap_or(f64::INFINITY),
    );
    if after >= before {
        return Err(format!(
            "`after` = {after} is not before `before` = {before}"
        ));
    }
    Ok((Condition::Band { max_outside }, after, before, None))
}

/// The most bytes of a reference CSV.
pub const MAX_REFERENCE_BYTES: u64 = 64 << 20;

/// Reads a check's reference CSV (`path` relative to `dir`).
pub fn read_reference(dir: &Path, path: &str) -> Result<Trajectories, String> {
    Trajectories::read_csv(&dir.join(path), MAX_REFERENCE_BYTES)
        .map_err(|e| format!("`reference`: {e:#}"))
}

/// `name` or `name[i]` (i >= 1) -> the metric target; timings are refused.
fn metric_key(m: &str) -> Result<Target, String> {
    let (key, element) = match m.split_once('[') {
        None => (m, None),
        Some((key, rest)) => {
            let i: usize = rest
                .strip_suffix(']')
                .and_then(|i| i.parse().ok())
                .filter(|&i| i >= 1)
                .ok_or_else(|| {
                    format!("`metric` = {m:?}: write `name` or `name[i]` with i from 1")
                })?;
            (key, Some(i - 1))
        }
    };
    if TIMINGS.contains(&key) {
        return Err(format!(
            "`metric` = {m:?} is a timing, which differs from run to run: checks are deterministic"
        ));
    }
    Ok(Target::Metric {
        key: key.to_string(),
        element,
    })
}

/// Fails when a metric check names a key (or element) that metrics.json of this master and
/// hook does not have; `metrics` is metrics.json of a run with default metrics.
pub fn metric_exists(check: &Check, metrics: &Json) -> Result<(), String> {
    let Target::Metric { key, element } = &check.target else {
        return Ok(());
    };
    let what = format!("check `{}` ({})", check.name, check.at);
    let Some(v) = metrics.get(key) else {
        let mut keys: Vec<&str> = metrics
            .as_object()
            .map(|o| o.keys().map(String::as_str).collect())
            .unwrap_or_default();
        keys.retain(|k| !TIMINGS.contains(k));
        return Err(format!(
            "{what}: `metric`: no metric `{key}`; metrics.json has {}",
            keys.join(", ")
        ));
    };
    match (v, element) {
        (Json::Array(a), Some(i)) if *i < a.len() => Ok(()),
        (Json::Array(a), Some(i)) => Err(format!(
            "{what}: `metric`: `{key}` has {} elements, not {}",
            a.len(),
            i + 1
        )),
        (Json::Array(a), None) => Err(format!(
            "{what}: `metric`: `{key}` is an array of {}: name an element, `{key}[1]`",
            a.len()
        )),
        (Json::Object(_) | Json::String(_), _) => {
            Err(format!("{what}: `metric`: `{key}` is not a number"))
        }
        (_, Some(_)) => Err(format!("{what}: `metric`: `{key}` is not an array")),
        _ => Ok(()),
    }
}

fn within(condition: Condition, v: f64) -> bool {
    match condition {
        Condition::Band { .. } => false,
        Condition::Bounds { min, max } => min.is_none_or(|m| v >= m) && max.is_none_or(|m| v <= m),
        Condition::Final { value, tol } => (v - value).abs() <= tol,
    }
}

/// How far `v` is outside the condition (0 inside, infinite when not finite).
fn excess(condition: Condition, v: f64) -> f64 {
    if !v.is_finite() {
        return f64::INFINITY;
    }
    match condition {
        Condition::Band { .. } => f64::INFINITY,
        Condition::Bounds { min, max } => min
            .map_or(0.0, |m| (m - v).max(0.0))
            .max(max.map_or(0.0, |m| (v - m).max(0.0))),
        Condition::Final { value, tol } => ((v - value).abs() - tol).max(0.0),
    }
}

fn show(condition: Condition) -> String {
    match condition {
        Condition::Bounds { min, max } => match (min, max) {
            (Some(a), Some(b)) => format!("in [{a}, {b}]"),
            (Some(a), None) => format!(">= {a}"),
            (None, Some(b)) => format!("<= {b}"),
            (None, None) => "any".into(),
        },
        Condition::Final { value, tol } => format!("within {value} +- {tol}"),
        Condition::Band { max_outside } => {
            format!("inside the reference's band but for {max_outside} of the samples")
        }
    }
}

/// The verdict of `check` on a run: `time(k)` is t_k, `series(p)` the values of probe `p`
/// at the communication points reached, `metrics` the run's metrics.json.
pub fn evaluate(
    check: &Check,
    time: impl Fn(usize) -> f64,
    series: impl Fn(usize) -> Vec<f64>,
    metrics: &Json,
) -> Verdict {
    let verdict = |passed, detail| Verdict {
        name: check.name.clone(),
        passed,
        detail,
    };
    let c = check.condition;
    match &check.target {
        Target::Reference {
            reference,
            variables,
            ..
        } => {
            let Condition::Band { max_outside } = c else {
                return verdict(false, "a reference check without a band".into());
            };
            let rows = variables.first().map_or(0, |(_, p)| series(*p).len());
            let result = Trajectories {
                time_name: "time".into(),
                time: (0..rows).map(&time).collect(),
                names: variables.iter().map(|(n, _)| n.clone()).collect(),
                columns: variables.iter().map(|(_, p)| series(*p)).collect(),
            };
            let window = (check.after.is_finite() || check.before.is_finite()).then(|| {
                let first = reference.time.first().copied().unwrap_or(0.0);
                let last = reference.time.last().copied().unwrap_or(0.0);
                (check.after.max(first), check.before.min(last))
            });
            let rule = BandRule {
                max_outside,
                ..BandRule::default()
            };
            let report = band(reference, &result, window, &rule);
            let worst = report
                .variables
                .iter()
                .max_by(|a, b| a.outside_share().total_cmp(&b.outside_share()))
                .map(|v| {
                    format!(
                        "most outside: {} ({} of {} samples)",
                        v.name, v.outside, v.samples
                    )
                })
                .unwrap_or_default();
            if report.passed() {
                verdict(
                    true,
                    format!(
                        "{} variables inside the band; {worst}",
                        report.variables.len()
                    ),
                )
            } else {
                verdict(
                    false,
                    format!(
                        "outside the band: {}; {worst}",
                        report.failures().join(", ")
                    ),
                )
            }
        }
        Target::Metric { key, element } => {
            let v = metrics.get(key);
            let v = match element {
                Some(i) => v.and_then(|a| a.get(i)),
                None => v,
            };
            let shown = match element {
                Some(i) => format!("{key}[{}]", i + 1),
                None => key.clone(),
            };
            let v = match v {
                Some(Json::Bool(b)) => Some(f64::from(u8::from(*b))),
                Some(v) => v.as_f64(),
                None => None,
            };
            match v {
                Some(v) => verdict(within(c, v), format!("{shown} = {v} (must be {})", show(c))),
                None => verdict(false, format!("{shown} was not computed (null)")),
            }
        }
        Target::Variables(vars) => {
            // The worst sample over every element: the largest excess, else the closest to a
            // bound (the smallest margin).
            let mut worst: Option<(f64, String, f64, f64)> = None;
            for (name, p) in vars {
                let s = series(*p);
                let samples: Box<dyn Iterator<Item = (usize, f64)>> = match c {
                    Condition::Final { .. } => {
                        Box::new(s.iter().copied().enumerate().next_back().into_iter())
                    }
                    Condition::Bounds { .. } | Condition::Band { .. } => Box::new(
                        s.iter()
                            .copied()
                            .enumerate()
                            .filter(|&(k, _)| (check.after..=check.before).contains(&time(k))),
                    ),
                };
                for (k, v) in samples {
                    let e = excess(c, v);
                    let margin = match c {
                        Condition::Bounds { min, max } => min
                            .map_or(f64::INFINITY, |m| v - m)
                            .min(max.map_or(f64::INFINITY, |m| m - v)),
                        Condition::Final { value, tol } => tol - (v - value).abs(),
                        Condition::Band { .. } => f64::NEG_INFINITY,
                    };
                    let score = if e > 0.0 { e } else { -margin };
                    if worst.as_ref().is_none_or(|w| score > w.0) {
                        worst = Some((score, name.clone(), time(k), v));
                    }
                }
            }
            match worst {
                None => verdict(
                    false,
                    format!(
                        "no sample in the window [{}, {}]",
                        check.after, check.before
                    ),
                ),
                Some((_, name, t, v)) => verdict(
                    within(c, v),
                    format!("worst: {name} = {v} at t = {t} (must be {})", show(c)),
                ),
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    fn spec(toml: &str) -> CheckSpec {
        toml::from_str(toml).unwrap()
    }

    fn variable_check(condition: Condition, after: f64, before: f64) -> Check {
        Check {
            name: "c".into(),
            at: "s.toml:1".into(),
            target: Target::Variables(vec![("a.x".into(), 0), ("a.y".into(), 1)]),
            condition,
            after,
            before,
        }
    }

    /// Bounds over a window: the verdict names the worst sample, computed by hand.
    #[test]
    fn bounds_name_the_worst_sample_in_the_window() {
        let x = vec![0.0, 1.0, 2.0, 3.0];
        let y = vec![0.5, 0.5, 2.5, 0.5];
        let series = |p: usize| if p == 0 { x.clone() } else { y.clone() };
        let time = |k: usize| k as f64 * 0.5;
        let c = Condition::Bounds {
            min: None,
            max: Some(2.2),
        };
        let all = evaluate(
            &variable_check(c, f64::NEG_INFINITY, f64::INFINITY),
            time,
            series,
            &json!({}),
        );
        assert!(!all.passed);
        assert_eq!(all.detail, "worst: a.x = 3 at t = 1.5 (must be <= 2.2)");
        // Up to t = 0.5 both series stay below 2.2; the closest is a.x = 1 (margin 1.2).
        let early = evaluate(&variable_check(c, 0.0, 0.5), time, series, &json!({}));
        assert!(early.passed, "{early:?}");
        assert_eq!(early.detail, "worst: a.x = 1 at t = 0.5 (must be <= 2.2)");
        // t = 1.0 only: a.y = 2.5 exceeds by 0.3, a.x = 2 does not.
        let mid = evaluate(&variable_check(c, 1.0, 1.0), time, series, &json!({}));
        assert_eq!(mid.detail, "worst: a.y = 2.5 at t = 1 (must be <= 2.2)");
        let none = evaluate(&variable_check(c, 5.0, 6.0), time, series, &json!({}));
        assert!(!none.passed);
    }

    /// A non-finite sample fails whatever the bounds.
    #[test]
    fn a_nan_sample_fails() {
        let series = |_| vec![0.0, f64::NAN];
        let c = Condition::Bounds {
            min: Some(-1.0),
            max: Some(1.0),
        };
        let v = evaluate(
            &variable_check(c, f64::NEG_INFINITY, f64::INFINITY),
            |k| k as f64,
            series,
            &json!({}),
        );
        assert!(!v.passed, "{v:?}");
    }

    /// `final` looks at the last sample only.
    #[test]
    fn final_value_within_a_band() {
        let series = |p: usize| {
            if p == 0 {
                vec![9.0, 1.04]
            } else {
                vec![-9.0, 0.97]
            }
        };
        let ok = Condition::Final {
            value: 1.0,
            tol: 0.05,
        };
        let v = evaluate(
            &variable_check(ok, f64::NEG_INFINITY, f64::INFINITY),
            |k| k as f64,
            series,
            &json!({}),
        );
        assert!(v.passed, "{v:?}");
        let tight = Condition::Final {
            value: 1.0,
            tol: 0.035,
        };
        let v = evaluate(
            &variable_check(tight, f64::NEG_INFINITY, f64::INFINITY),
            |k| k as f64,
            series,
            &json!({}),
        );
        assert!(!v.passed);
        assert_eq!(
            v.detail,
            "worst: a.x = 1.04 at t = 1 (must be within 1 +- 0.035)"
        );
    }

    /// Metrics: numbers, array elements, booleans as 0/1, null fails.
    #[test]
    fn metrics_by_key_and_element() {
        let m = json!({"jump": [1.0, 4.0], "max": 4.0, "completed": true, "none": null});
        let check = |metric: &str, max: f64| {
            let s = spec(&format!("name = \"m\"\nmetric = \"{metric}\"\nmax = {max}"));
            let (condition, after, before, target) = parse(&s).unwrap();
            Check {
                name: s.name,
                at: "s:1".into(),
                target: target.unwrap(),
                condition,
                after,
                before,
            }
        };
        let eval = |c: &Check| evaluate(c, |k| k as f64, |_| vec![], &m);
        assert!(eval(&check("jump[1]", 2.0)).passed);
        assert!(!eval(&check("jump[2]", 2.0)).passed);
        assert_eq!(eval(&check("max", 3.0)).detail, "max = 4 (must be <= 3)");
        assert!(eval(&check("completed", 1.0)).passed);
        assert!(!eval(&check("none", 1.0)).passed);
        assert!(
            metric_exists(&check("jump", 1.0), &m)
                .unwrap_err()
                .contains("name an element")
        );
        assert!(
            metric_exists(&check("jump[3]", 1.0), &m)
                .unwrap_err()
                .contains("2 elements")
        );
        assert!(
            metric_exists(&check("nope", 1.0), &m)
                .unwrap_err()
                .contains("no metric `nope`")
        );
        assert!(metric_exists(&check("jump[2]", 1.0), &m).is_ok());
    }

    /// Every malformed check is refused with what is wrong.
    #[test]
    fn malformed_checks_are_refused() {
        let err = |body: &str| parse(&spec(body)).unwrap_err();
        assert!(err("name = \"a b\"\nvariable = \"a.x\"\nmax = 1").contains("letters"));
        assert!(err("name = \"a\"\nvariable = \"a.x\"").contains("no condition"));
        assert!(err("name = \"a\"\nvariable = \"a.x\"\nmin = 2\nmax = 1").contains("above"));
        assert!(err("name = \"a\"\nvariable = \"a.x\"\nfinal = 1").contains("needs `tol`"));
        assert!(err("name = \"a\"\nvariable = \"a.x\"\nfinal = 1\ntol = -1").contains("negative"));
        assert!(
            err("name = \"a\"\nvariable = \"a.x\"\nmax = 1\nfinal = 1\ntol = 1")
                .contains("not both")
        );
        assert!(err("name = \"a\"\nmax = 1").contains("give `variable` or `metric`"));
        assert!(
            err("name = \"a\"\nmetric = \"m\"\nvariable = \"a.x\"\nmax = 1").contains("not both")
        );
        assert!(
            err("name = \"a\"\nmetric = \"m\"\nmax = 1\nafter = 1").contains("not to a metric")
        );
        assert!(err("name = \"a\"\nmetric = \"real_time_factor\"\nmin = 1").contains("timing"));
        assert!(err("name = \"a\"\nmetric = \"m[0]\"\nmax = 1").contains("from 1"));
        assert!(
            err("name = \"a\"\nvariable = \"a.x\"\nmax = 1\nafter = 2\nbefore = 1")
                .contains("past")
        );
        assert!(err("name = \"a\"\nvariable = \"a.x\"\nmax = nan").contains("finite"));
        assert!(
            err("name = \"a\"\nvariable = \"a.x\"\nfinal = 1\ntol = 1\nafter = 1")
                .contains("no `after`")
        );
    }
}
