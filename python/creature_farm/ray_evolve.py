"""``python -m creature_farm.ray_evolve``: one evolution, evaluated on Ray actors.

The NEAT loop stays on the driver (it is cheap: reproduction of a
generation takes well under a millisecond); each generation's episodes
are spread over Ray actors in contiguous chunks, and the run file is the
one ``npm run evolve`` writes for the same task and seed, bit for bit
(only the measured wall times differ).
"""

from __future__ import annotations

import argparse
import json
import logging
import os
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Sequence

import ray

from . import CreatureFarmError, Evolution, Task
from .ray_pool import EvaluatorPool, Hook, Traffic, default_chunk


@dataclass
class RayRun:
    """A finished run with what it cost."""

    evolution: Evolution
    reports: list[dict[str, Any]]
    traffic: list[Traffic]
    wall_seconds: float
    actors: int
    chunk: int
    replaced_actors: int
    generation_seconds: list[float] = field(default_factory=list)


def generation_line(r: dict[str, Any]) -> str:
    """One line per generation, the layout of ``evolve``'s."""
    n = r["neat"]
    if r["champion_solved"]:
        solved = "yes"
    elif r["solved_count"] > 0:
        solved = f"no ({r['solved_count']} others)"
    else:
        solved = "no"
    broken = f"  broken {r['broken_count']}" if r["broken_count"] else ""
    return (
        f"gen {n['generation']:>4}  best {n['best_fitness']:>10.3f}  mean {n['mean_fitness']:>10.3f}"
        f"  species {n['species_count']:>3}  solved {solved:<12} {r['wall_seconds']:>6.2f} s{broken}"
    )


def run_evolution(
    task: Task,
    generations: int,
    seed: int,
    actors: int,
    chunk: int | None = None,
    overrides: dict[str, Any] | str | None = None,
    until_solved: bool = False,
    hook: Callable[[int], Hook | None] | None = None,
    log: Callable[[str], None] | None = None,
    resume: Evolution | None = None,
) -> RayRun:
    """Runs ``generations`` generations on ``actors`` actors (Ray must be up).

    ``hook(generation)`` may return a callback run once that generation's
    first chunks are out (tests kill an actor there). ``resume`` continues
    that run (from :meth:`Evolution.resume`) instead of starting one; its
    ``seed`` and ``overrides`` are its own, ``task`` must be its task.
    """
    evolution = resume if resume is not None else Evolution(task, seed, overrides)
    size = chunk or default_chunk(evolution.population_size, actors)
    pool = EvaluatorPool(task, actors)
    reports: list[dict[str, Any]] = []
    traffic: list[Traffic] = []
    seconds: list[float] = []
    started = time.perf_counter()
    for _ in range(generations):
        t0 = time.perf_counter()
        on_submitted = hook(evolution.generation) if hook else None
        result, moved = pool.evaluate_generation(evolution, size, on_submitted)
        wall = time.perf_counter() - t0
        report = evolution.advance(result, wall)
        seconds.append(time.perf_counter() - t0)
        reports.append(report)
        traffic.append(moved)
        if log:
            log(generation_line(report))
        if until_solved and report["champion_solved"]:
            break
    return RayRun(
        evolution=evolution,
        reports=reports,
        traffic=traffic,
        wall_seconds=time.perf_counter() - started,
        actors=actors,
        chunk=size,
        replaced_actors=pool.replaced,
        generation_seconds=seconds,
    )


def start_ray(address: str | None, cpus: int | None) -> None:
    """Joins the cluster at ``address``, or starts a local Ray with ``cpus`` CPUs."""
    if ray.is_initialized():
        return
    if address:
        ray.init(address=address, logging_level=logging.WARNING)
    else:
        ray.init(
            num_cpus=cpus or os.cpu_count() or 1,
            include_dashboard=False,
            logging_level=logging.WARNING,
        )


def cluster_cpus() -> int:
    """CPUs of the whole cluster (every node)."""
    resources: dict[str, float] = ray.cluster_resources()  # type: ignore[no-untyped-call]
    return max(1, int(resources.get("CPU", 1)))


