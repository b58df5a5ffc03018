//! The study's outputs: `summary.json`, the figures of the named experiments and
//! `report.md`, a report a control engineer can read: what was run, the tables, the figures
//! and the comparison with the paper's claims.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::Path;

use anyhow::{Context, Result};
use serde::{Deserialize, Serialize};

use super::analysis::{MethodRow, Reading, RunRow, Tuning, method_rows, run_row, tuning_study};
use super::figures::{self, Drawn};
use super::inertia;
use super::refine::Refined;
use super::trace::Trace;
use super::{Experiment, Role, RunOutcome, StudySpec};

/// summary.json: the fitted exponent, the tuning study per reading of eqs. 18-20, what ran,
/// the figures, the initialisation methods' switch metrics, and one row per run of the
/// non-tuning experiments.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct StudySummary {
    /// The literal reading's a (eq. 20: p_ref = the hybrid at (m0, delta0)).
    pub a_fit: Option<f64>,
    pub a_paper: f64,
    pub quick: bool,
    pub tuning: TuningSummary,
    pub experiments: Vec<ExperimentSummary>,
    pub figures: Vec<String>,
    /// The switch metrics of the initialisation methods over the init-matrix runs (the
    /// largest per method), in the order of the runs.
    pub switch_ranking: Vec<MethodRow>,
    /// Fig. 5's numbers (absent without a task experiment).
    #[serde(default)]
    pub inertia: Option<InertiaSummary>,
    pub runs: Vec<RunRow>,
}

/// Fig. 5 in summary.json: the range of Mx,zz [kg] along the task and over the workspace
/// grid's converged points, and how many of the grid's points converged.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct InertiaSummary {
    pub task_min: f64,
    pub task_max: f64,
    pub grid_converged: usize,
    pub grid_points: usize,
    pub grid_min: Option<f64>,
    pub grid_max: Option<f64>,
}

/// The tuning study in summary.json.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct TuningSummary {
    /// Switching phases averaged in the first stage (N) and the second (2N), periods of the
    /// coarse grid, steps per coarse interval of the refined window, runs of the second stage.
    pub phases: usize,
    pub phases_refined: usize,
    pub deltas: usize,
    pub refine: usize,
    pub refined_runs: usize,
    /// By reading ("current", "nominal", "literal").
    pub readings: BTreeMap<String, ReadingSummary>,
}

/// One reading of eqs. 18-20 in summary.json.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ReadingSummary {
    /// Eq. 17's exponent, its 95 % interval, the fit's R^2 (log-log) and delta0 (fixed for
    /// the literal reading).
    pub a: Option<f64>,
    pub a_ci: Option<[f64; 2]>,
    pub r2: Option<f64>,
    pub delta0: Option<f64>,
    /// delta_opt per inertia: the minimiser of eq. 21's sum, 2N phases on the refined grid
    /// (what eq. 17 is fitted to).
    pub delta_opt: Vec<Optimum>,
    /// Per inertia, side by side: the first stage's optimum, delta_opt at N and 2N phases,
    /// at half the grid density, and the moves in steps of the refined grid
    /// ([`crate::refine`]).
    pub optima: Vec<Refined>,
    /// The largest moves over the inertias, halving the phases and halving the grid
    /// density, in steps of the refined grid; `stable` when neither exceeds 1.
    pub shift_phases_steps: Option<f64>,
    pub shift_grid_steps: Option<f64>,
    pub stable: bool,
    pub optima_at_grid_end: usize,
    /// Optima outside their refined window (another coarse minimum won with 2N phases).
    pub optima_outside_window: usize,
    /// "reproduced", "contradicted" or "not identifiable" ([`super::analysis::verdict`]).
    pub verdict: String,
}

/// The optimal period at one inertia.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Optimum {
    pub m: f64,
    pub delta_opt: f64,
}

/// One experiment in summary.json.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ExperimentSummary {
    pub name: String,
    pub scenario: String,
    pub runs: usize,
    pub failed: usize,
    pub wall_s: f64,
}

