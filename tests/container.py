"""Building a container FMU with fmu-manipulation-toolbox's `fmucontainer` (C container,
Jacobi by default), from explicit rules only (no auto input/output/link)."""

import shutil
import subprocess
import sys
from pathlib import Path


def build_container(directory, fmus, rules, step, name="container", undriven=(), profile=False):
    """Copy `fmus` (paths) into `directory`, write `name`.csv with the header and one FMU rule
    per FMU followed by `rules` (tuples (rule, from_fmu, from_port, to_fmu, to_port), FMUs by
    file name), run fmucontainer with step `step` (s) and auto-input, auto-output and
    auto-link off; returns the path of `name`.fmu. Fails on a non-zero exit or an ERROR line,
    except the toolbox's "Input '<fmu>/<port>' is not connected" for the inputs listed in
    `undriven` as "<fmu file>/<port>" (they keep their start values). `profile`: the toolbox's
    -profile option (an `rt_ratio` variable per embedded FMU)."""
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    lines = ["rule;from_fmu;from_port;to_fmu;to_port"]
    for fmu in fmus:
        shutil.copy(fmu, directory / Path(fmu).name)
        lines.append(f"FMU;{Path(fmu).name};;;")
    lines += [";".join(str(x) for x in rule) for rule in rules]
    (directory / f"{name}.csv").write_text("\n".join(lines) + "\n")
    tool = Path(sys.executable).parent / "fmucontainer"
    proc = subprocess.run(
        [str(tool), "-container", f"{name}.csv:{step!r}", "-fmu-directory", str(directory),
         "-no-auto-input", "-no-auto-output", "-no-auto-link"] + (["-profile"] if profile else []),
        cwd=directory, capture_output=True, text=True)
    out = proc.stdout + proc.stderr
    allowed = {f"Input 'Port {port}' is not connected" for port in undriven}
    errors = [line for line in out.splitlines()
              if "ERROR" in line and line.split("|", 1)[-1].strip() not in allowed]
    assert proc.returncode == 0 and errors == [], out
    path = directory / f"{name}.fmu"
    assert path.exists(), out
    return path


def closed_loop_container(directory, run, columns, name="paper", profile=False):
    """The container of a `cosim run`'s closed loop (run.json `run`, results.csv header
    `columns` without `time`): run.json's start values as START rules, its element-wise
    connections as LINK rules, its sources as container inputs (named like the results
    columns), every recorded output as a container output. Returns (path, outputs)."""
    from fmpy import read_model_description

    files = {spec["name"]: Path(spec["fmu"]).name for spec in run["instances"]}
    mds = {spec["name"]: read_model_description(spec["fmu"]) for spec in run["instances"]}
    rules = []
    for spec in run["instances"]:
        for var, value in spec["start_values"].items():
            text = ("true" if value else "false") if isinstance(value, bool) else repr(value)
            rules.append(("START", files[spec["name"]], var, text, ""))
    for a, b in run["connections"]:
        (ia, va), (ib, vb) = a.split(".", 1), b.split(".", 1)
        rules.append(("LINK", files[ia], va, files[ib], vb))
    for source in run["sources"]:
        inst, var = source.split(".", 1)
        rules.append(("INPUT", "", source, files[inst], var))
    outputs = []
    for column in columns:
        inst, var = column.split(".", 1)
        if next(v for v in mds[inst].modelVariables if v.name == var).causality == "output":
            rules.append(("OUTPUT", files[inst], var, "", column))
            outputs.append(column)
    driven = {b for _, b in run["connections"]} | set(run["sources"])
    undriven = [f"{files[name]}/{v.name}" for name, md in mds.items() for v in md.modelVariables
                if v.causality == "input" and f"{name}.{v.name}" not in driven]
    path = build_container(directory, [spec["fmu"] for spec in run["instances"]], rules,
                           run["step"], name=name, undriven=undriven, profile=profile)
    return path, outputs
