"""The FMU toolbox's C container next to cosim's master, for `cargo xtask bench`: the same two
FMUs, the same task (a scenario's closed loop), the container's own per-step cost against
cosim's master share.

    python tests/bench_container.py COSIM FMU_DIR SCENARIO OUT_DIR [PAIRS] [REPEAT]

1. `cosim run SCENARIO` gives run.json and the recorded columns; `closed_loop_container`
   (container.py) packs the two FMUs into the toolbox's container (Jacobi, every link
   explicit, the recorded outputs as container outputs, the sources as container inputs).
2. cosim drives the container as one FMU (the scenario's sources into the container's
   inputs). A first run records every container output and must reproduce the scenario's
   results.csv (the test_cosim_cross tolerance, 1e-12): the container runs the same task.
3. PAIRS alternating pairs of `cosim bench --repeat REPEAT` (FMI mode; cosim bench's
   fmi2DoStep profile: one clock read after each call): the scenario alone, for cosim's
   master share (its loop minus the instances' fmi2DoStep), then OUT_DIR/both.toml, the
   scenario's instances and the container side by side in one loop, independent of each
   other, so that both see the same machine at the same moments: the container's own cost
   per step = its fmi2DoStep minus the fmi2DoStep of the scenario's two instances (what the
   container does around its embedded steps: its exchange over the links, reading its
   outputs, setting the embedded inputs; the toolbox calls fmi2SetReal once per value).

The toolbox's own `-profile` option is not used: its 2.0 build times each embedded step with
CLOCK_REALTIME truncated to milliseconds, far coarser than a 2 us step; two processes timed
one after the other (the container alone against the scenario alone) differed by more than the
container's cost on this shared machine.

Prints JSON (medians over the pairs, us per communication step) on stdout; the ratio of cosim's
master share to the container's own cost, of the medians, and pair by pair with each share
divided by the FMUs' steps of its own run (a loaded machine slows a whole run, both alike).
"""

import json
import statistics
import subprocess
import sys
import tomllib
from importlib.metadata import version
from pathlib import Path

import numpy as np

from container import closed_loop_container
from fmpy_master import load_run

INSTANCE = "paper"
# The keys of a source that name variables.
PORTS = ("position", "velocity", "acceleration", "relative_to", "target")
TOL = 1e-12


def cosim(binary, *args):
    proc = subprocess.run([str(binary), *map(str, args)], capture_output=True, text=True)
    if proc.returncode != 0:
        sys.exit(f"{binary} {' '.join(map(str, args))} failed:\n{proc.stdout}{proc.stderr}")
    return proc.stdout


def toml_value(v):
    """A TOML value of the few types a scenario's sources hold."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, float)):
        return repr(v)
    if isinstance(v, str):
        return json.dumps(v)
    if isinstance(v, list):
        return "[" + ", ".join(toml_value(x) for x in v) + "]"
    if isinstance(v, dict):
        return toml_table(v)
    raise TypeError(f"no TOML for {v!r}")


def toml_key(k):
    return json.dumps(k)


def toml_table(d):
    """An inline table, every key quoted (`"env.s[1..8]"` stays one key)."""
    return "{ " + ", ".join(f"{toml_key(k)} = {toml_value(v)}" for k, v in d.items()) + " }"


def container_scenario(scenario, fmu, record, fmu_dir=None):
    """The scenario's time grid and sources, with one instance: the container `fmu`, whose
    ports are named like the scenario's variables (`plant.x[1]`). With `fmu_dir`, the
    scenario's own instances (their FMUs from `fmu_dir`), connections, undriven inputs and
    sources too, beside the container and independent of it: both loops in one run."""
    s = tomllib.loads(Path(scenario).read_text())
    lines = [f"{k} = {toml_value(s[k])}" for k in ("start", "stop", "step") if k in s]
    lines.append(f"record = {toml_value([f'{INSTANCE}.{c}' for c in record])}")
    sources = [{k: f"{INSTANCE}.{v}" if k in PORTS else v for k, v in src.items()}
               for src in s.get("sources", [])]
    if fmu_dir:
        lines.append(f"connections = {toml_value(s.get('connections', []))}")
        lines.append(f"undriven = {toml_value(s.get('undriven', []))}")
        for inst in s["instances"]:
            path = Path(fmu_dir).resolve() / Path(inst["fmu"]).name
            lines += ["", "[[instances]]", f"name = {toml_value(inst['name'])}", f"fmu = {toml_value(str(path))}",
                      f"start = {toml_table(inst.get('start', {}))}"]
        sources = s.get("sources", []) + sources
    lines += ["", "[[instances]]", f'name = "{INSTANCE}"', f"fmu = {toml_value(str(fmu))}"]
    for src in sources:
        lines += ["", "[[sources]]"] + [f"{k} = {toml_value(v)}" for k, v in src.items()]
    return "\n".join(lines) + "\n"


def bench(binary, fmu_dir, scenario, out, repeat):
    """`cosim bench` of `scenario` (its FMUs from `fmu_dir`, or as it names them with None):
    FMI mode's loop and split, us per step."""
    where = ["--fmu-dir", fmu_dir] if fmu_dir else []
    b = json.loads(cosim(binary, *where, "bench", scenario, "--repeat", repeat, "--out", out))
    n = b["steps"]
    fmi = b["fmi"]
    us = lambda s: s / n * 1e6  # noqa: E731
    return {
        "loop": us(fmi["loop_time"]),
        "do_step": {name: us(s) for name, s in fmi["do_step"]},
        "master": us(fmi["master"]),
        "exchange": {name: us(s) for name, s in fmi["exchange"]},
        "master_own": us(fmi["master_own"]),
    }