impl ReadingSummary {
    fn of(r: &Reading) -> ReadingSummary {
        let list = |v: &[(f64, f64)]| {
            v.iter()
                .map(|&(m, delta_opt)| Optimum { m, delta_opt })
                .collect()
        };
        ReadingSummary {
            a: r.fit.map(|f| f.a),
            a_ci: r.fit.map(|f| f.a_ci),
            r2: r.fit.map(|f| f.r2),
            delta0: r.fit.map(|f| f.delta0),
            delta_opt: list(&r.optimum),
            optima: r.refined.clone(),
            shift_phases_steps: r.shift_phases,
            shift_grid_steps: r.shift_grid,
            stable: [r.shift_phases, r.shift_grid]
                .iter()
                .all(|s| s.is_some_and(|s| s <= 1.0)),
            optima_at_grid_end: r.at_edge,
            optima_outside_window: r.outside_window,
            verdict: r.verdict.to_string(),
        }
    }
}

fn fmt(x: Option<f64>, digits: usize) -> String {
    match x {
        Some(v) if v.is_finite() => {
            if v != 0.0 && (v.abs() < 1e-3 || v.abs() >= 1e5) {
                format!("{v:.*e}", digits.saturating_sub(1))
            } else {
                format!("{v:.digits$}")
            }
        }
        _ => "–".into(),
    }
}

/// Writes everything; returns summary.json.
pub fn write(
    spec: &StudySpec,
    experiments: &[Experiment],
    out: &Path,
    quick: bool,
) -> Result<StudySummary> {
    let find = |name: &str| experiments.iter().find(|e| e.spec.name == name);
    let with_role = |role: Role| experiments.iter().filter(move |e| e.spec.role == role);
    let rows: Vec<RunRow> = experiments
        .iter()
        .filter(|e| e.spec.role != Role::Tuning)
        .flat_map(|e| e.runs.iter().map(run_row))
        .collect();

    // Figures of the experiments by role (roles absent from the study file are skipped).
    let mut drawn: Vec<Drawn> = Vec::new();
    let runs_of = |role: Role| -> Vec<&RunOutcome> {
        with_role(role)
            .flat_map(|e| e.runs.iter().filter(|r| r.ok))
            .collect()
    };
    if let Some(run) = runs_of(Role::Task).first() {
        drawn.push(figures::task(out, run)?);
        drawn.push(figures::delta_inertia(out, run)?);
    }
    let inertia = match runs_of(Role::Task).first() {
        Some(run) => Some(inertia_figures(out, run, &mut drawn)?),
        None => None,
    };
    let matrix = runs_of(Role::InitMethods);
    let fixed: Vec<&RunOutcome> = matrix
        .iter()
        .copied()
        .filter(|r| r.mode("delta.mode") == "fixed")
        .collect();
    if !fixed.is_empty() {
        drawn.push(figures::init_methods(out, &fixed)?);
        drawn.push(figures::force_at_switch(out, &fixed)?);
    }
    if !runs_of(Role::NLaw).is_empty() {
        drawn.push(figures::n_law(out, &runs_of(Role::NLaw))?);
    }
    if !runs_of(Role::Stiffness).is_empty() {
        drawn.push(figures::stiffness(out, &runs_of(Role::Stiffness))?);
    }
    if let Some(e) = with_role(Role::DeltaSweep).next() {
        let key = orchestrator::batch::design(&e.scenario)?
            .keys()
            .first()
            .cloned()
            .unwrap_or_default();
        drawn.push(figures::delta_sweep(out, &runs_of(Role::DeltaSweep), &key)?);
    }

    let t = &spec.tuning;
    let mut tuning = match (find(&t.hybrid), find(&t.pure)) {
        (Some(h), Some(p)) => tuning_study(t, h, find(&super::refined_name(t)), p, out)?,
        _ => Tuning::default(),
    };
    let readings = &tuning.readings;
    drawn.extend(std::mem::take(&mut tuning.drawn));

    let summary = StudySummary {
        a_fit: readings
            .iter()
            .find(|r| r.name == "literal")
            .and_then(|r| r.fit)
            .map(|f| f.a),
        a_paper: t.a_paper,
        quick,
        tuning: TuningSummary {
            phases: tuning.phases,
            phases_refined: tuning.phases_refined,
            deltas: tuning.deltas,
            refine: tuning.splits,
            refined_runs: tuning.refined_runs,
            readings: readings
                .iter()
                .map(|r| (r.name.to_string(), ReadingSummary::of(r)))
                .collect(),
        },
        experiments: experiments
            .iter()
            .map(|e| ExperimentSummary {
                name: e.spec.name.clone(),
                scenario: e.spec.scenario.clone(),
                runs: e.runs.len(),
                failed: e.runs.iter().filter(|r| !r.ok).count(),
                wall_s: e.wall_s,
            })
            .collect(),
        figures: drawn.iter().map(|d| d.file.clone()).collect(),
        switch_ranking: method_rows(rows.iter().filter(|r| {
            experiments
                .iter()
                .any(|e| e.spec.role == Role::InitMethods && e.spec.name == r.experiment)
        })),
        inertia,
        runs: rows,
    };
    std::fs::write(
        out.join("summary.json"),
        serde_json::to_string_pretty(&summary).expect("json") + "\n",
    )
    .context("cannot write summary.json")?;
    let md = markdown(spec, experiments, &summary, &drawn);
    std::fs::write(out.join("report.md"), md).context("cannot write report.md")?;
    eprint!("{}", table(&summary));
    Ok(summary)
}

