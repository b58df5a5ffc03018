//! The paper's study (`cosim study scenarios/study.toml --out results/paper`), a layer above
//! the generic master (`orchestrator`): runs every experiment of a study file through the
//! master's batch runner (all cores) with the study's [`metrics::SwitchMetrics`] hook, then
//! analyses them: the per-run rows and the tuning of the exponent a ([`analysis`], with the
//! equations in [`tuning`]), the figures ([`figures`], drawn by [`figure`]) and `report.md`
//! + `summary.json` ([`report`]).
//!
//! A study file lists experiments, each a scenario of the same folder (runnable alone with
//! `cosim run` or `cosim sweep`) with the part of the report it feeds ([`Role`]) and the
//! changes `--quick` applies (shorter horizons, coarser grids), and the names of the tuning
//! study's swept parameters.

pub mod analysis;
pub mod figure;
pub mod figures;
pub mod inertia;
pub mod metrics;
pub mod refine;
pub mod report;
pub mod trace;
pub mod tuning;

use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Instant;

use anyhow::{Context, Result, bail};
use fmi2_slave::Scalar;
use orchestrator::batch::{self, SweepOptions};
use orchestrator::fmu::Fmu;
use orchestrator::hook::Hook;
use orchestrator::plan;
use orchestrator::run::{self, Mode, RunMetrics};
use orchestrator::scenario::{Scenario, Variant, flatten};
use serde::Deserialize;
use toml::Value as Toml;

use metrics::{CONTROLLER, Keeping, Metrics, SwitchMetrics};

/// A study file.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StudySpec {
    #[serde(default)]
    pub description: String,
    #[serde(rename = "experiment")]
    pub experiments: Vec<ExperimentSpec>,
    pub tuning: TuningSpec,
}

/// The part of the report an experiment feeds (its figures, tables and claims).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Role {
    /// The paper's task (section 4.1): `task.svg`, Figs. 14-15, the range of n_z (eq. 22).
    Task,
    /// The initialization methods (Fig. 13): `force_at_switch.svg`, force continuity (aim i).
    InitMethods,
    /// Ott's n law against the proposed one (Fig. 16).
    NLaw,
    /// Stiffness input against the estimate.
    Stiffness,
    /// The switching period (Fig. 6): the delta table.
    DeltaSweep,
    /// The tuning study's runs (named by [`TuningSpec`]); only in its tables and figures.
    Tuning,
}

/// One experiment: a scenario (with or without a sweep).
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ExperimentSpec {
    /// Output folder name and key in the report.
    pub name: String,
    /// Scenario file, relative to the study file.
    pub scenario: String,
    /// One line for the report.
    pub title: String,
    /// What the experiment feeds in the report.
    pub role: Role,
    /// What `--quick` changes (a variant without `extends`).
    #[serde(default)]
    pub quick: Variant,
}

/// Which experiments and parameters make the tuning study of a.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TuningSpec {
    /// The hybrid runs (sweep over mass x stiffness x n x delta).
    pub hybrid: String,
    /// The pure impedance (n = 1) and pure admittance (n = 0) runs (mass x stiffness x n).
    pub pure: String,
    /// Swept parameter names.
    pub mass: String,
    pub stiffness: String,
    pub duty: String,
    pub period: String,
    /// The swept switching phase (`switch.phase`, eq. 11's t0) the costs are averaged over;
    /// absent: one phase.
    #[serde(default)]
    pub phase: Option<String>,
    /// The recorded response compared by eq. 19 (p = x - x_ref, eq. 20).
    pub response: String,
    /// Nominal inertia and period of eq. 17 for this study.
    pub m0: f64,
    pub delta0: f64,
    /// The paper's exponent.
    pub a_paper: f64,
    /// The second stage of the search of delta_opt ([`refine`]): steps per coarse interval
    /// of the refined window (even, from 2 to 64; every other point of it is the grid of half
    /// the density).
    pub refine: usize,
    /// `refine` of the reduced study (`--quick`), whose coarse grid is coarser; absent: `refine`.
    #[serde(default)]
    pub quick_refine: Option<usize>,
}

