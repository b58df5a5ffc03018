"""Cross-tool checks of the example FMU of fmi2-slave (FirstOrder, a first-order lag
T y' + y = k u integrated exactly): fmpy's validation, the FMU toolbox's checker, and fmpy's
simulation against the closed form.

Built by `cargo xtask fmu` into $HYBRID_TARGET_DIR/fmu/FirstOrder.fmu.
"""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu

from conftest import fmu_path
from container import build_container

TOL = 1e-12


@pytest.fixture(scope="module")
def fmu() -> Path:
    return fmu_path("FirstOrder")


def closed_form(t, T, k, u, y0):
    return k * u + (y0 - k * u) * np.exp(-t / T)


def test_fmpy_validate_reports_no_problem(fmu):
    problems = validate_fmu(str(fmu))
    assert problems == [], problems


def test_fmutool_check_reports_no_problem(fmu):
    fmutool = Path(sys.executable).parent / "fmutool"
    proc = subprocess.run([str(fmutool), "-input", str(fmu), "-check"], capture_output=True, text=True)
    out = proc.stdout + proc.stderr
    print(out)
    assert proc.returncode == 0, out
    bad = [line for line in out.splitlines() if "ERROR" in line.upper() and "no semantic error" not in line.lower()
           or "WARNING" in line.upper()]
    assert bad == [], bad
    assert "compliant with FMI-2.0" in out, out
    assert "No semantic error" in out, out


def test_archive_layout(fmu):
    import zipfile
    with zipfile.ZipFile(fmu) as z:
        names = set(z.namelist())
        html = z.read("documentation/index.html").decode()
    assert names == {"modelDescription.xml", "binaries/linux64/FirstOrder.so", "documentation/index.html"}
    for name in ["u", "y", "e[1]", "e[2]", "T", "k", "method", "label"]:
        assert f"<code>{name}</code>" in html, name


def test_model_description(fmu):
    md = read_model_description(str(fmu), validate=True)
    assert md.fmiVersion == "2.0"
    assert md.coSimulation.modelIdentifier == "FirstOrder"
    assert md.coSimulation.canGetAndSetFMUstate and md.coSimulation.canSerializeFMUstate
    assert not md.coSimulation.providesDirectionalDerivative
    names = {v.name: v for v in md.modelVariables}
    assert names["e[1]"].causality == "output" and names["e[2]"].causality == "output"
    assert names["method"].type == "Enumeration"
    assert {u.name for u in md.unitDefinitions} == {"1", "s"}
    assert [o.variable.name for o in md.outputs] == ["y", "e[1]", "e[2]", "steps", "settled"]
    assert all(o.dependencies == [] for o in md.outputs), "no direct feedthrough: dependencies=\"\""


def test_simulate_matches_closed_form(fmu):
    T, k, u, y0 = 0.7, 2.0, 1.5, 0.3
    inputs = np.array([(0.0, u), (5.0, u)], dtype=[("time", np.float64), ("u", np.float64)])
    result = simulate_fmu(
        str(fmu),
        stop_time=5.0,
        output_interval=0.01,
        start_values={"T": T, "k": k, "y0": y0},
        input=inputs,
        output=["y", "steps", "settled", "e[1]"],
    )
    t = result["time"]
    err = np.max(np.abs(result["y"] - closed_form(t, T, k, u, y0)))
    print(f"max |y - closed form| = {err:.3e} over {len(t)} points")
    assert err < TOL
    assert result["steps"][-1] == len(t) - 1
    settled = np.abs(k * u - result["y"]) < 1e-3
    assert np.array_equal(result["settled"].astype(bool), settled)
    assert np.max(np.abs(result["e[1]"] - (k * u - result["y"]))) < TOL


def test_fmu2slave_loop_with_varying_input_and_state_round_trip(fmu):
    """A master loop over fmpy's FMU2Slave: u changes every step (held over the step), so the
    exact solution is the recursion y+ = k u + (y - k u) exp(-h/T); an FMU state serialized
    in the middle and restored repeats the second half bit for bit."""
    md = read_model_description(str(fmu))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    from fmpy import extract
    unzipdir = extract(str(fmu))
    slave = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier="FirstOrder", instanceName="loop")
    slave.instantiate()
    slave.setupExperiment(startTime=0.0)
    slave.setReal([vr["T"], vr["k"]], [0.25, -1.5])
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    h, T, k = 0.01, 0.25, -1.5
    y_ref = 0.0
    ys = []
    state = None
    for n in range(400):
        if n == 200:
            state = slave.serializeFMUstate(slave.getFMUstate())
        u = np.sin(0.05 * n)
        slave.setReal([vr["u"]], [u])
        slave.doStep(n * h, h)
        y_ref = k * u + (y_ref - k * u) * np.exp(-h / T)
        y = slave.getReal([vr["y"]])[0]
        assert abs(y - y_ref) < TOL, (n, y, y_ref)
        ys.append(y)
    slave.setFMUstate(slave.deSerializeFMUstate(state))
    again = []
    for n in range(200, 400):
        slave.setReal([vr["u"]], [np.sin(0.05 * n)])
        slave.doStep(n * h, h)
        again.append(slave.getReal([vr["y"]])[0])
    assert again == ys[200:]
    slave.terminate()
    slave.freeInstance()


def test_fmu_toolbox_container_runs_the_fmu(fmu, tmp_path):
    """The toolbox's C container (fmucontainer) embeds the FMU and drives it through
    fmi2DoStep, fmi2GetRealStatus and fmi2GetBooleanStatus; fmpy simulates the container."""
    container = build_container(tmp_path, [fmu], [("INPUT", "", "u", "FirstOrder.fmu", "u"),
                                                  ("OUTPUT", "FirstOrder.fmu", "y", "", "y")], 0.01, name="c")
    inputs = np.array([(0.0, 1.5), (5.0, 1.5)], dtype=[("time", np.float64), ("u", np.float64)])
    result = simulate_fmu(str(container), stop_time=2.0, output_interval=0.01, input=inputs, output=["y"])
    err = np.max(np.abs(result["y"] - closed_form(result["time"], 1.0, 2.0, 1.5, 0.0)))
    assert err < TOL, err
