"""Building a container FMU with fmu-manipulation-toolbox's `fmucontainer` (C container,
Jacobi by default), from explicit rules only (no auto input/output/link)."""

import shutil
import subprocess
import sys
from pathlib import Path


def build_container(directory, fmus, rules, step, name="container", undriven=()):
    """Copy `fmus` (paths) into `directory`, write `name`.csv with the header and one FMU rule
    per FMU followed by `rules` (tuples (rule, from_fmu, from_port, to_fmu, to_port), FMUs by
    file name), run fmucontainer with step `step` (s) and auto-input, auto-output and
    auto-link off; returns the path of `name`.fmu. Fails on a non-zero exit or an ERROR line,
    except the toolbox's "Input '<fmu>/<port>' is not connected" for the inputs listed in
    `undriven` as "<fmu file>/<port>" (they keep their start values)."""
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
         "-no-auto-input", "-no-auto-output", "-no-auto-link"],
        cwd=directory, capture_output=True, text=True)
    out = proc.stdout + proc.stderr
    allowed = {f"Input 'Port {port}' is not connected" for port in undriven}
    errors = [line for line in out.splitlines()
              if "ERROR" in line and line.split("|", 1)[-1].strip() not in allowed]
    assert proc.returncode == 0 and errors == [], out
    path = directory / f"{name}.fmu"
    assert path.exists(), out
    return path
