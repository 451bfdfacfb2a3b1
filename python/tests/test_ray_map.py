"""Variety maps from Python: the map file of a map whose batches were
evaluated on Ray actors (any number), or stepped in this process, or stopped
and resumed, is the native ``map`` command's, byte for byte."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from creature_farm import CreatureFarmError, Map, Task, evaluate, native, ray_map

#: quadbot-stand is solved in the first batch, so the turns of the archive
#: and NEAT after the first solved elite are covered too.
TASK, BATCHES, SEED = "quadbot-stand", 4, 2


@pytest.fixture(scope="module")
def native_map(tmp_path_factory: pytest.TempPathFactory) -> str:
    population = Task.load(TASK).population
    out = tmp_path_factory.mktemp("native-map") / "native.map.json"
    return native.map_run(TASK, BATCHES * population, SEED, out)


@pytest.mark.usefixtures("local_ray")
@pytest.mark.parametrize("actors", [1, 2])
def test_a_ray_map_is_the_native_map_file(native_map: str, actors: int) -> None:
    task = Task.load(TASK)
    run = ray_map.run_map(Map(task, SEED), BATCHES * task.population, actors, chunk=20)
    assert run.map.map_file_json() == native_map
    assert len(run.figures) == BATCHES
    assert json.loads(native_map)["cells"], "the map has elites"


def test_stepped_and_resumed_here_is_the_native_map_file(native_map: str) -> None:
    task = Task.load(TASK)
    half = Map(task, SEED)
    for _ in range(BATCHES // 2):
        half.step(threads=2)
    resumed = Map.resume(half.map_file_json())
    for _ in range(BATCHES - BATCHES // 2):
        resumed.step()
    assert resumed.map_file_json() == native_map


def test_scores_without_the_grid_values_are_refused() -> None:
    task = Task.load(TASK)
    m = Map(task, SEED)
    plain = evaluate(task, m.genomes(), m.evaluation_seed)
    with pytest.raises(CreatureFarmError, match="values"):
        m.advance(plain)
    with pytest.raises(CreatureFarmError, match="grid"):
        Map(task, SEED, grid={"axes": [{"measure": "no_such_measure", "min": 0, "max": 1, "bins": 4}]})


def test_the_cli_writes_the_native_map_file(native_map: str, tmp_path: Path) -> None:
    out = tmp_path / "ray.map.json"
    population = Task.load(TASK).population
    code = ray_map.main(
        ["--task", TASK, "--evaluations", str(BATCHES * population), "--seed", str(SEED), "--actors", "2", "--out", str(out)]
    )
    assert code == 0
    assert out.read_text(encoding="utf-8") == native_map