/// Options of `cosim study`.
#[derive(Clone, Debug)]
pub struct StudyOptions {
    /// `cosim --fmu-dir`, applied to every experiment.
    pub fmu_dir: Option<PathBuf>,
    pub jobs: usize,
    pub quick: bool,
    pub progress: bool,
}

/// One finished run of an experiment.
#[derive(Clone, Debug)]
pub struct RunOutcome {
    pub experiment: String,
    pub name: String,
    pub dir: PathBuf,
    /// The swept values of this run (empty for a single run).
    pub values: Vec<(String, Toml)>,
    /// Effective controller modes by parameter name (item names), for the tables.
    pub modes: Vec<(String, String)>,
    /// metrics.json (the default, `completed` false, for a run that could not start).
    pub metrics: RunMetrics<Metrics>,
    pub ok: bool,
}

impl RunOutcome {
    /// The swept value of `key` as a number (integers too), if this run swept it.
    pub fn value(&self, key: &str) -> Option<f64> {
        self.values
            .iter()
            .find(|(k, _)| k == key)
            .and_then(|(_, v)| v.as_float().or_else(|| v.as_integer().map(|i| i as f64)))
    }

    /// The controller's item for one of [`MODES`] ("" when unknown).
    pub fn mode(&self, key: &str) -> &str {
        self.modes
            .iter()
            .find(|(k, _)| k == key)
            .map_or("", |(_, v)| v.as_str())
    }
}

/// An experiment after running.
pub struct Experiment {
    pub spec: ExperimentSpec,
    pub scenario: Scenario,
    pub runs: Vec<RunOutcome>,
    pub wall_s: f64,
}

/// The controller parameters whose items the tables show.
pub const MODES: [&str; 4] = ["switch.init", "delta.mode", "n.mode", "n.stiffness"];

pub fn load(path: &Path) -> Result<StudySpec> {
    let text = std::fs::read_to_string(path)
        .with_context(|| format!("cannot read study {}", path.display()))?;
    let spec: StudySpec = toml::from_str(&text)
        .map_err(|e| anyhow::anyhow!("{e}"))
        .with_context(|| format!("{}: not a valid study file", path.display()))?;
    for e in &spec.experiments {
        if !e.quick.extends.is_empty() {
            bail!(
                "{}: experiment `{}`: `quick` changes its own scenario; it takes no `extends`",
                path.display(),
                e.name
            );
        }
    }
    for (key, splits) in [
        ("refine", Some(spec.tuning.refine)),
        ("quick_refine", spec.tuning.quick_refine),
    ] {
        if let Some(splits) = splits
            && (!(2..=64).contains(&splits) || !splits.is_multiple_of(2))
        {
            bail!(
                "{}: tuning.{key} = {splits}: the steps per coarse interval must be even, from 2 to 64",
                path.display()
            );
        }
    }
    let refined = refined_name(&spec.tuning);
    if spec.experiments.iter().any(|e| e.name == refined) {
        bail!(
            "{}: experiment `{refined}`: the name is the tuning study's second stage (`{}` + `_refined`)",
            path.display(),
            spec.tuning.hybrid
        );
    }
    for key in [&spec.tuning.hybrid, &spec.tuning.pure] {
        match spec.experiments.iter().find(|e| &e.name == key) {
            None => bail!("{}: tuning names no experiment `{key}`", path.display()),
            Some(e) if e.role != Role::Tuning => bail!(
                "{}: experiment `{key}` is named by [tuning] but its role is not \"tuning\"",
                path.display()
            ),
            Some(_) => {}
        }
    }
    Ok(spec)
}

