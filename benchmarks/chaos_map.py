"""The chaos map's engines and backends side by side in one run: heyoka vs the built-in Taylor method.

Part 1, engines (the figure of merit of issue 14): the same map spec (grid, orbits,
arc length, tolerance, chunks) computed by :func:`kovrod.chaosmap.chaos_map` on a
local pool of ``--workers`` processes with ``engine="heyoka"`` (heyoka's batch
integrator, JIT-compiled once per worker; the compilation is included) and with
``engine="taylor"`` (the built-in batched Taylor method), interleaved
heyoka / taylor / heyoka.  Printed: wall and CPU seconds (this process and its
reaped workers), the speed-up taylor / heyoka (against the faster heyoka run),
and the regular/chaotic verdicts compared orbit by orbit and grid point by grid
point (every disagreement is listed with its ``<Y>`` under both engines), the
line ``a = 1`` (Lagrange) and the points (1/2, 1) (Kovalevskaya) and (1/4, 1)
(Goryachev–Chaplygin, integrable on ``m.g = 0``) when they lie on the grid.
``--subgrid K`` computes only every K-th chunk (the same chunks for both engines).

Part 2, backends (``--backends``): with ``--engine``, a plain loop of one-orbit
calls (the named baseline, on ``--loop-points`` grid points), the local pool with
1 and W workers and a Dask ``LocalCluster`` of W workers (start-up timed apart),
in grid points per second and as ratios to the plain loop; the maps are compared
bit for bit.

Rows go to ``benchmarks/results/chaos_map.csv``.  Absolute rates on a shared
machine are only indicative; the ratios measured in one run are the figure of merit.

    python benchmarks/chaos_map.py --resolution 91 --ics 2 --s-end 100 --workers 2
    python benchmarks/chaos_map.py --resolution 12 --backends --engine heyoka
"""

from __future__ import annotations

import argparse
import csv
import os
import resource
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np

from kovrod.analysis.chaos import REGULAR_BELOW, chaos_indicators, level_states, spread_angles
from kovrod.chaosmap import MapSpec, chaos_map, compute_chunk


def cpu_seconds() -> float:
    """CPU time of this process and of every reaped descendant (pool and Dask workers)."""
    children = resource.getrusage(resource.RUSAGE_CHILDREN)
    return time.process_time() + children.ru_utime + children.ru_stime


def plain_loop(spec: MapSpec, points: int) -> float:
    """Seconds for ``points`` grid points, one integration per orbit."""
    a_grid, b_grid = spec.grid()
    angles = spread_angles(spec.ics)
    start = time.perf_counter()
    for flat in range(points):
        ia, ib = divmod(flat, spec.resolution[1])
        for row in angles:
            x0 = level_states(a_grid[ia], b_grid[ib], row[None, :], spec.levels)
            chaos_indicators(a_grid[ia], b_grid[ib], x0, s_end=float(spec.s_end), samples=spec.samples,
                             renormalize=float(spec.renormalize), tol=spec.tol, engine=spec.engine)
    return time.perf_counter() - start


def timed_map(spec: MapSpec, folder: Path, name: str, **kwargs: Any) -> tuple[float, float, Any]:
    """Wall and CPU seconds of one :func:`chaos_map` call, and its map."""
    cpu, start = cpu_seconds(), time.perf_counter()
    result = chaos_map(spec, folder / f"{name}.npz", progress=False, **kwargs)
    return time.perf_counter() - start, cpu_seconds() - cpu, result


def _chunks(spec: MapSpec, indices: list[int]) -> dict[str, np.ndarray]:
    parts = [compute_chunk(spec, index) for index in indices]
    return {name: np.concatenate([p[name] for p in parts]) for name in parts[0]}


def timed_chunks(spec: MapSpec, indices: list[int], workers: int) -> tuple[float, float, dict[str, np.ndarray]]:
    """Wall and CPU seconds of the chunks ``indices`` on a fresh pool of ``workers`` processes."""
    from concurrent.futures import ProcessPoolExecutor

    cpu, start = cpu_seconds(), time.perf_counter()
    shares = [indices[i::workers] for i in range(workers)]
    with ProcessPoolExecutor(max_workers=workers) as pool:
        parts = list(pool.map(_chunks, [spec] * workers, shares))
    order = np.argsort(np.concatenate(shares), kind="stable")
    sizes = [len(spec.chunk_points(i)) for share in shares for i in share]
    merged = {}
    for name in parts[0]:
        rows = np.split(np.concatenate([p[name] for p in parts]), np.cumsum(sizes)[:-1])
        merged[name] = np.concatenate([rows[i] for i in order])
    return time.perf_counter() - start, cpu_seconds() - cpu, merged


