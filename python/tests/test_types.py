"""The package type-checks strictly (mypy --strict), and the hand-written
stubs of the Rust extension match the module as built: mypy trusts a stub,
so ``mypy.stubtest`` imports ``creature_farm._core`` and compares every name,
class and parameter of ``_core.pyi`` with it. The typed API is part of what
the package promises."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

PYTHON_DIR = Path(__file__).resolve().parents[1]


def run_mypy(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", *args],
        cwd=PYTHON_DIR,
        capture_output=True,
        text=True,
    )


def test_mypy_strict() -> None:
    r = run_mypy("mypy", "--strict", "--no-incremental", "creature_farm", "tests")
    assert r.returncode == 0, r.stdout + r.stderr


def test_the_stub_matches_the_built_module() -> None:
    r = run_mypy("mypy.stubtest", "creature_farm._core")
    assert r.returncode == 0, r.stdout + r.stderr
    assert "no issues found in 1 module" in r.stdout, r.stdout
