"""Ray actors that evaluate a generation in contiguous chunks, in chunk order.

Each actor loads the task once (from its files' text, so nothing but the
driver needs the repository) and then only receives binary genome lists
and an episode seed. Results are placed by chunk index, never by arrival,
so the generation's scores are the same whatever the number of actors, the
chunk size or which actor finished first. An actor that dies mid-generation
is replaced by a fresh one and its unfinished chunks run again; since
evaluation is pure, the re-run gives the same bits.
"""

from __future__ import annotations

import math
import os
import pickle
from collections import deque
from dataclasses import dataclass
from typing import Any, Callable

import ray
from ray.exceptions import RayActorError

from . import EvaluationResult, Evolution, Map, Task, evaluate


@ray.remote(num_cpus=1, max_restarts=0)
class EvaluatorActor:
    """One CPU's evaluator: holds the loaded task, evaluates genome lists."""

    def __init__(self, source: tuple[str, str, str, str], grid_json: str | None = None) -> None:
        self._task = Task.from_json(*source)
        self._grid = grid_json

    def ready(self) -> int:
        """The worker's process id, once the task is loaded."""
        return os.getpid()

    def evaluate(self, genomes: bytes, seed: int, first_index: int) -> EvaluationResult:
        return evaluate(self._task, genomes, seed, first_index, self._grid)


@dataclass
class Traffic:
    """Payload bytes one generation moved between the driver and the actors.

    ``sent_bytes`` are the genome lists, ``received_bytes`` the pickled
    results; Ray's own framing (task specs, a few hundred bytes per call) is
    not counted.
    """

    sent_bytes: int = 0
    received_bytes: int = 0
    chunks: int = 0
    retried_chunks: int = 0

    @property
    def total_bytes(self) -> int:
        return self.sent_bytes + self.received_bytes


def chunk_ranges(n: int, chunk: int) -> list[tuple[int, int]]:
    """``[0, n)`` cut into contiguous ranges of ``chunk`` genomes (the last shorter)."""
    if chunk < 1:
        raise ValueError(f"chunk must be at least 1, got {chunk}")
    return [(s, min(s + chunk, n)) for s in range(0, n, chunk)]


def default_chunk(population: int, actors: int) -> int:
    """About four chunks per actor: small enough to balance episodes that end
    early and to lose little work when an actor dies, large enough that the
    per-call cost (about a millisecond) stays negligible."""
    return max(1, math.ceil(population / (max(1, actors) * 4)))


Hook = Callable[["EvaluatorPool"], None]


class EvaluatorPool:
    """``actors`` Ray actors for one task; up to ``depth`` chunks queued per actor.

    With ``grid_json`` (a :class:`Map`'s grid) the actors also return each
    genome's values on the map's axes.
    """

    def __init__(self, task: Task, actors: int, depth: int = 2, grid_json: str | None = None) -> None:
        if actors < 1:
            raise ValueError(f"actors must be at least 1, got {actors}")
        self._source = task.source()
        self._grid = grid_json
        self._depth = max(1, depth)
        self._actors: list[Any] = [self._spawn() for _ in range(actors)]
        self._incarnation = [0] * actors
        #: Actors replaced after dying.
        self.replaced = 0
        # A task that does not load fails here, once, not in every chunk.
        ray.get([a.ready.remote() for a in self._actors])

    def _spawn(self) -> Any:
        return EvaluatorActor.remote(self._source, self._grid)  # type: ignore[attr-defined]

    @property
    def size(self) -> int:
        return len(self._actors)

    def actors(self) -> list[Any]:
        """The current actor handles (a test kills one of them)."""
        return list(self._actors)

    def _replace(self, slot: int, incarnation: int) -> None:
        if self._incarnation[slot] != incarnation:
            return  # already replaced for an earlier failed chunk
        try:
            ray.kill(self._actors[slot])
        except Exception:  # noqa: BLE001 - it is dead or dying either way
            pass
        self._actors[slot] = self._spawn()
        self._incarnation[slot] += 1
        self.replaced += 1

    def evaluate_generation(
        self, evolution: Evolution | Map, chunk: int, on_submitted: Hook | None = None
    ) -> tuple[EvaluationResult, Traffic]:
        """Scores of the generation (or a map's batch) awaiting evaluation, in genome order.

        ``on_submitted`` runs once, right after the first chunks were handed
        out (the killed-actor test uses it).
        """
        seed = evolution.evaluation_seed
        ranges = chunk_ranges(evolution.population_size, chunk)
        payloads = [evolution.genomes(s, e) for s, e in ranges]
        results: list[EvaluationResult | None] = [None] * len(ranges)
        todo = deque(range(len(ranges)))
        # ref -> (chunk index, actor slot, that slot's incarnation)
        in_flight: dict[Any, tuple[int, int, int]] = {}
        traffic = Traffic(chunks=len(ranges))
        hooked = on_submitted is None
        while todo or in_flight:
            self._hand_out(todo, in_flight, payloads, ranges, seed, traffic)
            if not hooked and on_submitted is not None:
                hooked = True
                on_submitted(self)
            ready, _ = ray.wait(list(in_flight), num_returns=1)
            for ref in ready:
                index, slot, incarnation = in_flight.pop(ref)
                try:
                    result: EvaluationResult = ray.get(ref)
                except RayActorError:
                    self._replace(slot, incarnation)
                    todo.appendleft(index)
                    traffic.retried_chunks += 1
                    continue
                results[index] = result
                traffic.received_bytes += len(pickle.dumps(result, protocol=5))
        done = [r for r in results if r is not None]
        if len(done) != len(results):  # unreachable: the loop ends with every chunk done
            raise RuntimeError("a chunk has no result")
        return EvaluationResult.concat(done), traffic

    def _hand_out(
        self,
        todo: deque[int],
        in_flight: dict[Any, tuple[int, int, int]],
        payloads: list[bytes],
        ranges: list[tuple[int, int]],
        seed: int,
        traffic: Traffic,
    ) -> None:
        load = [0] * len(self._actors)
        for _, slot, incarnation in in_flight.values():
            if self._incarnation[slot] == incarnation:
                load[slot] += 1
        while todo:
            slot = min(range(len(load)), key=lambda s: load[s])
            if load[slot] >= self._depth:
                return
            index = todo.popleft()
            ref = self._actors[slot].evaluate.remote(payloads[index], seed, ranges[index][0])
            in_flight[ref] = (index, slot, self._incarnation[slot])
            traffic.sent_bytes += len(payloads[index])
            load[slot] += 1
