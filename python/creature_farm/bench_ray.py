"""``npm run bench:ray``: Ray against the native CLI on the same generations.

Measures ``spider-walk`` (84 creatures x 10 s) for a few generations:
native ``evolve --threads 2``, then Ray with 1 and 2 actors on a local Ray
of 2 CPUs, checking that all three run files hold the same run bit for
bit; the payload bytes per generation; and a small sweep's runs per
minute. Prints one JSON object as its last line.

Seconds per generation are means over the generations, each from the
start of its evaluation to the end of its reproduction (what ``evolve``
reports as a generation's ``wall_seconds``); with ``--repeat N`` each figure
is the best of N rounds, the three setups measured in turn within a round,
so that load from other work on the machine hurts them alike.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import resource
import sys
import tempfile
import time
from pathlib import Path
from statistics import mean
from typing import Any, Sequence

import ray

from . import Evolution, Task, evaluate, native
from .compare import same_run
from .ray_evolve import run_evolution, start_ray
from .ray_sweep import run_sweep


def measure(task: Task, args: argparse.Namespace, tmp: Path) -> tuple[float, list[float], bool, int]:
    """One round: native seconds per generation, Ray's with 1 and 2 actors,
    whether all three runs are the same run, and Ray's bytes per generation."""
    native_json = native.evolve(args.task, args.generations, args.seed, tmp / "native.run.json", threads=2)
    native_seconds = mean(g["wall_seconds"] for g in json.loads(native_json)["statistics"])
    print(f"native, evolve --threads 2: {native_seconds:.3f} s per generation")
    seconds: list[float] = []
    identical = True
    moved = 0
    for actors in (1, 2):
        run = run_evolution(task, args.generations, args.seed, actors)
        seconds.append(mean(run.generation_seconds))
        same = same_run(run.evolution.run_file_json(run.wall_seconds), native_json)
        identical = identical and same
        moved = round(mean(t.total_bytes for t in run.traffic))
        print(
            f"ray, {actors} actor(s), chunk {run.chunk}: {seconds[-1]:.3f} s per generation, "
            f"{moved} bytes per generation, identical to native: {same}"
        )
    return native_seconds, seconds, identical, moved


def cpu_ratio(task: Task, args: argparse.Namespace, tmp: Path) -> float:
    """CPU seconds of generation 0 evaluated by the bindings in this process
    over those of ``evolve --threads 1`` for the same generation (whole
    process: loading and reproduction too). CPU time, unlike wall time, is
    barely moved by other work on the machine, so this says whether an
    actor evaluates as fast as the native CLI even when the machine is busy."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    native.evolve(args.task, 1, args.seed, tmp / "native-1.run.json", threads=1)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    native_cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    evolution = Evolution(task, args.seed)
    t0 = time.process_time()
    evaluate(task, evolution.genomes(), evolution.evaluation_seed)
    ours = time.process_time() - t0
    print(f"CPU seconds of generation 0: bindings {ours:.3f}, native evolve --threads 1 {native_cpu:.3f}")
    return ours / native_cpu


def main(argv: Sequence[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m creature_farm.bench_ray", description=__doc__)
    p.add_argument("--task", default="spider-walk")
    p.add_argument("--generations", type=int, default=3)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--repeat", type=int, default=1, help="rounds; each figure is the best round's (default 1)")
    p.add_argument("--sweep-seeds", type=int, default=4, help="runs in the sweep measurement (default 4)")
    p.add_argument("--sweep-generations", type=int, default=1)
    args = p.parse_args(argv)
    tmp = Path(tempfile.mkdtemp(prefix="bench-ray-"))
    print(f"{args.task}, {args.generations} generations, seed {args.seed}, {args.repeat} round(s)")
    start_ray(None, 2)
    task = Task.load(args.task)
    rounds = [measure(task, args, tmp) for _ in range(max(1, args.repeat))]
    ratio = cpu_ratio(task, args, tmp)
    native_seconds = min(r[0] for r in rounds)
    seconds = [min(r[1][i] for r in rounds) for i in range(2)]
    identical = all(r[2] for r in rounds)
    bytes_per_generation = rounds[-1][3]

    seeds = list(range(1, args.sweep_seeds + 1))
    t0 = time.perf_counter()
    run_sweep([args.task], seeds, args.sweep_generations, tmp / "sweep")
    sweep_seconds = time.perf_counter() - t0
    runs_per_minute = len(seeds) / sweep_seconds * 60
    print(
        f"sweep: {len(seeds)} runs x {args.sweep_generations} generation(s) in {sweep_seconds:.1f} s "
        f"= {runs_per_minute:.2f} runs per minute"
    )
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else None

    figures: dict[str, Any] = {
        "ray_version": ray.__version__,
        "identical_to_native": identical,
        "actors": [1, 2],
        "seconds_per_generation": [round(s, 3) for s in seconds],
        "speedup_2_actors": round(seconds[0] / seconds[1], 3),
        "overhead_vs_native_threads": round(seconds[1] / native_seconds - 1, 3),
        "bytes_per_generation": bytes_per_generation,
        "sweep_runs_per_minute": round(runs_per_minute, 2),
        "details": {
            "task": args.task,
            "generations": args.generations,
            "seed": args.seed,
            "rounds": len(rounds),
            "evaluator_cpu_seconds_vs_native": round(ratio, 3),
            "native_threads_2_seconds_per_generation": round(native_seconds, 3),
            "sweep": f"{len(seeds)} seeds x {args.sweep_generations} generation(s), 2 CPUs",
            "machine": f"{platform.machine()}, {os.cpu_count()} cores, Python {platform.python_version()}",
            "load_average_1min_at_end": None if load is None else round(load, 2),
        },
    }
    ray.shutdown()
    print(json.dumps(figures))
    return 0 if identical else 1


if __name__ == "__main__":
    sys.exit(main())
