//! Batches: a scenario's `[sweep]` (Cartesian product of parameter lists, the first key
//! varying slowest) run in parallel (rayon; every worker thread owns its FMU instances and
//! re-uses them across runs with fmi2Reset), sharded for clusters (`--shard K/N` runs the
//! indices i with i % N == K - 1, K from 1), and merged (`cosim merge`).
//!
//! Output: `runs/<index>-<name>/` per run (results unless `--traces none`, run.json and
//! metrics.json unless `--run-files none`; no `runs/` when a run writes neither), `summary.csv`
//! (one row per run, sorted by index; only deterministic columns, so it is identical whatever
//! `--jobs` or sharding) and `sweep.json` (the parameters, the run count and the shard).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use anyhow::{Context, Result, bail};
use rayon::prelude::*;
use serde_json::json;
use toml::Value as Toml;

use crate::design::Design;
use crate::fmu::Fmu;
use crate::hook::{Hook, summary_fields};
use crate::plan;
use crate::run::{self, Limits, Mode, Output, RunFiles, RunMetrics, Traces};
use crate::scenario::Scenario;

/// A shard `K/N` (1 <= K <= N).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shard {
    pub k: usize,
    pub n: usize,
}

impl std::str::FromStr for Shard {
    type Err = String;
    fn from_str(s: &str) -> Result<Shard, String> {
        let bad = || format!("`{s}`: expected K/N with 1 <= K <= N, e.g. 3/8");
        let (k, n) = s.split_once('/').ok_or_else(bad)?;
        let (k, n): (usize, usize) = (
            k.trim().parse().map_err(|_| bad())?,
            n.trim().parse().map_err(|_| bad())?,
        );
        if k == 0 || n == 0 || k > n {
            return Err(bad());
        }
        Ok(Shard { k, n })
    }
}

impl Shard {
    pub fn contains(&self, index: usize) -> bool {
        index % self.n == self.k - 1
    }
}

/// A list of run indices, `3,7-9,12` (ranges inclusive), as `cosim sweep --runs` takes and
/// `cosim merge --missing` prints it: sorted, disjoint, non-adjacent ranges.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RunList(Vec<(usize, usize)>);

/// The longest `--runs` list accepted (bytes).
pub const MAX_RUN_LIST_BYTES: usize = 1 << 20;

impl std::str::FromStr for RunList {
    type Err = String;
    fn from_str(s: &str) -> Result<RunList, String> {
        if s.len() > MAX_RUN_LIST_BYTES {
            return Err(format!(
                "a run list of {} bytes; at most {MAX_RUN_LIST_BYTES}",
                s.len()
            ));
        }
        let index = |x: &str| {
            x.trim()
                .parse::<usize>()
                .map_err(|_| format!("`{x}` in `{s}`: expected run indices or ranges, e.g. 3,7-9"))
        };
        let mut ranges = Vec::new();
        for item in s.split(',').filter(|i| !i.trim().is_empty()) {
            let (a, b) = match item.split_once('-') {
                Some((a, b)) => (index(a)?, index(b)?),
                None => (index(item)?, index(item)?),
            };
            if b < a {
                return Err(format!("`{item}`: write the lower index first"));
            }
            ranges.push((a, b));
        }
        if ranges.is_empty() {
            return Err("an empty run list".into());
        }
        Ok(RunList::from_ranges(ranges))
    }
}

impl std::fmt::Display for RunList {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let items: Vec<String> = self
            .0
            .iter()
            .map(|&(a, b)| {
                if a == b {
                    a.to_string()
                } else {
                    format!("{a}-{b}")
                }
            })
            .collect();
        f.write_str(&items.join(","))
    }
}