/// The force-jump table (also printed at the end of the study).
fn table(summary: &StudySummary) -> String {
    let mut s = String::from(
        "| run | switch.init | delta.mode | n.mode | n.stiffness | F mismatch z [N] | F' mismatch z [N/s] | F_ext mismatch z [N] | RMS p_z [m] | switches z | n_z range |\n|---|---|---|---|---|---|---|---|---|---|---|\n",
    );
    for r in &summary.runs {
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {}–{} |",
            r.name,
            r.switch_init,
            r.delta_mode,
            r.n_mode,
            r.n_stiffness,
            fmt(r.force_mismatch_z, 3),
            fmt(r.force_rate_mismatch_z, 3),
            fmt(r.contact_force_mismatch_z, 3),
            fmt(r.rms_p_z, 3),
            fmt(r.switches_z.map(|n| n as f64), 0),
            fmt(r.n_z_min, 2),
            fmt(r.n_z_max, 2),
        );
    }
    s
}

/// Fig. 5 (a and b) from the task run: its joint trajectory and, for the grid, its initial
/// configuration (the first recorded row).
fn inertia_figures(out: &Path, run: &RunOutcome, drawn: &mut Vec<Drawn>) -> Result<InertiaSummary> {
    let mut model = inertia::Model::default();
    let along = figures::inertia_task(out, run, &mut model)?;
    let q = inertia::joint_trajectory(&Trace::read(&run.dir.join("results.csv"))?)?;
    let q_init = q.first().context("the task run recorded no rows")?;
    let task: Vec<f64> = q.iter().map(|q| model.mx_zz(q)).collect::<Result<_>>()?;
    let grid = inertia::task_plane(&mut model, q_init)?;
    drawn.push(along);
    drawn.push(figures::inertia_workspace(out, &grid)?);
    let values: Vec<f64> = grid.mx_zz.iter().flatten().flatten().copied().collect();
    let (grid_converged, grid_points) = grid.counts();
    Ok(InertiaSummary {
        task_min: task.iter().copied().fold(f64::INFINITY, f64::min),
        task_max: task.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        grid_converged,
        grid_points,
        grid_min: values.iter().copied().reduce(f64::min),
        grid_max: values.iter().copied().reduce(f64::max),
    })
}