def dask_startup(workers: int) -> float:
    from dask.distributed import Client, LocalCluster

    start = time.perf_counter()
    with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        with Client(cluster):
            pass
    return time.perf_counter() - start


def compare_verdicts(spec: MapSpec, indices: list[int], fast: dict[str, np.ndarray],
                     slow: dict[str, np.ndarray]) -> list[str]:
    """Lines comparing the regular/chaotic verdicts of two engines on the same chunks."""
    a_grid, b_grid = spec.grid()
    flat = np.concatenate([np.array(spec.chunk_points(i)) for i in indices])
    ia, ib = np.divmod(flat, spec.resolution[1])
    fast_regular, slow_regular = fast["megno"] < REGULAR_BELOW, slow["megno"] < REGULAR_BELOW
    orbit_same = fast_regular == slow_regular
    point_same = orbit_same.all(axis=1)
    lines = [f"verdicts: identical at {point_same.mean():.4%} of {len(flat)} grid points "
             f"({orbit_same.mean():.4%} of {orbit_same.size} orbits); NaN orbits heyoka "
             f"{int(np.isnan(fast['megno']).sum())}, taylor {int(np.isnan(slow['megno']).sum())}"]
    for row in np.flatnonzero(~point_same):
        lines.append(f"  disagreement at (a, b) = ({a_grid[ia[row]]:.4f}, {b_grid[ib[row]]:.4f}): "
                     f"<Y> heyoka {np.round(fast['megno'][row], 2).tolist()}, "
                     f"taylor {np.round(slow['megno'][row], 2).tolist()}")
    for label, where in (("a = 1 (Lagrange)", np.isclose(a_grid[ia], 1.0)),
                         ("(1/2, 1) (Kovalevskaya)", np.isclose(a_grid[ia], 0.5) & np.isclose(b_grid[ib], 1.0)),
                         ("(1/4, 1) (Goryachev-Chaplygin, m.g = 0)",
                          np.isclose(a_grid[ia], 0.25) & np.isclose(b_grid[ib], 1.0))):
        if where.any():
            lines.append(f"{label}: {int(where.sum())} grid points, regular orbits heyoka "
                         f"{int(fast_regular[where].sum())}/{fast_regular[where].size}, taylor "
                         f"{int(slow_regular[where].sum())}/{slow_regular[where].size}; largest <Y> heyoka "
                         f"{np.nanmax(fast['megno'][where]):.3f}, taylor {np.nanmax(slow['megno'][where]):.3f}")
        else:
            lines.append(f"{label}: not on this grid")
    return lines


def engines(spec: MapSpec, args: argparse.Namespace, rows: list[tuple[Any, ...]]) -> list[str]:
    """Part 1: heyoka / taylor / heyoka on the same chunks; returns the verdict lines."""
    indices = list(range(0, spec.chunk_count(), args.subgrid))
    points = sum(len(spec.chunk_points(i)) for i in indices)
    results, times = {}, {}
    for run, engine in enumerate(("heyoka", "taylor", "heyoka")):
        wall, cpu, results[engine] = timed_chunks(MapSpec(**{**spec.__dict__, "engine": engine}), indices,
                                                  args.workers)
        times.setdefault(engine, []).append((wall, cpu))
        rows.append((f"engine {engine}, {args.workers} workers (run {run + 1})", points, wall, cpu, float("nan")))
        print(f"{rows[-1][0]:52s} {points:7d} {wall:8.2f} {cpu:7.1f}", flush=True)
    best = min(times["heyoka"])
    (taylor_wall, taylor_cpu), = times["taylor"]
    ratio = taylor_wall / best[0]
    rows.append((f"speed-up taylor / heyoka (wall; cpu {taylor_cpu / best[1]:.1f}x)", points, ratio, float("nan"),
                 float("nan")))
    return [f"speed-up of heyoka over the built-in engine on {points} grid points: {ratio:.1f}x wall, "
            f"{taylor_cpu / best[1]:.1f}x cpu (heyoka runs {', '.join(f'{w:.2f}' for w, _ in times['heyoka'])} s, "
            f"taylor {taylor_wall:.2f} s)"] + compare_verdicts(spec, indices, results["heyoka"], results["taylor"])