impl RunList {
    /// Sorted and merged (overlapping or adjacent ranges become one).
    fn from_ranges(mut ranges: Vec<(usize, usize)>) -> RunList {
        ranges.sort_unstable();
        let mut out: Vec<(usize, usize)> = Vec::new();
        for (a, b) in ranges {
            match out.last_mut() {
                Some(last) if a <= last.1.saturating_add(1) => last.1 = last.1.max(b),
                _ => out.push((a, b)),
            }
        }
        RunList(out)
    }

    /// The indices of `0..total` not in `present` (sorted), as a list; `None` when none is
    /// missing.
    pub fn missing(total: usize, present: impl IntoIterator<Item = usize>) -> Option<RunList> {
        let mut ranges = Vec::new();
        let mut next = 0;
        for i in present.into_iter().filter(|&i| i < total) {
            if i > next {
                ranges.push((next, i - 1));
            }
            next = next.max(i + 1);
        }
        if next < total {
            ranges.push((next, total - 1));
        }
        (!ranges.is_empty()).then(|| RunList::from_ranges(ranges))
    }

    pub fn contains(&self, i: usize) -> bool {
        self.0.iter().any(|&(a, b)| (a..=b).contains(&i))
    }

    /// How many indices the list names.
    pub fn count(&self) -> usize {
        self.0.iter().map(|&(a, b)| b - a + 1).sum()
    }

    /// The largest index.
    pub fn last(&self) -> usize {
        self.0.last().map_or(0, |r| r.1)
    }
}

/// The runs of a sweep this process runs: all, a shard, or a list.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub enum Subset {
    #[default]
    All,
    Shard(Shard),
    Runs(RunList),
}

impl Subset {
    pub fn contains(&self, i: usize) -> bool {
        match self {
            Subset::All => true,
            Subset::Shard(s) => s.contains(i),
            Subset::Runs(r) => r.contains(i),
        }
    }

    /// How many of `total` runs it selects.
    pub fn count(&self, total: usize) -> usize {
        match self {
            Subset::All => total,
            Subset::Shard(s) => (total + s.n - s.k) / s.n,
            Subset::Runs(r) => r.count(),
        }
    }

    /// sweep.json's `shard` and `selected` (a `--runs` list).
    fn describe(&self) -> (serde_json::Value, Option<String>) {
        match self {
            Subset::All => (serde_json::Value::Null, None),
            Subset::Shard(s) => (json!(format!("{}/{}", s.k, s.n)), None),
            Subset::Runs(r) => (serde_json::Value::Null, Some(r.to_string())),
        }
    }
}
/// One run of a sweep.
#[derive(Clone, Debug)]
pub struct RunSpec {
    pub index: usize,
    pub name: String,
    pub values: Vec<(String, Toml)>,
}

/// The design of a scenario's `[sweep]` ([`Design`]).
pub fn design(scenario: &Scenario) -> Result<Design> {
    let Some(sweep) = &scenario.sweep else {
        bail!("{}: no [sweep] table", scenario.origin.display());
    };
    Design::parse(sweep, &scenario.origin.display().to_string())
}

pub use crate::design::show;

fn sanitize(s: &str) -> String {
    s.chars()
        .filter(|c| !matches!(c, '[' | ']' | '"'))
        .map(|c| {
            if c.is_ascii_alphanumeric() || "._=+-".contains(c) {
                c
            } else {
                '_'
            }
        })
        .collect()
}

/// The most bytes of a run's name (the sanitized `key=value` pairs): longer names are cut, so
/// that `runs/<index>-<name>/` stays a valid directory name (the index keeps it unique).
pub const MAX_NAME_BYTES: usize = 120;

/// The number of runs, checked (an error, never a wrap, for a grid of more than 2^64).
pub fn count(design: &Design) -> Result<u64> {
    design.count()
}

