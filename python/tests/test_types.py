"""The package type-checks strictly (mypy --strict), stubs of the Rust
extension included: the typed API is part of what the package promises."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

PYTHON_DIR = Path(__file__).resolve().parents[1]


def test_mypy_strict() -> None:
    r = subprocess.run(
        [sys.executable, "-m", "mypy", "--strict", "--no-incremental", "creature_farm", "tests"],
        cwd=PYTHON_DIR,
        capture_output=True,
        text=True,
    )
    assert r.returncode == 0, r.stdout + r.stderr