fn markdown(
    spec: &StudySpec,
    experiments: &[Experiment],
    summary: &StudySummary,
    drawn: &[Drawn],
) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "# The paper's study, reproduced\n");
    let _ = writeln!(
        s,
        "Formenti, Bucca, Shahid, Piga, Roveda, *Improved impedance/admittance switching controller for the interaction with a variable stiffness environment*, Complex Engineering Systems 2 (2022) 12. {}\n",
        spec.description
    );
    if summary.quick {
        let _ = writeln!(
            s,
            "**Quick run** (`--quick`: short horizons, coarse grids): the numbers below check the pipeline, not the paper.\n"
        );
    }
    let _ = writeln!(
        s,
        "## What was run\n\n| experiment | scenario | runs | failed | wall time [s] |\n|---|---|---|---|---|"
    );
    for e in experiments {
        let _ = writeln!(
            s,
            "| {} — {} | `scenarios/{}` | {} | {} | {:.1} |",
            e.spec.name,
            e.spec.title,
            e.spec.scenario,
            e.runs.len(),
            e.runs.iter().filter(|r| !r.ok).count(),
            e.wall_s
        );
    }
    let _ = writeln!(
        s,
        "\nEvery run is a closed-loop co-simulation of `HybridController.fmu` and `PandaEnvironment.fmu` through FMI 2.0 (fixed step 1 ms, Jacobi); each scenario runs alone with `cosim run` or `cosim sweep`. Per-run results are in `<experiment>/` (`results.csv`, `run.json`, `metrics.json`; sweeps under `runs/`, with `summary.csv`).\n"
    );

    let _ = writeln!(
        s,
        "## Force continuity at the impedance-to-admittance switch\n"
    );
    let _ = writeln!(
        s,
        "The paper's aim (i): with a moving setpoint, the standard initialization (`ott`) makes the control force jump at every switch; the algebraic, differential and iterative methods (and our exact one) keep it continuous. Metrics along z (largest over the switches): the mismatch of F_ctrl,z against the force the impedance law would have produced over the first two admittance ticks (the controller's output F_imp, eq. 4) and of its rate, the same for the measured contact force F_ext,z against its extrapolated trend, the RMS of p = x - x_ref (eq. 20), the number of switches and the range of n_z.\n"
    );
    s.push_str(&table(summary));
    let runs = &summary.runs;
    let has_role = |r: &RunRow, role: Role| {
        experiments
            .iter()
            .any(|e| e.spec.role == role && e.spec.name == r.experiment)
    };
    let ranking = &summary.switch_ranking;
    if !ranking.is_empty() {
        s.push_str(&ranking_table(ranking));
    }
    let verdict = ranking_verdict(ranking);
    if let Some(v) = &verdict {
        let _ = writeln!(s, "\n{}\n", v.text);
    }

    let delta_runs: Vec<&RunRow> = runs
        .iter()
        .filter(|r| has_role(r, Role::DeltaSweep))
        .collect();
    if !delta_runs.is_empty() {
        let _ = writeln!(
            s,
            "## The switching period at n = 0.5 (Fig. 6)\n\nThe paper task with a fixed delta. The smallest contact force after the first touch is 0 N when the robot bounces off the surface.\n\n| run | RMS p_z [m] | F mismatch z [N] | F' mismatch z [N/s] | smallest F_ext,z in contact [N] |\n|---|---|---|---|---|"
        );
        for r in &delta_runs {
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} | {} |",
                r.name,
                fmt(r.rms_p_z, 3),
                fmt(r.force_mismatch_z, 3),
                fmt(r.force_rate_mismatch_z, 3),
                fmt(r.min_force_after_contact_z, 2)
            );
        }
        let bounced: Vec<&str> = delta_runs
            .iter()
            .filter(|r| r.min_force_after_contact_z == Some(0.0))
            .map(|r| r.name.as_str())
            .collect();
        let _ = writeln!(
            s,
            "\nShort periods keep the force smooth (the phases average out); {}. `fig6_delta_sweep.svg` shows the traces.\n",
            if bounced.is_empty() {
                "no period in this sweep lost contact".to_string()
            } else {
                format!(
                    "with long phases the robot rides out the stiffness steps in one mode and loses contact: {}",
                    bounced.join(", ")
                )
            }
        );
    }

    tuning_section(&mut s, spec, experiments, summary);
    let _ = writeln!(s, "## Figures\n");
    for d in drawn {
        let _ = writeln!(
            s,
            "### {}\n\n![{}]({})\n\n{}\n",
            d.file, d.file, d.file, d.caption
        );
    }

    let _ = writeln!(s, "## Comparison with the paper\n");
    let continuity = match &verdict {
        Some(v) if v.force_continuity => {
            "reproduced: ott's force mismatch is more than ten times the largest of the four new methods"
        }
        Some(_) => "not reproduced here: ott's force mismatch is not ten times the new methods'",
        None => "not measured (no matrix runs)",
    };
    let _ = writeln!(
        s,
        "- **Force continuity (aim i)**: {continuity}; see the ranking table and `force_at_switch.svg`."
    );
    let task = runs.iter().find(|r| has_role(r, Role::Task));
    let n_range = task.map(|r| {
        (
            r.n_z_min == Some(0.0),
            r.n_z_max == Some(1.0),
            r.n_z_intermediate_fraction.unwrap_or(0.0),
        )
    });
    let duty = match n_range {
        Some((true, true, mid)) if mid > 0.0 => format!(
            "reproduced: over the paper task the proposed law takes n_z = 1 on the stiff part, intermediate levels on the medium part ({} % of the time) and 0 on the soft part and in free space",
            fmt(Some(100.0 * mid), 1)
        ),
        Some(_) => "not reproduced here: n_z does not take 0, intermediate values and 1 over the paper task".to_string(),
        None => "not measured (no paper run)".to_string(),
    };
    let _ = writeln!(
        s,
        "- **Duty cycle from the stiffness (eq. 22)**: {duty} (`task.svg`, `fig16_n_law.svg`). Eq. 22 is implemented in its continuous form (K - K_min)/(K_max - K_min), not as printed; Ott's law is our reading (the paper's Fig. 10 is not available)."
    );
    let verdicts: Vec<String> = summary
        .tuning
        .readings
        .iter()
        .map(|(name, r)| format!("{name}: {}", r.verdict))
        .collect();
    let _ = writeln!(
        s,
        "- **Switching period from the inertia (eq. 17)**: delta_z follows Mx,zz along the task (`fig14_15_delta_inertia.svg`), as in the paper's Figs. 14-15. The exponent a = {} against our tuning study (above), per reading: {}; every Panda experiment uses the paper's value, not our fit.",
        spec.tuning.a_paper,
        if verdicts.is_empty() {
            "not run".to_string()
        } else {
            verdicts.join(", ")
        }
    );
    if let Some(i) = &summary.inertia {
        let _ = writeln!(
            s,
            "- **The Cartesian inertia of the Panda (Fig. 5)**: Mx,zz (eq. 5, the plant's model with the hand) ranges from {} to {} kg along the task (`fig5a_inertia_task.svg`) and from {} to {} kg over the {} of {} grid points of its plane that inverse kinematics reached (`fig5b_inertia_workspace.svg`): the variation with the configuration that eq. 17 adapts delta to.",
            fmt(Some(i.task_min), 2),
            fmt(Some(i.task_max), 2),
            fmt(i.grid_min, 2),
            fmt(i.grid_max, 2),
            i.grid_converged,
            i.grid_points
        );
    }
    let _ = writeln!(
        s,
        "- **The stiffness profile** of the task is our reconstruction (the paper's Fig. 12 is not available): 3200 N/m, ramps and steps through 2000 and 1200 N/m, then 600 and 150 N/m (`scenarios/paper.toml`)."
    );
    let _ = writeln!(
        s,
        "- **n convention**: n is the impedance share (eqs. 18, 22, Fig. 16), not the admittance share of eq. 11."
    );
    let _ = writeln!(
        s,
        "- **Algorithm 1's initial step** is 1e-4 m (`iter.step`), not the paper's 0.02 m (section 4.2): from the algebraic start both reach the tolerance and the exact fixed point, ours in 24 iterations and the paper's in 32, whose first step overshoots a start 0.29 mm from the solution 70-fold (`crates/hybrid` test `iterative_step_ours_and_the_papers`); `iter.step = 0.02` gives the paper's."
    );
    s
}