/// The run of index `index` (< [`count`]) of the design (of a grid, the first parameter
/// varying slowest); computed alone, so that no caller needs the whole list.
pub fn spec(design: &Design, index: usize) -> RunSpec {
    let values = design.values(index);
    let mut name = values
        .iter()
        .map(|(k, v)| {
            let short = k.split_once('.').map_or(k.as_str(), |x| x.1);
            sanitize(&format!("{short}={}", show(v)))
        })
        .collect::<Vec<_>>()
        .join("_");
    // Sanitized names are ASCII: any byte is a char boundary.
    name.truncate(MAX_NAME_BYTES);
    RunSpec {
        index,
        name,
        values,
    }
}

/// Every run of the design, in index order. It materialises
/// them all: call it only for a sweep whose [`count`] was checked against a ceiling
/// ([`validate`] does); it panics when the count does not fit in memory's index type.
pub fn runs(design: &Design) -> Vec<RunSpec> {
    let total = count(design)
        .ok()
        .and_then(|n| usize::try_from(n).ok())
        .expect("batch::runs of a sweep whose run count was not checked (batch::count)");
    (0..total).map(|index| spec(design, index)).collect()
}

/// The plans of a sweep's runs, from run 0's ([`plan::Template`]).
fn plan_template<'a>(
    scenario: &'a Scenario,
    fmus: &'a [Arc<Fmu>],
    design: &Design,
    probes: &'a [(usize, String)],
) -> plan::Template<'a> {
    let first = match count(design) {
        Ok(n) if n > 0 => spec(design, 0).values,
        _ => Vec::new(),
    };
    plan::Template::new(scenario, fmus, &first, probes)
}

/// A sweep checked before it starts ([`validate`]).
#[derive(Clone, Debug)]
pub struct Checked {
    /// All runs, and those of the shard.
    pub total: usize,
    pub selected: usize,
    /// What the selected runs write in all (their [`run::Estimate`]s, summary.csv and
    /// sweep.json), and the most one run keeps in memory.
    pub output_bytes: u64,
    pub run_memory_bytes: u64,
    /// The warnings of run 0's plan.
    pub warnings: Vec<String>,
}

/// Checks a sweep writing every file ([`validate_for`] with the default [`Output`]).
pub fn validate<H: Hook>(
    scenario: &Scenario,
    fmus: &[Arc<Fmu>],
    subset: &Subset,
    limits: &Limits,
    hook: &H,
) -> Result<Checked> {
    validate_for(scenario, fmus, subset, Output::default(), limits, hook)
}

/// Runs whose plans [`validate_for`] builds at once (in parallel) before it folds their
/// estimates in index order: a sweep refused by its output builds at most this many plans
/// past the run that exceeds it.
const VALIDATE_CHUNK: usize = 1024;

