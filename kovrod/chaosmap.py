"""The (a, b) plane as a chaos map: MEGNO over a grid of rods, computed in resumable chunks.

A map is a grid of stiffness ratios ``(a, b)`` in the fundamental domain
``0 < a <= 1`` (``a`` and ``b`` equally spaced, end points included) times a
fixed set of initial conditions on one level of the integrals
(:class:`kovrod.analysis.chaos.Levels`; by default ``|g| = 1``, ``m.g = 0``, ``H = 3/2``,
the same angles :func:`kovrod.analysis.chaos.spread_angles` at every grid point).  Each
orbit gets its mean MEGNO, FLI and integral drift (:func:`kovrod.analysis.chaos.chaos_indicators`),
integrated by the engine ``engine`` (``"auto"``: heyoka's batch integrator when
heyoka imports, else the built-in Taylor method; the spec records the engine
actually used, so a map and its resumed chunks never mix engines).

The grid points are cut into chunks (consecutive points in row-major order,
``chunk_size`` points times ``ics`` orbits, integrated as one batch).  Each
finished chunk is written atomically to ``<out>.chunks/chunk-NNNNN.npz``, next
to ``spec.json`` with the parameters; an interrupted run loses only the chunks
in flight (one per worker) and the same call continues where it stopped.  When
every chunk is in, the map is written to ``out`` and the chunk folder removed.
Each chunk file carries a record (format tag ``kovrod.chaosmap-chunk/1``): the
SHA-256 digest of the spec it was computed for (:meth:`MapSpec.digest`), its
index and grid points, and a SHA-256 checksum of the record and its values.
Resuming reads every chunk file first and refuses, naming the file, one that is
damaged or truncated, computed for another map, copied over another chunk, or
not a chunk of this grid at all, so a map never mixes chunks whatever happened
to ``spec.json``.

Bounds: while a chunk is integrated it holds ``lanes x samples`` samples of about
:data:`BYTES_PER_SAMPLE` bytes each, its orbits counted in lanes of :data:`LANES`
(heyoka pads a batch to its SIMD width; measured: 185 to 208 bytes per lane and
sample, either engine), at most :data:`CHUNK_MEMORY` (1 GiB) per chunk; the local
pool and a ``LocalCluster`` have at most ``os.cpu_count()`` workers (one chunk
each at a time).  The workers of the local pool die with the process that runs the
map, even when it is killed with ``SIGKILL`` (Linux: the kernel's parent-death
signal, ``prctl(PR_SET_PDEATHSIG)``; elsewhere a thread that polls the parent);
the workers of a ``LocalCluster`` are Dask's, which exit when their parent's
pipe closes; the workers of a ``scheduler`` are not children of the map and keep
serving the cluster (the scheduler drops the client's tasks when it disconnects).

Backends: ``local`` (a process pool on this machine, default all cores, with a
tqdm progress bar) and ``dask`` (``dask.distributed``: a ``LocalCluster`` by
default, or the scheduler at ``scheduler``; extra ``dask``).  A chunk's result
does not depend on the backend or on the number of workers.

File format (``numpy.savez_compressed``, format tag ``kovrod.chaosmap/1``):

* ``a`` ``(na,)``, ``b`` ``(nb,)``: the grid values (float64);
* ``megno``, ``fli``, ``drift`` ``(na, nb, ics)``: mean MEGNO ``<Y>(s_end)``,
  ``max ln |v|``, and the largest change of ``H``, ``|g|^2``, ``m.g`` (NaN
  where an orbit could not be integrated to the tolerance);
* ``angles`` ``(ics, 3)``: ``(theta, phi, psi)`` of the initial conditions;
* ``spec``: JSON text of every parameter (exact ranges and levels as strings,
  ``s_end``, ``samples``, ``renormalize``, ``tol``, ``chunk_size``, the initial
  tangent vector, the engine (``"heyoka"`` or ``"taylor"``), the format tag and the
  kovrod version).

Command line::

    python -m kovrod.chaosmap --a-range A0 A1 --b-range B0 B1 --resolution N \\
        [--ics M] [--s-end S] [--energy H] [--mg MU] [--workers W] \\
        [--integrator auto|heyoka|taylor] [--backend local|dask] [--scheduler ADDRESS] --out FILE

>>> spec = MapSpec(("1/2", 1), ("1/2", 2), (2, 3), ics=1, s_end=10, samples=21)
>>> spec.grid()[1].tolist(), spec.chunk_count()
([0.5, 1.25, 2.0], 1)
"""

