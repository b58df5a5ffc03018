//! The reduced paper study (`cosim study scenarios/study.toml --quick`, what `cargo xtask
//! demo` runs in full), on the product FMUs: the shape of summary.json, the report's links,
//! and the paper's qualitative claims, checked against the paper (Formenti et al. 2022) and
//! the control law's library tests (`crates/hybrid/tests/cartesian.rs`,
//! `continuity_at_switches`): the standard `ott` initialization makes the control force jump
//! at the switch while the four new methods keep it continuous (aim i), the algebraic and
//! differential methods leave a rate mismatch that the iterative and exact ones remove, and
//! the proposed n law (eq. 22) takes n = 1 and intermediate levels over the task.

mod common;

use study::analysis::RunRow;
use study::report::StudySummary;

#[test]
fn quick_study_has_the_summary_shape_and_the_papers_claims() {
    let tmp = common::tempdir();
    let out = tmp.path().join("paper");
    let study = common::scenarios_dir().join("study.toml");
    let fmu_dir = common::product_fmu_dir();
    let o = common::cosim(&[
        "study",
        study.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--quick",
        "--jobs",
        "2",
        "--fmu-dir",
        fmu_dir.to_str().unwrap(),
    ]);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{stderr}");

    // summary.json reads back as the typed summary the study wrote (an unknown or misspelt
    // field would fail here, not become null).
    let s: StudySummary =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(s.a_paper, 0.68);
    assert!(s.quick);
    let runs = &s.runs;
    // paper 1 + matrix 10 + n_law 2 + stiffness 2 + delta 2 (quick).
    assert_eq!(runs.len(), 17, "{runs:#?}");
    for r in runs {
        assert_eq!(r.status, "ok", "{r:?}");
        for v in [
            &r.name,
            &r.switch_init,
            &r.delta_mode,
            &r.n_mode,
            &r.n_stiffness,
        ] {
            assert!(!v.is_empty(), "{r:?}");
        }
        for v in [r.rms_p_z, Some(r.wall_s), r.n_z_min, r.n_z_max] {
            assert!(v.is_some_and(f64::is_finite), "{r:?}");
        }
    }

    // Aim (i), measured on the FMU runs against the impedance candidate F_imp (eq. 4) over
    // the first admittance ticks: every ott run mismatches F more than ten times every run of
    // the new methods, and so does the measured contact force.
    let matrix: Vec<&RunRow> = runs.iter().filter(|r| r.experiment == "matrix").collect();
    assert_eq!(matrix.len(), 10);
    let of = |methods: &[&str], f: fn(&RunRow) -> Option<f64>| -> Vec<f64> {
        matrix
            .iter()
            .filter(|r| methods.contains(&r.switch_init.as_str()))
            .map(|r| f(r).unwrap_or_else(|| panic!("{}: the z DoF switched", r.name)))
            .collect()
    };
    let lo = |v: Vec<f64>| v.into_iter().fold(f64::INFINITY, f64::min);
    let hi = |v: Vec<f64>| v.into_iter().fold(0.0, f64::max);
    let new = ["algebraic", "differential", "iterative", "exact"];
    let (force, contact) = (
        |r: &RunRow| r.force_mismatch_z,
        |r: &RunRow| r.contact_force_mismatch_z,
    );
    let (ott_f, new_f) = (lo(of(&["ott"], force)), hi(of(&new, force)));
    assert!(
        ott_f > 10.0 * new_f,
        "F mismatch: ott {ott_f} N, new methods {new_f} N"
    );
    let (ott_c, new_c) = (lo(of(&["ott"], contact)), hi(of(&new, contact)));
    assert!(
        ott_c > 10.0 * new_c,
        "F_ext mismatch: ott {ott_c} N, new {new_c} N"
    );
    // The rate: algebraic and differential leave an F' mismatch, iterative and exact remove
    // it down to the floor of the controller's x'' and F_IMP' estimates (the library's order).
    let rate = |r: &RunRow| r.force_rate_mismatch_z;
    let (first, second) = (
        lo(of(&["algebraic", "differential"], rate)),
        hi(of(&["iterative", "exact"], rate)),
    );
    assert!(first > 5.0 * second, "F' mismatch: {first} vs {second} N/s");
    assert!(lo(of(&["ott"], rate)) > 5.0 * hi(of(&["algebraic", "differential"], rate)));
    // Iterative converges to exact (Algorithm 1 at iter.tol = 1e-3 N/s): the measured rates
    // agree to 1 %, and in the controller's own terms exact leaves rounding only, iterative
    // less than its tolerance.
    let (it, ex) = (hi(of(&["iterative"], rate)), hi(of(&["exact"], rate)));
    assert!(
        (it - ex).abs() <= 0.01 * ex,
        "iterative {it} vs exact {ex} N/s"
    );
    let model = |r: &RunRow| r.model_rate_mismatch_z;
    let (it_m, ex_m) = (hi(of(&["iterative"], model)), hi(of(&["exact"], model)));
    assert!(
        ex_m < 1e-9 && ex_m < it_m && it_m < 1e-3,
        "{it_m} vs {ex_m} N/s"
    );
    // The summary's ranking table: one row per method, two runs each.
    let methods: Vec<(&str, usize)> = s
        .switch_ranking
        .iter()
        .map(|m| (m.method.as_str(), m.runs))
        .collect();
    assert_eq!(
        methods,
        [
            ("ott", 2),
            ("algebraic", 2),
            ("differential", 2),
            ("iterative", 2),
            ("exact", 2)
        ]
    );

    // The tuning study (section 3.2.1): one entry per reading of eqs. 18-20 over the quick
    // sweep's 3 inertias, 8 switching phases and 9 periods (ratio sqrt 2), and the second
    // stage's runs (refined windows, 4 steps per coarse interval, and the other coarse minima,
    // with 16 phases); each with eq. 17's fit (a inside its 95 % interval, R^2 at most 1), its
    // verdict by the rule of the issue (0.68 inside the interval: reproduced; outside with
    // R^2 >= 0.5: contradicted; else not identifiable), and the stability of delta_opt as
    // issue 15's item 2 defines it, recomputed here from the optima side by side: doubling the
    // phases (8 -> 16) or the grid density (every other window point -> all) moves no
    // delta_opt by more than one step of the refined grid, |ln(d1 / d2)| / ln(step ratio),
    // the ratio being sqrt(2)^(1/4) by the grid's construction (the window's own ratio).
    let tu = &s.tuning;
    assert_eq!(
        (tu.phases, tu.phases_refined, tu.deltas, tu.refine),
        (8, 16, 9, 4)
    );
    assert!(tu.refined_runs > 0, "{tu:?}");
    let ratio = 2f64.sqrt().powf(0.25);
    let names: Vec<&str> = tu.readings.keys().map(String::as_str).collect();
    assert_eq!(names, ["current", "literal", "nominal"]);
    for (name, r) in &tu.readings {
        let ms: Vec<f64> = r.delta_opt.iter().map(|o| o.m).collect();
        assert_eq!(ms, [0.8, 1.0, 1.5], "{name}");
        let (a, ci, r2) = (r.a.unwrap(), r.a_ci.unwrap(), r.r2.unwrap());
        assert!(ci[0] <= a && a <= ci[1] && r2 <= 1.0, "{name}: {r:?}");
        let expected = if r2 < 0.5 {
            "not identifiable"
        } else if ci[0] <= 0.68 && 0.68 <= ci[1] {
            "reproduced"
        } else {
            "contradicted"
        };
        assert_eq!(r.verdict, expected, "{name}: {r:?}");
        assert_eq!(r.optima.len(), 3, "{name}");
        let (mut phases, mut grid) = (0.0f64, 0.0f64);
        for (o, d) in r.optima.iter().zip(&r.delta_opt) {
            let steps = |x: f64, y: f64| (x / y).ln().abs() / o.ratio.ln();
            assert_eq!((o.m, o.doubled), (d.m, d.delta_opt), "{name}");
            // (The quick grid's periods are sqrt(2)^k rounded to 4 digits.)
            assert!((o.ratio / ratio - 1.0).abs() < 1e-4, "{name}: {o:?}");
            let (p, g) = (
                steps(o.doubled, o.n_phases),
                steps(o.doubled, o.half_density),
            );
            assert!(
                (p - o.shift_phases).abs() < 1e-6 && (g - o.shift_grid).abs() < 1e-6,
                "{name}: {o:?}"
            );
            assert!(
                p <= 1.0 && g <= 1.0,
                "{name}, m = {}: delta_opt moves by {p:.2} steps (8 -> 16 phases) and {g:.2} (half -> full density): {o:?}",
                o.m
            );
            (phases, grid) = (phases.max(p), grid.max(g));
        }
        let reported = [r.shift_phases_steps.unwrap(), r.shift_grid_steps.unwrap()];
        assert!(
            (reported[0] - phases).abs() < 1e-6 && (reported[1] - grid).abs() < 1e-6,
            "{name}: {reported:?}"
        );
        assert!(r.stable, "{name}");
    }
    // Eq. 20's literal reference is the hybrid at (m0, delta0) itself: its cost vanishes at
    // delta0 for m = m0, so the optimum there is delta0 to within one refined grid step.
    let at_m0 = tu.readings["literal"]
        .delta_opt
        .iter()
        .find(|o| o.m == 1.0)
        .unwrap();
    assert!(
        (at_m0.delta_opt / 0.02).ln().abs() <= ratio.ln(),
        "{at_m0:?}"
    );
    // The literal reading fixes delta0 (delta(m0) = delta0 by construction).
    assert_eq!(tu.readings["literal"].delta0, Some(0.02));
    assert_eq!(s.a_fit, tu.readings["literal"].a);

    // The proposed n law over the task: 1 on the stiff part (3200 N/m > K_max), intermediate
    // on the softer ones. (n_z = 0 in the free descent says nothing: K_env = 0 there.)
    let paper = runs.iter().find(|r| r.name == "paper/paper").unwrap();
    assert_eq!(paper.n_mode, "proposed");
    assert_eq!(paper.n_z_max, Some(1.0));
    assert!(paper.n_z_intermediate_fraction.unwrap() > 0.05, "{paper:?}");

    // Fig. 5a: the study's Mx,zz from the recorded plant.q (eq. 5 of the plant's Panda with
    // the hand, `study::inertia`) equals the controller FMU's own Mx,zz (`controller.Mx[3]`,
    // computed in its tick from q one row earlier: the controller's inputs at the step's
    // start); a wrong model, load or reading of eq. 5 would differ by far more than 1e-9.
    // (Pinocchio's (J^T)^+ M J^+ agrees with the recorded value to 1e-14 at rows 600, 1500
    // and 2500 of the full task; tests/test_panda_pinocchio.py checks the function.)
    let tr = study::trace::Trace::read(&out.join("paper/results.csv")).unwrap();
    let ours = study::inertia::along_trace(&mut study::inertia::Model::default(), &tr).unwrap();
    let recorded = tr.col("controller.Mx[3]").unwrap();
    assert!(ours.len() > 100);
    for k in 1..ours.len() {
        let (a, b) = (recorded[k], ours[k - 1]);
        assert!(
            (a - b).abs() <= 1e-9 * b,
            "row {k}: controller Mx,zz {a}, study {b}"
        );
    }
    // Fig. 5b: most of the grid around the task is reachable, and Mx,zz is a positive,
    // finite mass there (it grows without bound towards the stretched-arm singularity at the
    // grid's far corners: 4.8 to 302 kg when written).
    let figures = &s.figures;
    let i = s
        .inertia
        .as_ref()
        .expect("summary.json has Fig. 5's numbers");
    assert_eq!(i.grid_points, 25 * 6);
    assert!(i.grid_converged > i.grid_points / 2, "{i:?}");
    let (lo, hi) = (i.grid_min.unwrap(), i.grid_max.unwrap());
    assert!(lo > 0.0 && lo <= hi && hi.is_finite(), "{i:?}");
    assert!(
        i.task_min > 0.5 && i.task_min <= i.task_max && i.task_max < 100.0,
        "{i:?}"
    );
    assert!(
        figures.iter().any(|f| f == "fig5a_inertia_task.svg"),
        "{figures:?}"
    );
    assert!(
        figures.iter().any(|f| f == "fig5b_inertia_workspace.svg"),
        "{figures:?}"
    );

    // The report links every figure, and every figure is an SVG file.
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(figures.len() >= 8, "{figures:?}");
    for f in figures {
        assert!(
            report.contains(&format!("]({f})")),
            "report.md does not link {f}"
        );
        let svg = std::fs::read_to_string(out.join(f)).unwrap();
        assert!(svg.starts_with("<svg") || svg.starts_with("<?xml"), "{f}");
    }
    assert!(out.join("tuning_cost.csv").exists() && out.join("tuning_optimum.csv").exists());
}