/// Checks a sweep before it starts, in this order: the run count (checked product) against
/// `limits.max_runs` (before any run is built, so a 2^64-run sweep is refused at once),
/// every run's plan (cheap: no FMU is instantiated), then what the runs of `subset` write
/// (`output`: only what is written counts) against `limits.max_output_bytes` and one run's
/// memory against `limits.max_memory_bytes`. Every run has `hook`'s probes, summary columns
/// and metric checks against its metrics.json.
///
/// The plans are built in parallel on the current rayon pool (the sweep's), a chunk of
/// [`VALIDATE_CHUNK`] runs at a time, and checked in index order: the error reported is
/// the one of the lowest failing index, the same as one thread checking run after run.
pub fn validate_for<H: Hook>(
    scenario: &Scenario,
    fmus: &[Arc<Fmu>],
    subset: &Subset,
    output: Output,
    limits: &Limits,
    hook: &H,
) -> Result<Checked> {
    let probes = &hook.probes(scenario, fmus);
    let metric_columns = summary_fields(&H::Summary::default())?.0.len() + scenario.checks.len();
    let design = design(scenario)?;
    let total = count(&design)?;
    if total > limits.max_runs {
        let size = match &design {
            Design::Grid(params) => format!(
                "{} values",
                params
                    .iter()
                    .map(|(_, v)| v.len().to_string())
                    .collect::<Vec<_>>()
                    .join(" x ")
            ),
            _ => "sweep.samples or sweep.runs".to_string(),
        };
        bail!(
            "{}: the sweep has {total} runs ({size}), more than --max-runs = {}; shrink the \
             [sweep], split it with --shard (each shard still checks every run) or \
             raise --max-runs",
            scenario.origin.display(),
            limits.max_runs
        );
    }
    let total = usize::try_from(total).context("the run count does not fit this machine")?;
    if let Subset::Runs(r) = subset
        && r.last() >= total
    {
        bail!(
            "--runs {r}: the sweep has runs 0 to {} only",
            total.saturating_sub(1)
        );
    }
    // summary.csv: a row per run (index, name, values, status, metrics); sweep.json: the
    // values once.
    let row_bytes = 64
        + MAX_NAME_BYTES as u64
        + design.longest_values().iter().map(|n| n + 3).sum::<u64>()
        + metric_columns as u64 * crate::recorder::MAX_CELL_BYTES;
    let sweep_json = design.describe().to_string().len() as u64 * 2 + 1024;
    let mut output_bytes: u64 = sweep_json;
    let mut run_memory_bytes = 0;
    let mut selected = 0;
    let mut warnings = Vec::new();
    let plans = plan_template(scenario, fmus, &design, probes);
    // One run's plan and, for a run of the subset, its estimate checked against one run's
    // limits; run 0 also gives the warnings and checks the metric keys.
    let check = |index: usize| -> Result<(Option<run::Estimate>, Vec<String>)> {
        let r = spec(&design, index);
        let p = plans
            .build(&r.values)
            .with_context(|| format!("sweep run {} ({})", r.index, r.name))?;
        let warnings = if index == 0 {
            run::check_metric_keys::<H>(&p)?;
            p.warnings.clone()
        } else {
            Vec::new()
        };
        if !subset.contains(index) {
            return Ok((None, warnings));
        }
        let e = run::estimate_for(&p, output).with_context(|| format!("sweep run {index}"))?;
        limits
            .check_run(&e)
            .with_context(|| format!("sweep run {index} ({})", r.name))?;
        Ok((Some(e), warnings))
    };
    let mut start = 0;
    while start < total {
        let end = total.min(start.saturating_add(VALIDATE_CHUNK));
        let checked: Vec<_> = (start..end).into_par_iter().map(check).collect();
        for result in checked {
            let (estimate, w) = result?;
            if !w.is_empty() {
                warnings = w;
            }
            let Some(e) = estimate else { continue };
            run_memory_bytes = run_memory_bytes.max(e.memory_bytes);
            output_bytes = output_bytes
                .saturating_add(e.output_bytes())
                .saturating_add(row_bytes);
            selected += 1;
            // The sum only grows: refuse as soon as it is over (without building the rest).
            if output_bytes > limits.max_output_bytes {
                let runs = subset.count(total);
                let (so_far, each) = (run::show_bytes(output_bytes), e.output_bytes());
                bail!(
                    "{}: the sweep of {runs} runs would write about {} (already {so_far} after \
                     {selected} of them; one run writes up to {}: its results, run.json and \
                     metrics.json), more than --max-output-bytes = {}; shorten the runs, shrink \
                     the sweep, split it with --shard or raise --max-output-bytes",
                    scenario.origin.display(),
                    run::show_bytes(each.saturating_mul(runs as u64)),
                    run::show_bytes(each),
                    run::show_bytes(limits.max_output_bytes)
                );
            }
        }
        start = end;
    }
    Ok(Checked {
        total,
        selected,
        output_bytes,
        run_memory_bytes,
        warnings,
    })
}

/// The most worker threads of a sweep (`--jobs`).
pub const MAX_JOBS: usize = 256;

fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

