//! Issue 13, items 1 and 2, at the library level: the run count is a checked product and runs
//! are computed from their index (no list of every run), the time grid's step count is a
//! checked conversion, a run's output and memory are estimated (an upper bound of what it
//! writes) and refused above the [`Limits`], sweeps are refused before anything is written,
//! and `output` is a plain file name.

mod common;

use std::path::Path;
use std::sync::Arc;

use common::*;
use orchestrator::batch::{self, Shard, Subset};
use orchestrator::design::Design;
use orchestrator::fmu::Fmu;
use orchestrator::hook::NoHook;
use orchestrator::run::{self, Limits, Mode};
use orchestrator::{plan, scenario::Scenario};
use toml::Value as Toml;

fn load(dir: &Path, extra: &str, tail: &str) -> (Scenario, Vec<Arc<Fmu>>) {
    let text = lag(extra) + tail;
    let path = write_scenario(dir, "s.toml", &text);
    let s = Scenario::load(&path).unwrap();
    let fmus = plan::load_fmus(&s).unwrap();
    (s, fmus)
}

fn build_err(extra: &str) -> String {
    let dir = tempdir();
    let (s, fmus) = load(dir.path(), extra, "");
    format!("{:#}", plan::build(&s, &fmus, &[], &[]).unwrap_err())
}

fn params(lengths: &[usize]) -> Design {
    Design::Grid(
        lengths
            .iter()
            .enumerate()
            .map(|(i, &n)| {
                (
                    format!("lag.p{i}"),
                    (0..n as i64).map(Toml::Integer).collect(),
                )
            })
            .collect(),
    )
}

/// The count is the product of the lengths, checked: 2^64 is an error naming the lengths
/// (it was 0), 2^40 is counted exactly; a run far down a huge product is computed alone.
#[test]
fn the_run_count_is_a_checked_product_and_runs_are_lazy() {
    let e = format!("{:#}", batch::count(&params(&[65536; 4])).unwrap_err());
    assert!(
        e.contains("65536 x 65536 x 65536 x 65536") && e.contains("2^64"),
        "{e}"
    );
    assert_eq!(batch::count(&params(&[1024; 4])).unwrap(), 1 << 40);
    let p = params(&[1024; 4]);
    let r = batch::spec(&p, (1 << 40) - 1);
    assert!(r.values.iter().all(|(_, v)| *v == Toml::Integer(1023)));
    assert_eq!(r.name, "p0=1023_p1=1023_p2=1023_p3=1023");
    let r = batch::spec(&p, 1025);
    let got: Vec<i64> = r
        .values
        .iter()
        .map(|(_, v)| v.as_integer().unwrap())
        .collect();
    assert_eq!(got, [0, 0, 1, 1], "first key slowest");
    // runs() and spec() agree.
    let small = params(&[2, 3]);
    for r in batch::runs(&small) {
        assert_eq!(batch::spec(&small, r.index).values, r.values);
    }
}