def parse_args(argv: Sequence[str] | None) -> argparse.Namespace:
    p = argparse.ArgumentParser(
        prog="python -m creature_farm.ray_evolve",
        description="Evolves a creature controller with NEAT, evaluating each generation on Ray actors.",
    )
    p.add_argument("--task", help="built-in task name or a .task.json path")
    p.add_argument(
        "--resume",
        metavar="FILE.run.json",
        help="continue a version 2 run file from its last generation (its task, seed, evaluator and overrides)",
    )
    p.add_argument("--generations", type=int, default=60, help="generations to run at most (default 60)")
    p.add_argument("--seed", type=int, default=1, help="run seed (default 1)")
    p.add_argument("--address", help="Ray cluster to join (`auto`, or host:port); default: start a local Ray")
    p.add_argument("--actors", type=int, help="evaluator actors (default: one per CPU of the cluster)")
    p.add_argument("--chunk", type=int, help="genomes per chunk (default: about 4 chunks per actor)")
    p.add_argument("--overrides", help="NEAT overrides as a JSON object, e.g. '{\"weight_mutation_rate\": 0.9}'")
    p.add_argument("--until-solved", action="store_true", help="stop at the first solved generation")
    p.add_argument("--out", help="run file (default runs/<task>-seed<seed>.run.json)")
    args = p.parse_args(argv)
    if (args.task is None) == (args.resume is None):
        p.error("give --task or --resume FILE (not both)")
    if args.resume and args.overrides:
        p.error("--overrides cannot change a resumed run (the file keeps its own)")
    if args.generations < 1:
        p.error("--generations must be at least 1")
    check_cluster_args(p, args)
    return args


def check_cluster_args(p: argparse.ArgumentParser, args: argparse.Namespace) -> None:
    """The checks every Ray driver makes of ``--seed``, ``--actors`` and ``--chunk``."""
    if args.seed < 0:
        p.error("--seed must be a whole number >= 0")
    if args.actors is not None and args.actors < 1:
        p.error("--actors must be at least 1")
    if args.chunk is not None and args.chunk < 1:
        p.error("--chunk must be at least 1")


def main(argv: Sequence[str] | None = None) -> int:
    args = parse_args(argv)
    try:
        return _main(args)
    except CreatureFarmError as e:
        print(f"ray_evolve: {e}", file=sys.stderr)
        return 1


def _main(args: argparse.Namespace) -> int:
    resumed: Evolution | None = None
    if args.resume:
        try:
            text = Path(args.resume).read_text(encoding="utf-8")
        except OSError as e:
            print(f"ray_evolve: cannot read {args.resume}: {e}", file=sys.stderr)
            return 1
        resumed = Evolution.resume(text)
        task, seed = resumed.task, resumed.seed
        print(f"continuing {args.resume}: generation {resumed.generation}")
    else:
        task, seed = Task.load(args.task), args.seed
        Evolution(task, seed, args.overrides)  # bad overrides fail before Ray starts
    start_ray(args.address, args.actors)
    actors = args.actors or cluster_cpus()
    population = resumed.population_size if resumed else task.population
    print(
        f"task {task.name}: population {population}, {task.frames} frames per episode, "
        f"seed {seed}, {actors} Ray actor(s), Ray {ray.__version__}"
    )
    run = run_evolution(
        task, args.generations, seed, actors, args.chunk, args.overrides, args.until_solved, log=print, resume=resumed
    )
    out = Path(args.out or f"runs/{task.name}-seed{seed}.run.json")
    run.evolution.write_run_file(out, run.wall_seconds)
    solved = run.evolution.first_solved_generation
    print("not solved" if solved is None else f"solved in generation {solved}", f"({run.wall_seconds:.1f} s)")
    print(f"run written to {out}")
    mean_bytes = sum(t.total_bytes for t in run.traffic) / len(run.traffic)
    print(
        json.dumps(
            {
                "task": task.name,
                "seed": seed,
                "generations": len(run.reports),
                "actors": actors,
                "chunk": run.chunk,
                "first_solved_generation": solved,
                "best_fitness": run.evolution.best_fitness,
                "wall_seconds": round(run.wall_seconds, 3),
                "bytes_per_generation": round(mean_bytes),
                "replaced_actors": run.replaced_actors,
                "run_file": str(out),
            }
        )
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