fn summary_header(keys: &[String], metrics: &[String]) -> String {
    let mut cols = vec!["run".to_string(), "name".to_string()];
    cols.extend(keys.iter().cloned());
    cols.push("status".into());
    cols.extend(metrics.iter().cloned());
    cols.iter()
        .map(|c| csv_field(c))
        .collect::<Vec<_>>()
        .join(",")
}

/// The `check.<name>` fields of a run: `pass` or `fail`, empty when the run did not start.
fn check_fields<M>(scenario: &Scenario, metrics: Option<&RunMetrics<M>>) -> Vec<String> {
    let verdicts = metrics.map_or(&[][..], |m| &m.checks[..]);
    (0..scenario.checks.len())
        .map(|k| match verdicts.get(k) {
            Some(v) if v.passed => "pass".into(),
            Some(_) => "fail".into(),
            None => String::new(),
        })
        .collect()
}

/// Options of `cosim sweep`.
#[derive(Clone, Debug)]
pub struct SweepOptions {
    pub jobs: usize,
    pub subset: Subset,
    pub mode: Mode,
    /// Whether each run writes its results.csv (`--traces`); the summary is the same.
    pub traces: Traces,
    /// Whether each run writes run.json and metrics.json (`--run-files`); the summary is
    /// the same.
    pub run_files: RunFiles,
    /// Re-use instances across runs (fmi2Reset) instead of instantiating for every run.
    pub reuse: bool,
    pub progress: bool,
}

/// The result of a sweep: the runs' metrics (by index, `None` for a run that could not
/// start) and which runs failed.
pub struct SweepReport<M> {
    pub runs: usize,
    pub failed: Vec<(usize, String)>,
    pub metrics: Vec<(usize, Option<RunMetrics<M>>)>,
}

/// Runs the sweep of `scenario` into `out` with the default [`Limits`]; `hook` adds its
/// probes to every run and its summary columns to summary.csv.
pub fn sweep<H: Hook>(
    scenario: &Scenario,
    fmus: &[Arc<Fmu>],
    out: &Path,
    opts: &SweepOptions,
    hook: &H,
) -> Result<SweepReport<H::Metrics>> {
    sweep_limited(scenario, fmus, out, opts, &Limits::default(), hook)
}

