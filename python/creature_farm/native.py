"""Running the native CLIs (``evolve``, ``map``) for comparisons and benchmarks.

Only the repository checkout has it: ``cargo run --release -p sim-wasm
--bin evolve`` from ``rust/Cargo.toml``, which is what ``npm run evolve``
runs.
"""

from __future__ import annotations

import subprocess
from pathlib import Path

#: The repository root (this file is python/creature_farm/native.py).
ROOT = Path(__file__).resolve().parents[2]


def _run_bin(binary: str, args: list[str], out: Path, threads: int | None) -> str:
    """Runs one of the native binaries with ``args`` writing ``out``; returns its text."""
    cmd = [
        "cargo", "run", "--quiet", "--release",
        "--manifest-path", str(ROOT / "rust" / "Cargo.toml"),
        "-p", "sim-wasm", "--bin", binary, "--", *args, "--out", str(out),
    ]  # fmt: skip
    if threads is not None:
        cmd += ["--threads", str(threads)]
    subprocess.run(cmd, cwd=ROOT, check=True, stdout=subprocess.DEVNULL)
    return out.read_text(encoding="utf-8")


def evolve(task: str, generations: int, seed: int, out: Path, threads: int | None = None) -> str:
    """Runs ``evolve`` and returns the run file's text."""
    return _run_bin("evolve", ["--task", task, "--generations", str(generations), "--seed", str(seed)], out, threads)


def map_run(task: str, evaluations: int, seed: int, out: Path, threads: int | None = None) -> str:
    """Runs ``map`` (``npm run map``) and returns the map file's text."""
    return _run_bin("map", ["--task", task, "--evaluations", str(evaluations), "--seed", str(seed)], out, threads)