def backends(spec: MapSpec, args: argparse.Namespace, rows: list[tuple[Any, ...]]) -> list[str]:
    """Part 2: plain loop, local 1 and W workers, Dask LocalCluster, with one engine."""
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        cpu = cpu_seconds()
        loop = plain_loop(spec, args.loop_points)
        rows.append(("plain loop (one orbit per call)", args.loop_points, loop, cpu_seconds() - cpu, 1.0))
        base = args.loop_points / loop
        serial, cpu, reference = timed_map(spec, folder, "serial", workers=1)
        rows.append(("local, 1 worker", spec.points, serial, cpu, spec.points / serial / base))
        pool, cpu, pooled = timed_map(spec, folder, "pool", workers=args.workers)
        rows.append((f"local, {args.workers} workers", spec.points, pool, cpu, spec.points / pool / base))
        startup = dask_startup(args.workers)
        dask, cpu, dasked = timed_map(spec, folder, "dask", backend="dask", workers=args.workers)
        rows.append((f"dask LocalCluster, {args.workers} workers", spec.points, dask, cpu,
                     spec.points / dask / base))
        rows.append((f"dask LocalCluster, {args.workers} workers, minus start-up", spec.points, dask - startup,
                     float("nan"), spec.points / (dask - startup) / base))
        same = all(np.array_equal(reference.megno, other.megno) for other in (pooled, dasked))
    return [f"backends ({spec.engine}): Dask start-up {startup:.1f} s; maps identical: {same}"]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--resolution", type=int, default=91)
    parser.add_argument("--ics", type=int, default=2)
    parser.add_argument("--s-end", default="100")
    parser.add_argument("--chunk-size", type=int, default=32)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--subgrid", type=int, default=1, help="engines: compute every K-th chunk only")
    parser.add_argument("--backends", action="store_true", help="part 2 instead of part 1")
    parser.add_argument("--engine", default="heyoka", choices=("heyoka", "taylor"), help="the engine of part 2")
    parser.add_argument("--loop-points", type=int, default=8)
    parser.add_argument("--out", default=str(Path(__file__).parent / "results" / "chaos_map.csv"))
    args = parser.parse_args()
    spec = MapSpec(("1/10", 1), ("1/10", "47/20"), args.resolution, ics=args.ics, s_end=args.s_end,
                   samples=2 * int(args.s_end) + 1, chunk_size=args.chunk_size, engine=args.engine)
    rows: list[tuple[Any, ...]] = []
    load = os.getloadavg()[0]
    print(f"{'contender':52s} {'points':>7s} {'wall s':>8s} {'cpu s':>7s}")
    lines = backends(spec, args, rows) if args.backends else engines(spec, args, rows)
    load = max(load, os.getloadavg()[0])
    print(f"map: {spec.resolution[0]} x {spec.resolution[1]} rods x {spec.ics} orbits, s = {spec.s_end}, "
          f"chunks of {spec.chunk_size} points, every {args.subgrid}. chunk; load average up to {load:.1f} on "
          f"{os.cpu_count()} cores")
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    with open(args.out, "w", newline="") as stream:
        writer = csv.writer(stream)
        writer.writerow(["contender", "points", "wall_s", "cpu_s", "ratio_to_plain_loop", "load_average"])
        for name, points, seconds, cpu, ratio in rows:
            if args.backends:
                print(f"{name:52s} {points:7d} {seconds:8.2f} {cpu:7.1f} {points / seconds:9.2f} pts/s "
                      f"{ratio:8.1f}x")
            writer.writerow([name, points, f"{seconds:.3f}", f"{cpu:.2f}", f"{ratio:.2f}", f"{load:.1f}"])
    for line in lines:
        print(line)


if __name__ == "__main__":
    main()