/// [`sweep`] within `limits`: [`validate`] refuses it before any file is written when it is
/// too large; the worker threads are `opts.jobs` at most [`MAX_JOBS`] and the runs of the
/// shard (and their memory at most `limits.max_memory_bytes` together).
pub fn sweep_limited<H: Hook>(
    scenario: &Scenario,
    fmus: &[Arc<Fmu>],
    out: &Path,
    opts: &SweepOptions,
    limits: &Limits,
    hook: &H,
) -> Result<SweepReport<H::Metrics>> {
    let design = design(scenario)?;
    let probes = hook.probes(scenario, fmus);
    let (mut metric_columns, empty_metrics) = summary_fields(&H::Summary::default())?;
    let empty_metrics: Vec<String> = empty_metrics.iter().map(|_| String::new()).collect();
    // One pass/fail column per check, after the hook's.
    metric_columns.extend(
        scenario
            .checks
            .iter()
            .map(|(c, _)| format!("check.{}", c.name)),
    );
    let output = Output {
        traces: opts.traces,
        run_files: opts.run_files,
    };
    // The plans are checked on as many threads as the runs will have (at most).
    let threads = opts.jobs.clamp(1, MAX_JOBS);
    let build_pool = |n: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .context("cannot start worker threads")
    };
    let mut pool = build_pool(threads)?;
    let checked =
        pool.install(|| validate_for(scenario, fmus, &opts.subset, output, limits, hook))?;
    for w in &checked.warnings {
        eprintln!("cosim: warning: {w}");
    }
    run::guard_scenario(scenario, out, &["summary.csv", "sweep.json"])?;
    let total = checked.total;
    let selected: Vec<RunSpec> = (0..total)
        .filter(|&i| opts.subset.contains(i))
        .map(|i| spec(&design, i))
        .collect();
    let folder = if output.writes_files() {
        out.join("runs")
    } else {
        out.to_path_buf()
    };
    std::fs::create_dir_all(&folder)
        .with_context(|| format!("cannot create {}", folder.display()))?;

    let bar = if opts.progress {
        indicatif::ProgressBar::new(selected.len() as u64)
    } else {
        indicatif::ProgressBar::hidden()
    };
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "{bar:40} {pos}/{len} runs, {elapsed} elapsed, ETA {eta} {msg}",
        )
        .expect("valid template"),
    );
    let mut jobs = opts.jobs.clamp(1, MAX_JOBS).min(selected.len().max(1));
    let memory = checked.run_memory_bytes.max(1);
    if memory.saturating_mul(jobs as u64) > limits.max_memory_bytes {
        let fit = usize::try_from(limits.max_memory_bytes / memory).unwrap_or(usize::MAX);
        eprintln!(
            "cosim: warning: {jobs} runs at once would keep {} in memory, more than \
             --max-memory-bytes = {}: running with --jobs {}",
            run::show_bytes(memory.saturating_mul(jobs as u64)),
            run::show_bytes(limits.max_memory_bytes),
            fit.max(1)
        );
        jobs = fit.max(1);
    }
    if jobs > 1
        && fmus
            .iter()
            .any(|f| f.description.can_be_instantiated_only_once_per_process)
    {
        eprintln!(
            "cosim: warning: an FMU can be instantiated only once per process: running with --jobs 1"
        );
        jobs = 1;
    }
    if jobs != threads {
        pool = build_pool(jobs)?;
    }
    type Row<M> = (usize, String, Option<String>, Option<RunMetrics<M>>);
    let plans = plan_template(scenario, fmus, &design, &probes);
    let rows: Vec<Row<H::Metrics>> = pool.install(|| {
        selected
            .par_iter()
            .map(|r| {
                let dir = out.join("runs").join(format!("{:04}-{}", r.index, r.name));
                let result = plans.build(&r.values).and_then(|p| {
                    run::execute_output(&p, opts.mode, &dir, opts.reuse, output, hook)
                });
                let mut values: Vec<String> = vec![r.index.to_string(), csv_field(&r.name)];
                values.extend(r.values.iter().map(|(_, v)| csv_field(&show(v))));
                let (status, error, metrics) = match result {
                    Ok(rep) => (
                        match (&rep.error, &rep.metrics.ended) {
                            (Some(_), _) => "error",
                            (None, Some(_)) => "ended",
                            (None, None) => "ok",
                        },
                        rep.error.map(|e| format!("{e:#}")),
                        Some(rep.metrics),
                    ),
                    Err(e) => ("error", Some(format!("{e:#}")), None),
                };
                values.push(status.into());
                match metrics
                    .as_ref()
                    .map(|m| summary_fields(&hook.summary(&m.metrics)))
                {
                    Some(Ok((_, fields))) => {
                        values.extend(fields.iter().map(|f| csv_field(f)));
                    }
                    Some(Err(e)) => {
                        eprintln!("cosim: warning: run {}: summary: {e:#}", r.index);
                        values.extend(empty_metrics.iter().cloned());
                    }
                    None => values.extend(empty_metrics.iter().cloned()),
                }
                values.extend(check_fields(scenario, metrics.as_ref()));
                bar.inc(1);
                (r.index, values.join(","), error, metrics)
            })
            .collect()
    });
    pool.broadcast(|_| run::clear_pool());
    bar.finish_and_clear();

    let mut text = summary_header(&design.keys(), &metric_columns) + "\n";
    let mut failed = Vec::new();
    let mut metrics = Vec::new();
    for (index, line, error, m) in rows {
        text.push_str(&line);
        text.push('\n');
        if let Some(e) = error {
            failed.push((index, e));
        }
        metrics.push((index, m));
    }
    std::fs::write(out.join("summary.csv"), &text).context("cannot write summary.csv")?;
    let (shard, listed) = opts.subset.describe();
    let mut info = json!({
        "scenario": std::path::absolute(&scenario.origin).unwrap_or(scenario.origin.clone()).display().to_string(),
        "runs": total,
        "shard": shard,
    });
    if let (Some(o), serde_json::Value::Object(d)) = (info.as_object_mut(), design.describe()) {
        o.extend(d);
    }
    if let Some(selected) = listed {
        info["selected"] = json!(selected);
    }
    std::fs::write(
        out.join("sweep.json"),
        serde_json::to_string_pretty(&info).expect("json") + "\n",
    )
    .context("cannot write sweep.json")?;
    Ok(SweepReport {
        runs: selected.len(),
        failed,
        metrics,
    })
}