/// Runs the study file at `path` into `out` and writes the analysis.
pub fn run(path: &Path, out: &Path, opts: &StudyOptions) -> Result<report::StudySummary> {
    let mut spec = load(path)?;
    if opts.quick
        && let Some(splits) = spec.tuning.quick_refine
    {
        spec.tuning.refine = splits;
    }
    let base = path.parent().unwrap_or(Path::new(""));
    std::fs::create_dir_all(out).with_context(|| format!("cannot create {}", out.display()))?;
    // Load and validate everything before running anything.
    let mut prepared = Vec::new();
    for e in &spec.experiments {
        let mut s = Scenario::load(&base.join(&e.scenario))
            .with_context(|| format!("experiment `{}`", e.name))?;
        s.fmu_dir.clone_from(&opts.fmu_dir);
        if opts.quick {
            s.apply(&e.quick)
                .with_context(|| format!("experiment `{}`: quick", e.name))?;
        }
        let fmus = plan::load_fmus(&s).with_context(|| format!("experiment `{}`", e.name))?;
        plan::build(&s, &fmus, &[], &SwitchMetrics.probes(&s, &fmus))
            .with_context(|| format!("experiment `{}`", e.name))?;
        prepared.push((e.clone(), s, fmus));
    }
    let mut experiments = Vec::new();
    let total = prepared.len();
    for (k, (e, s, fmus)) in prepared.into_iter().enumerate() {
        let clock = Instant::now();
        let dir = out.join(&e.name);
        // The tuning runs' consumer is eq. 19 on one variable: it is kept in memory, and
        // their sweeps write no results.csv.
        let runs = if e.role == Role::Tuning {
            let hook = Keeping {
                variable: spec.tuning.response.clone(),
            };
            execute(&e, &s, &fmus, &dir, opts, &hook, run::Traces::None)?
        } else {
            execute(&e, &s, &fmus, &dir, opts, &SwitchMetrics, run::Traces::Csv)?
        };
        let wall_s = clock.elapsed().as_secs_f64();
        finished(&format!("{}/{total}", k + 1), &e.name, &runs, wall_s);
        experiments.push(Experiment {
            spec: e,
            scenario: s,
            runs,
            wall_s,
        });
    }
    if let Some(stage) = second_stage(&spec, &experiments, out, opts)? {
        experiments.push(stage);
    }
    report::write(&spec, &experiments, out, opts.quick)
}

/// The progress line of a finished experiment.
fn finished(label: &str, name: &str, runs: &[RunOutcome], wall_s: f64) {
    let failed = runs.iter().filter(|r| !r.ok).count();
    eprintln!(
        "study: [{label}] {name:<10} {:>5} run(s) in {wall_s:6.1} s{}",
        runs.len(),
        if failed > 0 {
            format!(", {failed} failed")
        } else {
            String::new()
        }
    );
}

/// The name (and output folder) of the tuning study's second stage.
pub fn refined_name(t: &TuningSpec) -> String {
    format!("{}_refined", t.hybrid)
}

/// The tuning study's second stage ([`refine`]): the runs the first stage's costs ask for
/// ([`analysis::refinement`]), a list sweep of the hybrid scenario, kept in memory like the
/// first stage's. None when the study has no tuning runs or nothing to add.
fn second_stage(
    spec: &StudySpec,
    experiments: &[Experiment],
    out: &Path,
    opts: &StudyOptions,
) -> Result<Option<Experiment>> {
    let t = &spec.tuning;
    let find = |name: &str| experiments.iter().find(|e| e.spec.name == name);
    let (Some(hybrid), Some(pure)) = (find(&t.hybrid), find(&t.pure)) else {
        return Ok(None);
    };
    let Some(sweep) = analysis::refinement(t, hybrid, pure)? else {
        return Ok(None);
    };
    let clock = Instant::now();
    let mut s = hybrid.scenario.clone();
    s.sweep = Some(sweep);
    let e = ExperimentSpec {
        name: refined_name(t),
        scenario: hybrid.spec.scenario.clone(),
        title: format!(
            "tuning of a, second stage: refined windows and candidates with twice the phases ({})",
            hybrid.spec.name
        ),
        role: Role::Tuning,
        quick: Variant::default(),
    };
    let fmus = plan::load_fmus(&s).with_context(|| format!("experiment `{}`", e.name))?;
    let hook = Keeping {
        variable: t.response.clone(),
    };
    let runs = execute(
        &e,
        &s,
        &fmus,
        &out.join(&e.name),
        opts,
        &hook,
        run::Traces::None,
    )?;
    let wall_s = clock.elapsed().as_secs_f64();
    finished("2nd stage", &e.name, &runs, wall_s);
    Ok(Some(Experiment {
        spec: e,
        scenario: s,
        runs,
        wall_s,
    }))
}