from __future__ import annotations

import argparse
import ctypes
import hashlib
import json
import logging
import multiprocessing
import os
import re
import shutil
import signal
import sys
import threading
import time
import zipfile
import zlib
from collections.abc import Iterator, Sequence
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import sympy as sp

from kovrod.analysis.chaos import REGULAR_BELOW, TANGENT0, Levels, chaos_indicators, level_states, spread_angles
from kovrod.core.errors import NumericalError
from kovrod.numeric.backends import BATCH_CHOICES, engine
from kovrod.cli import (BAD_INPUT, DONE, NUMERICAL_FAILURE, UNDECIDED, Parser, number, numerical_failure, one_line,
                        shadowed_package, write_atomic)
from kovrod.core.params import Exact, count, exact
from kovrod.core.errors import InputError
from kovrod.core.version import __version__

FORMAT = "kovrod.chaosmap/1"
CHUNK_FORMAT = "kovrod.chaosmap-chunk/1"
BACKENDS = ("local", "dask")
MAX_ORBITS = 10**6  # grid points x initial conditions of one map
BYTES_PER_SAMPLE = 256  # peak memory of one lane and sample while a chunk is integrated (measured: 208 at most)
LANES = 8  # orbits are counted in groups of 8: heyoka's batch pads a chunk to its SIMD width (at most 8 doubles)
CHUNK_MEMORY = 2**30  # bytes that one chunk in flight may take: lanes x samples x BYTES_PER_SAMPLE
_VALUES = ("megno", "fli", "drift")  # the arrays of a chunk and of a map, one value per orbit


def _range(values: Sequence[Exact], name: str, upper: sp.Rational | None = None) -> tuple[sp.Rational, sp.Rational]:
    if len(values) != 2:
        raise InputError(f"the {name} range needs two numbers, got {len(values)}")
    low, high = (exact(v) for v in values)
    if not 0 < low <= high:
        raise InputError(f"the {name} range must satisfy 0 < {name}0 <= {name}1, got {low} {high}")
    if upper is not None and high > upper:
        raise InputError(f"the {name} range must lie in the fundamental domain 0 < {name} <= {upper}, got {high}; "
                         "fold with (a, b) -> (1/a, b/a)")
    return low, high


