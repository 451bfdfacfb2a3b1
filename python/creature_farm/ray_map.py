"""``python -m creature_farm.ray_map``: a variety map, its batches evaluated on Ray actors.

The archive stays on the driver (placing a batch and breeding the next takes
well under a millisecond); each iteration's batch is spread over Ray actors
in contiguous chunks, as :mod:`creature_farm.ray_evolve` spreads a
generation, and the actors also return each genome's values on the map's
axes. The map file is the one ``npm run map`` writes for the same task and
seed, bit for bit (docs/variety.md).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Sequence

from . import CreatureFarmError, Map, Task
from .ray_evolve import check_cluster_args, cluster_cpus, start_ray
from .ray_pool import EvaluatorPool, Traffic, default_chunk


@dataclass
class RayMap:
    """A finished map run with what it cost."""

    map: Map
    figures: list[dict[str, Any]]
    traffic: list[Traffic]
    wall_seconds: float
    actors: int
    chunk: int


def iteration_line(f: dict[str, Any]) -> str:
    """One line per iteration, the layout of ``npm run map``'s."""
    best = "–" if f["best_fitness"] is None else f"{f['best_fitness']:.3f}"
    return (
        f"iteration {f['iteration']:>4}  evaluations {f['evaluations']:>7}  placed {f['placed']:>3}"
        f"  coverage {100 * f['coverage']:5.1f}%  qd {f['qd_score']:10.2f}"
        f"  solved cells {f['solved_cells']:>4}  distinct solved {f['distinct_solved']:>3}  best {best}"
    )


def run_map(
    the_map: Map,
    evaluations: int,
    actors: int,
    chunk: int | None = None,
    log: Callable[[str], None] | None = None,
) -> RayMap:
    """Evaluates ``evaluations`` more genomes (whole batches) on ``actors`` actors (Ray must be up)."""
    size = chunk or default_chunk(the_map.population_size, actors)
    pool = EvaluatorPool(the_map.task, actors, grid_json=the_map.grid_json())
    figures: list[dict[str, Any]] = []
    traffic: list[Traffic] = []
    target = the_map.evaluations + evaluations
    started = time.perf_counter()
    while the_map.evaluations < target:
        result, moved = pool.evaluate_generation(the_map, size)
        f = the_map.advance(result)
        figures.append(f)
        traffic.append(moved)
        if log:
            log(iteration_line(f))
    return RayMap(the_map, figures, traffic, time.perf_counter() - started, actors, size)


def parse_args(argv: Sequence[str] | None) -> argparse.Namespace:
    p = argparse.ArgumentParser(
        prog="python -m creature_farm.ray_map",
        description="Fills a variety map (MAP-Elites over NEAT genomes), evaluating each batch on Ray actors.",
    )
    p.add_argument("--task", help="built-in task name or a .task.json path")
    p.add_argument("--resume", metavar="FILE.map.json", help="continue a map file")
    p.add_argument("--evaluations", type=int, default=10_000, help="genomes to evaluate (with --resume: more)")
    p.add_argument("--seed", type=int, default=1, help="run seed (default 1)")
    p.add_argument("--grid", help="the grid, a JSON object like a task file's `variety` section")
    p.add_argument("--address", help="Ray cluster to join (`auto`, or host:port); default: start a local Ray")
    p.add_argument("--actors", type=int, help="evaluator actors (default: one per CPU of the cluster)")
    p.add_argument("--chunk", type=int, help="genomes per chunk (default: about 4 chunks per actor)")
    p.add_argument("--out", help="map file (default runs/<task>-seed<seed>.map.json)")
    args = p.parse_args(argv)
    if (args.task is None) == (args.resume is None):
        p.error("give --task or --resume FILE (not both)")
    if args.resume and args.grid:
        p.error("--grid cannot change a resumed map (the file keeps its own)")
    if args.evaluations < 1:
        p.error("--evaluations must be at least 1")
    check_cluster_args(p, args)
    return args


def main(argv: Sequence[str] | None = None) -> int:
    args = parse_args(argv)
    try:
        return _main(args)
    except CreatureFarmError as e:
        print(f"ray_map: {e}", file=sys.stderr)
        return 1


def _main(args: argparse.Namespace) -> int:
    if args.resume:
        try:
            text = Path(args.resume).read_text(encoding="utf-8")
        except OSError as e:
            print(f"ray_map: cannot read {args.resume}: {e}", file=sys.stderr)
            return 1
        the_map = Map.resume(text)
        seed = json.loads(text)["seed"]
        print(f"continuing {args.resume}: iteration {the_map.iteration}, {the_map.evaluations} evaluations")
    else:
        seed = args.seed
        the_map = Map(Task.load(args.task), seed, grid=args.grid)  # a bad grid fails before Ray starts
    start_ray(args.address, args.actors)
    actors = args.actors or cluster_cpus()
    task = the_map.task
    print(f"map of {task.name}: batches of {the_map.population_size}, seed {seed}, {actors} Ray actor(s)")
    run = run_map(the_map, args.evaluations, actors, args.chunk, log=print)
    out = Path(args.out or f"runs/{task.name}-seed{seed}.map.json")
    the_map.write_map_file(out)
    last = run.figures[-1]
    print(f"map written to {out}")
    print(
        json.dumps(
            {
                "task": task.name,
                "seed": seed,
                "evaluations": the_map.evaluations,
                "actors": actors,
                "chunk": run.chunk,
                "coverage": last["coverage"],
                "qd_score": last["qd_score"],
                "solved_cells": last["solved_cells"],
                "distinct_solved": last["distinct_solved"],
                "wall_seconds": round(run.wall_seconds, 3),
                "map_file": str(out),
            }
        )
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
