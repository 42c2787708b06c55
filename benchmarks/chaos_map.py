"""Grid points per second of the chaos map: local pool vs Dask LocalCluster vs a plain loop, one run.

Contenders, all on the same map spec (same grid, orbits, arc length, tolerance):

* ``plain loop``: one :func:`kovrod.chaos.chaos_indicators` call per orbit (a batch
  of one), in this process, on the first ``--loop-points`` grid points only;
* ``local, 1 worker``: :func:`kovrod.chaosmap.chaos_map`, chunks in this process;
* ``local, W workers``: the process pool;
* ``dask LocalCluster, W workers``: the same call with ``backend="dask"``
  (cluster start-up included; the start-up alone is also timed).

Each prints grid points per second and its ratio to the plain loop (the named
baseline); the rows go to ``benchmarks/results/chaos_map.csv``.  The maps of
the local and Dask runs are also compared bit for bit.  Absolute rates on a
shared machine are only indicative; the ratios are the figure of merit.

    python benchmarks/chaos_map.py --resolution 12 --ics 2 --s-end 100 --workers 2
"""

from __future__ import annotations

import argparse
import csv
import os
import resource
import tempfile
import time
from pathlib import Path

import numpy as np

from kovrod.chaos import chaos_indicators, level_states, spread_angles
from kovrod.chaosmap import MapSpec, chaos_map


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
                             renormalize=float(spec.renormalize), tol=spec.tol)
    return time.perf_counter() - start


def timed_map(spec: MapSpec, folder: Path, name: str, **kwargs) -> tuple[float, object]:
    start = time.perf_counter()
    result = chaos_map(spec, folder / f"{name}.npz", progress=False, **kwargs)
    return time.perf_counter() - start, result


def dask_startup(workers: int) -> float:
    from dask.distributed import Client, LocalCluster

    start = time.perf_counter()
    with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        with Client(cluster):
            pass
    return time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--resolution", type=int, default=12)
    parser.add_argument("--ics", type=int, default=2)
    parser.add_argument("--s-end", default="100")
    parser.add_argument("--chunk-size", type=int, default=24)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--loop-points", type=int, default=8)
    parser.add_argument("--out", default=str(Path(__file__).parent / "results" / "chaos_map.csv"))
    args = parser.parse_args()
    spec = MapSpec(("1/10", 1), ("1/10", "5/2"), args.resolution, ics=args.ics, s_end=args.s_end,
                   samples=2 * int(args.s_end) + 1, chunk_size=args.chunk_size)
    rows = []
    load = os.getloadavg()[0]
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        cpu = cpu_seconds()
        loop = plain_loop(spec, args.loop_points)
        base = args.loop_points / loop
        rows.append(("plain loop (one orbit per call)", args.loop_points, loop, cpu_seconds() - cpu))
        cpu = cpu_seconds()
        serial, reference = timed_map(spec, folder, "serial", workers=1)
        rows.append(("local, 1 worker", spec.points, serial, cpu_seconds() - cpu))
        cpu = cpu_seconds()
        pool, pooled = timed_map(spec, folder, "pool", workers=args.workers)
        rows.append((f"local, {args.workers} workers", spec.points, pool, cpu_seconds() - cpu))
        startup = dask_startup(args.workers)
        cpu = cpu_seconds()
        dask, dasked = timed_map(spec, folder, "dask", backend="dask", workers=args.workers)
        rows.append((f"dask LocalCluster, {args.workers} workers", spec.points, dask, cpu_seconds() - cpu))
        rows.append((f"dask LocalCluster, {args.workers} workers, minus start-up", spec.points, dask - startup,
                     float("nan")))
        same = all(np.array_equal(reference.megno, other.megno) for other in (pooled, dasked))
    load = max(load, os.getloadavg()[0])
    print(f"map: {spec.resolution[0]} x {spec.resolution[1]} rods x {spec.ics} orbits, s = {spec.s_end}, "
          f"chunks of {spec.chunk_size} points; Dask start-up {startup:.1f} s; maps identical: {same}; "
          f"load average up to {load:.1f} on {os.cpu_count()} cores")
    print(f"{'contender':52s} {'points':>7s} {'wall s':>8s} {'cpu s':>7s} {'points/s':>9s} {'x plain loop':>12s}")
    with open(args.out, "w", newline="") as stream:
        writer = csv.writer(stream)
        writer.writerow(["contender", "points", "wall_s", "cpu_s", "points_per_s", "ratio_to_plain_loop",
                         "load_average"])
        for name, points, seconds, cpu in rows:
            rate = points / seconds
            print(f"{name:52s} {points:7d} {seconds:8.2f} {cpu:7.1f} {rate:9.2f} {rate / base:12.1f}")
            writer.writerow([name, points, f"{seconds:.3f}", f"{cpu:.2f}", f"{rate:.3f}", f"{rate / base:.2f}",
                             f"{load:.1f}"])


if __name__ == "__main__":
    main()
