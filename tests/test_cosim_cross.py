"""Cross-tool checks of the co-simulation master `cosim` (issue 6, "Done when"), on a
`cosim run` of scenarios/paper.toml (5 s, step 1 ms, 5001 communication points):

1. fmpy open-loop replay: each FMU alone, driven by fmpy's simulate_fmu with the inputs that
   cosim recorded for it, reproduces the outputs cosim recorded.
2. fmpy closed loop: the Jacobi master of fmpy_master.py over fmpy's FMU2Slave, reading only
   run.json (and the source-driven inputs from results.csv), reproduces results.csv.
3. Second master: the FMU toolbox's C container (Jacobi, explicit links, step 1 ms) simulated by
   fmpy reproduces cosim's closed-loop results.

Agreement means |a - b| <= 1e-12 * max(1, |b|) element by element (absolute for values up to
1, relative above); the differences measured are printed (pytest -s).

cosim is $HYBRID_TARGET_DIR/debug/cosim (built by `cargo test --workspace`), the FMUs
$HYBRID_TARGET_DIR/fmu/*.fmu (built by `cargo xtask fmu`); a missing one fails the test.
"""

import subprocess

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu

from conftest import cosim_binary, fixed_step_slave, fmu_path, root_dir, target_dir
from container import closed_loop_container
from fmpy_master import closed_loop, load_run

TOL = 1e-12