/// The summary rows of shard directories by run index, their header, and the run count of
/// the sweep (from sweep.json). With `partial`, a directory without summary.csv (a shard
/// that was killed) counts as having no rows.
struct Summaries {
    header: Option<String>,
    rows: BTreeMap<usize, String>,
    total: Option<u64>,
}

fn read_summaries(dirs: &[PathBuf], partial: bool) -> Result<Summaries> {
    let mut sum = Summaries {
        header: None,
        rows: BTreeMap::new(),
        total: None,
    };
    for d in dirs {
        let path = d.join("summary.csv");
        let text = match std::fs::read_to_string(&path) {
            Ok(text) => Some(text),
            Err(e) if partial && e.kind() == std::io::ErrorKind::NotFound => None,
            Err(e) => return Err(e).with_context(|| format!("cannot read {}", path.display())),
        };
        if let Some(text) = text {
            let mut lines = text.lines();
            let h = lines
                .next()
                .with_context(|| format!("{} is empty", path.display()))?
                .to_string();
            match &sum.header {
                None => sum.header = Some(h),
                Some(prev) if *prev != h => bail!(
                    "{}: its header differs from the first summary's (another sweep?)",
                    path.display()
                ),
                _ => {}
            }
            for line in lines.filter(|l| !l.is_empty()) {
                let index: usize = line
                    .split(',')
                    .next()
                    .and_then(|i| i.parse().ok())
                    .with_context(|| {
                        format!(
                            "{}: a row does not start with a run index: {line}",
                            path.display()
                        )
                    })?;
                if sum.rows.insert(index, line.to_string()).is_some() {
                    bail!("run {index} appears in more than one summary (overlapping shards?)");
                }
            }
        }
        if let Ok(info) = std::fs::read_to_string(d.join("sweep.json")) {
            let runs = serde_json::from_str::<serde_json::Value>(&info)
                .ok()
                .and_then(|v| v["runs"].as_u64());
            match (sum.total, runs) {
                (Some(t), Some(r)) if t != r => bail!(
                    "{}: sweep.json says {r} runs, another shard says {t}",
                    d.display()
                ),
                (None, r) => sum.total = r,
                _ => {}
            }
        }
    }
    Ok(sum)
}

/// Joins the summaries of shard directories into `out/summary.csv`, byte for byte the summary
/// of the unsharded sweep; fails on differing headers, duplicated or missing runs (naming
/// them as a `--runs` list).
pub fn merge(dirs: &[PathBuf], out: &Path) -> Result<usize> {
    let sum = read_summaries(dirs, false)?;
    let header = sum.header.context("cosim merge: no directories given")?;
    if let Some(t) = sum.total {
        // sweep.json may claim any number of runs: the list is of ranges, not of indices.
        let t = usize::try_from(t).unwrap_or(usize::MAX);
        if let Some(missing) = RunList::missing(t, sum.rows.keys().copied()) {
            bail!(
                "the shards miss {} run(s): {missing} (rerun them with `cosim sweep --runs {missing}` \
                 and merge that folder too; `cosim merge --missing` prints the list)",
                missing.count()
            );
        }
    }
    std::fs::create_dir_all(out).with_context(|| format!("cannot create {}", out.display()))?;
    let mut text = header + "\n";
    for line in sum.rows.values() {
        text.push_str(line);
        text.push('\n');
    }
    std::fs::write(out.join("summary.csv"), text).context("cannot write the merged summary.csv")?;
    Ok(sum.rows.len())
}

