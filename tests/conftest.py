"""Shared helpers of the cross-tool tests.

`cargo xtask test` sets HYBRID_ROOT (the workspace) and HYBRID_TARGET_DIR (cargo's target
directory, which holds the built examples and the packed FMUs in fmu/).
"""

import os
from pathlib import Path

import pytest


def root_dir() -> Path:
    """The workspace root."""
    return Path(os.environ.get("HYBRID_ROOT", Path(__file__).resolve().parents[1]))


def target_dir() -> Path:
    """Cargo's target directory."""
    return Path(os.environ.get("HYBRID_TARGET_DIR", root_dir() / "target"))


def fmu_path(model_identifier: str) -> Path:
    """target/fmu/<modelIdentifier>.fmu; fails (never skips) when it has not been built."""
    path = target_dir() / "fmu" / f"{model_identifier}.fmu"
    if not path.exists():
        pytest.fail(f"{path} is missing: build it with `cargo xtask fmu` (run by `cargo xtask test`)")
    return path
