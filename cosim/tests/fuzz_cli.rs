//! Issue 13, item 6: a fuzz test of `cosim check` (and of `run` / `sweep` on what `check`
//! accepts). Scenario files and command lines are generated from a fixed seed (SplitMix64, in
//! this file) by mutating a valid scenario on the example FMU: times and start values
//! (huge, negative, NaN, inf, 1e-300, wrong types), output names (`..`, `/`, absolute, the
//! run's own files, 300 bytes), sweeps (lists by repetition count up to 4 x 65536 = 2^64
//! runs), unknown keys, instance names, variants (`extends`), broken TOML (cut or spliced
//! text), and flags (`--max-runs`, `--max-output-bytes`, `--max-memory-bytes`, a bad flag).
//!
//! For every case: exit 0, or exit 1 with a `cosim: error:` line, or a usage error from clap
//! (exit 2, `error:`); never a panic (RUST_BACKTRACE=1, stderr without "panicked") nor a
//! signal; `check` writes nothing; for a case `check` accepts, `cosim run` with a tiny stop
//! (and `cosim sweep` for a small sweep) into a fresh folder writes nothing outside its
//! `--out` (the tree of the folder around it compared before and after) and leaves the
//! scenario files as they were.
//!
//! `COSIM_FUZZ_CASES` (default 120) and `COSIM_FUZZ_SEED` choose the cases, e.g.
//! `COSIM_FUZZ_CASES=100000 cargo test -p cosim --test fuzz_cli -- --nocapture`;
//! `COSIM_FUZZ_VERBOSE=1` prints every case's verdict and first lines of stderr.

mod common;

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use common::*;

/// SplitMix64, and whether the case being generated is wild (many mutations) or mild (a few,
/// so that about half the cases pass `check` and are run).
struct Rng(u64, bool);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
    fn chance(&mut self, percent: usize) -> bool {
        self.below(100) < percent
    }
    /// A mutation: `percent` in a wild case, a tenth of it in a mild one.
    fn mutate(&mut self, percent: usize) -> bool {
        let p = if self.1 { percent } else { percent / 10 };
        self.chance(p)
    }
    fn pick<'a, T>(&mut self, items: &'a [T]) -> &'a T {
        &items[self.below(items.len())]
    }
}

/// A TOML basic string.
fn quote(s: &str) -> String {
    let mut out = String::from("\"");
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            c if c.is_control() => out.push_str(&format!("\\u{:04X}", c as u32)),
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

const NUMBERS: &[&str] = &[
    "0",
    "-0.0",
    "1",
    "-1",
    "2.0",
    "0.01",
    "0.5",
    "3",
    "1e-300",
    "5e-324",
    "1e300",
    "1.7976931348623157e308",
    "-1e308",
    "inf",
    "-inf",
    "nan",
    "9007199254740993",
    "2147483648",
    "-9223372036854775808",
    "18446744073709551616",
    "1e15",
    "true",
    "[1, 2]",
    "{ a = 1 }",
];

/// An output name, a string start value or a swept string.
fn string(rng: &mut Rng, root: &Path) -> String {
    let plain = [
        "results.csv",
        "../x.csv",
        "../../x.csv",
        "a/b.csv",
        "..",
        ".",
        "",
        "run.json",
        "metrics.json",
        "summary.csv",
        "runs",
        "sweep.json",
        "s.toml",
        "a\\b",
        "C:x.csv",
        "ü.csv",
        "\u{0}",
        "exact",
        "euler",
        "x..csv",
        "./r.csv",
        "~",
    ];
    match rng.below(plain.len() + 3) {
        i if i < plain.len() => plain[i].to_string(),
        i if i == plain.len() => root.join("abs.csv").display().to_string(),
        i if i == plain.len() + 1 => "x".repeat(1 + rng.below(400)),
        _ => "../".repeat(1 + rng.below(6)) + "y.csv",
    }
}

/// A valid start value of FirstOrder's `key` (mild cases), else any value.
fn value_of(rng: &mut Rng, root: &Path, key: &str) -> String {
    let good = match key {
        "T" => "0.5",
        "k" => "2.0",
        "y0" => "-1",
        "u_max" => "1e3",
        "substeps" => "3",
        "method" => "\"euler\"",
        "active" => "true",
        "label" => return quote(&string(rng, root)),
        _ => "",
    };
    if good.is_empty() || rng.mutate(60) {
        value(rng, root)
    } else {
        good.to_string()
    }
}

fn value(rng: &mut Rng, root: &Path) -> String {
    if rng.chance(30) {
        quote(&string(rng, root))
    } else {
        rng.pick(NUMBERS).to_string()
    }
}

/// One case: the files (name, text) and the command line after `check SCENARIO`.
struct Case {
    files: Vec<(String, String)>,
    flags: Vec<String>,
}

const KEYS: &[&str] = &[
    "T", "k", "y0", "u_max", "substeps", "method", "label", "active", "nope", "y", "e",
];

/// A start-value key: any of [`KEYS`] (wild), mostly FirstOrder's parameters (mild).
fn key(rng: &mut Rng) -> &'static str {
    if rng.mutate(100) {
        KEYS[rng.below(KEYS.len())]
    } else {
        KEYS[rng.below(8)]
    }
}

