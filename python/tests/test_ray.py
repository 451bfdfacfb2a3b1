"""Ray runs against the native CLI: bit-identical whatever the number of
actors, when an actor is killed mid-generation, and in a sweep."""

from __future__ import annotations

import csv
import json
from pathlib import Path
from typing import Any

import pytest
import ray

from creature_farm import Task, ray_evolve, ray_sweep
from creature_farm.compare import fitness_bits, same_run
from creature_farm.ray_pool import EvaluatorPool, chunk_ranges

from .conftest import native_run

TASK, GENERATIONS, SEED = "quadbot-stand", 3, 1


@pytest.fixture(scope="module")
def native(native_runs: dict[Any, str], tmp_path_factory: pytest.TempPathFactory) -> str:
    return native_run(native_runs, tmp_path_factory.mktemp("native"), TASK, GENERATIONS, SEED)


def test_chunks_cover_the_population_in_order() -> None:
    assert chunk_ranges(10, 4) == [(0, 4), (4, 8), (8, 10)]
    assert chunk_ranges(3, 5) == [(0, 3)]
    with pytest.raises(ValueError):
        chunk_ranges(3, 0)


@pytest.mark.usefixtures("local_ray")
@pytest.mark.parametrize("actors", [1, 2])
def test_same_bits_as_native_whatever_the_actors(native: str, actors: int) -> None:
    run = ray_evolve.run_evolution(Task.load(TASK), GENERATIONS, SEED, actors, chunk=10)
    ours = run.evolution.run_file_json(run.wall_seconds)
    assert fitness_bits(ours) == fitness_bits(native)
    assert same_run(ours, native)
    assert all(t.sent_bytes > 0 and t.received_bytes > 0 for t in run.traffic)


@pytest.mark.usefixtures("local_ray")
def test_a_killed_actor_is_replaced_and_its_chunk_rerun(native: str) -> None:
    def kill_one(pool: EvaluatorPool) -> None:
        ray.kill(pool.actors()[0])

    run = ray_evolve.run_evolution(
        Task.load(TASK), GENERATIONS, SEED, 2, chunk=10, hook=lambda g: kill_one if g == 1 else None
    )
    assert run.replaced_actors == 1
    assert run.traffic[1].retried_chunks >= 1
    assert same_run(run.evolution.run_file_json(), native)


@pytest.mark.usefixtures("local_ray")
def test_cli_writes_the_native_run_file(native: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "ray.run.json"
    args = ["--task", TASK, "--generations", str(GENERATIONS), "--seed", str(SEED), "--actors", "2", "--out", str(out)]
    assert ray_evolve.main(args) == 0
    assert same_run(out.read_text(encoding="utf-8"), native)
    summary = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert summary["generations"] == GENERATIONS and summary["bytes_per_generation"] > 0
    assert ray_evolve.main(["--task", "no-such-task", "--generations", "1"]) == 1


@pytest.mark.usefixtures("local_ray")
def test_resume_continues_a_run_file_bit_for_bit(
    native_runs: dict[Any, str], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    first, more = tmp_path / "first.run.json", tmp_path / "more.run.json"
    common = ["--actors", "2", "--chunk", "10"]
    assert ray_evolve.main(["--task", TASK, "--generations", "3", "--seed", str(SEED), *common, "--out", str(first)]) == 0
    assert ray_evolve.main(["--resume", str(first), "--generations", "2", *common, "--out", str(more)]) == 0
    assert "continuing" in capsys.readouterr().out
    whole = native_run(native_runs, tmp_path, TASK, 5, SEED)
    ours = more.read_text(encoding="utf-8")
    assert fitness_bits(ours) == fitness_bits(whole)
    assert same_run(ours, whole)
    with pytest.raises(SystemExit):
        ray_evolve.main(["--resume", str(first), "--task", TASK])


@pytest.mark.usefixtures("local_ray")
def test_a_tiny_sweep(native_runs: dict[Any, str], tmp_path: Path) -> None:
    out = tmp_path / "sweep"
    assert ray_sweep.main(["--tasks", TASK, "--seeds", "1-2", "--generations", "2", "--out", str(out)]) == 0
    rows = json.loads((out / "summary.json").read_text(encoding="utf-8"))
    assert [(r["task"], r["seed"]) for r in rows] == [(TASK, 1), (TASK, 2)]
    with (out / "summary.csv").open(encoding="utf-8") as f:
        table = list(csv.DictReader(f))
    assert [r["seed"] for r in table] == ["1", "2"] and list(table[0]) == ray_sweep.COLUMNS
    native = native_run(native_runs, tmp_path, TASK, 2, 1)
    assert same_run((out / f"{TASK}-seed1.run.json").read_text(encoding="utf-8"), native)
    best = json.loads(native)["champion"]["fitness"]
    assert rows[0]["best_fitness"] == best and rows[0]["generations"] == 2


def test_seed_lists() -> None:
    assert ray_sweep.parse_seeds("1-3,7,2") == [1, 2, 3, 7]
    for bad in ["", "x", "5-2", "-1"]:
        with pytest.raises(ValueError):
            ray_sweep.parse_seeds(bad)
