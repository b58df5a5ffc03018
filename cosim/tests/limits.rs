//! Issue 13, items 1 and 2, through the `cosim` binary: sizes that overflow or are never
//! bounded (run counts, steps, output bytes, `--jobs`) and output names that escape `--out`
//! are refused with a `cosim: error:` naming the numbers or the key, a non-zero exit, no
//! panic and no file written; `check` refuses them as `run` and `sweep` do.

mod common;

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

use common::*;

/// Every file and directory under `dir` (relative paths).
fn tree(dir: &Path) -> BTreeSet<PathBuf> {
    let mut out = BTreeSet::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).into_iter().flatten().flatten() {
            let p = e.path();
            out.insert(p.strip_prefix(dir).unwrap().to_path_buf());
            if p.is_dir() {
                stack.push(p);
            }
        }
    }
    out
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// `count` lists of `len` values each, as a `[sweep]` table over FirstOrder's Reals.
fn big_sweep(count: usize, len: usize) -> String {
    let keys = ["lag.T", "lag.k", "lag.y0", "lag.u_max"];
    let mut t = String::from("[sweep]\n");
    for key in &keys[..count] {
        let values: Vec<String> = (0..len).map(|i| format!("{}.5", i + 1)).collect();
        t.push_str(&format!("\"{key}\" = [{}]\n", values.join(",")));
    }
    t
}

/// The examples of the issue: 4 x 65536 = 2^64 runs (the product overflows u64: it used to
/// be `0 run(s)` and exit 0) and 4 x 1024 = 2^40 runs (it used to abort on allocating every
/// RunSpec) are errors in `check` and `sweep`, before any file is written.
#[test]
fn huge_sweeps_are_refused_before_anything_is_built() {
    let dir = tempdir();
    for (len, needles) in [
        (65536, ["65536 x 65536 x 65536 x 65536", "more than 2^64"]),
        (1024, ["1099511627776 runs", "--max-runs = 1000000"]),
    ] {
        let text = lag("") + "\n" + &big_sweep(4, len);
        // The sweep table goes last: after [[sources]] it is its own table anyway.
        let scenario = write_scenario(dir.path(), "big.toml", &text);
        let started = std::time::Instant::now();
        refused(&cosim(&["check", s(&scenario)]), &needles);
        let out = dir.path().join(format!("out{len}"));
        refused(
            &cosim(&["sweep", s(&scenario), "--out", s(&out), "--jobs", "2"]),
            &needles,
        );
        assert!(!out.exists(), "a refused sweep writes nothing");
        assert!(started.elapsed().as_secs() < 20, "no run is built");
    }
}

/// A sweep under --max-runs whose output is too large (1000 runs of 10^5 steps: about 5 GB of
/// results and run files, over a 1G ceiling) is refused by `check` and `sweep` with the
/// estimate and the flag; a smaller one passes `check`, which prints the estimate.
#[test]
fn a_sweep_too_large_to_write_is_refused_with_its_estimate() {
    let dir = tempdir();
    let text = lag("").replace("stop = 2.0", "stop = 1000.0") + "\n" + &big_sweep(2, 32);
    let scenario = write_scenario(dir.path(), "wide.toml", &text);
    let err = refused(
        &cosim(&["check", s(&scenario), "--max-output-bytes", "1G"]),
        &[
            "the sweep of 1024 runs would write about",
            "--max-output-bytes = 1.0 GiB",
        ],
    );
    assert!(err.contains("one run writes up to"), "{err}");
    let out = dir.path().join("out");
    refused(
        &cosim(&[
            "sweep",
            s(&scenario),
            "--out",
            s(&out),
            "--max-output-bytes",
            "1G",
        ]),
        &["--max-output-bytes"],
    );
    assert!(!out.exists());
    let text = ok(&cosim(&[
        "check",
        s(&scenario),
        "--max-output-bytes",
        "100G",
    ]));
    assert!(text.contains("1024 run(s)"), "{text}");
    assert!(text.contains("estimated output: at most"), "{text}");
    // Only what is written counts (issue 17, item 5): without traces and run files the
    // sweep writes its summary.csv and sweep.json only (under 2 MiB here), with run
    // files but no traces 1024 x (run.json + 64 KiB), about 70 MB (under 1G, over 50M), with
    // traces still too much.
    let text = ok(&cosim(&[
        "check",
        s(&scenario),
        "--max-output-bytes",
        "2M",
        "--traces",
        "none",
        "--run-files",
        "none",
    ]));
    assert!(text.contains("1024 run(s)"), "{text}");
    ok(&cosim(&[
        "check",
        s(&scenario),
        "--max-output-bytes",
        "1G",
        "--traces",
        "none",
    ]));
    refused(
        &cosim(&[
            "check",
            s(&scenario),
            "--max-output-bytes",
            "50M",
            "--traces",
            "none",
        ]),
        &["the sweep of 1024 runs would write about"],
    );
    refused(
        &cosim(&[
            "check",
            s(&scenario),
            "--max-output-bytes",
            "1G",
            "--run-files",
            "none",
        ]),
        &["the sweep of 1024 runs would write about"],
    );
    // results.arrow is counted at 8 bytes a value and its framing (columnar::max_bytes), not
    // 25: about a third of the CSV estimate, so a 3G ceiling refuses CSV traces only.
    refused(
        &cosim(&["check", s(&scenario), "--max-output-bytes", "3G"]),
        &["the sweep of 1024 runs would write about"],
    );
    ok(&cosim(&[
        "check",
        s(&scenario),
        "--max-output-bytes",
        "3G",
        "--traces",
        "arrow",
    ]));
    // --max-runs lowers the run ceiling.
    refused(
        &cosim(&["check", s(&scenario), "--max-runs", "1000"]),
        &["1024 runs", "--max-runs = 1000"],
    );
}

