//! Sweeps: the same summary whatever --jobs, shards merged equal to the unsharded sweep
//! byte for byte, merge refusing incomplete or overlapping shards.

mod common;

use std::path::Path;

use common::*;

const SWEEP: &str = r#"
stop = 1.0
step = 0.01

[[instances]]
name = "lag"
fmu = "{FMU}"
start = { y0 = 0.5 }

[[sources]]
type = "table"
target = "lag.u"
time = [0.0, 0.5, 1.0]
values = [0.0, 1.0, -1.0]

[sweep]
lag.k = [1.0, 2.0, 3.0]
"lag.T" = [0.2, 0.5]
"#;

fn sweep(scenario: &Path, out: &Path, extra: &[&str]) {
    let mut args = vec![
        "sweep",
        scenario.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    let o = cosim(&args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}

#[test]
fn summaries_do_not_depend_on_jobs_or_shards() {
    let dir = tempdir();
    let scenario = write_scenario(dir.path(), "sweep.toml", SWEEP);
    let (one, two) = (dir.path().join("j1"), dir.path().join("j2"));
    sweep(&scenario, &one, &["--jobs", "1"]);
    sweep(&scenario, &two, &["--jobs", "2"]);
    let s1 = std::fs::read_to_string(one.join("summary.csv")).unwrap();
    let s2 = std::fs::read_to_string(two.join("summary.csv")).unwrap();
    assert_eq!(s1, s2);
    let lines: Vec<&str> = s1.lines().collect();
    assert_eq!(lines.len(), 7, "{s1}");
    assert!(
        lines[0].starts_with("run,name,lag.k,lag.T,status,rms_p[1]"),
        "{}",
        lines[0]
    );
    assert!(
        lines[1].starts_with("0,k=1.0_T=0.2,1.0,0.2,ok,"),
        "{}",
        lines[1]
    );
    assert!(
        lines[6].starts_with("5,k=3.0_T=0.5,3.0,0.5,ok,"),
        "{}",
        lines[6]
    );
    // Every run's results are identical too, and each run is its own FMU configuration.
    let dirs: Vec<_> = std::fs::read_dir(one.join("runs"))
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(dirs.len(), 6);
    for d in &dirs {
        let a = std::fs::read(one.join("runs").join(d).join("results.csv")).unwrap();
        let b = std::fs::read(two.join("runs").join(d).join("results.csv")).unwrap();
        assert_eq!(a, b, "{d:?}");
    }
    let run: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(one.join("runs/0005-k=3.0_T=0.5/run.json")).unwrap(),
    )
    .unwrap();
    assert_eq!(run["instances"][0]["start_values"]["k"], 3.0);
    assert_eq!(run["instances"][0]["start_values"]["T"], 0.5);
    assert_eq!(run["instances"][0]["start_values"]["y0"], 0.5);

    // Two shards merged = the unsharded summary, byte for byte.
    let (a, b, merged) = (
        dir.path().join("s1"),
        dir.path().join("s2"),
        dir.path().join("merged"),
    );
    sweep(&scenario, &a, &["--shard", "1/2", "--jobs", "1"]);
    sweep(
        &scenario,
        &b,
        &["--shard", "2/2", "--jobs", "2", "--no-reuse"],
    );
    assert_eq!(
        std::fs::read_to_string(a.join("summary.csv"))
            .unwrap()
            .lines()
            .count(),
        4
    );
    let o = cosim(&[
        "merge",
        b.to_str().unwrap(),
        a.to_str().unwrap(),
        "--out",
        merged.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(
        std::fs::read(merged.join("summary.csv")).unwrap(),
        s1.as_bytes()
    );

    // An incomplete or overlapping set of shards is refused.
    let o = cosim(&[
        "merge",
        a.to_str().unwrap(),
        "--out",
        dir.path().join("m2").to_str().unwrap(),
    ]);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("miss 3 run(s): 1,3,5"));
    let o = cosim(&[
        "merge",
        a.to_str().unwrap(),
        a.to_str().unwrap(),
        "--out",
        dir.path().join("m3").to_str().unwrap(),
    ]);
    assert!(String::from_utf8_lossy(&o.stderr).contains("more than one summary"));
}

#[test]
fn invalid_sweep_values_are_reported_before_any_run() {
    let dir = tempdir();
    let text = SWEEP.replace(
        "\"lag.T\" = [0.2, 0.5]",
        "lag.method = [\"exact\", \"rk4\"]",
    );
    let scenario = write_scenario(dir.path(), "bad.toml", &text);
    let o = cosim(&[
        "sweep",
        scenario.to_str().unwrap(),
        "--out",
        dir.path().join("o").to_str().unwrap(),
    ]);
    assert!(!o.status.success());
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(
        e.contains("sweep.\"lag.method\"") && e.contains("`rk4` is not an item"),
        "{e}"
    );
    assert!(!dir.path().join("o").join("summary.csv").exists());
    let o = cosim(&["check", scenario.to_str().unwrap()]);
    assert!(!o.status.success());
}

/// Issue 17, item 4: sampled designs. A Latin hypercube of 12 runs over lag.k and lag.T
/// gives the same summary with --jobs 1, --jobs 2 and three shards merged; each run's start
/// values are the design's (read back from run.json), and k covers its 12 strata once each
/// (the defining property of a Latin hypercube, McKay et al. 1979). A random design and an
/// explicit list run too; `--runs` reruns a subset with the same values.
#[test]
fn sampled_designs_are_the_same_whatever_jobs_or_shards() {
    let dir = tempdir();
    let lhs = SWEEP.replace(
        "lag.k = [1.0, 2.0, 3.0]\n\"lag.T\" = [0.2, 0.5]\n",
        "design = \"latin_hypercube\"\nsamples = 12\nseed = 2026\n\"lag.k\" = { min = 0.5, max = 3.5 }\n\"lag.T\" = { min = 0.1, max = 0.6 }\n",
    );
    let scenario = write_scenario(dir.path(), "lhs.toml", &lhs);
    let out = |n: &str| dir.path().join(n);
    sweep(&scenario, &out("j1"), &["--jobs", "1"]);
    sweep(&scenario, &out("j2"), &["--jobs", "2"]);
    for k in 1..=3 {
        sweep(
            &scenario,
            &out(&format!("s{k}")),
            &["--shard", &format!("{k}/3")],
        );
    }
    let o = cosim(&[
        "merge",
        out("s3").to_str().unwrap(),
        out("s1").to_str().unwrap(),
        out("s2").to_str().unwrap(),
        "--out",
        out("merged").to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let summary = std::fs::read_to_string(out("j1/summary.csv")).unwrap();
    assert_eq!(
        summary,
        std::fs::read_to_string(out("j2/summary.csv")).unwrap()
    );
    assert_eq!(
        summary,
        std::fs::read_to_string(out("merged/summary.csv")).unwrap()
    );
    let lines: Vec<&str> = summary.lines().collect();
    assert_eq!(lines.len(), 13);
    assert!(
        lines[0].starts_with("run,name,lag.k,lag.T,status,"),
        "{}",
        lines[0]
    );
    let mut strata = [0; 12];
    for line in &lines[1..] {
        let f: Vec<&str> = line.split(',').collect();
        let (k, t): (f64, f64) = (f[2].parse().unwrap(), f[3].parse().unwrap());
        assert!((0.5..3.5).contains(&k) && (0.1..0.6).contains(&t), "{line}");
        strata[((k - 0.5) / 3.0 * 12.0) as usize] += 1;
        // run.json's value as written (shortest round-trip digits, like the summary's;
        // serde_json's default parser may be 1 ulp off, so the text is compared).
        let run = std::fs::read_to_string(
            std::fs::read_dir(out("j1/runs"))
                .unwrap()
                .map(|e| e.unwrap().path())
                .find(|p| {
                    p.file_name()
                        .unwrap()
                        .to_string_lossy()
                        .starts_with(&format!("{:04}-", f[0].parse::<usize>().unwrap()))
                })
                .unwrap()
                .join("run.json"),
        )
        .unwrap();
        assert!(run.contains(&format!("\"k\": {}", f[2])), "{line}\n{run}");
    }
    assert_eq!(strata, [1; 12]);
    let info: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out("j1/sweep.json")).unwrap()).unwrap();
    assert_eq!(info["design"], "latin_hypercube");
    assert_eq!(info["seed"], 2026);

    // --runs reruns a subset of the design with the same values.
    sweep(&scenario, &out("rerun"), &["--runs", "2,7-8"]);
    let rerun = std::fs::read_to_string(out("rerun/summary.csv")).unwrap();
    let rows: Vec<&str> = rerun.lines().skip(1).collect();
    assert_eq!(rows, [lines[3], lines[8], lines[9]]);

    for (name, design) in [
        (
            "random",
            "design = \"random\"\nsamples = 5\nseed = 1\n\"lag.k\" = { min = 1, max = 2 }\n",
        ),
        (
            "list",
            "design = \"list\"\nruns = [{ \"lag.k\" = 1.5, \"lag.T\" = 0.3 }, { \"lag.k\" = 2.5, \"lag.T\" = 0.4 }]\n",
        ),
    ] {
        let text = SWEEP.replace("lag.k = [1.0, 2.0, 3.0]\n\"lag.T\" = [0.2, 0.5]\n", design);
        let s = write_scenario(dir.path(), &format!("{name}.toml"), &text);
        sweep(&s, &out(name), &["--jobs", "2"]);
        let text = std::fs::read_to_string(out(name).join("summary.csv")).unwrap();
        assert_eq!(
            text.lines().count(),
            if name == "random" { 6 } else { 3 },
            "{text}"
        );
        if name == "list" {
            assert!(
                text.lines()
                    .nth(2)
                    .unwrap()
                    .starts_with("1,k=2.5_T=0.4,2.5,0.4,ok,"),
                "{text}"
            );
        }
    }
}

/// The sweep of [`SWEEP`] with a check (y >= 0 after 0.9 s) that passes for T = 0.5 and
/// fails for T = 0.2, in `dir`.
fn checked_scenario(dir: &Path) -> std::path::PathBuf {
    let checked = format!(
        "{SWEEP}\n[[checks]]\nname = \"high\"\nvariable = \"lag.y\"\nafter = 0.9\nmin = 0.0\n"
    );
    write_scenario(dir, "sweep.toml", &checked)
}

/// `cosim merge DIRS --out OUT` (which must succeed): the merged summary.csv.
fn merge_summaries(dirs: &[&Path], out: &Path) -> Vec<u8> {
    let mut args = vec!["merge"];
    args.extend(dirs.iter().map(|d| d.to_str().unwrap()));
    args.extend(["--out", out.to_str().unwrap()]);
    ok(&cosim(&args));
    std::fs::read(out.join("summary.csv")).unwrap()
}

/// Issue 17, item 5: `--traces none` writes no results.csv, and its summary.csv (status, the
/// hook's metrics and a check's verdict, all computed from the probes in memory) is byte for
/// byte the `--traces csv` sweep's (the reference: today's output), with --jobs 1, --jobs 2
/// and two shards merged. The check (y >= 0 after 0.9 s) passes for T = 0.5 and fails for
/// T = 0.2 (a fine Euler integration of T y' = k u - y by hand: the smallest y after 0.9 s is
/// 0.10 to 0.16 for T = 0.5, -0.29 to -0.88 for T = 0.2), so wrong probe values would show.
#[test]
fn traces_none_keeps_the_summary_and_writes_no_results() {
    let dir = tempdir();
    let scenario = checked_scenario(dir.path());
    let csv = dir.path().join("csv");
    sweep(&scenario, &csv, &["--jobs", "1"]);
    let reference = std::fs::read(csv.join("summary.csv")).unwrap();
    let text = String::from_utf8_lossy(&reference).to_string();
    assert!(
        text.contains(",pass") && text.contains(",fail"),
        "the check should split the runs: {text}"
    );
    let none = |name: &str, extra: &[&str]| {
        let out = dir.path().join(name);
        let mut args = vec!["--traces", "none"];
        args.extend_from_slice(extra);
        sweep(&scenario, &out, &args);
        out
    };
    for (name, extra) in [("n1", &["--jobs", "1"][..]), ("n2", &["--jobs", "2"][..])] {
        let out = none(name, extra);
        assert_eq!(std::fs::read(out.join("summary.csv")).unwrap(), reference);
        let runs: Vec<_> = std::fs::read_dir(out.join("runs")).unwrap().collect();
        assert_eq!(runs.len(), 6);
        for r in runs {
            let r = r.unwrap().path();
            assert!(r.join("metrics.json").exists() && r.join("run.json").exists());
            assert!(!r.join("results.csv").exists(), "{}", r.display());
        }
    }
    let (a, b, merged) = (
        none("s1", &["--shard", "1/2"]),
        none("s2", &["--shard", "2/2", "--jobs", "2"]),
        dir.path().join("merged"),
    );
    assert_eq!(merge_summaries(&[&a, &b], &merged), reference);
    let o = cosim(&[
        "sweep",
        scenario.to_str().unwrap(),
        "--out",
        dir.path().join("bad").to_str().unwrap(),
        "--traces",
        "parquet",
    ]);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("--traces"));
}

/// Issue 17, item 5: `--run-files none` writes no run.json or metrics.json, and with
/// `--traces none` no `runs/` folder at all; summary.csv (the hook's metrics, a check's
/// verdicts) is byte for byte the default sweep's (the reference: today's layout), with
/// --jobs 1, --jobs 2, and two shards merged; `merge --missing` reads such shards too.
/// With `--traces csv --run-files none` each run folder holds only its results.csv, equal
/// to the default sweep's byte for byte.
#[test]
fn run_files_none_keeps_the_summary_and_writes_no_run_files() {
    let dir = tempdir();
    let scenario = checked_scenario(dir.path());
    let all = dir.path().join("all");
    sweep(&scenario, &all, &["--jobs", "1"]);
    let reference = std::fs::read(all.join("summary.csv")).unwrap();
    let info = std::fs::read(all.join("sweep.json")).unwrap();
    let bare = |name: &str, extra: &[&str]| {
        let out = dir.path().join(name);
        let mut args = vec!["--traces", "none", "--run-files", "none"];
        args.extend_from_slice(extra);
        sweep(&scenario, &out, &args);
        out
    };
    for (name, jobs) in [("b1", "1"), ("b2", "2")] {
        let out = bare(name, &["--jobs", jobs]);
        assert_eq!(std::fs::read(out.join("summary.csv")).unwrap(), reference);
        assert_eq!(std::fs::read(out.join("sweep.json")).unwrap(), info);
        let mut files: Vec<_> = std::fs::read_dir(&out)
            .unwrap()
            .map(|e| e.unwrap().file_name().into_string().unwrap())
            .collect();
        files.sort();
        assert_eq!(files, ["summary.csv", "sweep.json"], "{}", out.display());
    }
    let (a, b, merged) = (
        bare("s1", &["--shard", "1/2"]),
        bare("s2", &["--shard", "2/2", "--jobs", "2"]),
        dir.path().join("merged"),
    );
    let o = cosim(&["merge", a.to_str().unwrap(), "--missing"]);
    assert_eq!(ok(&o).trim(), "1,3,5");
    assert_eq!(merge_summaries(&[&a, &b], &merged), reference);

    let only = dir.path().join("only");
    sweep(&scenario, &only, &["--run-files", "none", "--jobs", "2"]);
    assert_eq!(std::fs::read(only.join("summary.csv")).unwrap(), reference);
    let runs: Vec<_> = std::fs::read_dir(only.join("runs")).unwrap().collect();
    assert_eq!(runs.len(), 6);
    for r in runs {
        let r = r.unwrap();
        let files: Vec<_> = std::fs::read_dir(r.path())
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(files, ["results.csv"], "{}", r.path().display());
        assert_eq!(
            std::fs::read(r.path().join("results.csv")).unwrap(),
            std::fs::read(all.join("runs").join(r.file_name()).join("results.csv")).unwrap()
        );
    }
}

/// Issue 17, item 5: the plans are validated in parallel, yet the error is the lowest
/// failing run's, as one thread checking run after run reports it (every odd run of this
/// 24-run sweep has an unknown `method` item; run 1 is the first), whatever --jobs, for
/// `sweep` and `check`; nothing is written.
#[test]
fn parallel_validation_reports_the_lowest_failing_run() {
    let dir = tempdir();
    let text = SWEEP.replace(
        "lag.k = [1.0, 2.0, 3.0]\n\"lag.T\" = [0.2, 0.5]",
        "lag.k = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0, 11.0, 12.0]\n\
         lag.method = [\"exact\", \"rk4\"]",
    );
    let scenario = write_scenario(dir.path(), "bad.toml", &text);
    for jobs in ["1", "2", "2", "2"] {
        let out = dir.path().join(format!("o{jobs}"));
        let o = cosim(&[
            "sweep",
            scenario.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
            "--jobs",
            jobs,
        ]);
        let e = refused(
            &o,
            &["sweep run 1 (k=1.0_method=rk4)", "`rk4` is not an item"],
        );
        assert!(!e.contains("sweep run 3"), "{e}");
        assert!(!out.exists());
    }
    let o = cosim(&["check", scenario.to_str().unwrap()]);
    refused(&o, &["sweep run 1 (k=1.0_method=rk4)"]);
}

/// Issue 17, item 5: `--traces arrow` writes each run's results.arrow (an Arrow IPC file:
/// the magic `ARROW1` first and last, by the format's specification) instead of
/// results.csv; summary.csv, computed from the probes, is byte for byte the CSV sweep's.
/// (Its values against results.csv: tests/test_arrow.py, with pyarrow.)
#[test]
fn arrow_traces_keep_the_summary() {
    let dir = tempdir();
    let scenario = checked_scenario(dir.path());
    let csv = dir.path().join("csv");
    sweep(&scenario, &csv, &["--jobs", "1"]);
    let arrow = dir.path().join("arrow");
    sweep(&scenario, &arrow, &["--jobs", "2", "--traces", "arrow"]);
    assert_eq!(
        std::fs::read(arrow.join("summary.csv")).unwrap(),
        std::fs::read(csv.join("summary.csv")).unwrap()
    );
    let runs: Vec<_> = std::fs::read_dir(arrow.join("runs")).unwrap().collect();
    assert_eq!(runs.len(), 6);
    for r in runs {
        let r = r.unwrap().path();
        assert!(!r.join("results.csv").exists(), "{}", r.display());
        let bytes = std::fs::read(r.join("results.arrow")).unwrap();
        assert!(bytes.starts_with(b"ARROW1\0\0") && bytes.ends_with(b"ARROW1"));
    }
}
