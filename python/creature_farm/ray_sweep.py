"""``python -m creature_farm.ray_sweep``: many whole evolutions as Ray tasks.

One Ray task per (task, seed), each a complete run on one CPU (the same
generations ``evolve --threads 1`` would run), so a sweep over a hundred
seeds fills every core of every node without any coordination; Ray
retries a run whose worker died. The driver writes each run file as it
arrives, then a summary table as CSV and JSON.
"""

from __future__ import annotations

import argparse
import csv
import json
import sys
import time
from pathlib import Path
from typing import Any, Sequence

import ray

from . import CreatureFarmError, Evolution, Task
from .ray_evolve import cluster_cpus, start_ray

#: Columns of the summary table.
COLUMNS = ["task", "seed", "solved", "first_solved_generation", "best_fitness", "generations", "wall_seconds"]


def parse_seeds(text: str) -> list[int]:
    """``1-100``, ``1,5,9`` or a mix (``1-3,10``); in order, without repeats."""
    seeds: list[int] = []
    for part in text.split(","):
        part = part.strip()
        if not part:
            continue
        lo, dash, hi = part.partition("-")
        try:
            first, last = (int(lo), int(hi)) if dash else (int(part), int(part))
        except ValueError:
            raise ValueError(f"seeds are whole numbers or ranges like 1-100, got `{part}`") from None
        if first < 0 or last < first:
            raise ValueError(f"bad seed range `{part}`")
        seeds.extend(s for s in range(first, last + 1) if s not in seeds)
    if not seeds:
        raise ValueError("no seeds given")
    return seeds


@ray.remote(num_cpus=1)
def evolve_one(
    source: tuple[str, str, str, str], seed: int, generations: int, overrides: str, until_solved: bool
) -> dict[str, Any]:
    """One whole run in this worker; returns its summary row and run file."""
    task = Task.from_json(*source)
    evolution = Evolution(task, seed, overrides)
    started = time.perf_counter()
    for _ in range(generations):
        report = evolution.step(threads=1)
        if until_solved and report["champion_solved"]:
            break
    wall = time.perf_counter() - started
    first = evolution.first_solved_generation
    return {
        "task": task.name,
        "seed": seed,
        "solved": first is not None,
        "first_solved_generation": first,
        "best_fitness": evolution.best_fitness,
        "generations": evolution.generation,
        "wall_seconds": round(wall, 3),
        "run_json": evolution.run_file_json(wall),
    }


def run_sweep(
    tasks: Sequence[str],
    seeds: Sequence[int],
    generations: int,
    out: Path,
    overrides: str = "",
    until_solved: bool = False,
    log: Any = None,
) -> list[dict[str, Any]]:
    """Runs every (task, seed) on Ray (which must be up); writes the files; returns the rows."""
    loaded = {name: Task.load(name) for name in tasks}
    out.mkdir(parents=True, exist_ok=True)
    pending = {
        evolve_one.remote(loaded[name].source(), seed, generations, overrides, until_solved): (name, seed)
        for name in tasks
        for seed in seeds
    }
    rows: list[dict[str, Any]] = []
    while pending:
        ready, _ = ray.wait(list(pending), num_returns=1)
        for ref in ready:
            pending.pop(ref)
            row = ray.get(ref)
            run_json = row.pop("run_json")
            (out / f"{row['task']}-seed{row['seed']}.run.json").write_text(run_json, encoding="utf-8")
            rows.append(row)
            if log:
                solved = row["first_solved_generation"]
                log(
                    f"{row['task']} seed {row['seed']}: "
                    + ("not solved" if solved is None else f"solved at generation {solved}")
                    + f", best {row['best_fitness']:.3f} ({row['wall_seconds']:.1f} s; {len(pending)} to go)"
                )
    order = {name: i for i, name in enumerate(tasks)}
    rows.sort(key=lambda r: (order[r["task"]], r["seed"]))
    write_summary(rows, out)
    return rows


def write_summary(rows: list[dict[str, Any]], out: Path) -> None:
    with (out / "summary.csv").open("w", newline="", encoding="utf-8") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS)
        w.writeheader()
        for r in rows:
            w.writerow({k: "" if r[k] is None else r[k] for k in COLUMNS})
    (out / "summary.json").write_text(json.dumps(rows, indent=2) + "\n", encoding="utf-8")


def main(argv: Sequence[str] | None = None) -> int:
    p = argparse.ArgumentParser(
        prog="python -m creature_farm.ray_sweep",
        description="Runs whole evolutions (one per task and seed) as Ray tasks; writes run files and a summary.",
    )
    p.add_argument("--tasks", required=True, help="comma-separated task names, e.g. quadbot-stand,spider-walk")
    p.add_argument("--seeds", required=True, help="seeds: 1-100, 1,5,9 or a mix")
    p.add_argument("--generations", type=int, default=100, help="generations per run (default 100)")
    p.add_argument("--out", default="runs/sweep", help="folder for run files and summary (default runs/sweep)")
    p.add_argument("--address", help="Ray cluster to join (`auto`, or host:port); default: start a local Ray")
    p.add_argument("--cpus", type=int, help="CPUs of the local Ray (default: all)")
    p.add_argument("--overrides", default="", help="NEAT overrides as a JSON object, for every run")
    p.add_argument("--until-solved", action="store_true", help="stop each run at its first solved generation")
    args = p.parse_args(argv)
    if args.generations < 1:
        p.error("--generations must be at least 1")
    try:
        seeds = parse_seeds(args.seeds)
    except ValueError as e:
        p.error(str(e))
    tasks = [t.strip() for t in args.tasks.split(",") if t.strip()]
    if not tasks:
        p.error("--tasks names no task")
    try:
        for name in tasks:
            Task.load(name)  # a bad name fails before Ray starts
        start_ray(args.address, args.cpus)
        print(f"{len(tasks) * len(seeds)} runs on {cluster_cpus()} CPU(s), Ray {ray.__version__}")
        started = time.perf_counter()
        out = Path(args.out)
        rows = run_sweep(tasks, seeds, args.generations, out, args.overrides, args.until_solved, log=print)
    except CreatureFarmError as e:
        print(f"ray_sweep: {e}", file=sys.stderr)
        return 1
    wall = time.perf_counter() - started
    solved = sum(1 for r in rows if r["solved"])
    print(f"{solved}/{len(rows)} solved; summary in {out / 'summary.csv'} and {out / 'summary.json'}")
    print(json.dumps({"runs": len(rows), "solved": solved, "wall_seconds": round(wall, 3), "out": str(out)}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
