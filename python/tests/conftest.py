"""Shared fixtures: one local Ray for the whole session (it takes seconds to
start), and the native CLI's run files to compare against."""

from __future__ import annotations

import logging
from collections.abc import Iterator
from pathlib import Path

import pytest
import ray

from creature_farm import native


@pytest.fixture(scope="session")
def local_ray() -> Iterator[None]:
    ray.init(num_cpus=2, include_dashboard=False, logging_level=logging.WARNING)
    yield
    ray.shutdown()


@pytest.fixture(scope="session")
def native_runs(tmp_path_factory: pytest.TempPathFactory) -> dict[tuple[str, int, int], str]:
    """Run files of ``evolve`` by (task, generations, seed), made on demand."""
    return {}


def native_run(cache: dict[tuple[str, int, int], str], tmp: Path, task: str, generations: int, seed: int) -> str:
    key = (task, generations, seed)
    if key not in cache:
        cache[key] = native.evolve(task, generations, seed, tmp / f"native-{task}-{generations}-{seed}.run.json")
    return cache[key]
