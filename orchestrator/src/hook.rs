//! The hook through which a layer above the master (a study, a product's own command line)
//! asks for extra variables to read at every communication point and computes per-run
//! metrics from them. The master itself computes no metric of a model: it knows FMI
//! variables, not what they mean.
//!
//! A [`Hook`] names its probes before the plan is built ([`Hook::probes`]); the master reads
//! them into memory at every communication point, recorded or not, and after the run hands
//! them back as [`Probes`] to [`Hook::metrics`]. The metrics are a typed struct that
//! metrics.json carries (flattened into [`crate::run::RunMetrics`]) and that
//! [`Hook::summary`] turns into a sweep's summary.csv columns.

use std::fmt::Debug;
use std::sync::Arc;

use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};

use crate::fmu::Fmu;
use crate::plan::Plan;
use crate::scenario::Scenario;

/// A layer's extra probes and per-run metrics.
pub trait Hook: Sync {
    /// This layer's part of metrics.json (flattened into it: its field names must not be
    /// those of [`crate::run::RunMetrics`]).
    type Metrics: Serialize + DeserializeOwned + Clone + Debug + Default + Send;
    /// Its columns of a sweep's summary.csv: a struct of scalars (numbers, strings,
    /// `Option`s of them; `None` is an empty field), only values that do not depend on
    /// timing, so the summary is the same whatever `--jobs` or sharding.
    type Summary: Serialize + Default;

    /// The variables to read at every communication point: (index of the instance in
    /// `scenario.instances` = in `fmus`, variable name in its modelDescription).
    fn probes(&self, scenario: &Scenario, fmus: &[Arc<Fmu>]) -> Vec<(usize, String)>;

    /// The metrics of a finished (or stopped) run from its probes.
    fn metrics(&self, plan: &Plan, probes: &Probes<'_>) -> Self::Metrics;

    /// The summary.csv columns of a run's metrics.
    fn summary(&self, metrics: &Self::Metrics) -> Self::Summary;
}

/// No metrics: what the master alone computes (timings, rows) is in
/// [`crate::run::RunMetrics`].
#[derive(Clone, Copy, Debug, Default)]
pub struct NoHook;

/// The empty metrics of [`NoHook`].
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct NoMetrics {}

impl Hook for NoHook {
    type Metrics = NoMetrics;
    type Summary = NoMetrics;
    fn probes(&self, _: &Scenario, _: &[Arc<Fmu>]) -> Vec<(usize, String)> {
        Vec::new()
    }
    fn metrics(&self, _: &Plan, _: &Probes<'_>) -> NoMetrics {
        NoMetrics {}
    }
    fn summary(&self, _: &NoMetrics) -> NoMetrics {
        NoMetrics {}
    }
}

/// The probe values of a run: row k holds the probes at t_k, in the order of
/// [`Plan::probes`].
#[derive(Clone, Copy, Debug)]
pub struct Probes<'a> {
    plan: &'a Plan,
    /// Row-major, `plan.probes.len()` values per row.
    data: &'a [f64],
}

impl<'a> Probes<'a> {
    pub fn new(plan: &'a Plan, data: &'a [f64]) -> Probes<'a> {
        Probes { plan, data }
    }

    /// The communication step h.
    pub fn step(&self) -> f64 {
        self.plan.step
    }

    /// Rows recorded (communication points reached).
    pub fn rows(&self) -> usize {
        self.data
            .len()
            .checked_div(self.plan.probes.len())
            .unwrap_or(0)
    }

    /// The series of probe `k` (an index into [`Plan::probes`]).
    pub fn column(&self, k: usize) -> Vec<f64> {
        self.view(k).to_vec()
    }

    /// The series of variable `name` of instance `instance` (an index into
    /// `plan.instances`), when it was probed.
    pub fn series(&self, instance: usize, name: &str) -> Option<Vec<f64>> {
        self.find(instance, name).map(|v| v.to_vec())
    }

    /// [`Probes::column`] without a copy: a view of probe `k`'s values in the rows.
    pub fn view(&self, k: usize) -> Series<'a> {
        Series {
            data: self.data,
            width: self.plan.probes.len(),
            k,
            rows: self.rows(),
        }
    }

    /// Every probed variable of instance `instance` (an index into `plan.instances`): its
    /// name and series (a view, no copy), in probe order.
    pub fn views_of(&self, instance: usize) -> impl Iterator<Item = (&'a str, Series<'a>)> + '_ {
        let plan = self.plan;
        let skip = plan.instances.get(instance).map_or(0, |i| i.name.len() + 1);
        plan.probes
            .iter()
            .enumerate()
            .filter(move |(_, (_, slot))| slot.instance == instance)
            .map(move |(k, (full, _))| (&full[skip..], self.view(k)))
    }

    /// [`Probes::series`] without a copy.
    pub fn find(&self, instance: usize, name: &str) -> Option<Series<'a>> {
        let inst = self.plan.instances.get(instance)?;
        let full = format!("{}.{name}", inst.name);
        let k = self
            .plan
            .probes
            .iter()
            .position(|(n, slot)| slot.instance == instance && *n == full)?;
        Some(self.view(k))
    }
}