/// The initialisation methods' switch metrics (the largest over their matrix runs).
fn ranking_table(rows: &[MethodRow]) -> String {
    let mut s = String::from(
        "\n| switch.init | runs | F mismatch z [N] | F' mismatch z [N/s] | controller's F' mismatch z [N/s] | F_ext mismatch z [N] | F_ext' mismatch z [N/s] |\n|---|---|---|---|---|---|---|\n",
    );
    for m in rows {
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} | {} | {} |",
            m.method,
            m.runs,
            fmt(m.force_mismatch_z, 3),
            fmt(m.force_rate_mismatch_z, 3),
            fmt(m.model_rate_mismatch_z, 3),
            fmt(m.contact_force_mismatch_z, 3),
            fmt(m.contact_force_rate_mismatch_z, 3),
        );
    }
    s
}

/// What the ranking table shows, computed from it.
struct RankingVerdict {
    /// ott's force mismatch is more than ten times every new method's.
    force_continuity: bool,
    text: String,
}

fn ranking_verdict(rows: &[MethodRow]) -> Option<RankingVerdict> {
    let get = |name: &str| rows.iter().find(|m| m.method == name);
    let (ott, alg, diff, iter, exact) = (
        get("ott")?,
        get("algebraic")?,
        get("differential")?,
        get("iterative")?,
        get("exact")?,
    );
    let new = [alg, diff, iter, exact];
    let largest = |f: fn(&MethodRow) -> Option<f64>, ms: &[&MethodRow]| {
        ms.iter()
            .filter_map(|m| f(m))
            .fold(None, |a: Option<f64>, x| Some(a.map_or(x, |a| a.max(x))))
    };
    let smallest = |f: fn(&MethodRow) -> Option<f64>, ms: &[&MethodRow]| {
        ms.iter()
            .filter_map(|m| f(m))
            .fold(None, |a: Option<f64>, x| Some(a.map_or(x, |a| a.min(x))))
    };
    let force = |m: &MethodRow| m.force_mismatch_z;
    let rate = |m: &MethodRow| m.force_rate_mismatch_z;
    let force_continuity = matches!(
        (force(ott), largest(force, &new)),
        (Some(o), Some(n)) if o > 10.0 * n
    );
    let rate_order = matches!(
        (smallest(rate, &[alg, diff]), largest(rate, &[iter, exact])),
        (Some(a), Some(b)) if a > b
    );
    let (ri, re) = (rate(iter)?, rate(exact)?);
    let tie = (ri - re).abs() / ri.abs().max(re.abs()).max(1e-300);
    let text = format!(
        "Measured from the FMU runs (the largest over each method's runs): ott's force mismatch ({} N) is {} the new methods' (at most {} N), its rate mismatch {} N/s; the rate mismatch ranks the algebraic ({} N/s) and differential ({} N/s) initialisations {} the iterative ({} N/s) and exact ({} N/s) ones. Iterative and exact differ by {} % in the measured rate: the difference the controller computes between them ({} against {} N/s, its F_ADM' - F_IMP' from the backward-difference estimates of x'' and F_IMP') is far below what those estimates miss of the true rates, so the measurement cannot order these two; the controller's own column does, as the library tests do.",
        fmt(force(ott), 3),
        if force_continuity {
            "more than ten times"
        } else {
            "not ten times"
        },
        fmt(largest(force, &new), 3),
        fmt(rate(ott), 3),
        fmt(rate(alg), 3),
        fmt(rate(diff), 3),
        if rate_order { "above" } else { "*not* above" },
        fmt(Some(ri), 3),
        fmt(Some(re), 3),
        fmt(Some(100.0 * tie), 2),
        fmt(iter.model_rate_mismatch_z, 3),
        fmt(exact.model_rate_mismatch_z, 3),
    );
    Some(RankingVerdict {
        force_continuity,
        text,
    })
}

