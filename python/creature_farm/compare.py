"""Comparing run files bit for bit, wall times aside.

Two runs of the same task and seed, one from ``evolve`` and one from Ray,
must agree on everything but how long they took: every fitness, every
statistic, every genome. JSON numbers are written by serde as the shortest
text that round-trips, and Python's ``repr`` of a float is the same, so the
canonical text below differs exactly when some bit differs (``-0.0`` and
``0.0`` included, which ``==`` would call equal).
"""

from __future__ import annotations

import json
from typing import Any


def without_walls(value: Any) -> Any:
    """``value`` with every ``wall_seconds`` key removed, at any depth."""
    if isinstance(value, dict):
        return {k: without_walls(v) for k, v in value.items() if k != "wall_seconds"}
    if isinstance(value, list):
        return [without_walls(v) for v in value]
    return value


def canonical(run_json: str) -> str:
    """The run file's content as canonical text, wall times removed."""
    return json.dumps(without_walls(json.loads(run_json)), sort_keys=True)


def fitness_bits(run_json: str) -> list[str]:
    """Per generation, the best and mean fitness as exact hex floats."""
    run = json.loads(run_json)
    return [
        f"{float(g['neat']['best_fitness']).hex()} {float(g['neat']['mean_fitness']).hex()}"
        for g in run["statistics"]
    ]


def same_run(a: str, b: str) -> bool:
    """Whether two run files hold the same run, bit for bit, wall times aside."""
    return canonical(a) == canonical(b)