/// One probe's series as a view into a run's row-major probe values (every `width`-th value
/// from `k`, `rows` of them), or into a plain slice ([`Series::from`]): the values of
/// [`Probes::column`] without copying them.
#[derive(Clone, Copy, Debug)]
pub struct Series<'a> {
    data: &'a [f64],
    width: usize,
    k: usize,
    rows: usize,
}

impl<'a> From<&'a [f64]> for Series<'a> {
    fn from(values: &'a [f64]) -> Series<'a> {
        Series {
            data: values,
            width: 1,
            k: 0,
            rows: values.len(),
        }
    }
}

impl<'a> Series<'a> {
    pub fn len(&self) -> usize {
        self.rows
    }

    pub fn is_empty(&self) -> bool {
        self.rows == 0
    }

    /// The value of row `j`, if there is one.
    pub fn get(&self, j: usize) -> Option<f64> {
        (j < self.rows).then(|| self.data[j * self.width + self.k])
    }

    pub fn last(&self) -> Option<f64> {
        self.rows.checked_sub(1).and_then(|j| self.get(j))
    }

    /// The values in row order.
    pub fn iter(&self) -> impl Iterator<Item = f64> + 'a {
        let data = self.data.get(self.k..).unwrap_or_default();
        data.iter()
            .step_by(self.width.max(1))
            .take(self.rows)
            .copied()
    }

    pub fn to_vec(&self) -> Vec<f64> {
        self.iter().collect()
    }
}

impl std::ops::Index<usize> for Series<'_> {
    type Output = f64;
    /// Row `j`'s value; panics when `j >= len()`, like a slice.
    fn index(&self, j: usize) -> &f64 {
        assert!(j < self.rows, "row {j} of a series of {} rows", self.rows);
        &self.data[j * self.width + self.k]
    }
}

/// The header and the fields of one summary struct, as summary.csv writes them (the csv
/// crate's serialization: numbers by ryu/itoa, `None` empty, quoting where needed).
pub fn summary_fields<S: Serialize>(summary: &S) -> anyhow::Result<(Vec<String>, Vec<String>)> {
    let mut w = csv::WriterBuilder::new()
        .has_headers(true)
        .from_writer(Vec::new());
    w.serialize(summary)?;
    let bytes = w.into_inner().map_err(|e| anyhow::anyhow!("{e}"))?;
    let mut r = csv::ReaderBuilder::new()
        .has_headers(false)
        .from_reader(bytes.as_slice());
    let mut records = r.records();
    let header = records.next().transpose()?.unwrap_or_default();
    // A struct without fields: csv writes one empty (quoted) header field and no row.
    if header.len() == 1 && header[0].is_empty() {
        return Ok((Vec::new(), Vec::new()));
    }
    let row = records.next().transpose()?.unwrap_or_default();
    if header.len() != row.len() {
        anyhow::bail!(
            "a summary struct gave {} column names and {} values",
            header.len(),
            row.len()
        );
    }
    let strings = |r: csv::StringRecord| r.iter().map(str::to_string).collect::<Vec<_>>();
    Ok((strings(header), strings(row)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Default, Serialize)]
    struct Row {
        #[serde(rename = "rms[1]")]
        a: Option<f64>,
        b: Option<u64>,
        c: f64,
    }

    /// The csv crate's float format is ryu's shortest round trip (the format of the
    /// recorder and of every summary.csv so far); `None` is an empty field.
    #[test]
    fn summary_fields_name_and_format_every_column() {
        let (h, v) = summary_fields(&Row {
            a: Some(0.1),
            b: None,
            c: 1.0,
        })
        .unwrap();
        assert_eq!(h, ["rms[1]", "b", "c"]);
        assert_eq!(v, ["0.1", "", "1.0"]);
        let (h, v) = summary_fields(&NoMetrics {}).unwrap();
        assert!(h.is_empty() && v.is_empty(), "{h:?} {v:?}");
    }
}