/// Issue 17, item 5: the tuning study's response kept in memory by the `Keeping` hook (what
/// the study now uses instead of reading every results.csv back) is, value for value and bit
/// for bit, the `controller.p[3]` column of the results.csv the same run writes (the
/// reference: the file the study read before), on a run of the tuning scenario at n = 0.5;
/// with `Traces::None` the run writes no results.csv and keeps the same series.
#[test]
fn the_kept_tuning_response_is_the_results_column() {
    use orchestrator::hook::Hook;
    use orchestrator::run::{self, Mode, Traces};
    let tmp = common::tempdir();
    let mut s =
        orchestrator::scenario::Scenario::load(&common::scenarios_dir().join("tuning.toml"))
            .unwrap();
    s.fmu_dir = Some(common::product_fmu_dir());
    s.stop = 0.5;
    let fmus = orchestrator::plan::load_fmus(&s).unwrap();
    let hook = study::metrics::Keeping {
        variable: "controller.p[3]".into(),
    };
    let p = orchestrator::plan::build(&s, &fmus, &[], &hook.probes(&s, &fmus)).unwrap();
    let kept = |dir: &std::path::Path, traces| {
        let r = run::execute_traced(&p, Mode::Fmi, dir, false, traces, &hook).unwrap();
        assert!(r.error.is_none() && r.metrics.completed);
        r.metrics.metrics.kept.expect("the kept response")
    };
    let (csv, none) = (tmp.path().join("csv"), tmp.path().join("none"));
    let a = kept(&csv, Traces::Csv);
    let tr = study::trace::Trace::read(&csv.join("results.csv")).unwrap();
    let column = tr.col("controller.p[3]").unwrap();
    assert_eq!(a.len(), 501);
    assert!(a.iter().any(|&x| x != 0.0), "a response that moves");
    let bits = |v: &[f64]| v.iter().map(|x| (x + 0.0).to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&a), bits(column));
    let b = kept(&none, Traces::None);
    assert_eq!(bits(&a), bits(&b));
    assert!(!none.join("results.csv").exists() && none.join("metrics.json").exists());
}