/// `validate` refuses 2^64 and 2^40 runs (over --max-runs) before building any run, and a
/// sweep whose estimated output exceeds the ceiling; a small one passes with its estimate
/// (the sum over the runs of the shard).
#[test]
fn sweeps_are_validated_against_the_limits() {
    let dir = tempdir();
    let list = |n: usize| {
        (0..n)
            .map(|i| format!("{}.5", i + 1))
            .collect::<Vec<_>>()
            .join(",")
    };
    for (n, needle) in [(65536, "more than 2^64"), (1024, "--max-runs = 1000000")] {
        let tail = format!(
            "\n[sweep]\n\"lag.T\" = [{0}]\n\"lag.k\" = [{0}]\n\"lag.y0\" = [{0}]\n\"lag.u_max\" = [{0}]\n",
            list(n)
        );
        let (s, fmus) = load(dir.path(), "", &tail);
        let e = batch::validate(&s, &fmus, &Subset::All, &Limits::default(), &NoHook).unwrap_err();
        assert!(format!("{e:#}").contains(needle), "{e:#}");
    }
    let tail = format!("\n[sweep]\n\"lag.T\" = [{}]\n", list(10));
    let (s, fmus) = load(dir.path(), "", &tail);
    let c = batch::validate(&s, &fmus, &Subset::All, &Limits::default(), &NoHook).unwrap();
    assert_eq!((c.total, c.selected), (10, 10));
    let one = run::estimate(&plan::build(&s, &fmus, &[], &[]).unwrap()).unwrap();
    assert!(c.output_bytes >= 10 * one.output_bytes(), "{c:?} {one:?}");
    let half = batch::validate(
        &s,
        &fmus,
        &Subset::Shard(Shard { k: 2, n: 2 }),
        &Limits::default(),
        &NoHook,
    )
    .unwrap();
    assert_eq!(half.selected, 5);
    assert!(half.output_bytes < c.output_bytes);
    let tight = Limits {
        max_output_bytes: 3 * one.output_bytes(),
        ..Limits::default()
    };
    let e = format!(
        "{:#}",
        batch::validate(&s, &fmus, &Subset::All, &tight, &NoHook).unwrap_err()
    );
    assert!(
        e.contains("the sweep of 10 runs") && e.contains("--max-output-bytes"),
        "{e}"
    );
    // The library's sweep refuses it too, before writing anything.
    let out = dir.path().join("out");
    let opts = batch::SweepOptions {
        jobs: 1,
        subset: Subset::All,
        mode: Mode::Fmi,
        traces: orchestrator::run::Traces::Csv,
        run_files: orchestrator::run::RunFiles::All,
        reuse: true,
        progress: false,
    };
    assert!(batch::sweep_limited(&s, &fmus, &out, &opts, &tight, &NoHook).is_err());
    assert!(!out.exists());
}

/// The grid: non-finite times, 10^300 steps and steps beyond 2^53 are errors (the count used
/// to saturate to 2^64 - 1); 2^53 steps exactly still plans.
#[test]
fn the_step_count_is_a_checked_conversion() {
    for (top, needle) in [
        ("stop = inf", "must be finite numbers"),
        ("stop = -inf", "must be finite numbers"),
        ("start = nan", "must be finite numbers"),
        ("step = 1e-300", "more than the 9007199254740992 (2^53)"),
        ("step = inf", "must be a positive number"),
        ("step = nan", "must be a positive number"),
    ] {
        let dir = tempdir();
        let text = LAG.replace("{EXTRA}", "");
        let text = match top.split_once(" = ").unwrap().0 {
            "stop" => text.replace("stop = 2.0", top),
            "step" => text.replace("step = 0.01", top),
            _ => format!("{top}\n{text}"),
        };
        let path = write_scenario(dir.path(), "s.toml", &text);
        let s = Scenario::load(&path).unwrap();
        let fmus = plan::load_fmus(&s).unwrap();
        let e = format!("{:#}", plan::build(&s, &fmus, &[], &[]).unwrap_err());
        assert!(e.contains(needle), "{top}: {e}");
    }
    let dir = tempdir();
    let text = LAG
        .replace("{EXTRA}", "")
        .replace("stop = 2.0", "stop = 9007199254740992.0")
        .replace("step = 0.01", "step = 1.0");
    let path = write_scenario(dir.path(), "s.toml", &text);
    let s = Scenario::load(&path).unwrap();
    let fmus = plan::load_fmus(&s).unwrap();
    let p = plan::build(&s, &fmus, &[], &[]).unwrap();
    assert_eq!(p.steps, plan::MAX_STEPS);
    // ... and its estimate is refused by the default output ceiling, never wrapped.
    let e = run::estimate(&p).unwrap();
    assert_eq!(e.rows, plan::MAX_STEPS + 1);
    let err = format!("{:#}", Limits::default().check_run(&e).unwrap_err());
    assert!(err.contains("--max-output-bytes"), "{err}");
}