def worst(a, b):
    """Largest |a - b| / max(1, |b|)."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    return float(np.max(np.abs(a - b) / np.maximum(1.0, np.abs(b)))) if a.size else 0.0


def compare(label, got, results, columns):
    """Worst difference over columns (got[c] against results[c]); prints the worst ones."""
    diffs = {c: worst(got[c], results[c]) for c in columns}
    top = sorted(diffs.items(), key=lambda kv: -kv[1])[:3]
    print(f"{label}: {len(columns)} columns x {len(results)} rows, max diff "
          + ", ".join(f"{c} {d:.3e}" for c, d in top))
    return max(diffs.values())


@pytest.fixture(scope="module")
def paper_run(tmp_path_factory):
    """`cosim run scenarios/paper.toml`; returns (run.json, results.csv)."""
    cosim = cosim_binary()
    for name in ("HybridController", "PandaEnvironment"):
        fmu_path(name)
    tmp = tmp_path_factory.mktemp("paper")
    scenario = root_dir() / "scenarios" / "paper.toml"
    fmu_dir = target_dir() / "fmu"  # the FMUs of this target dir, whatever CARGO_TARGET_DIR is
    out = tmp / "out"
    proc = subprocess.run(
        [str(cosim), "run", str(scenario), "--out", str(out), "--fmu-dir", str(fmu_dir)],
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr
    run, results = load_run(out)
    n = int(round((run["stop"] - run["start"]) / run["step"]))
    assert len(results) == n + 1 == 5001
    assert np.array_equal(results["time"], run["start"] + np.arange(n + 1) * run["step"])
    return run, results


def replay(run, results, spec, exact_step=True):
    """simulate_fmu of one instance, inputs from results.csv; returns (result, output columns)."""
    name = spec["name"]
    md = read_model_description(spec["fmu"])
    driver = {b: a for a, b in run["connections"]}
    t = run["start"] + np.arange(len(results)) * run["step"]
    inputs = {}
    for v in md.modelVariables:
        if v.causality != "input":
            continue
        full = f"{name}.{v.name}"
        # Row k: the inputs set at t_k (a recorded input, or the output that drives it, read at t_k).
        column = full if full in results.dtype.names else driver.get(full)
        if column in results.dtype.names:
            inputs[v.name] = results[column]
        else:
            assert full not in driver and full not in run["sources"], f"{full} is driven but not recorded"
    # One row per communication point: fmpy's Input interpolates linearly between rows and,
    # at a row's time exactly (fmpy's t_k = start + k h is the same float as cosim's), its
    # weight is 1: the value applied before doStep(t_k) is row k exactly.
    table = np.zeros(len(t), dtype=[("time", np.float64)] + [(v, np.float64) for v in inputs])
    table["time"] = t
    for v, column in inputs.items():
        table[v] = column
    output_names = {v.name for v in md.modelVariables if v.causality == "output"}
    outputs = [c.split(".", 1)[1] for c in results.dtype.names
               if c.startswith(name + ".") and c.split(".", 1)[1] in output_names]
    kwargs = {}
    count = None
    if exact_step:
        kwargs["fmu_instance"], count = fixed_step_slave(spec["fmu"], md, run["step"])
    result = simulate_fmu(spec["fmu"], start_time=run["start"], stop_time=run["stop"], step_size=run["step"],
                          output_interval=run["step"], start_values=spec["start_values"],
                          apply_default_start_values=False, input=table, output=outputs, **kwargs)
    if exact_step:
        kwargs["fmu_instance"].freeInstance()
        print(f"{name}: {count[0]} of {len(t) - 1} fmpy steps differed from h by rounding")
    assert np.array_equal(result["time"], t)
    return {f"{name}.{o}": result[o] for o in outputs}, len(inputs), [f"{name}.{o}" for o in outputs]


@pytest.mark.parametrize("instance", ["plant", "controller"])
def test_fmpy_open_loop_replay(paper_run, instance):
    run, results = paper_run
    spec = next(s for s in run["instances"] if s["name"] == instance)
    got, n_inputs, columns = replay(run, results, spec)
    assert n_inputs > 0 and len(columns) > 0
    d = compare(f"open-loop replay of {instance} ({n_inputs} inputs)", got, results, columns)
    assert d <= TOL
    # With simulate_fmu's own step sizes (t_{k+1} - t_k rounded): the controller does not
    # amplify the rounding; the plant, driven open loop, does (measured, not asserted).
    got, _, _ = replay(run, results, spec, exact_step=False)
    d = compare("  with fmpy's own step sizes", got, results, columns)
    if instance == "controller":
        assert d <= TOL


def test_fmpy_closed_loop_from_run_json(paper_run):
    run, results = paper_run
    got = closed_loop(run, results)
    columns = [c for c in results.dtype.names if c != "time"]
    assert sorted(got) == sorted(columns)
    assert set(run["sources"]) <= set(columns)
    d = compare("fmpy closed loop from run.json", got, results, columns)
    assert d <= TOL


def test_fmu_toolbox_container_reproduces_the_closed_loop(paper_run, tmp_path):
    """The toolbox's C container of the two FMUs (Jacobi, the default; every link explicit, no
    auto input/output/link; step 1 ms; no tolerance), simulated by fmpy with the setpoint
    columns of results.csv as its inputs, reproduces every recorded output of cosim's run.

    The start values of run.json become START rules, its element-wise connections LINK rules,
    its sources container inputs (named like the results columns), and every recorded output a
    container output. The inputs no connection or source drives keep their start values in both
    masters (the toolbox logs them as "not connected" errors; those are the only ones allowed).
    The toolbox warns that it cuts the plant -> controller -> plant loop at initialization;
    cosim exchanges nothing before t0 either: the results agree from row 0."""
    run, results = paper_run
    container, outputs = closed_loop_container(tmp_path / "container", run, results.dtype.names[1:])

    t = run["start"] + np.arange(len(results)) * run["step"]
    table = np.zeros(len(t), dtype=[("time", np.float64)] + [(s, np.float64) for s in run["sources"]])
    table["time"] = t
    for source in run["sources"]:
        table[source] = results[source]
    result = simulate_fmu(str(container), start_time=run["start"], stop_time=run["stop"], step_size=run["step"],
                          output_interval=run["step"], input=table, output=outputs)
    assert np.array_equal(result["time"], t)
    assert len(outputs) + len(run["sources"]) == len(results.dtype.names) - 1
    d = compare("toolbox container (Jacobi) simulated by fmpy", result, results, outputs)
    assert d <= TOL
