"""The bindings on their own: round trips through bytes and pickles, slices
that add up to the whole, and the core's errors as Python exceptions."""

from __future__ import annotations

import json
import pickle

import pytest

from creature_farm import CreatureFarmError, EvaluationResult, Evolution, Task, evaluate, genome_count
from creature_farm.compare import same_run

# A small population keeps these tests to a second or two.
SMALL = {"population_size": 8}


@pytest.fixture(scope="module")
def quadbot() -> Task:
    return Task.load("quadbot-stand")


def test_task_loads_by_name_and_describes_itself(quadbot: Task) -> None:
    assert quadbot.name == "quadbot-stand"
    assert quadbot.population > 0 and quadbot.frames > 0 and quadbot.dt > 0
    assert quadbot.input_count > 0 and quadbot.output_count > 0
    assert json.loads(quadbot.neat_config_json())["population_size"] == quadbot.population
    task_json, creature_json, task_file, creature_file = quadbot.source()
    assert task_file == "quadbot-stand.task.json" and creature_file.endswith(".creature.json")
    assert json.loads(task_json)["name"] == "quadbot-stand" and json.loads(creature_json)


def test_unknown_task_raises_the_cli_message() -> None:
    with pytest.raises(CreatureFarmError, match="no built-in task named 'no-such-task'") as e:
        Task.load("no-such-task")
    assert isinstance(e.value, ValueError)


def test_bad_task_text_is_located() -> None:
    _, creature_json, _, _ = Task.load("quadbot-stand").source()
    with pytest.raises(CreatureFarmError, match=r"mine\.task\.json.*1:") as e:
        Task.from_json("{ nope", creature_json, "mine.task.json", "quadbot.creature.json")
    assert "mine.task.json" in str(e.value)


def test_task_pickles_as_its_source(quadbot: Task) -> None:
    again = pickle.loads(pickle.dumps(quadbot))
    assert isinstance(again, Task) and again.source() == quadbot.source()


def test_slices_add_up_to_the_whole(quadbot: Task) -> None:
    evo = Evolution(quadbot, 1, SMALL)
    assert evo.population_size == 8 and genome_count(evo.genomes()) == 8
    seed = evo.evaluation_seed
    whole = evaluate(quadbot, evo.genomes(0, 4), seed)
    parts = [evaluate(quadbot, evo.genomes(0, 1), seed), evaluate(quadbot, evo.genomes(1, 4), seed, 1)]
    joined = EvaluationResult.concat(parts)
    assert [f.hex() for f in joined.fitness] == [f.hex() for f in whole.fitness]
    assert joined == whole and len(whole) == 4
    assert whole.creature_steps > 0 and all(len(b) > 0 for b in whole.behaviours)
    # A task rebuilt from its pickle evaluates the very same bits.
    assert evaluate(pickle.loads(pickle.dumps(quadbot)), evo.genomes(0, 4), seed) == whole


def test_split_generation_equals_step(quadbot: Task) -> None:
    split, stepped = Evolution(quadbot, 3, SMALL), Evolution(quadbot, 3, SMALL)
    for _ in range(2):
        n = split.population_size
        result = [evaluate(quadbot, split.genomes(s, min(s + 3, n)), split.evaluation_seed, s) for s in range(0, n, 3)]
        a = split.advance(result)
        b = stepped.step(threads=2)
        assert a["neat"] == b["neat"] and a["evaluation_seed"] == b["evaluation_seed"]
    assert split.generation == 2
    assert same_run(split.run_file_json(), stepped.run_file_json())
    assert split.best_fitness == stepped.best_fitness