@dataclass(frozen=True)
class MapSpec:
    """Everything that determines a map: the grid, the level, the initial conditions, the integration.

    ``resolution`` is ``(na, nb)`` (or one number for a square grid).  Ranges and
    levels are exact (ints, Fractions, strings such as ``"1/2"``; floats are refused).  ``engine`` is
    ``"auto"``, ``"heyoka"`` or ``"taylor"``; it is resolved when the spec is made (``"auto"`` never stays).
    """

    a_range: tuple[Exact, Exact]
    b_range: tuple[Exact, Exact]
    resolution: int | tuple[int, int]
    ics: int = 2
    levels: Levels = field(default_factory=Levels)
    s_end: Exact = 100
    samples: int = 201
    renormalize: Exact = 50
    tol: float = 1e-10
    chunk_size: int = 32
    engine: str = "auto"

    def __post_init__(self) -> None:

        try:
            object.__setattr__(self, "engine", engine(self.engine))
        except ImportError as error:
            raise InputError(str(error)) from None
        object.__setattr__(self, "a_range", _range(self.a_range, "a", sp.Integer(1)))
        object.__setattr__(self, "b_range", _range(self.b_range, "b"))
        resolution = self.resolution
        if isinstance(resolution, (int, np.integer)) and not isinstance(resolution, bool):
            resolution = (resolution, resolution)
        if not isinstance(resolution, tuple) or len(resolution) != 2:
            raise InputError(f"the resolution must be an integer or a pair of integers, got {self.resolution!r}")
        object.__setattr__(self, "resolution", tuple(count(n, "the resolution", 1) for n in resolution))
        for name, (low, high), n in zip("ab", (self.a_range, self.b_range), self.resolution):
            if low == high and n > 1:
                raise InputError(f"the {name} range is the single value {low}: its resolution must be 1, got {n}")
        object.__setattr__(self, "ics", count(self.ics, "the number of initial conditions", 1))
        if self.points * self.ics > MAX_ORBITS:
            raise InputError(f"a map of {self.resolution[0]} x {self.resolution[1]} rods x {self.ics} orbits has "
                             f"{self.points * self.ics} orbits, more than {MAX_ORBITS}; lower the resolution or ics")
        object.__setattr__(self, "samples", count(self.samples, "the number of samples", 3))
        object.__setattr__(self, "chunk_size", count(self.chunk_size, "the chunk size", 1))
        orbits = min(self.chunk_size, self.points) * self.ics
        lanes = -(-orbits // LANES) * LANES
        if lanes * self.samples * BYTES_PER_SAMPLE > CHUNK_MEMORY:
            raise InputError(f"{self.samples} samples of the {orbits} orbits of a chunk ({lanes} lanes) need about "
                             f"{lanes * self.samples * BYTES_PER_SAMPLE / 2**30:.1f} GiB ({BYTES_PER_SAMPLE} bytes per "
                             f"lane and sample), more than the {CHUNK_MEMORY // 2**30} GiB a chunk may take; pass at "
                             f"most {CHUNK_MEMORY // (BYTES_PER_SAMPLE * lanes)} samples or a smaller chunk size")
        for name in ("s_end", "renormalize"):
            value = exact(getattr(self, name))
            if value <= 0:
                raise InputError(f"{name} must be positive, got {value}")
            object.__setattr__(self, name, value)
        if not isinstance(self.tol, float) or not 0 < self.tol < 1:
            raise InputError(f"tol must be a float between 0 and 1, got {self.tol!r}")
        a, b = (values.ravel() for values in np.meshgrid(*self.grid(), indexing="ij"))
        level_states(np.repeat(a, self.ics), np.repeat(b, self.ics),
                     np.tile(spread_angles(self.ics), (self.points, 1)), self.levels)  # refuses an empty level

    def grid(self) -> tuple[np.ndarray, np.ndarray]:
        """The grid values of ``a`` and ``b`` (end points included; one point: the lower end)."""
        (a0, a1), (b0, b1) = self.a_range, self.b_range
        na, nb = self.resolution
        return (np.linspace(float(a0), float(a1), na), np.linspace(float(b0), float(b1), nb))

    @property
    def points(self) -> int:
        """The number of grid points."""
        return self.resolution[0] * self.resolution[1]

    def chunk_count(self) -> int:
        """The number of chunks."""
        return -(-self.points // self.chunk_size)

    def chunk_points(self, index: int) -> range:
        """The flat (row-major, ``a`` major) grid indices of chunk ``index``."""
        if not 0 <= index < self.chunk_count():
            raise IndexError(f"chunk {index} out of range 0..{self.chunk_count() - 1}")
        return range(index * self.chunk_size, min(self.points, (index + 1) * self.chunk_size))

    def as_dict(self) -> dict[str, Any]:
        """The parameters as JSON-ready data (exact numbers as strings)."""

        return {
            "format": FORMAT,
            "a_range": [str(v) for v in self.a_range],
            "b_range": [str(v) for v in self.b_range],
            "resolution": list(self.resolution),
            "ics": self.ics,
            "levels": self.levels.as_dict(),
            "s_end": str(self.s_end),
            "samples": self.samples,
            "renormalize": str(self.renormalize),
            "tol": self.tol,
            "chunk_size": self.chunk_size,
            "tangent0": TANGENT0.tolist(),
            "engine": self.engine,
            "indicator": "mean MEGNO <Y>(s_end); regular below " + str(REGULAR_BELOW),
            "kovrod": __version__,
        }

    def to_json(self) -> str:
        """Deterministic JSON text of :meth:`as_dict`."""
        return json.dumps(self.as_dict(), sort_keys=True)

    def digest(self) -> str:
        """The SHA-256 hex digest of :meth:`to_json`: what every chunk of this map records.

        >>> MapSpec((1, 1), (1, 1), 1).digest() == MapSpec((1, 1), (1, 1), 1, s_end=101).digest()
        False
        """
        return hashlib.sha256(self.to_json().encode()).hexdigest()


def compute_chunk(spec: MapSpec, index: int) -> dict[str, np.ndarray]:
    """Integrate the orbits of chunk ``index``: ``megno``, ``fli``, ``drift`` of shape ``(points, ics)``.

    All orbits of the chunk form one batch.  If the batch cannot be integrated
    to the tolerance it is split in halves until the failing orbits are
    isolated; those get NaN.

    >>> spec = MapSpec((1, 1), ("7/10", 1), (1, 2), ics=1, s_end=20, samples=41)
    >>> chunk = compute_chunk(spec, 0)
    >>> chunk["megno"].shape, bool((chunk["megno"] < REGULAR_BELOW).all())  # a = 1: Lagrange, regular
    ((2, 1), True)
    """
    a_grid, b_grid = spec.grid()
    flat = np.array(spec.chunk_points(index))
    ia, ib = np.divmod(flat, spec.resolution[1])
    a = np.repeat(a_grid[ia], spec.ics)
    b = np.repeat(b_grid[ib], spec.ics)
    angles = np.tile(spread_angles(spec.ics), (len(flat), 1))
    x0 = level_states(a, b, angles, spec.levels)
    out = {name: np.full(len(a), np.nan) for name in _VALUES}

    def run(rows: np.ndarray) -> None:
        try:
            result = chaos_indicators(a[rows], b[rows], x0[rows], s_end=float(spec.s_end), samples=spec.samples,
                                      renormalize=float(spec.renormalize), tol=spec.tol, engine=spec.engine)
        except NumericalError:
            if len(rows) > 1:
                run(rows[: len(rows) // 2])
                run(rows[len(rows) // 2:])
            return
        for name in out:
            out[name][rows] = getattr(result, name)

    run(np.arange(len(a)))
    return {name: values.reshape(len(flat), spec.ics) for name, values in out.items()}


@dataclass(frozen=True)
class ChaosMap:
    """A finished map (see the module docstring for the meaning of each array)."""

    a: np.ndarray
    b: np.ndarray
    megno: np.ndarray
    fli: np.ndarray
    drift: np.ndarray
    angles: np.ndarray
    spec: dict[str, Any]

    def regular_fraction(self) -> np.ndarray:
        """Per grid point, the fraction of integrated orbits with ``<Y>`` below :data:`REGULAR_BELOW`."""
        finite = np.isfinite(self.megno)
        regular = np.where(finite, self.megno < REGULAR_BELOW, False)
        with np.errstate(invalid="ignore"):
            return regular.sum(axis=2) / finite.sum(axis=2)

    def save(self, path: str | os.PathLike[str]) -> None:
        """Write the map in the documented ``.npz`` format (atomically)."""
        arrays = {name: getattr(self, name) for name in ("a", "b", "megno", "fli", "drift", "angles")}
        _save_atomic(Path(path), spec=np.array(json.dumps(self.spec, sort_keys=True)), **arrays)

    @classmethod
    def load(cls, path: str | os.PathLike[str]) -> "ChaosMap":
        """Read a map written by :meth:`save` (refuses other formats, and files that are not ``.npz``)."""
        try:
            with np.load(path, allow_pickle=False) as data:
                spec = json.loads(str(data["spec"]))
                if not isinstance(spec, dict) or spec.get("format") != FORMAT:
                    found = spec.get("format") if isinstance(spec, dict) else None
                    raise InputError(f"{path} is not a kovrod chaos map (format {found!r}, expected {FORMAT})")
                return cls(*(data[name] for name in ("a", "b", "megno", "fli", "drift", "angles")), spec=spec)
        except InputError:
            raise
        except _UNREADABLE as error:
            raise InputError(f"{path} is not a kovrod chaos map (unreadable as .npz: {type(error).__name__})") from None


# What reading a damaged or truncated .npz can raise: a flipped bit gives zlib.error, a bad CRC (BadZipFile), a
# missing member (KeyError), an "unsupported compression method" or "encrypted member" (RuntimeError); a cut EOFError.
_UNREADABLE = (OSError, ValueError, KeyError, EOFError, RuntimeError, zipfile.BadZipFile, zlib.error)


def _save_atomic(path: Path, **arrays: np.ndarray) -> None:
    """Write ``arrays`` to ``path`` atomically (:func:`kovrod.cli.write_atomic`): never a half-written file."""
    write_atomic(path, lambda stream: np.savez_compressed(stream, **arrays))


def _chunk_checksum(record: dict[str, Any], values: dict[str, np.ndarray]) -> str:
    """SHA-256 of a chunk's record (without the checksum) and of its values as little-endian float64."""
    digest = hashlib.sha256(json.dumps({k: v for k, v in record.items() if k != "sha256"}, sort_keys=True).encode())
    for name in _VALUES:
        array = np.ascontiguousarray(values[name], dtype="<f8")
        digest.update(f"{name} {array.shape}".encode())
        digest.update(array.tobytes())
    return digest.hexdigest()


class _Store:
    """The chunk folder of a map in progress: ``spec.json`` and one ``.npz`` per finished chunk.

    Opening it checks ``spec.json`` (if there) and then every chunk file (:meth:`read`), before it writes
    ``spec.json``: a folder of foreign chunks stays as it was for the map it belongs to.
    """

    def __init__(self, out: Path, spec: MapSpec) -> None:
        self.folder = out.with_name(out.name + ".chunks")
        self.spec = spec
        recorded = self.folder / "spec.json"
        if recorded.exists():
            try:
                found = json.loads(recorded.read_text())
            except (json.JSONDecodeError, UnicodeDecodeError):
                raise InputError(f"{recorded} is not valid JSON (a damaged chunk folder); remove {self.folder} "
                                 "to start the map afresh") from None
            if found != spec.as_dict():
                raise InputError(f"{self.folder} holds chunks of a map with other parameters; "
                                 "remove it or choose another output file")
        self.done = self._check_folder()
        if not recorded.exists():
            self.folder.mkdir(parents=True, exist_ok=True)
            recorded.write_text(spec.to_json())

    def path(self, index: int) -> Path:
        return self.folder / f"chunk-{index:05d}.npz"

    def _check_folder(self) -> set[int]:
        """The indices of the chunk files in the folder, each read and checked; refuses a file of no chunk."""
        if not self.folder.is_dir():
            return set()
        found = set()
        for path in sorted(self.folder.glob("chunk-*.npz")):
            match = re.fullmatch(r"chunk-(\d{5,})\.npz", path.name)
            if match is None or path != self.path(int(match[1])) or int(match[1]) >= self.spec.chunk_count():
                raise InputError(f"{path} is not a chunk of this map (it has {self.spec.chunk_count()} chunks, "
                                 f"{self.path(0).name} to {self.path(self.spec.chunk_count() - 1).name}); "
                                 f"delete it, or the folder {self.folder}, or choose another output file")
            self.read(int(match[1]))
            found.add(int(match[1]))
        return found

    def read(self, index: int) -> dict[str, np.ndarray]:
        """The values of chunk ``index`` from its file, refused (:class:`InputError` naming the file and what to
        do) if the file is unreadable, damaged (checksum), of another map (spec digest) or of another chunk."""
        path = self.path(index)
        again = "delete it and rerun the same command to compute that chunk again"
        try:
            with np.load(path, allow_pickle=False) as data:
                if "record" not in data.files:
                    raise InputError(f"{path} has no chunk record (damaged, written by another kovrod version, "
                                     f"or not a chunk); {again}")
                record = json.loads(str(data["record"]))
                values = {name: data[name] for name in _VALUES}
        except InputError:
            raise
        except _UNREADABLE as error:
            reason = one_line(f"{type(error).__name__}: {error}")
            raise InputError(f"{path} is damaged or truncated (unreadable as .npz, {reason}); {again}") from None
        if not isinstance(record, dict) or record.get("format") != CHUNK_FORMAT:
            raise InputError(f"{path} is not a {CHUNK_FORMAT} chunk file; {again}")
        if record.get("sha256") != _chunk_checksum(record, values):
            raise InputError(f"{path} is damaged (its record and values do not match their checksum); {again}")
        if record.get("spec") != self.spec.digest():
            raise InputError(f"{path} was computed for another map (spec digest {str(record.get('spec'))[:12]}..., "
                             f"this map {self.spec.digest()[:12]}...): delete it, or the folder {self.folder}, or "
                             "choose another output file for this map")
        points = self.spec.chunk_points(index)
        if record.get("index") != index:
            raise InputError(f"{path} holds chunk {record.get('index')} (grid points {record.get('points')}), not "
                             f"chunk {index} (grid points {[points.start, points.stop]}): a chunk file copied over "
                             f"another; {again}")
        return values

    def write(self, index: int, chunk: dict[str, np.ndarray]) -> None:
        points = self.spec.chunk_points(index)
        record = {"format": CHUNK_FORMAT, "spec": self.spec.digest(), "index": index,
                  "points": [points.start, points.stop]}
        record["sha256"] = _chunk_checksum(record, chunk)
        _save_atomic(self.path(index), record=np.array(json.dumps(record, sort_keys=True)), **chunk)

    def assemble(self) -> ChaosMap:
        parts = [self.read(index) for index in range(self.spec.chunk_count())]
        shape = (*self.spec.resolution, self.spec.ics)
        a, b = self.spec.grid()
        arrays = {name: np.concatenate([part[name] for part in parts]).reshape(shape) for name in _VALUES}
        return ChaosMap(a, b, angles=spread_angles(self.spec.ics), spec=self.spec.as_dict(), **arrays)


_PR_SET_PDEATHSIG = 1  # linux/prctl.h


def _die_with_parent(parent: int) -> None:
    """Initializer of a pool worker: end this process when ``parent`` (the process running the map) dies.

    On Linux the kernel sends SIGKILL to the worker when the thread that forked it ends, even if the parent
    was killed with SIGKILL (``prctl(PR_SET_PDEATHSIG)``; the pool forks its workers in the thread that
    runs :func:`chaos_map`, which outlives the pool); elsewhere a daemon thread polls ``os.getppid()`` once
    a second.  A parent that died before this ran has already made ``os.getppid()`` differ.
    """
    if not _kernel_kills_on_parent_death():
        threading.Thread(target=_watch_parent, args=(parent,), daemon=True, name="kovrod-watch-parent").start()
    if os.getppid() != parent:
        os._exit(1)


def _kernel_kills_on_parent_death() -> bool:
    """Ask Linux to send this process SIGKILL when its parent thread ends; ``False`` where that is not available."""
    if not sys.platform.startswith("linux"):
        return False
    try:
        return ctypes.CDLL(None, use_errno=True).prctl(_PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0) == 0
    except (OSError, AttributeError):
        return False


def _watch_parent(parent: int) -> None:
    """Poll until the parent is gone (this process re-parented), then exit at once."""
    while os.getppid() == parent:
        time.sleep(1.0)
    os._exit(1)


def _local(spec: MapSpec, todo: list[int], workers: int) -> Iterator[tuple[int, dict[str, np.ndarray]]]:
    if workers == 1:
        for index in todo:
            yield index, compute_chunk(spec, index)
        return
    from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait

    # Workers forked (Linux) or spawned by this process itself, never by a fork server: _die_with_parent watches
    # the direct parent.
    context = multiprocessing.get_context("fork" if sys.platform.startswith("linux") else "spawn")
    pool = ProcessPoolExecutor(max_workers=workers, mp_context=context, initializer=_die_with_parent,
                               initargs=(os.getpid(),))
    try:
        pending = {pool.submit(compute_chunk, spec, index): index for index in todo}
        while pending:
            finished, _ = wait(pending, return_when=FIRST_COMPLETED)
            for future in finished:
                yield pending.pop(future), future.result()
    finally:
        pool.shutdown(wait=True, cancel_futures=True)


def _dask(spec: MapSpec, todo: list[int], workers: int, scheduler: str | None) -> Iterator[tuple[int, dict[str, np.ndarray]]]:
    try:
        from dask.distributed import Client, LocalCluster, as_completed
    except ImportError:
        raise InputError("the dask backend needs dask.distributed: pip install 'kovrod[dask]'") from None
    cluster = None
    if scheduler is None:
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None,
                               silence_logs=logging.ERROR)
        client = Client(cluster)
    else:
        client = Client(scheduler)
    futures = []
    try:
        futures = [client.submit(compute_chunk, spec, index, pure=False) for index in todo]
        index_of = {future.key: index for future, index in zip(futures, todo)}
        for future in as_completed(futures):
            yield index_of[future.key], future.result()
    finally:
        client.cancel(futures)
        client.close()
        if cluster is not None:
            cluster.close()


def chaos_map(
    spec: MapSpec,
    out: str | os.PathLike[str],
    *,
    backend: str = "local",
    workers: int | None = None,
    scheduler: str | None = None,
    progress: bool = True,
    max_chunks: int | None = None,
) -> ChaosMap | None:
    """Compute the map ``spec`` into the file ``out``, resuming from any chunks already there.

    ``backend`` is ``"local"`` (a process pool of ``workers`` processes, default
    all cores, at most ``os.cpu_count()``; one worker runs in this process) or ``"dask"`` (a ``LocalCluster``
    of ``workers`` processes, or the scheduler at address ``scheduler``, whose
    workers must be able to import kovrod; results come back to this process,
    which alone writes the files).  Chunk files already in the folder are checked first: a damaged,
    foreign or misplaced one is refused with :class:`InputError` naming it.
    ``max_chunks`` stops after that many new chunks (returns ``None`` if the map
    is then still incomplete); rerunning the same call continues.  If ``out``
    already holds this map, it is read and returned without computing.

    >>> import tempfile, pathlib
    >>> spec = MapSpec(("1/2", 1), (1, 1), (2, 1), ics=1, s_end=10, samples=21)
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     result = chaos_map(spec, pathlib.Path(folder) / "map.npz", workers=1, progress=False)
    >>> result.megno.shape
    (2, 1, 1)
    """
    if backend not in BACKENDS:
        raise InputError(f"backend must be one of {BACKENDS}, got {backend!r}")
    if scheduler is not None and backend != "dask":
        raise InputError("a scheduler address needs the dask backend")
    cores = os.cpu_count() or 1
    workers = count(cores if workers is None else workers, "the number of workers", 1)
    if workers > cores:
        raise InputError(f"at most {cores} workers on this machine (os.cpu_count(), one process per core), got "
                         f"{workers}; the workers of a Dask cluster are set on the cluster")
    out = Path(out)
    if out.exists():
        existing = ChaosMap.load(out)
        if existing.spec != spec.as_dict():
            raise InputError(f"{out} holds a map with other parameters; choose another output file or remove it")
        return existing
    store = _Store(out, spec)
    done = store.done
    todo = [i for i in range(spec.chunk_count()) if i not in done]
    if max_chunks is not None:
        todo = todo[:count(max_chunks, "max_chunks", 0)]
    bar = _progress(spec.chunk_count(), len(done)) if progress else None
    results = _local(spec, todo, workers) if backend == "local" else _dask(spec, todo, workers, scheduler)
    try:
        for index, chunk in results:
            store.write(index, chunk)
            done.add(index)
            if bar is not None:
                bar.update(1)
    finally:
        results.close()
        if bar is not None:
            bar.close()
    if len(done) < spec.chunk_count():
        return None
    result = store.assemble()
    result.save(out)
    shutil.rmtree(store.folder)
    return result


def _progress(total: int, initial: int) -> Any:
    """A tqdm progress bar over chunks, or ``None`` if tqdm is not installed."""
    try:
        from tqdm import tqdm
    except ImportError:
        return None
    return tqdm(total=total, initial=initial, unit="chunk", desc="chaos map", file=sys.stderr)


def _parser() -> argparse.ArgumentParser:
    parser = Parser(prog="python -m kovrod.chaosmap",
                     description="Map MEGNO over a grid of stiffness ratios (a, b) of the static Kirchhoff rod.")
    parser.add_argument("--a-range", nargs=2, required=True, metavar=("A0", "A1"), help="0 < A0 <= A1 <= 1")
    parser.add_argument("--b-range", nargs=2, required=True, metavar=("B0", "B1"), help="0 < B0 <= B1")
    parser.add_argument("--resolution", required=True, metavar="N", help="grid points per axis")
    parser.add_argument("--ics", default="2", metavar="M", help="initial conditions per grid point (default 2)")
    parser.add_argument("--s-end", default="100", metavar="S", help="arc length of each orbit (default 100)")
    parser.add_argument("--samples", default="201",
                        help=f"samples of the tangent growth (default 201); the orbits of a chunk (chunk size x ics, "
                             f"rounded up to a multiple of {LANES}) x samples x {BYTES_PER_SAMPLE} bytes must stay "
                             f"within {CHUNK_MEMORY // 2**30} GiB: at most "
                             f"{CHUNK_MEMORY // (BYTES_PER_SAMPLE * 64)} samples with the default 32 x 2")
    parser.add_argument("--energy", default="3/2", metavar="H", help="level of the energy H (default 3/2)")
    parser.add_argument("--mg", default="0", metavar="MU", help="level of the Casimir m.g (default 0)")
    parser.add_argument("--chunk-size", default="32", help="grid points per chunk (default 32)")
    parser.add_argument("--workers", help=f"worker processes, at most os.cpu_count() = {os.cpu_count() or 1} "
                                           "(default: all cores)")
    parser.add_argument("--integrator", choices=BATCH_CHOICES, default="auto",
                        help="heyoka's batch integrator, the built-in Taylor method, or auto: heyoka when installed")
    parser.add_argument("--backend", choices=BACKENDS, default="local")
    parser.add_argument("--scheduler", metavar="ADDRESS", help="a dask scheduler address (implies --backend dask)")
    parser.add_argument("--no-progress", action="store_true",
                        help="no progress bar (there is none either when standard error is not a terminal)")
    parser.add_argument("--out", required=True, metavar="FILE", help="the .npz file to write")
    return parser


def _integer(text: str, name: str) -> int:
    value = number(name, text)
    if not value.is_integer:
        raise InputError(f"{name}: expected an integer, got {text!r}")
    return int(value)


def spec_from_args(args: argparse.Namespace) -> MapSpec:
    """The :class:`MapSpec` of parsed command-line arguments (strict number parsing)."""
    levels = Levels(mg=number("--mg", args.mg), energy=number("--energy", args.energy))
    return MapSpec(
        a_range=tuple(number("--a-range", t) for t in args.a_range),
        b_range=tuple(number("--b-range", t) for t in args.b_range),
        resolution=_integer(args.resolution, "--resolution"),
        ics=_integer(args.ics, "--ics"),
        levels=levels,
        s_end=number("--s-end", args.s_end),
        samples=_integer(args.samples, "--samples"),
        chunk_size=_integer(args.chunk_size, "--chunk-size"),
        engine=args.integrator,
    )


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; return the exit status (:mod:`kovrod.cli`'s: ``DONE`` 0; ``UNDECIDED`` 1, here
    interrupted or a pool worker killed, with the finished chunks kept; ``BAD_INPUT`` 2, bad input or unusable files, damaged, foreign
    or misplaced chunk files included; ``NUMERICAL_FAILURE`` 3, no orbit of the map could be integrated)."""
    args = _parser().parse_args(sys.argv[1:] if argv is None else list(argv))
    prog = "python -m kovrod.chaosmap"
    if (problem := shadowed_package()) is not None:
        print(f"{prog}: error: {problem}", file=sys.stderr)
        return BAD_INPUT
    try:
        spec = spec_from_args(args)
        workers = None if args.workers is None else _integer(args.workers, "--workers")
        backend = "dask" if args.scheduler else args.backend
        start = time.perf_counter()
        result = chaos_map(spec, args.out, backend=backend, workers=workers, scheduler=args.scheduler,
                           progress=not args.no_progress and sys.stderr.isatty())  # logs get no bar
    except InputError as error:
        print(f"{prog}: error: {error}", file=sys.stderr)
        return BAD_INPUT
    except NumericalError as error:
        print(numerical_failure(prog, "the chaos map", error), file=sys.stderr)
        return NUMERICAL_FAILURE
    except (OSError, ValueError, KeyError, EOFError, zipfile.BadZipFile) as error:
        # unwritable --out or chunk folder, unreachable --scheduler
        print(f"{prog}: error: {type(error).__name__}: {' '.join(str(error).split())}", file=sys.stderr)
        return BAD_INPUT
    except KeyboardInterrupt:
        print(f"{prog}: interrupted; finished chunks are kept, rerun the same command to continue", file=sys.stderr)
        return UNDECIDED
    except BrokenProcessPool:
        print(f"{prog}: a worker process died (killed by a signal or out of memory); the pool is stopped, finished "
              "chunks are kept, rerun the same command to continue", file=sys.stderr)
        return UNDECIDED
    failed, orbits = int(np.isnan(result.megno).sum()), result.megno.size
    if failed == orbits:
        print(f"{prog}: numerical failure in the chaos map: no orbit of the map ({orbits} in all) could be integrated "
              f"to the tolerance {spec.tol} up to s = {spec.s_end} ({args.out} holds only NaN); shorten --s-end, or raise "
              "--samples for shorter integrations between samples", file=sys.stderr)
        return NUMERICAL_FAILURE
    regular = float(np.nanmean(result.regular_fraction()))
    lost = f", {failed} of {orbits} orbits not integrated (NaN)" if failed else ""
    print(f"{args.out}: {spec.resolution[0]} x {spec.resolution[1]} rods x {spec.ics} orbits ({spec.engine}), "
          f"mean regular fraction {regular:.3f}{lost}, {time.perf_counter() - start:.1f} s")
    return DONE


__all__ = ["BACKENDS", "BYTES_PER_SAMPLE", "CHUNK_FORMAT", "CHUNK_MEMORY", "FORMAT", "LANES", "MAX_ORBITS", "ChaosMap",
           "MapSpec", "chaos_map", "compute_chunk", "main", "spec_from_args"]

if __name__ == "__main__":
    from kovrod.chaosmap import main as _main  # the importable module, so workers can unpickle its functions

    raise SystemExit(_main())
