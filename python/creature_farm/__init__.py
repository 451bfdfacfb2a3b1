"""Creature Farm's native core from Python: tasks, evaluation, evolution, run files.

A thin typed layer over the Rust extension ``creature_farm._core``; nothing
is computed here. The split is the one the browser's helper workers use:
the driver owns an :class:`Evolution` and hands contiguous slices of its
generation, as binary genome lists (``bytes``), to :func:`evaluate`
anywhere (a Ray actor, another machine); the slices' results go back to
:meth:`Evolution.advance` in genome order. Evaluation is a pure function of
(task, genome, seed), so the run is bit-identical to ``npm run evolve``
with the same task and seed however the slices were spread.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Sequence, overload

from . import _core
from ._core import CreatureFarmError, Task, genome_count

__all__ = [
    "CreatureFarmError",
    "EvaluationResult",
    "Evolution",
    "Map",
    "Task",
    "evaluate",
    "genome_count",
]

#: Flag bits of an evaluation (``EvaluationResult.flags``), as in the core.
SOLVED = 1
BROKEN = 2
ENDED_EARLY = 4
SCORE_NON_FINITE = 8


@dataclass(frozen=True)
class EvaluationResult:
    """Raw scores of a contiguous slice of a generation, one entry per genome.

    ``fitness`` is the evaluator's total before the broken-creature penalty
    (the driver's ``advance`` applies it, which needs ``flags``); the
    behaviour descriptors end up in the run file's species champions;
    ``values`` are each genome's values on a map's axes (evaluated with a
    grid, for :class:`Map`; empty otherwise).
    """

    fitness: list[float]
    flags: bytes
    behaviours: list[list[float]]
    creature_steps: int
    values: list[list[float]] = field(default_factory=list)

    def __len__(self) -> int:
        return len(self.fitness)

    @property
    def solved_count(self) -> int:
        return sum(1 for f in self.flags if f & SOLVED)

    @property
    def broken_count(self) -> int:
        return sum(1 for f in self.flags if f & BROKEN)

    @staticmethod
    def concat(parts: Sequence[EvaluationResult]) -> EvaluationResult:
        """The slices joined in the order given (chunk order = genome order)."""
        fitness: list[float] = []
        flags = bytearray()
        behaviours: list[list[float]] = []
        values: list[list[float]] = []
        steps = 0
        for p in parts:
            fitness.extend(p.fitness)
            flags.extend(p.flags)
            behaviours.extend(p.behaviours)
            values.extend(p.values)
            steps += p.creature_steps
        return EvaluationResult(fitness, bytes(flags), behaviours, steps, values)


def evaluate(
    task: Task, genomes: bytes, seed: int, first_index: int = 0, grid_json: str | None = None
) -> EvaluationResult:
    """Evaluates a binary genome list with episode seed ``seed`` on this thread.

    ``first_index`` only names genomes in errors (their index in the generation);
    with ``grid_json`` (:meth:`Map.grid_json`) each genome's values on the map's
    axes come back too.
    """
    fitness, flags, behaviours, steps, values = _core.evaluate(task, genomes, seed, first_index, grid_json)
    return EvaluationResult(fitness, flags, behaviours, steps, values)


class Map:
    """A quality-diversity map (MAP-Elites over NEAT genomes, as ``npm run map``).

    The archive stays on the driver; each iteration's batch goes out as
    binary genome lists to :func:`evaluate` with :meth:`grid_json`, and the
    results come back to :meth:`advance` in genome order, so the map file is
    the one ``npm run map`` writes for the same task and seed, bit for bit.
    ``grid`` is a task file's ``variety`` section (dict or JSON text; default:
    the task's, or duty factor × body height).
    """

    def __init__(
        self,
        task: Task,
        seed: int,
        overrides: dict[str, Any] | str | None = None,
        grid: dict[str, Any] | str | None = None,
    ) -> None:
        text = overrides if isinstance(overrides, str) else json.dumps(overrides) if overrides else ""
        grid_text = grid if isinstance(grid, str) else json.dumps(grid) if grid else ""
        self.task = task
        self._map = _core.Map(task, seed, text, grid_text)

    @classmethod
    def resume(cls, map_file_text: str) -> Map:
        """Continues a map file bit for bit (its task, grid, seed and archive)."""
        native, task = _core.Map.from_map_file(map_file_text)
        m = cls.__new__(cls)
        m.task = task
        m._map = native
        return m

    def grid_json(self) -> str:
        """The grid as JSON, for :func:`evaluate` (``grid_json=``)."""
        return self._map.grid_json()

    @property
    def iteration(self) -> int:
        return self._map.iteration

    @property
    def evaluations(self) -> int:
        return self._map.evaluations

    @property
    def evaluation_seed(self) -> int:
        return self._map.evaluation_seed

    @property
    def population_size(self) -> int:
        """Genomes in the batch awaiting evaluation (the name a pool reads)."""
        return self._map.batch_size

    def genomes(self, start: int = 0, end: int | None = None) -> bytes:
        """Genomes ``start..end`` of the batch as a binary genome list."""
        return self._map.genomes(start, end)

    def advance(self, result: EvaluationResult | Sequence[EvaluationResult]) -> dict[str, Any]:
        """Places the whole batch's results (one, or slices in order, with
        values); returns the iteration's figures (the map file's ``history`` entry)."""
        whole = result if isinstance(result, EvaluationResult) else EvaluationResult.concat(result)
        figures: dict[str, Any] = json.loads(
            self._map.advance(whole.fitness, whole.flags, whole.values, whole.creature_steps)
        )
        return figures

    def step(self, threads: int = 1) -> dict[str, Any]:
        """Evaluates and advances one iteration in this process."""
        figures: dict[str, Any] = json.loads(self._map.step(threads))
        return figures

    def map_file_json(self) -> str:
        """The map file ``npm run map`` writes (JSON text; :meth:`resume` continues it)."""
        return self._map.map_file_json()

    def write_map_file(self, path: str | Path) -> Path:
        """Writes the map file (creating folders); returns its path."""
        out = Path(path)
        out.parent.mkdir(parents=True, exist_ok=True)
        out.write_text(self.map_file_json(), encoding="utf-8")
        return out


class Evolution:
    """One evolution run: NEAT population, solved record, history.

    ``overrides`` is a dict (or JSON text) of NEAT settings on top of the
    task's, as the playground's parameter panel sends them.
    """

    def __init__(self, task: Task, seed: int, overrides: dict[str, Any] | str | None = None) -> None:
        text = overrides if isinstance(overrides, str) else json.dumps(overrides) if overrides else ""
        self.task = task
        self._run = _core.Evolution(task, seed, text)

    @overload
    @classmethod
    def resume(cls, run_file_text: str) -> Evolution: ...

    @overload
    @classmethod
    def resume(cls, run_file_text: Task, checkpoint: bytes) -> Evolution: ...

    @classmethod
    def resume(cls, run_file_text: str | Task, checkpoint: bytes | None = None) -> Evolution:
        """Continues a run bit for bit: from a version 2 run file's text (written
        by ``npm run evolve``, the browser's *Download run* or
        :meth:`write_run_file`; its task is the file's own, its statistics stay
        the run's history), or from :meth:`checkpoint` bytes on the same task.
        """
        evolution = cls.__new__(cls)
        if isinstance(run_file_text, str):
            if checkpoint is not None:
                raise TypeError("resume(run_file_text) takes no checkpoint")
            evolution._run, evolution.task = _core.Evolution.from_run_file(run_file_text)
        else:
            if checkpoint is None:
                raise TypeError("resume(task, checkpoint) needs the checkpoint bytes")
            evolution.task = run_file_text
            evolution._run = _core.Evolution.resume(run_file_text, checkpoint)
        return evolution

    @classmethod
    def from_champion(cls, task: Task, saved: str, seed: int, overrides: dict[str, Any] | str | None = None) -> Evolution:
        """A new run on ``task`` whose first population is a saved champion plus
        mutated copies of it (``npm run evolve -- --from``, the page's *Evolve
        from this*): ``saved`` is the text of a run file, a genome file or a
        share link. The task may be another one than the champion's (a
        quadbot-stand champion goes on to quadbot-wave) as long as the input
        and output counts fit; the error says what does not.
        """
        text = overrides if isinstance(overrides, str) else json.dumps(overrides) if overrides else ""
        evolution = cls.__new__(cls)
        evolution.task = task
        evolution._run = _core.Evolution.from_champion(task, saved, seed, text)
        return evolution

    def checkpoint(self) -> bytes:
        """The run as bytes (the playground's checkpoint format), for :meth:`resume`."""
        return self._run.checkpoint()

    @property
    def seed(self) -> int:
        return self._run.seed

    @property
    def generation(self) -> int:
        """The generation awaiting evaluation."""
        return self._run.generation

    @property
    def evaluation_seed(self) -> int:
        """The episode seed every genome of this generation is evaluated with."""
        return self._run.evaluation_seed

    @property
    def population_size(self) -> int:
        return self._run.population_size

    @property
    def first_solved_generation(self) -> int | None:
        return self._run.first_solved_generation

    @property
    def best_fitness(self) -> float | None:
        """The run's best fitness so far (after the broken-creature penalty)."""
        return self._run.best_fitness

    def genomes(self, start: int = 0, end: int | None = None) -> bytes:
        """Genomes ``start..end`` of the current generation as a binary genome list."""
        return self._run.genomes(start, end)

    def advance(
        self, result: EvaluationResult | Sequence[EvaluationResult], wall_seconds: float = 0.0
    ) -> dict[str, Any]:
        """Advances with the whole generation's results (one, or slices in order).

        Returns the generation report (the run file's ``statistics`` entry).
        """
        whole = result if isinstance(result, EvaluationResult) else EvaluationResult.concat(result)
        text = self._run.advance(
            whole.fitness, whole.flags, whole.behaviours, whole.creature_steps, wall_seconds
        )
        report: dict[str, Any] = json.loads(text)
        return report

    def step(self, threads: int = 1) -> dict[str, Any]:
        """Evaluates and advances one generation in this process."""
        report: dict[str, Any] = json.loads(self._run.step(threads))
        return report

    def run_file_json(self, wall_seconds: float = 0.0) -> str:
        """The run file ``evolve`` writes for this run (JSON text, version 2:
        :meth:`resume` continues it); ``wall_seconds`` adds to a continued
        file's wall time."""
        return self._run.run_file_json(wall_seconds)

    def share_link(self) -> str:
        """The share link payload of the last generation's champion: open it as
        ``<page>/#/play?c=<payload>``; the page replays it and checks its fitness."""
        return self._run.share_link(self.task)

    def write_run_file(self, path: str | Path, wall_seconds: float = 0.0) -> Path:
        """Writes the run file (creating folders); returns its path."""
        out = Path(path)
        out.parent.mkdir(parents=True, exist_ok=True)
        out.write_text(self.run_file_json(wall_seconds), encoding="utf-8")
        return out
