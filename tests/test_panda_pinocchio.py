"""Cross-tool test: the Rust `panda` crate against Pinocchio (PyPI `pin`).

The same robot is built independently in Pinocchio from the numbers restated in panda_params.py
(modified DH as fixed joint placements followed by revolute-z joints, Gaz et al. p-hat link
inertias, the Franka Hand as a separate body fixed at the flange, an operational frame at the
TCP). The Rust side is the example `panda_dump` (crates/panda/examples/panda_dump.rs), which
prints every quantity as JSON for seeded random configurations within the joint limits.

Error measure, per quantity and configuration: max |rust - pinocchio| / max(1, max |pinocchio|)
(max-norm, relative where values exceed 1); bound 1e-9. The Cartesian inertias are checked against
their definitions evaluated with numpy on Pinocchio's J and M; there rounding is amplified by the
condition number kappa of J J^T (resp. J M^-1 J^T), which reaches 1e6-1e7 at random configurations,
so their bound is error / kappa < 1e-13.
"""

import json
import math
import os
import platform
import statistics
import subprocess
import time
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import panda_params as P
from pinocchio_panda import build_model, rpy_matrix

ROOT = Path(os.environ.get("HYBRID_ROOT", Path(__file__).resolve().parents[1]))
TARGET = Path(os.environ.get("HYBRID_TARGET_DIR", ROOT / "target"))
BINARY = TARGET / "debug" / "examples" / "panda_dump"
N_CONFIGS = 256
SEED = 20190731
TOL = 1e-9
CARTESIAN_TOL = 1e-13
LWA = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED


def random_configs(n, seed):
    rng = np.random.default_rng(seed)
    lo, hi = np.array(P.Q_MIN), np.array(P.Q_MAX)
    configs = []
    for k in range(n):
        q = rng.uniform(lo, hi)
        if k == 0:
            q = np.array([0.0, -math.pi / 4, 0.0, -3 * math.pi / 4, 0.0, math.pi / 2, math.pi / 4])
        configs.append(
            {
                "q": q.tolist(),
                "dq": rng.uniform(-np.array(P.DQ_MAX), np.array(P.DQ_MAX)).tolist(),
                "ddq": rng.uniform(-np.array(P.DDQ_MAX), np.array(P.DDQ_MAX)).tolist(),
                "tau": rng.uniform(-np.array(P.TAU_MAX), np.array(P.TAU_MAX)).tolist(),
            }
        )
    return configs


def run_rust(configs, hand=True):
    if not BINARY.is_file():
        pytest.fail(
            f"{BINARY} is missing: run `cargo build -p panda --examples` "
            "(cargo xtask test builds it with `cargo test --workspace`)"
        )
    out = subprocess.run(
        [str(BINARY)],
        input=json.dumps({"hand": hand, "configs": configs}),
        capture_output=True,
        text=True,
        check=True,
    )
    return json.loads(out.stdout)["results"]


def pinocchio_quantities(model, data, c):
    q, dq, ddq, tau = (np.array(c[k]) for k in ("q", "dq", "ddq", "tau"))
    tcp = model.getFrameId("tcp")
    out = {}
    pin.forwardKinematics(model, data, q, dq, np.zeros(model.nv))
    pin.updateFramePlacements(model, data)
    out["tcp"] = data.oMf[tcp].homogeneous.copy()
    out["flange_rotation"] = data.oMf[model.getFrameId("flange")].rotation.copy()
    out["flange_position"] = data.oMf[model.getFrameId("flange")].translation.copy()
    out["twist"] = pin.getFrameVelocity(model, data, tcp, LWA).vector.copy()
    # classical acceleration with q'' = 0: spatial acceleration + w x v (done by Pinocchio)
    out["jdot_qdot"] = pin.getFrameClassicalAcceleration(model, data, tcp, LWA).vector.copy()
    out["jacobian"] = pin.computeFrameJacobian(model, data, q, tcp, LWA).copy()
    m = pin.crba(model, data, q).copy()
    out["mass"] = np.triu(m) + np.triu(m, 1).T
    g = pin.computeGeneralizedGravity(model, data, q).copy()
    out["gravity"] = g
    out["coriolis"] = pin.nonLinearEffects(model, data, q, dq).copy() - g
    out["rnea"] = pin.rnea(model, data, q, dq, ddq).copy()
    out["forward_dynamics"] = pin.aba(model, data, q, dq, tau).copy()
    out["coriolis_matrix"] = pin.computeCoriolisMatrix(model, data, q, dq).copy()
    # Cartesian inertias by their definitions, from Pinocchio's J and M
    J, M = out["jacobian"], out["mass"]
    J_pinv = J.T @ np.linalg.inv(J @ J.T)
    out["cartesian_inertia_pseudoinverse"] = J_pinv.T @ M @ J_pinv
    out["cartesian_inertia_dynamically_consistent"] = np.linalg.inv(J @ np.linalg.solve(M, J.T))
    phi1, phi2, phi3 = (np.array(x) for x in (P.PHI1, P.PHI2, P.PHI3))
    out["friction"] = phi1 / (1 + np.exp(-phi2 * (dq + phi3))) - phi1 / (1 + np.exp(-phi2 * phi3))
    return out


def rel_err(rust, ref):
    rust, ref = np.asarray(rust, dtype=float), np.asarray(ref, dtype=float)
    assert rust.shape == ref.shape, (rust.shape, ref.shape)
    return float(np.max(np.abs(rust - ref)) / max(1.0, float(np.max(np.abs(ref)))))