fn execute<H: Hook<Metrics = Metrics>>(
    e: &ExperimentSpec,
    s: &Scenario,
    fmus: &[Arc<Fmu>],
    dir: &Path,
    opts: &StudyOptions,
    hook: &H,
    traces: run::Traces,
) -> Result<Vec<RunOutcome>> {
    let controller = fmus
        .iter()
        .position(|f| f.description.model_identifier == CONTROLLER);
    let outcome = |name: String,
                   dir: PathBuf,
                   values: Vec<(String, Toml)>,
                   metrics: Option<RunMetrics<Metrics>>|
     -> RunOutcome {
        let metrics = metrics.unwrap_or_default();
        let modes = controller
            .map(|c| modes(s, c, &fmus[c], &values))
            .unwrap_or_default();
        RunOutcome {
            experiment: e.name.clone(),
            name,
            dir,
            values,
            modes,
            ok: metrics.completed,
            metrics,
        }
    };
    if s.sweep.is_none() {
        let p = plan::build(s, fmus, &[], &hook.probes(s, fmus))?;
        let report = run::execute_traced(&p, Mode::Fmi, dir, false, traces, hook)?;
        if let Some(err) = report.error {
            eprintln!("study: {}: the run stopped: {err:#}", e.name);
        }
        return Ok(vec![outcome(
            e.name.clone(),
            dir.to_path_buf(),
            Vec::new(),
            Some(report.metrics),
        )]);
    }
    let sweep = SweepOptions {
        jobs: opts.jobs,
        subset: orchestrator::batch::Subset::All,
        mode: Mode::Fmi,
        traces,
        // The tuning sweeps (no traces) are consumed from memory: no run.json/metrics.json.
        run_files: match traces {
            run::Traces::None => run::RunFiles::None,
            _ => run::RunFiles::All,
        },
        reuse: true,
        progress: opts.progress,
    };
    let report = batch::sweep(s, fmus, dir, &sweep, hook)?;
    for (i, err) in &report.failed {
        eprintln!("study: {}: run {i} failed: {err}", e.name);
    }
    let mut metrics: Vec<Option<RunMetrics<Metrics>>> = Vec::new();
    for (index, m) in report.metrics {
        if metrics.len() <= index {
            metrics.resize(index + 1, None);
        }
        metrics[index] = m;
    }
    let specs = batch::runs(&batch::design(s)?);
    Ok(specs
        .into_iter()
        .map(|r| {
            let d = dir.join("runs").join(format!("{:04}-{}", r.index, r.name));
            let m = metrics.get_mut(r.index).and_then(Option::take);
            outcome(r.name, d, r.values, m)
        })
        .collect())
}