def main():
    binary, fmu_dir, scenario, out = sys.argv[1:5]
    pairs = int(sys.argv[5]) if len(sys.argv) > 5 else 3
    repeat = int(sys.argv[6]) if len(sys.argv) > 6 else 5
    out = Path(out).resolve()
    cosim(binary, "--fmu-dir", fmu_dir, "run", scenario, "--out", out / "run")
    run, results = load_run(out / "run")
    fmu, outputs = closed_loop_container(out / "container", run, results.dtype.names[1:])

    # The container runs the same task: every output it records equals cosim's.
    check = out / "container_check.toml"
    check.write_text(container_scenario(scenario, fmu, outputs))
    cosim(binary, "run", check, "--out", out / "container_run")
    _, got = load_run(out / "container_run")
    worst = max(float(np.max(np.abs(got[f"{INSTANCE}.{c}"] - results[c]) / np.maximum(1.0, np.abs(results[c]))))
                for c in outputs)
    if not worst <= TOL:
        sys.exit(f"the container's run differs from cosim's by {worst:.3e} (> {TOL})")

    both = out / "both.toml"
    both.write_text(container_scenario(scenario, fmu, [], fmu_dir))
    samples = []
    for _ in range(pairs):
        ours = bench(binary, fmu_dir, scenario, out / "bench_cosim", repeat)
        side = bench(binary, None, both, out / "bench_both", repeat)["do_step"]
        container = side.pop(INSTANCE)
        embedded = sum(side.values())
        steps = sum(ours["do_step"].values())
        samples.append({"cosim": ours, "container_do_step": container, "embedded_do_step": embedded,
                        "container_own": container - embedded,
                        # Each share per us of the FMUs' own steps in its run: a load that slows
                        # the whole run slows both alike.
                        "cosim_master_over_steps": ours["master"] / steps,
                        "container_own_over_steps": (container - embedded) / embedded})
    med = lambda f: statistics.median(f(s) for s in samples)  # noqa: E731
    own = med(lambda s: s["container_own"])
    master = med(lambda s: s["cosim"]["master"])
    print(json.dumps({
        "toolbox": f"fmu_manipulation_toolbox {version('fmu_manipulation_toolbox')}",
        "pairs": pairs,
        "repeat": repeat,
        "container_results_max_diff": worst,
        "us_per_step": {
            "cosim_master": master,
            "cosim_master_own": med(lambda s: s["cosim"]["master_own"]),
            "cosim_exchange_calls": med(lambda s: sum(s["cosim"]["exchange"].values())),
            "embedded_do_step": med(lambda s: s["embedded_do_step"]),
            "container_do_step": med(lambda s: s["container_do_step"]),
            "container_own": own,
        },
        "cosim_master_over_container_own": master / own if own > 0 else None,
        # The same ratio pair by pair, each share relative to the FMUs' steps of its run.
        "cosim_master_over_container_own_normalized": med(
            lambda s: s["cosim_master_over_steps"] / s["container_own_over_steps"]),
        "samples": samples,
    }, indent=2))


if __name__ == "__main__":
    main()