def test_errors_from_the_core(quadbot: Task) -> None:
    evo = Evolution(quadbot, 1, SMALL)
    with pytest.raises(CreatureFarmError, match=r"genome range 5\.\.100 is outside the population of 8"):
        evo.genomes(5, 100)
    with pytest.raises(CreatureFarmError, match="no generation was evaluated"):
        evo.run_file_json()
    with pytest.raises(CreatureFarmError, match="genome list"):
        evaluate(quadbot, b"CFGL junk", 1)
    with pytest.raises(CreatureFarmError, match="magic"):
        genome_count(b"XXXX")
    spider = Task.load("spider-walk")
    with pytest.raises(CreatureFarmError, match="genome 2: the genome has"):
        evaluate(spider, evo.genomes(0, 1), 1, first_index=2)
    with pytest.raises(CreatureFarmError, match="no_such_setting"):
        Evolution(quadbot, 1, {"no_such_setting": 1})
    short = evaluate(quadbot, evo.genomes(0, 3), evo.evaluation_seed)
    with pytest.raises(CreatureFarmError, match="expected 8"):
        evo.advance(short)
    with pytest.raises(OverflowError):
        Evolution(quadbot, -1)


def test_a_checkpoint_resumes_bit_for_bit(quadbot: Task) -> None:
    whole = Evolution(quadbot, 5, SMALL)
    reports = [whole.step() for _ in range(2)]
    first = Evolution(quadbot, 5, SMALL)
    first.step()
    resumed = Evolution.resume(quadbot, first.checkpoint())
    assert resumed.generation == 1 and resumed.seed == 5
    assert resumed.step()["neat"] == reports[1]["neat"]
    assert resumed.genomes() == whole.genomes() and resumed.best_fitness == whole.best_fitness
    with pytest.raises(CreatureFarmError, match="magic"):
        Evolution.resume(quadbot, b"nope")


def test_a_run_file_resumes_bit_for_bit(quadbot: Task) -> None:
    whole = Evolution(quadbot, 6, SMALL)
    for _ in range(3):
        whole.step()
    first = Evolution(quadbot, 6, SMALL)
    for _ in range(2):
        first.step()
    text = first.run_file_json(1.5)
    assert json.loads(text)["version"] == 2
    resumed = Evolution.resume(text)
    assert resumed.generation == 2 and resumed.seed == 6
    assert resumed.task.name == "quadbot-stand"
    resumed.step()
    assert same_run(resumed.run_file_json(), whole.run_file_json())
    assert json.loads(resumed.run_file_json(0.5))["wall_seconds"] == 2.0
    old = json.loads(text)
    old["version"] = 1
    del old["resume"]
    with pytest.raises(CreatureFarmError, match="version 1 run file"):
        Evolution.resume(json.dumps(old))
    with pytest.raises(CreatureFarmError, match=r"run\.json:\d+:\d+"):
        Evolution.resume(text[: len(text) // 2])


def test_a_share_link_opens_with_the_stored_fitness(quadbot: Task) -> None:
    evo = Evolution(quadbot, 2, SMALL)
    with pytest.raises(CreatureFarmError, match="nothing to share"):
        evo.share_link()
    evo.step()
    link = evo.share_link()
    assert 0 < len(link) < 4000 and link.isascii() and "=" not in link


def test_a_champion_seeds_a_run_on_another_task(quadbot: Task) -> None:
    stand = Evolution(quadbot, 3, SMALL)
    for _ in range(2):
        stand.step()
    wave = Task.load("quadbot-wave")
    seeded = Evolution.from_champion(wave, stand.run_file_json(), 4, SMALL)
    assert seeded.task.name == "quadbot-wave" and seeded.generation == 0 and seeded.population_size == 8
    # The same start from the same text and seed; a share link seeds too.
    assert Evolution.from_champion(wave, stand.run_file_json(), 4, SMALL).genomes() == seeded.genomes()
    assert Evolution.from_champion(wave, stand.share_link(), 4, SMALL).population_size == 8
    # The first genome is the champion unchanged, the others mutated copies.
    champion = seeded.genomes(0, 1)
    assert seeded.genomes(1, 2) != champion
    own = evaluate(wave, champion, seeded.evaluation_seed).fitness[0]
    assert seeded.step()["neat"]["best_fitness"] >= own
    with pytest.raises(CreatureFarmError, match="inputs"):
        Evolution.from_champion(Task.load("humanoid-arm"), stand.run_file_json(), 4)
    with pytest.raises(CreatureFarmError, match="the saved champion"):
        Evolution.from_champion(wave, "{not a file", 4)