/// The 10^6-run sweep (1000 x 1000, at the default --max-runs), which started
/// writing without a word (854 MB in 10 s): refused by the output ceiling (about 70 GiB)
/// before anything is written, in `check` and `sweep`, without building every run.
#[test]
fn a_million_run_sweep_is_refused_by_its_output() {
    let dir = tempdir();
    let scenario = write_scenario(
        dir.path(),
        "m.toml",
        &(lag("") + "\n" + &big_sweep(2, 1000)),
    );
    let needles = [
        "the sweep of 1000000 runs would write about",
        "--max-output-bytes",
    ];
    refused(&cosim(&["check", s(&scenario)]), &needles);
    let out = dir.path().join("out");
    refused(&cosim(&["sweep", s(&scenario), "--out", s(&out)]), &needles);
    assert!(!out.exists());
}

/// `stop = inf` and `step = 1e-300` (10^300 steps) used to pass `check` as 2^64 - 1 steps
/// and `run` wrote until the disk was full: both are errors now, in `check` and `run`; a
/// long run (10^9 steps, within 2^53) is refused by the output ceiling unless it is raised.
#[test]
fn endless_runs_are_refused() {
    let dir = tempdir();
    for (name, text, needle) in [
        (
            "inf.toml",
            lag("").replace("stop = 2.0", "stop = inf"),
            "must be finite numbers",
        ),
        (
            "nan.toml",
            lag("").replace("stop = 2.0", "stop = nan"),
            "must be finite numbers",
        ),
        (
            "tiny.toml",
            lag("").replace("step = 0.01", "step = 1e-300"),
            "more than the 9007199254740992 (2^53)",
        ),
        (
            "long.toml",
            lag("").replace("stop = 2.0", "stop = 1e7"),
            "more than --max-output-bytes = 10.0 GiB",
        ),
    ] {
        let scenario = write_scenario(dir.path(), name, &text);
        refused(&cosim(&["check", s(&scenario)]), &[needle]);
        let out = dir.path().join(format!("out-{name}"));
        refused(&cosim(&["run", s(&scenario), "--out", s(&out)]), &[needle]);
        assert!(!out.exists(), "{name}: a refused run writes nothing");
    }
    let scenario = dir.path().join("long.toml");
    let text = ok(&cosim(&["check", s(&scenario), "--max-output-bytes", "1T"]));
    assert!(text.contains("1000000000 steps"), "{text}");
    assert!(text.contains("1000000001 rows x 2 values"), "{text}");
}

/// `--jobs 0` and `--jobs 100000` (and 2000, which spawned 2000 threads for 3 runs) are
/// usage errors from the value parser naming the range; `--jobs 200` for 3 runs works.
#[test]
fn jobs_are_between_1_and_256() {
    let dir = tempdir();
    let scenario = write_scenario(
        dir.path(),
        "sweep.toml",
        &(lag("") + "\n[sweep]\n\"lag.T\" = [0.1, 0.2, 0.3]\n"),
    );
    for jobs in ["0", "2000", "100000", "-1", "many"] {
        let out = dir.path().join(format!("out{jobs}"));
        let flag = format!("--jobs={jobs}");
        let o = cosim(&["sweep", s(&scenario), "--out", s(&out), &flag]);
        let (_, err) = text(&o);
        assert_eq!(o.status.code(), Some(2), "--jobs {jobs}: {err}");
        assert!(err.contains("--jobs"), "{err}");
        assert!(!err.contains("panicked"), "{err}");
        assert!(!out.exists());
    }
    let out = dir.path().join("out");
    ok(&cosim(&[
        "sweep",
        s(&scenario),
        "--out",
        s(&out),
        "--jobs",
        "200",
    ]));
    assert_eq!(std::fs::read_dir(out.join("runs")).unwrap().count(), 3);
}

