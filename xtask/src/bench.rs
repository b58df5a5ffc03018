//! `cargo xtask bench`: the end-to-end speed of the paper task (scenarios/paper.toml, 5 s
//! at 1 kHz), all numbers from one run on this machine: `cosim bench` (FMI and native mode
//! alternating: wall time, real-time factor, the split between plant, controller and master,
//! the FMI/native ratio), then the same closed loop under the fmpy master of the cross-tool
//! tests, for cosim's speed-up over it (both loops record into memory; cosim's writing of
//! results.csv afterwards is reported apart, and in a second ratio), and the FMU toolbox's C
//! container of the same two FMUs next to cosim's master (tests/bench_container.py: the
//! container's own cost per step, cosim's master share over it). Writes
//! target/bench/paper/summary.json.

use std::process::Command;

use anyhow::{Context, Result, bail};
use serde_json::Value;

use crate::{build_cosim, python, root, target_dir};

pub fn run(args: &[String]) -> Result<()> {
    if let Some(a) = args.first() {
        bail!("cargo xtask bench: unknown argument `{a}` (usage: cargo xtask bench)");
    }
    let venv = python::ensure()?;
    let cosim = build_cosim(&venv)?;

    let out = target_dir().join("bench/paper");
    let scenario = root().join("scenarios/paper.toml");
    let b = json_of(
        Command::new(&cosim)
            .args(["bench", "--repeat", "5", "--out"])
            .arg(&out)
            .arg(&scenario)
            .arg("--fmu-dir")
            .arg(target_dir().join("fmu")),
        "cosim bench",
    )?;
    let f = json_of(
        Command::new(venv.python())
            .arg(root().join("tests/bench_fmpy_master.py"))
            .arg(out.join("fmi"))
            .arg("3")
            .current_dir(root().join("tests")),
        "the fmpy master (tests/bench_fmpy_master.py)",
    )?;
    // Five alternating pairs of `cosim bench --repeat 5`: the paper task, then it and the container side by side.
    let mut c = json_of(
        Command::new(venv.python())
            .arg(root().join("tests/bench_container.py"))
            .arg(&cosim)
            .arg(target_dir().join("fmu"))
            .arg(&scenario)
            .arg(target_dir().join("bench/container"))
            .args(["5", "5"])
            .current_dir(root().join("tests")),
        "the container benchmark (tests/bench_container.py)",
    )?;
    if let Some(m) = c.as_object_mut() {
        m.remove("samples");
    }

    let num = |v: &Value, path: &[&str]| -> Result<f64> {
        path.iter()
            .try_fold(v, |v, k| v.get(k))
            .and_then(Value::as_f64)
            .with_context(|| format!("missing {}", path.join(".")))
    };
    let split = |mode: &str, name: &str| -> Result<f64> {
        b[mode]["do_step"]
            .as_array()
            .and_then(|a| a.iter().find(|e| e[0] == name))
            .and_then(|e| e[1].as_f64())
            .with_context(|| format!("missing {mode}.do_step {name}"))
    };
    // The FMUs' time in the master's fmi2Get*/fmi2Set* calls, over the instances.
    let exchange = |b: &Value| -> Result<f64> {
        b["fmi"]["exchange"]
            .as_array()
            .context("missing fmi.exchange")?
            .iter()
            .map(|e| e[1].as_f64().context("fmi.exchange: not a number"))
            .sum()
    };
    let steps = num(&b, &["steps"])?;
    let fmi_wall = num(&b, &["fmi", "wall_time"])?;
    let fmi_loop = num(&b, &["fmi", "loop_time"])?;
    let fmpy_wall = num(&f, &["wall_s"])?;
    let us = |s: f64| s / steps * 1e6;
    let summary = serde_json::json!({
        "scenario": "scenarios/paper.toml",
        "steps": steps,
        "fmi": {
            "loop_s": fmi_loop,
            "write_s": num(&b, &["fmi", "write_time"])?,
            "wall_s": fmi_wall,
            "real_time_factor": num(&b, &["fmi", "real_time_factor"])?,
            "wall_real_time_factor": num(&b, &["fmi", "wall_real_time_factor"])?,
            "us_per_step": { "plant": us(split("fmi", "plant")?), "controller": us(split("fmi", "controller")?),
                             "master": us(num(&b, &["fmi", "master"])?),
                             "master_unprofiled": us(num(&b, &["fmi", "master_unprofiled"])?),
                             "master_own": us(num(&b, &["fmi", "master_own"])?),
                             "exchange_calls": us(exchange(&b)?) },
        },
        "native": { "wall_s": num(&b, &["native", "wall_time"])?, "real_time_factor": num(&b, &["native", "real_time_factor"])? },
        "fmi_over_native": num(&b, &["fmi_over_native"])?,
        "identical_results": b["identical_results"],
        // Both masters record into memory inside their loops; cosim then writes results.csv.
        "fmpy_master_wall_s": fmpy_wall,
        "speedup_over_fmpy": fmpy_wall / fmi_loop,
        "speedup_over_fmpy_with_writing": fmpy_wall / fmi_wall,
        // The toolbox's C container on the same FMUs and task, its own pairs of runs.
        "fmu_toolbox_container": c,
    });
    std::fs::write(
        out.join("summary.json"),
        serde_json::to_string_pretty(&summary)?,
    )?;
    println!("{}", serde_json::to_string_pretty(&summary)?);
    Ok(())
}

/// Runs `cmd` and parses its standard output as JSON; fails with its standard error.
fn json_of(cmd: &mut Command, what: &str) -> Result<Value> {
    let out = cmd.output().with_context(|| format!("running {what}"))?;
    if !out.status.success() {
        bail!("{what} failed:\n{}", String::from_utf8_lossy(&out.stderr));
    }
    serde_json::from_slice(&out.stdout).with_context(|| format!("the JSON of {what}"))
}