/// The tuning study's section of report.md: the setup, the fit and verdict per reading, and
/// delta_opt per inertia at N and 2N phases and at the two grid densities (the stability
/// check of the optimum, [`crate::refine`]).
fn tuning_section(
    s: &mut String,
    spec: &StudySpec,
    experiments: &[Experiment],
    summary: &StudySummary,
) {
    let t = &spec.tuning;
    let tu = &summary.tuning;
    let scenario = |name: &str| {
        experiments
            .iter()
            .find(|e| e.spec.name == name)
            .map_or("", |e| e.spec.scenario.as_str())
    };
    let _ = writeln!(
        s,
        "## Tuning of the exponent a (section 3.2.1, eqs. 17-21)\n\nThe 1-DoF point mass (`scenarios/{}`, `scenarios/{}`). The controller holds a nominal model (Mx_in = m0 = {} kg, a constant) while the plant's mass m varies, so both pure responses depend on m. The response is p = x - x_ref (`{}`, eq. 20). For each inertia m, environment K, duty cycle n and period delta, the cost of eq. 19 is averaged over the switching phases (`switch.phase`, eq. 11's t0); eq. 21 sums the phase-averaged costs over the environments and duty cycles, each normalised by its mean over the {} periods of the coarse grid with {} phases, over the periods every duty cycle can realise at the {} ms tick (both phases at least one tick, min(n, 1 - n) delta >= h: a shorter phase falls on a tick or is skipped, so it would measure another duty cycle).\n\ndelta_opt(m) is found in two stages. The first, on the coarse grid with N = {} phases, gives a provisional optimum (the smallest sum, refined by a parabola in log delta) and the grid's other local minima. The second ({} runs) measures, with 2N = {} phases, the refined window around the provisional optimum (its two neighbouring coarse intervals, each split into {} geometric steps) and every other local minimum of the coarse sum. delta_opt is the 2N-phase sum's minimiser in the window (parabola again) unless another local minimum's 2N-phase sum is smaller. The check doubles the phases (the same search with N phases) and the grid density (the same with 2N phases on every other point of the window), and measures both moves in steps of the refined grid: stable when neither exceeds one step.\n\nEq. 17 is fitted by least squares in log-log to delta_opt with the regression's 95 % interval of a. Three readings of the reference of eq. 19: eq. 18's blend n p_IMP + (1 - n) p_ADM of the pure responses at the *current* inertia m or at the *nominal* m0, and eq. 20 *literally*: the hybrid at (m0, delta0 = {} ms), where delta(m0) = delta0 holds by construction (delta0 fixed in the fit, m0 itself left out). Verdict: *not identifiable* when R^2 < {}, else *reproduced* when the interval contains {}, else *contradicted*.\n",
        scenario(&t.hybrid),
        scenario(&t.pure),
        t.m0,
        t.response,
        tu.deltas,
        tu.phases,
        experiments
            .iter()
            .find(|e| e.spec.name == t.hybrid)
            .map_or(f64::NAN, |e| e.scenario.step * 1e3),
        tu.phases,
        tu.refined_runs,
        tu.phases_refined,
        tu.refine,
        t.delta0 * 1e3,
        super::analysis::GOOD_FIT_R2,
        t.a_paper
    );
    let _ = writeln!(
        s,
        "| reading | a | 95 % interval | delta0 [ms] | R^2 | optima at a grid end | optima outside their window | largest move, {} to {} phases [steps] | largest move, half to full density [steps] | stable | verdict |\n|---|---|---|---|---|---|---|---|---|---|---|",
        tu.phases, tu.phases_refined
    );
    for (name, r) in &tu.readings {
        let _ = writeln!(
            s,
            "| {name} | **{}** | [{}, {}] | {} | {} | {} of {} | {} | {} | {} | {} | **{}** |",
            fmt(r.a, 3),
            fmt(r.a_ci.map(|c| c[0]), 3),
            fmt(r.a_ci.map(|c| c[1]), 3),
            fmt(r.delta0.map(|d| d * 1e3), 3),
            fmt(r.r2, 2),
            r.optima_at_grid_end,
            r.delta_opt.len(),
            r.optima_outside_window,
            fmt(r.shift_phases_steps, 2),
            fmt(r.shift_grid_steps, 2),
            if r.stable { "yes" } else { "**no**" },
            r.verdict
        );
    }
    let _ = writeln!(
        s,
        "\n**Fitted a (literal reading) = {}; the paper reports a = {}.**\n",
        fmt(summary.a_fit, 3),
        t.a_paper
    );
    // delta_opt side by side per reading and inertia: both phase counts, both densities.
    let _ = writeln!(
        s,
        "delta_opt [ms] per reading and inertia: the first stage (coarse grid, {n} phases), the refined grid with {n} and with {n2} phases (delta_opt), half the refined density with {n2} phases, the moves of delta_opt in steps of the refined grid (step = ratio - 1), how well the {n2}-phase sum resolves its minimum (its phase-sampling error at delta_opt, and its rise across the window: a rise not well above the error is a plateau whose minimiser the sampling of the phases decides), and the window searched:\n\n| reading | m [kg] | coarse, {n} ph. | refined, {n} ph. | **refined, {n2} ph.** | half density, {n2} ph. | step [%] | move, phases | move, density | phase error [%] | rise over the window [%] | window [ms] | other minima |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|",
        n = tu.phases,
        n2 = tu.phases_refined
    );
    for (name, r) in &tu.readings {
        for o in &r.optima {
            let _ = writeln!(
                s,
                "| {name} | {} | {} | {} | **{}** | {} | {} | {} | {} | {} | {} | {}-{}{} | {} |",
                o.m,
                fmt(Some(o.coarse * 1e3), 2),
                fmt(Some(o.n_phases * 1e3), 2),
                fmt(Some(o.doubled * 1e3), 2),
                fmt(Some(o.half_density * 1e3), 2),
                fmt(Some((o.ratio - 1.0) * 100.0), 2),
                fmt(Some(o.shift_phases), 2),
                fmt(Some(o.shift_grid), 2),
                fmt(o.phase_error.map(|e| e * 100.0), 1),
                fmt(o.window_rise.map(|e| e * 100.0), 1),
                fmt(Some(o.window[0] * 1e3), 2),
                fmt(Some(o.window[1] * 1e3), 2),
                if o.outside_window {
                    " (optimum outside)"
                } else if o.at_grid_end {
                    " (grid end)"
                } else {
                    ""
                },
                o.candidates
            );
        }
    }
    let unstable: Vec<&str> = tu
        .readings
        .iter()
        .filter(|(_, r)| !r.stable)
        .map(|(n, _)| n.as_str())
        .collect();
    let _ = writeln!(
        s,
        "\n{} The costs per run and phase are in `tuning_cost.csv`, the optima in `tuning_optimum.csv`; `fig7_tuning_cost.svg` shows the first stage's phase-averaged curves (nothing else smooths them), `fig8_tuning_optimum_<reading>.svg` the optima at both phase counts and the fits.\n",
        if unstable.is_empty() {
            "Every reading's delta_opt is stable in this sense.".to_string()
        } else {
            format!(
                "**Not stable**: {} (doubling the phases or the grid density still moves an optimum by more than one step of the refined grid; the table above shows which inertias).",
                unstable.join(", ")
            )
        }
    );
}