fn scenario(rng: &mut Rng, root: &Path, tiny: bool, fmu: &str) -> String {
    let mut t = String::new();
    let num = |rng: &mut Rng, good: &str| {
        if rng.mutate(30) {
            rng.pick(NUMBERS).to_string()
        } else {
            good.to_string()
        }
    };
    if tiny {
        t.push_str("stop = 0.02\nstep = 0.01\n");
    } else {
        if rng.chance(20) {
            t.push_str(&format!("start = {}\n", num(rng, "0.0")));
        }
        if !rng.mutate(5) {
            t.push_str(&format!("stop = {}\n", num(rng, "1.0")));
        }
        if !rng.mutate(5) {
            t.push_str(&format!("step = {}\n", num(rng, "0.01")));
        }
    }
    if rng.chance(40) {
        t.push_str(&format!("output = {}\n", quote(&string(rng, root))));
    }
    if rng.mutate(10) {
        t.push_str(&format!(
            "{} = {}\n",
            rng.pick(&["bogus", "outputs", "jobs"]),
            value(rng, root)
        ));
    }
    if rng.mutate(10) {
        t.push_str(&format!("tolerance = {}\n", rng.pick(NUMBERS)));
    }
    if rng.chance(20) {
        t.push_str("connections = [\"lag.y -> lag2.u\"]\n");
    }
    if rng.chance(15) {
        let r = rng.pick(&[
            "lag.y",
            "lag.e[1..2]",
            "lag.e[1..99999999999]",
            "nope.x",
            "lag.label",
        ]);
        t.push_str(&format!("record = [\"{r}\"]\n"));
    }
    for name in ["lag", "lag2"] {
        if name == "lag2" && rng.chance(50) {
            continue;
        }
        let iname = if rng.mutate(5) {
            quote(&string(rng, root))
        } else {
            quote(name)
        };
        let path = if rng.mutate(5) {
            quote(&string(rng, root))
        } else {
            quote(fmu)
        };
        t.push_str(&format!("\n[[instances]]\nname = {iname}\nfmu = {path}\n"));
        let mut starts = Vec::new();
        for _ in 0..rng.below(4) {
            let key = key(rng);
            let v = value_of(rng, root, key);
            starts.push(format!("{} = {v}", quote(key)));
        }
        starts.sort();
        starts.dedup_by(|a, b| a.split(" = ").next() == b.split(" = ").next());
        if !starts.is_empty() {
            t.push_str(&format!("start = {{ {} }}\n", starts.join(", ")));
        }
    }
    if rng.chance(70) {
        t.push_str(&format!(
            "\n[[sources]]\ntype = \"constant\"\ntarget = \"lag.u\"\nvalue = {}\n",
            num(rng, "1.5")
        ));
    }
    if rng.chance(40) {
        t.push_str("\n[sweep]\n");
        let giant = rng.mutate(8);
        let keys = if giant { 4 } else { 1 + rng.below(3) };
        let mut used = BTreeSet::new();
        for _ in 0..keys {
            let name = key(rng);
            let key = format!("lag.{name}");
            if !used.insert(key.clone()) {
                continue;
            }
            let n = if giant {
                *rng.pick(&[1024, 65536])
            } else {
                *rng.pick(&[0, 1, 1, 2, 3, 7, 20])
            };
            let v = value_of(rng, root, name);
            t.push_str(&format!("{} = [{}]\n", quote(&key), vec![v; n].join(",")));
        }
    }
    t
}