/// `cosim merge --missing`: the runs that the summaries of `dirs` lack (a directory without
/// summary.csv, a shard that did not finish, has none), as a `--runs` list; `None` when the
/// sweep is complete. The run count comes from any directory's sweep.json.
pub fn missing(dirs: &[PathBuf]) -> Result<Option<RunList>> {
    let sum = read_summaries(dirs, true)?;
    let total = sum.total.with_context(|| {
        "none of the directories has a sweep.json: the sweep's run count is unknown".to_string()
    })?;
    let total = usize::try_from(total).context("the run count does not fit this machine")?;
    Ok(RunList::missing(total, sum.rows.keys().copied()))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Run lists: parsed into sorted merged ranges, printed back in the short form, and the
    /// complement of a set of present runs computed by hand.
    #[test]
    fn run_lists_parse_print_and_complement() {
        let r: RunList = "9, 3,7-8,4,0-1".parse().unwrap();
        assert_eq!(r.to_string(), "0-1,3-4,7-9");
        assert_eq!(r.count(), 7);
        assert!(r.contains(8) && !r.contains(2) && !r.contains(10));
        assert_eq!(r.last(), 9);
        for bad in ["", "a", "3-1", "1,-2", "1..3", "18446744073709551616"] {
            assert!(bad.parse::<RunList>().is_err(), "{bad}");
        }
        assert_eq!(
            RunList::missing(12, [0, 2, 3, 4, 6, 7, 8, 10, 11, 40])
                .unwrap()
                .to_string(),
            "1,5,9"
        );
        assert_eq!(RunList::missing(3, [0, 1, 2]), None);
        assert_eq!(RunList::missing(5, []).unwrap().to_string(), "0-4");
        // A huge run count is two numbers, not a list of indices.
        assert_eq!(
            RunList::missing(usize::MAX, [0]).unwrap().to_string(),
            format!("1-{}", usize::MAX - 1)
        );
        let subset = Subset::Runs("1,5,9".parse().unwrap());
        assert_eq!(subset.count(12), 3);
        assert_eq!(Subset::Shard(Shard { k: 2, n: 4 }).count(12), 3);
    }

    #[test]
    fn cartesian_product_first_key_slowest() {
        let params = vec![
            (
                "c.a[3]".to_string(),
                vec![Toml::Float(0.5), Toml::Float(0.68)],
            ),
            (
                "c.mode".to_string(),
                vec![
                    Toml::String("x".into()),
                    Toml::String("y".into()),
                    Toml::String("z".into()),
                ],
            ),
        ];
        let r = runs(&Design::Grid(params));
        assert_eq!(r.len(), 6);
        assert_eq!(r[0].name, "a3=0.5_mode=x");
        assert_eq!(r[4].name, "a3=0.68_mode=y");
        assert_eq!(show(&r[5].values[1].1), "z");
    }

    #[test]
    fn shards_partition_the_runs() {
        let s: Shard = "2/3".parse().unwrap();
        assert!(s.contains(1) && s.contains(4) && !s.contains(0));
        for bad in ["0/3", "4/3", "x", "1/0", "1-3"] {
            assert!(bad.parse::<Shard>().is_err(), "{bad}");
        }
        let shards: Vec<Shard> = (1..=3).map(|k| Shard { k, n: 3 }).collect();
        for i in 0..20 {
            assert_eq!(shards.iter().filter(|s| s.contains(i)).count(), 1);
        }
    }
}