/// `output` is a file name inside --out: relative paths up (`../x.csv`, which wrote next to
/// --out), subfolders (`a/b.csv`), absolute paths, `..`, empty names and the run's own files
/// (run.json, metrics.json; summary.csv, sweep.json, runs for a sweep) are errors naming
/// `output` and its `file:line`, also when a variant file sets it; nothing is written.
#[test]
fn output_names_cannot_escape_the_output_folder() {
    let root = tempdir();
    let dir = root.path().join("case");
    std::fs::create_dir(&dir).unwrap();
    let abs = root.path().join("abs.csv");
    let abs = abs.to_str().unwrap();
    let before = tree(root.path());
    for name in [
        "../x.csv",
        "../../x.csv",
        "a/b.csv",
        abs,
        "..",
        ".",
        "",
        "a\\\\b.csv",
        "run.json",
        "METRICS.json",
    ] {
        let scenario = write_scenario(&dir, "s.toml", &lag(&format!("output = \"{name}\"")));
        let err = refused(&cosim(&["check", s(&scenario)]), &["output = "]);
        assert!(err.contains("s.toml:4"), "names the line: {err}");
        let out = dir.join("out");
        refused(
            &cosim(&["run", s(&scenario), "--out", s(&out)]),
            &["output = "],
        );
        refused(
            &cosim(&["sweep", s(&scenario), "--out", s(&out)]),
            &[], // no [sweep] table, or the output name: an error either way
        );
        assert!(!out.exists(), "{name}");
    }
    // A sweep's own files.
    for name in ["summary.csv", "sweep.json", "runs"] {
        let text = lag(&format!("output = \"{name}\"")) + "\n[sweep]\n\"lag.T\" = [0.1]\n";
        let scenario = write_scenario(&dir, "s.toml", &text);
        refused(
            &cosim(&["check", s(&scenario)]),
            &["a file the run writes itself"],
        );
        let out = dir.join("out");
        refused(&cosim(&["sweep", s(&scenario), "--out", s(&out)]), &[name]);
        assert!(!out.exists());
    }
    // A variant's output: its own file and line.
    write_scenario(&dir, "base.toml", &lag(""));
    std::fs::write(
        dir.join("variant.toml"),
        "extends = \"base.toml\"\n\noutput = \"../v.csv\"\n",
    )
    .unwrap();
    let variant = dir.join("variant.toml");
    refused(
        &cosim(&["check", s(&variant)]),
        &["variant.toml:3", "output = \"../v.csv\""],
    );
    let out = dir.join("out");
    refused(
        &cosim(&["run", s(&variant), "--out", s(&out)]),
        &["../v.csv"],
    );
    std::fs::remove_file(dir.join("s.toml")).unwrap();
    std::fs::remove_file(dir.join("base.toml")).unwrap();
    std::fs::remove_file(dir.join("variant.toml")).unwrap();
    assert_eq!(tree(root.path()), before, "no file outside --out");
}

/// With `--out .` next to the scenario, an `output` equal to the scenario's file name would
/// overwrite the scenario: refused, the file unchanged; a plain name still runs.
#[test]
fn a_run_does_not_overwrite_its_scenario() {
    let dir = tempdir();
    let text = lag("output = \"s.toml\"");
    let scenario = write_scenario(dir.path(), "s.toml", &text);
    let before = std::fs::read(&scenario).unwrap();
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_cosim"))
        .args(["run", "s.toml", "--out", "."])
        .current_dir(dir.path())
        .output()
        .unwrap();
    refused(&o, &["is the scenario file itself"]);
    assert_eq!(std::fs::read(&scenario).unwrap(), before);
    assert!(!dir.path().join("run.json").exists());
}

/// Swept string values become run directory names: `../x`, `/abs` and `a/../../b` are
/// sanitized (no separator survives), so every run stays under runs/; a 300-byte value
/// makes a name cut at 120 bytes, not an invalid directory name.
#[test]
fn swept_strings_stay_inside_runs() {
    let root = tempdir();
    let dir = root.path().join("case");
    std::fs::create_dir(&dir).unwrap();
    let long = "x".repeat(300);
    let text = lag("").replace("stop = 2.0", "stop = 0.02")
        + &format!("\n[sweep]\n\"lag.label\" = [\"../x\", \"/abs\", \"a/../../b\", \"{long}\"]\n");
    let scenario = write_scenario(&dir, "s.toml", &text);
    let before = tree(root.path());
    let out = dir.join("out");
    ok(&cosim(&["sweep", s(&scenario), "--out", s(&out)]));
    let runs: Vec<String> = std::fs::read_dir(out.join("runs"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(runs.len(), 4, "{runs:?}");
    for r in &runs {
        assert!(!r.contains('/') && r.len() <= 125, "{r}");
    }
    let mut after = tree(root.path());
    after.retain(|p| !p.starts_with("case/out"));
    assert_eq!(after, before, "no file outside --out");
}