def compare(hand, n):
    model = build_model(hand)
    data = model.createData()
    configs = random_configs(n, SEED + (0 if hand else 1))
    results = run_rust(configs, hand)
    assert len(results) == len(configs)
    worst = {}
    for c, r in zip(configs, results):
        ref = pinocchio_quantities(model, data, c)
        errs = {k: rel_err(r[k], v) for k, v in ref.items()}
        # the pose vector: rebuild R = Rz Ry Rx from Rust's [x, y, z, roll, pitch, yaw]
        x = r["pose"]
        pose_ref = np.eye(4)
        pose_ref[:3, :3] = rpy_matrix(x[3], x[4], x[5])
        pose_ref[:3, 3] = x[:3]
        errs["pose"] = rel_err(pose_ref, ref["tcp"])
        errs["jacobian_times_dq"] = rel_err(np.array(r["jacobian"]) @ np.array(c["dq"]), ref["twist"])
        J, M = ref["jacobian"], ref["mass"]
        for key, kappa in (
            ("cartesian_inertia_pseudoinverse", np.linalg.cond(J @ J.T)),
            ("cartesian_inertia_dynamically_consistent", np.linalg.cond(J @ np.linalg.solve(M, J.T))),
        ):
            errs[key + " / kappa"] = errs.pop(key) / kappa
        for k, e in errs.items():
            worst[k] = max(worst.get(k, 0.0), e)
    print(f"\nPanda vs Pinocchio {pin.__version__}, {'with' if hand else 'without'} Franka Hand, {n} configurations")
    print("max over configs of max|rust - pin| / max(1, max|pin|):")
    for k in sorted(worst):
        print(f"  {k:50s} {worst[k]:.3e}")
    return worst


def test_panda_matches_pinocchio_with_hand():
    worst = compare(hand=True, n=N_CONFIGS)
    bad = {k: e for k, e in worst.items() if not e < (CARTESIAN_TOL if "kappa" in k else TOL)}
    assert not bad, f"quantities above {TOL}: {bad}"


def test_panda_matches_pinocchio_without_hand():
    worst = compare(hand=False, n=64)
    bad = {k: e for k, e in worst.items() if not e < (CARTESIAN_TOL if "kappa" in k else TOL)}
    assert not bad, f"quantities above {TOL}: {bad}"


def test_link1_com_z_does_not_matter():
    """Gaz et al. leave c1z undetermined ("*"); franka_ros uses -0.04762, we use 0.0: same dynamics."""
    a, b = build_model(c1z=0.0), build_model(c1z=-0.04762)
    da, db = a.createData(), b.createData()
    for c in random_configs(20, SEED + 2):
        q, dq = np.array(c["q"]), np.array(c["dq"])
        assert rel_err(pin.crba(a, da, q), pin.crba(b, db, q)) < 1e-12
        assert rel_err(pin.nonLinearEffects(a, da, q, dq), pin.nonLinearEffects(b, db, q, dq)) < 1e-12


def median_seconds(fn, number, repeat):
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        for _ in range(number):
            fn()
        times.append((time.perf_counter() - t0) / number)
    return statistics.median(times)


def test_pinocchio_timing():
    """Times Pinocchio's computeAllTerms through the Python binding (the speed target of the Rust
    crate's criterion benchmark `panda`) and writes it to $HYBRID_TARGET_DIR/pinocchio_timing.json."""
    model = build_model()
    data = model.createData()
    tcp = model.getFrameId("tcp")
    c = random_configs(1, SEED + 3)[0]
    q, dq = np.array(c["q"]), np.array(c["dq"])
    zero = np.zeros(model.nv)

    def all_terms():
        pin.computeAllTerms(model, data, q, dq)

    def full():
        # computeAllTerms + what it lacks for the Rust full evaluation: TCP frame, its Jacobian
        # and the classical acceleration (J' q') for q'' = 0
        pin.computeAllTerms(model, data, q, dq)
        pin.updateFramePlacement(model, data, tcp)
        pin.getFrameJacobian(model, data, tcp, LWA)
        pin.forwardKinematics(model, data, q, dq, zero)
        pin.getFrameClassicalAcceleration(model, data, tcp, LWA)

    def empty():
        pass

    number, repeat = 5000, 15
    all_terms()
    t_all = median_seconds(all_terms, number, repeat)
    t_full = median_seconds(full, number, repeat)
    t_empty = median_seconds(empty, number, repeat)
    result = {
        "pinocchio_version": pin.__version__,
        "computeAllTerms_median_s": t_all,
        "full_evaluation_median_s": t_full,
        "python_empty_call_median_s": t_empty,
        "calls_per_repeat": number,
        "repeats": repeat,
        "machine": platform.platform(),
        "processor": platform.processor(),
    }
    print(
        f"\nPinocchio {pin.__version__} via Python: computeAllTerms median {t_all * 1e6:.3f} us, "
        f"computeAllTerms + TCP frame J + J'q' median {t_full * 1e6:.3f} us "
        f"(empty Python call {t_empty * 1e6:.3f} us)",
        flush=True,
    )
    TARGET.mkdir(parents=True, exist_ok=True)
    (TARGET / "pinocchio_timing.json").write_text(json.dumps(result, indent=2) + "\n")
    assert t_all > 0
