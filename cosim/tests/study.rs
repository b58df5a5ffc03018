//! The reduced paper study (`cosim study scenarios/study.toml --quick`, what `cargo xtask
//! demo` runs in full), on the product FMUs: the shape of summary.json, the report's links,
//! and the paper's qualitative claims, checked against the paper (Formenti et al. 2022):
//! the standard `ott` initialization makes the control force jump at the switch while the
//! four new methods keep it continuous (aim i), and the proposed n law (eq. 22) takes n = 1,
//! intermediate levels and n = 0 over the variable-stiffness task.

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
    assert!(s.a_fit.is_some_and(f64::is_finite), "a_fit: {:?}", s.a_fit);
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

    // Aim (i): every ott run jumps more than every run of the new methods, by far.
    let matrix: Vec<&RunRow> = runs.iter().filter(|r| r.experiment == "matrix").collect();
    let jump = |r: &RunRow| r.max_force_jump_z.expect("the z DoF switched");
    let ott_min = matrix
        .iter()
        .filter(|r| r.switch_init == "ott")
        .map(|r| jump(r))
        .fold(f64::INFINITY, f64::min);
    let new_max = matrix
        .iter()
        .filter(|r| r.switch_init != "ott")
        .map(|r| jump(r))
        .fold(0.0, f64::max);
    assert_eq!(matrix.iter().filter(|r| r.switch_init != "ott").count(), 8);
    assert!(
        ott_min > 10.0 * new_max,
        "ott {ott_min} N vs new methods {new_max} N"
    );

    // The proposed n law over the task: 1 on the stiff part, intermediate, 0 in free space.
    let paper = runs.iter().find(|r| r.name == "paper/paper").unwrap();
    assert_eq!(paper.n_mode, "proposed");
    assert_eq!(paper.n_z_min, Some(0.0));
    assert_eq!(paper.n_z_max, Some(1.0));
    assert!(paper.n_z_intermediate_fraction.unwrap() > 0.05, "{paper:?}");

    // The report links every figure, and every figure is an SVG file.
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    let figures = &s.figures;
    assert!(figures.len() >= 8, "{figures:?}");
    for f in figures {
        assert!(
            report.contains(&format!("]({f})")),
            "report.md does not link {f}"
        );
        let svg = std::fs::read_to_string(out.join(f)).unwrap();
        assert!(svg.starts_with("<svg") || svg.starts_with("<?xml"), "{f}");
    }
    assert!(report.contains("0.68"));
    assert!(out.join("tuning_cost.csv").exists() && out.join("tuning_optimum.csv").exists());
}