fn case(rng: &mut Rng, root: &Path, tiny: bool) -> Case {
    let fmu = example_fmu().display().to_string();
    let mut files = Vec::new();
    if !tiny && rng.chance(15) {
        // A variant over a base.
        files.push(("base.toml".to_string(), scenario(rng, root, false, &fmu)));
        let mut v = String::from("extends = \"base.toml\"\n");
        if rng.chance(60) {
            v.push_str(&format!("output = {}\n", quote(&string(rng, root))));
        }
        if rng.chance(30) {
            let stop = if rng.mutate(60) {
                rng.pick(NUMBERS)
            } else {
                "0.5"
            };
            v.push_str(&format!("stop = {stop}\n"));
        }
        if rng.chance(30) {
            let key = key(rng);
            let v2 = value_of(rng, root, key);
            v.push_str(&format!("[set.lag]\n{} = {v2}\n", quote(key)));
        }
        files.push(("s.toml".to_string(), v));
    } else {
        files.push(("s.toml".to_string(), scenario(rng, root, tiny, &fmu)));
    }
    if !tiny && rng.mutate(20) {
        // Broken TOML: cut, or spliced with a stray character.
        let (name, text) = files.last_mut().unwrap();
        let _ = name;
        let mut at = rng.below(text.len().max(1));
        while !text.is_char_boundary(at) {
            at -= 1;
        }
        if rng.chance(50) {
            text.truncate(at);
        } else {
            text.insert(at, *rng.pick(&['[', ']', '"', '=', '\n', '{', '#', '\\']));
        }
    }
    let mut flags = Vec::new();
    if !tiny {
        if !rng.1 {
            // Mild: at most one valid flag.
            match rng.below(4) {
                0 => flags.extend(["--max-runs".into(), "1000000".into()]),
                1 => flags.extend(["--max-output-bytes".into(), "1T".into()]),
                2 => flags.extend(["--max-memory-bytes".into(), "4G".into()]),
                _ => {}
            }
        }
        for _ in 0..if rng.1 { rng.below(3) } else { 0 } {
            match rng.below(5) {
                0 => flags.extend([
                    "--max-runs".into(),
                    rng.pick(&["0", "1", "5", "1000000", "-1", "x"]).to_string(),
                ]),
                1 => flags.extend([
                    "--max-output-bytes".into(),
                    rng.pick(&["0", "1", "100K", "10G", "1Z", "99999999999999999999", "1T"])
                        .to_string(),
                ]),
                2 => flags.extend([
                    "--max-memory-bytes".into(),
                    rng.pick(&["0", "1K", "4G"]).to_string(),
                ]),
                3 if rng.mutate(50) => {
                    flags.push(rng.pick(&["--bogus", "--jobs=2", "--native"]).to_string())
                }
                _ => {}
            }
        }
    }
    Case { files, flags }
}

/// Every path under `dir`, relative, except those under `skip`.
fn tree(dir: &Path, skip: &Path) -> BTreeSet<PathBuf> {
    let mut out = BTreeSet::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).into_iter().flatten().flatten() {
            let p = e.path();
            if p.starts_with(skip) {
                continue;
            }
            out.insert(p.strip_prefix(dir).unwrap().to_path_buf());
            if p.is_dir() && !p.is_symlink() {
                stack.push(p);
            }
        }
    }
    out
}

fn cosim_env(args: &[String], dir: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cosim"))
        .args(args)
        .current_dir(dir)
        .env("RUST_BACKTRACE", "1")
        .output()
        .expect("running cosim")
}

#[derive(Debug, PartialEq)]
enum Verdict {
    Ok,
    Error,
    Usage,
}

/// The outcome of one invocation, or a panic of the test naming the case.
fn verdict(o: &Output, what: &str) -> Verdict {
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!err.contains("panicked"), "{what}: a panic:\n{err}");
    match o.status.code() {
        Some(0) => Verdict::Ok,
        Some(1) => {
            assert!(
                err.contains("cosim: error:"),
                "{what}: exit 1 without an error:\n{err}"
            );
            Verdict::Error
        }
        Some(2) => {
            assert!(
                err.starts_with("error:"),
                "{what}: exit 2 without a usage error:\n{err}"
            );
            Verdict::Usage
        }
        other => panic!("{what}: exit {other:?} (a signal?):\n{err}"),
    }
}

fn write(dir: &Path, c: &Case) {
    for (name, text) in &c.files {
        std::fs::write(dir.join(name), text).unwrap();
    }
}

fn steps_of(stdout: &str) -> Option<u64> {
    let i = stdout.find(" steps, ")?;
    stdout[..i].rsplit(' ').next()?.parse().ok()
}

fn runs_of(stdout: &str) -> Option<u64> {
    let i = stdout.find(" run(s))")?;
    stdout[..i].rsplit(' ').next()?.parse().ok()
}

