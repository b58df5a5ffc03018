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

    /// Every probed variable of instance `instance` (an index into `plan.instances`): its
    /// name and series, in probe order.
    pub fn of(&self, instance: usize) -> impl Iterator<Item = (&'a str, Vec<f64>)> + '_ {
        probes_of(self.plan, instance).map(move |(k, name)| (name, self.column(k)))
    }

    /// The series of probe `k` (an index into [`Plan::probes`]).
    pub fn column(&self, k: usize) -> Vec<f64> {
        let width = self.plan.probes.len();
        self.data.chunks_exact(width).map(|row| row[k]).collect()
    }

    /// The series of variable `name` of instance `instance` (an index into
    /// `plan.instances`), when it was probed.
    pub fn series(&self, instance: usize, name: &str) -> Option<Vec<f64>> {
        Some(self.column(probe_index(self.plan, instance, name)?))
    }

    /// Every series at once ([`Columns`]): one pass over the rows instead of one per series.
    pub fn columns(&self) -> Columns<'a> {
        let width = self.plan.probes.len();
        let rows = self.rows();
        let mut data = vec![0.0; width * rows];
        for (r, row) in self.data.chunks_exact(width.max(1)).take(rows).enumerate() {
            for (k, &x) in row.iter().enumerate() {
                data[k * rows + r] = x;
            }
        }
        Columns {
            plan: self.plan,
            rows,
            data,
        }
    }
}

/// The probe values of a run by series (column-major: series k is rows `k * rows ..
/// (k + 1) * rows`), borrowed by the hook's metrics without a copy per series; the same
/// values as [`Probes::column`].
#[derive(Clone, Debug)]
pub struct Columns<'a> {
    plan: &'a Plan,
    rows: usize,
    data: Vec<f64>,
}

impl<'a> Columns<'a> {
    /// The series of probe `k` (an index into [`Plan::probes`]).
    pub fn column(&self, k: usize) -> &[f64] {
        &self.data[k * self.rows..(k + 1) * self.rows]
    }

    /// [`Probes::of`], borrowed.
    pub fn of(&self, instance: usize) -> impl Iterator<Item = (&'a str, &[f64])> + '_ {
        probes_of(self.plan, instance).map(move |(k, name)| (name, self.column(k)))
    }

    /// [`Probes::series`], borrowed.
    pub fn series(&self, instance: usize, name: &str) -> Option<&[f64]> {
        Some(self.column(probe_index(self.plan, instance, name)?))
    }
}

/// The probes of instance `instance`: their indices into [`Plan::probes`] and their names
/// without the instance's.
fn probes_of(plan: &Plan, instance: usize) -> impl Iterator<Item = (usize, &str)> + '_ {
    let skip = plan
        .instances
        .get(instance)
        .map_or(0, |i| i.name.len() + 1);
    plan.probes
        .iter()
        .enumerate()
        .filter(move |(_, (_, slot))| slot.instance == instance)
        .map(move |(k, (full, _))| (k, &full[skip..]))
}

/// The index into [`Plan::probes`] of variable `name` of instance `instance`.
fn probe_index(plan: &Plan, instance: usize, name: &str) -> Option<usize> {
    let inst = plan.instances.get(instance)?;
    let full = format!("{}.{name}", inst.name);
    plan.probes
        .iter()
        .position(|(n, slot)| slot.instance == instance && *n == full)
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