/// The estimate is an upper bound of what a run writes (results.csv, run.json and
/// metrics.json); for results.csv it assumes 25 bytes per value, so short values (here `0.01`,
/// `1.5`: about 5 bytes) make it about 5x the real size, not more.
#[test]
fn the_estimate_bounds_the_files_a_run_writes() {
    let dir = tempdir();
    let (s, fmus) = load(dir.path(), "", "");
    let p = plan::build(&s, &fmus, &[], &[]).unwrap();
    let e = run::estimate(&p).unwrap();
    assert_eq!((e.rows, e.width), (201, 2));
    let out = dir.path().join("out");
    run::execute(&p, Mode::Fmi, &out, false, &NoHook).unwrap();
    let size = |n: &str| std::fs::metadata(out.join(n)).unwrap().len();
    let written = size("results.csv") + size("run.json") + size("metrics.json");
    assert!(written <= e.output_bytes(), "{written} > {e:?}");
    assert!(size("results.csv") <= e.results_bytes);
    assert!(e.results_bytes < 6 * size("results.csv"), "{e:?}");
}

/// Output names: a plain file name, or an error naming `output` with its `file:line`.
#[test]
fn output_is_a_plain_file_name() {
    for (name, needle) in [
        ("../x.csv", "contains a path separator"),
        ("a/b.csv", "contains a path separator"),
        ("/tmp/x.csv", "contains a path separator"),
        ("a\\\\b.csv", "contains a path separator"),
        ("C:x.csv", "contains a path separator"),
        ("..", "contains `..`"),
        ("x..csv", "contains `..`"),
        (".", "the output directory itself"),
        ("", "is empty"),
        ("run.json", "a file the run writes itself"),
        ("Metrics.JSON", "a file the run writes itself"),
    ] {
        let e = build_err(&format!("output = \"{name}\""));
        assert!(e.contains(needle), "{name}: {e}");
        assert!(e.contains("s.toml:4: output = "), "{name}: {e}");
    }
    let long = "x".repeat(256);
    let e = build_err(&format!("output = \"{long}\""));
    assert!(e.contains("256 bytes long"), "{e}");
    // The sweep's own files only matter for a sweep.
    let dir = tempdir();
    let (s, fmus) = load(dir.path(), "output = \"summary.csv\"", "");
    assert!(plan::build(&s, &fmus, &[], &[]).is_ok());
    let (s, fmus) = load(
        dir.path(),
        "output = \"summary.csv\"",
        "\n[sweep]\n\"lag.T\" = [1.0]\n",
    );
    let e = format!("{:#}", plan::build(&s, &fmus, &[], &[]).unwrap_err());
    assert!(
        e.contains("`summary.csv`, a file the run writes itself"),
        "{e}"
    );
}

/// A variant's `output` is checked with the variant's file and line.
#[test]
fn a_variants_output_is_checked_at_its_line() {
    let dir = tempdir();
    write_scenario(dir.path(), "base.toml", &LAG.replace("{EXTRA}", ""));
    let v = dir.path().join("v.toml");
    std::fs::write(
        &v,
        "extends = \"base.toml\"\nstop = 1.0\noutput = \"/etc/x.csv\"\n",
    )
    .unwrap();
    let s = Scenario::load(&v).unwrap();
    let fmus = plan::load_fmus(&s).unwrap();
    let e = format!("{:#}", plan::build(&s, &fmus, &[], &[]).unwrap_err());
    assert!(e.contains("v.toml:3: output = \"/etc/x.csv\""), "{e}");
}

/// Sizes with suffixes, checked.
#[test]
fn sizes_parse_with_binary_suffixes() {
    use orchestrator::cli::parse_size;
    assert_eq!(parse_size("123"), Ok(123));
    assert_eq!(parse_size("64K"), Ok(64 << 10));
    assert_eq!(parse_size("10G"), Ok(10 << 30));
    assert_eq!(parse_size("10GiB"), Ok(10 << 30));
    assert_eq!(parse_size("2T"), Ok(2 << 40));
    for bad in ["", "x", "-1", "1Z", "99999999999P", "1.5G"] {
        assert!(parse_size(bad).is_err(), "{bad}");
    }
}