#[test]
fn check_never_panics_and_no_run_escapes_its_output_folder() {
    let cases: usize = std::env::var("COSIM_FUZZ_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(120);
    let seed: u64 = std::env::var("COSIM_FUZZ_SEED")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(0x1313);
    let mut rng = Rng(seed, true);
    let (mut accepted, mut refused, mut usage, mut runs) = (0, 0, 0, 0);
    let started = std::time::Instant::now();
    for n in 0..cases {
        let root = tempdir();
        let dir = root.path().join("case");
        std::fs::create_dir(&dir).unwrap();
        rng.1 = rng.chance(50);
        let c = case(&mut rng, root.path(), false);
        write(&dir, &c);
        let what = |cmd: &str, c: &Case| {
            format!(
                "case {n} (seed {seed}), cosim {cmd} {:?}, files:\n{}",
                c.flags,
                c.files
                    .iter()
                    .map(|(n, t)| format!("--- {n}\n{:.3000}", t))
                    .collect::<String>()
            )
        };
        let before = tree(root.path(), Path::new("/nonexistent"));
        let mut args = vec!["check".to_string(), "s.toml".to_string()];
        args.extend(c.flags.iter().cloned());
        let o = cosim_env(&args, &dir);
        let v = verdict(&o, &what("check", &c));
        if std::env::var("COSIM_FUZZ_VERBOSE").is_ok() {
            eprintln!(
                "case {n}: {v:?}: {}",
                String::from_utf8_lossy(&o.stderr)
                    .lines()
                    .take(3)
                    .collect::<Vec<_>>()
                    .join(" | ")
            );
        }
        assert_eq!(
            tree(root.path(), Path::new("/nonexistent")),
            before,
            "{}: check wrote files",
            what("check", &c)
        );
        match v {
            Verdict::Ok => accepted += 1,
            Verdict::Error => refused += 1,
            Verdict::Usage => usage += 1,
        }
        if v != Verdict::Ok {
            continue;
        }
        // Accepted: run it, with a tiny stop when it is long.
        let stdout = String::from_utf8_lossy(&o.stdout).into_owned();
        let (runnable, c) = if steps_of(&stdout).is_some_and(|s| s <= 200) {
            (true, c)
        } else {
            let mut tiny_rng = Rng(rng.next(), false);
            let t = case(&mut tiny_rng, root.path(), true);
            std::fs::remove_file(dir.join("s.toml")).unwrap();
            write(&dir, &t);
            let o = cosim_env(&["check".into(), "s.toml".into()], &dir);
            (verdict(&o, &what("check (tiny)", &t)) == Verdict::Ok, t)
        };
        if !runnable {
            continue;
        }
        let originals: Vec<(PathBuf, Vec<u8>)> = c
            .files
            .iter()
            .map(|(name, _)| (dir.join(name), std::fs::read(dir.join(name)).unwrap()))
            .collect();
        let o = cosim_env(&["check".into(), "s.toml".into()], &dir);
        let runs_in_sweep = runs_of(&String::from_utf8_lossy(&o.stdout));
        let is_sweep = c.files.iter().any(|(_, t)| t.contains("[sweep]"));
        let mut commands = vec!["run"];
        if is_sweep && runs_in_sweep.is_some_and(|r| r <= 4) {
            commands.push("sweep");
        }
        for cmd in commands {
            // Into a fresh folder, or (sometimes) the scenario's own folder.
            let out = if rng.chance(20) {
                dir.clone()
            } else {
                dir.join(format!("out-{cmd}"))
            };
            let before = tree(root.path(), &out);
            let mut args = vec![cmd.to_string(), "s.toml".into(), "--out".into()];
            args.push(out.display().to_string());
            if cmd == "sweep" {
                args.extend(["--jobs".into(), "2".into()]);
            }
            let o = cosim_env(&args, &dir);
            verdict(&o, &what(cmd, &c));
            runs += 1;
            // (With --out the scenario's folder, only the folders above it are compared;
            // the scenario files are compared below.)
            assert_eq!(
                tree(root.path(), &out),
                before,
                "{}: files outside --out",
                what(cmd, &c)
            );
            for (path, bytes) in &originals {
                assert_eq!(
                    &std::fs::read(path).unwrap(),
                    bytes,
                    "{}: {} overwritten",
                    what(cmd, &c),
                    path.display()
                );
            }
        }
    }
    println!(
        "fuzz: {cases} cases (seed {seed}): check accepted {accepted}, refused {refused}, usage errors {usage}; {runs} runs and sweeps; {:.1} s",
        started.elapsed().as_secs_f64()
    );
    eprintln!("fuzz: {cases} cases of `cosim check` (COSIM_FUZZ_CASES to change)");
}