/// The controller's effective mode items: the sweep's value, else the scenario's start value,
/// else the FMU's default.
fn modes(
    s: &Scenario,
    controller: usize,
    fmu: &Fmu,
    values: &[(String, Toml)],
) -> Vec<(String, String)> {
    let name = &s.instances[controller].name;
    let starts = flatten(&s.instances[controller].start);
    MODES
        .iter()
        .map(|&m| {
            let swept = values
                .iter()
                .find(|(k, _)| {
                    k.strip_prefix(name.as_str())
                        .and_then(|k| k.strip_prefix('.'))
                        == Some(m)
                })
                .map(|(_, v)| v.clone());
            let set = starts.iter().find(|(k, _)| k == m).map(|(_, v)| v.clone());
            let item = match swept.or(set) {
                Some(Toml::String(item)) => item,
                Some(other) => other.to_string(),
                None => fmu
                    .description
                    .variable(m)
                    .and_then(|v| {
                        let ty = fmu.description.enum_type(v)?;
                        match v.start.as_ref()? {
                            Scalar::Integer(i) => ty.item_of(*i).map(str::to_string),
                            _ => None,
                        }
                    })
                    .unwrap_or_default(),
            };
            (m.to_string(), item)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    const TUNING: &str = r#"
[tuning]
hybrid = "h"
pure = "p"
mass = "plant.mass"
stiffness = "plant.env.K[1]"
duty = "controller.n.fixed[3]"
period = "controller.delta0[3]"
response = "plant.x[3]"
m0 = 1.0
delta0 = 0.02
a_paper = 0.68
refine = 8
"#;

    fn load_text(text: &str) -> Result<StudySpec> {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("study.toml");
        std::fs::write(&p, text).unwrap();
        load(&p)
    }

    /// The shipped study file parses, names existing scenarios and its tuning experiments.
    #[test]
    fn the_shipped_study_is_valid() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios/study.toml");
        let spec = load(&path).unwrap();
        for e in &spec.experiments {
            assert!(
                path.parent().unwrap().join(&e.scenario).exists(),
                "{}",
                e.scenario
            );
        }
        assert_eq!(spec.tuning.a_paper, 0.68);
    }

    /// Study-file errors name the file and what is wrong.
    #[test]
    fn bad_study_files_are_errors_naming_the_problem() {
        let exp = |name: &str, extra: &str| {
            format!(
                "[[experiment]]\nname = \"{name}\"\nscenario = \"s.toml\"\ntitle = \"t\"\nrole = \"tuning\"\n{extra}\n"
            )
        };
        let ok = format!("{}{}{TUNING}", exp("h", ""), exp("p", ""));
        assert!(load_text(&ok).is_ok());
        let e = format!(
            "{:#}",
            load_text(&format!("{}{TUNING}", exp("h", ""))).unwrap_err()
        );
        assert!(e.contains("no experiment `p`"), "{e}");
        let quick = exp("p", "quick = { extends = \"x.toml\" }");
        let e = format!(
            "{:#}",
            load_text(&format!("{}{quick}{TUNING}", exp("h", ""))).unwrap_err()
        );
        assert!(e.contains("`p`") && e.contains("extends"), "{e}");
        let e = format!(
            "{:#}",
            load_text(&format!(
                "{}{}bogus = 1\n{TUNING}",
                exp("h", ""),
                exp("p", "")
            ))
            .unwrap_err()
        );
        assert!(e.contains("bogus"), "{e}");
        for (bad, key) in [
            ("refine = 8", "refine = 5"),
            ("refine = 8", "refine = 66"),
            ("refine = 8", "refine = 8\nquick_refine = 3"),
        ] {
            let tuning = TUNING.replace(bad, key);
            let e = format!(
                "{:#}",
                load_text(&format!("{}{}{tuning}", exp("h", ""), exp("p", ""))).unwrap_err()
            );
            let named = key.lines().last().unwrap();
            assert!(
                e.contains(&format!("tuning.{named}")) && e.contains("even, from 2 to 64"),
                "{e}"
            );
        }
        let tuning = TUNING.replace("refine = 8", "refine = 8\nquick_refine = 4");
        let spec = load_text(&format!("{}{}{tuning}", exp("h", ""), exp("p", ""))).unwrap();
        assert_eq!((spec.tuning.refine, spec.tuning.quick_refine), (8, Some(4)));
    }
}
