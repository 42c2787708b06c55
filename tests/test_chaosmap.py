"""The chaos map: grid spec, chunks and resumption, local vs Dask backends, file format, CLI."""

import json
import os
import shutil
import signal
import subprocess
import sys

import numpy as np
import pytest

import kovrod.chaosmap as chaosmap
from kovrod.analysis.chaos import REGULAR_BELOW, Levels
from kovrod.chaosmap import FORMAT, ChaosMap, MapSpec, chaos_map, compute_chunk
from kovrod.core.errors import NumericalError
from kovrod.core.errors import InputError

# Small and quick: 3 x 3 rods, 2 orbits each, s = 30; chunks of 2 points (5 chunks).
SMALL = MapSpec(("1/2", 1), ("1/2", 2), 3, ics=2, s_end=30, samples=61, chunk_size=2)


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    """The small map computed in one uninterrupted in-process run."""
    return chaos_map(SMALL, tmp_path_factory.mktemp("ref") / "map.npz", workers=1, progress=False)


def test_grid_and_chunks():
    """linspace with end points: a in {1/2, 3/4, 1}, b in {1/2, 5/4, 2}; 9 points in chunks of 2
    give 5 chunks, the last holding the single point 8 (row-major: a = 1, b = 2)."""
    a, b = SMALL.grid()
    assert a.tolist() == [0.5, 0.75, 1.0] and b.tolist() == [0.5, 1.25, 2.0]
    assert SMALL.chunk_count() == 5
    assert list(SMALL.chunk_points(4)) == [8]
    with pytest.raises(IndexError):
        SMALL.chunk_points(5)


@pytest.mark.parametrize("kwargs, message", [
    ({"a_range": (1, 2)}, "fundamental domain"),
    ({"a_range": (0, 1)}, "0 < a0"),
    ({"b_range": (2, 1)}, "b0 <= b1"),
    ({"resolution": 0}, "resolution"),
    ({"a_range": ("1/2", "1/2"), "resolution": 3}, "single value"),
    ({"ics": 0}, "initial conditions"),
    ({"s_end": -1}, "s_end must be positive"),
    ({"tol": 1}, "tol"),
])
def test_spec_validation(kwargs, message):
    base = {"a_range": ("1/2", 1), "b_range": (1, 2), "resolution": 2}
    with pytest.raises(InputError, match=message):
        MapSpec(**{**base, **kwargs})


def test_spec_refuses_floats():
    """Floats are not exact: ranges are given as ints, Fractions or strings."""
    with pytest.raises(TypeError, match="floats are not exact"):
        MapSpec((0.5, 1), (1, 2), 2)


def test_file_format(reference, tmp_path):
    """The documented keys and shapes; the spec records every parameter exactly."""
    path = tmp_path / "copy.npz"
    reference.save(path)
    with np.load(path) as data:
        assert sorted(data.files) == ["a", "angles", "b", "drift", "fli", "megno", "spec"]
        assert data["megno"].shape == data["fli"].shape == data["drift"].shape == (3, 3, 2)
        assert data["angles"].shape == (2, 3)
        spec = json.loads(str(data["spec"]))
    assert spec["format"] == FORMAT
    assert spec["a_range"] == ["1/2", "1"] and spec["b_range"] == ["1/2", "2"]
    assert spec["levels"] == {"|g|": "1", "m.g": "0", "H": "3/2"}
    assert spec["s_end"] == "30" and spec["samples"] == 61 and spec["ics"] == 2
    loaded = ChaosMap.load(path)
    assert np.array_equal(loaded.megno, reference.megno, equal_nan=True)
    assert np.all(reference.drift < 1e-8)


def test_load_refuses_other_files(tmp_path):
    path = tmp_path / "other.npz"
    np.savez(path, spec=np.array(json.dumps({"format": "something else"})))
    with pytest.raises(InputError, match="not a kovrod chaos map"):
        ChaosMap.load(path)
    text = tmp_path / "text.npz"
    text.write_text("not an npz archive")
    with pytest.raises(InputError, match="not a kovrod chaos map"):
        ChaosMap.load(text)


def test_lagrange_row_is_regular(reference):
    """The row a = 1 (Lagrange-Poisson, integrable) is regular for every b and orbit."""
    assert reference.a[-1] == 1.0
    assert np.all(reference.megno[-1] < REGULAR_BELOW)
    assert np.all(reference.regular_fraction()[-1] == 1.0)


def test_chunks_are_deterministic(reference):
    """A chunk's result depends only on the spec: recomputing chunk 1 reproduces the map's entries
    for its points (flat indices 2, 3 -> (0, 2), (1, 0)) bit for bit."""
    chunk = compute_chunk(SMALL, 1)
    assert np.array_equal(chunk["megno"][0], reference.megno[0, 2])
    assert np.array_equal(chunk["megno"][1], reference.megno[1, 0])


def test_resumption_after_an_interrupt(reference, tmp_path, monkeypatch):
    """An interrupt during the third chunk keeps the two finished chunks; the rerun computes
    only the three missing ones and gives the same map as an uninterrupted run."""
    calls = []
    original = chaosmap.compute_chunk

    def interrupted(spec, index):
        calls.append(index)
        if len(calls) == 3:
            raise KeyboardInterrupt
        return original(spec, index)

    out = tmp_path / "map.npz"
    monkeypatch.setattr(chaosmap, "compute_chunk", interrupted)
    with pytest.raises(KeyboardInterrupt):
        chaos_map(SMALL, out, workers=1, progress=False)
    folder = tmp_path / "map.npz.chunks"
    assert sorted(p.name for p in folder.glob("chunk-*.npz")) == ["chunk-00000.npz", "chunk-00001.npz"]
    assert not out.exists()
    calls.clear()
    monkeypatch.setattr(chaosmap, "compute_chunk", lambda spec, index: calls.append(index) or original(spec, index))
    result = chaos_map(SMALL, out, workers=1, progress=False)
    assert calls == [2, 3, 4]
    assert np.array_equal(result.megno, reference.megno) and np.array_equal(result.fli, reference.fli)
    assert out.exists() and not folder.exists()


def test_max_chunks_and_rerun_of_a_finished_map(reference, tmp_path, monkeypatch):
    """max_chunks stops early (None, chunks kept); a finished file is read back, not recomputed."""
    out = tmp_path / "map.npz"
    assert chaos_map(SMALL, out, workers=1, progress=False, max_chunks=4) is None
    assert len(list((tmp_path / "map.npz.chunks").glob("chunk-*.npz"))) == 4
    result = chaos_map(SMALL, out, workers=1, progress=False)
    assert np.array_equal(result.megno, reference.megno)
    monkeypatch.setattr(chaosmap, "compute_chunk", lambda spec, index: pytest.fail("recomputed"))
    assert np.array_equal(chaos_map(SMALL, out, workers=1, progress=False).megno, reference.megno)


def test_resume_refuses_other_parameters(tmp_path):
    """Chunks of one map are never mixed into another: other s_end -> refused."""
    out = tmp_path / "map.npz"
    chaos_map(SMALL, out, workers=1, progress=False, max_chunks=1)
    other = MapSpec(("1/2", 1), ("1/2", 2), 3, ics=2, s_end=31, samples=61, chunk_size=2)
    with pytest.raises(InputError, match="other parameters"):
        chaos_map(other, out, workers=1, progress=False)


def test_failed_orbits_are_isolated(monkeypatch):
    """If one orbit cannot be integrated, the batch is bisected: only that orbit gets NaN."""
    original = chaosmap.chaos_indicators
    spec = MapSpec(("1/2", 1), (1, 1), (4, 1), ics=1, s_end=10, samples=21, chunk_size=4)
    bad_a = spec.grid()[0][2]

    def failing(a, b, x0, **kwargs):
        if np.any(np.asarray(a) == bad_a):
            raise NumericalError("step size underflow (test)")
        return original(a, b, x0, **kwargs)

    monkeypatch.setattr(chaosmap, "chaos_indicators", failing)
    chunk = compute_chunk(spec, 0)
    assert np.isnan(chunk["megno"][2, 0])
    assert np.isfinite(np.delete(chunk["megno"][:, 0], 2)).all()


@pytest.mark.slow
def test_local_pool_and_dask_agree_with_the_serial_run(reference, tmp_path):
    """Two worker processes and a Dask LocalCluster (2 workers) give the serial map bit for bit:
    each chunk is one batch whatever runs it."""
    pool = chaos_map(SMALL, tmp_path / "pool.npz", workers=2, progress=False)
    dask = chaos_map(SMALL, tmp_path / "dask.npz", backend="dask", workers=2, progress=False)
    for result in (pool, dask):
        assert np.array_equal(result.megno, reference.megno)
        assert np.array_equal(result.fli, reference.fli)
        assert result.spec == reference.spec and result.spec["engine"] == "heyoka"


def test_dask_local_cluster_runs_the_heyoka_engine(tmp_path):
    """A 2 x 2 grid on a LocalCluster of one worker process with engine="heyoka": the workers compile
    heyoka's integrator themselves, and the map equals the in-process heyoka run bit for bit."""
    spec = MapSpec(("1/2", 1), (1, 2), 2, ics=1, s_end=10, samples=21, chunk_size=2, engine="heyoka")
    here = chaos_map(spec, tmp_path / "here.npz", workers=1, progress=False)
    dask = chaos_map(spec, tmp_path / "dask.npz", backend="dask", workers=1, progress=False)
    assert dask.spec["engine"] == "heyoka" and np.array_equal(dask.megno, here.megno)


def test_engine_is_recorded_and_engines_agree(reference, tmp_path):
    """"auto" resolves when the spec is made (heyoka is installed here) and the file records it; the same
    small map with the built-in engine has a spec differing only in "engine", the same verdict at every
    orbit, and <Y> within 1e-4 on the Lagrange line a = 1 (tori, where both engines are accurate)."""
    assert SMALL.engine == "heyoka" and reference.spec["engine"] == "heyoka"
    builtin = chaos_map(MapSpec(**{**SMALL.__dict__, "engine": "taylor"}), tmp_path / "t.npz", workers=1,
                        progress=False)
    assert builtin.spec == {**reference.spec, "engine": "taylor"}
    assert ChaosMap.load(tmp_path / "t.npz").spec["engine"] == "taylor"
    assert np.array_equal(builtin.megno < REGULAR_BELOW, reference.megno < REGULAR_BELOW)
    assert np.abs(builtin.megno[-1] - reference.megno[-1]).max() < 1e-4
    with pytest.raises(InputError, match="integrator must be one of"):
        MapSpec(("1/2", 1), (1, 1), 1, engine="rk4")


def test_backend_arguments():
    with pytest.raises(InputError, match="backend"):
        chaos_map(SMALL, "unused.npz", backend="mpi")
    with pytest.raises(InputError, match="scheduler"):
        chaos_map(SMALL, "unused.npz", scheduler="tcp://127.0.0.1:8786")


def _cli(*args, **kwargs):
    return subprocess.run([sys.executable, "-m", "kovrod.chaosmap", *args], capture_output=True, text=True,
                          timeout=120, **kwargs)


@pytest.mark.parametrize("args, message", [
    (["--a-range", "1/2", "x"], "--a-range: expected an exact number"),
    (["--a-range", "1/2", "2"], "fundamental domain"),
    (["--a-range", "-1/2", "1"], "the a range must satisfy 0 < a0 <= a1, got -1/2 1"),
    (["--resolution", "2.5"], "--resolution: expected an integer"),
    (["--energy", "__import__('os')"], "--energy: expected an exact number"),
    (["--energy", "0"], "raise the energy"),
])
def test_cli_bad_input_is_one_line_and_exit_2(args, message, tmp_path):
    base = {"--a-range": ["1/2", "1"], "--b-range": ["1", "2"], "--resolution": ["2"],
            "--out": [str(tmp_path / "m.npz")], "--no-progress": [], "--workers": ["1"], "--s-end": ["5"]}
    base[args[0]] = args[1:]
    argv = [x for key, values in base.items() for x in (key, *values)]
    result = _cli(*argv)
    assert result.returncode == 2
    assert message in result.stderr and len(result.stderr.strip().splitlines()) == 1


def test_cli_writes_the_map(tmp_path):
    out = tmp_path / "m.npz"
    result = _cli("--a-range", "1", "1", "--b-range", "1/2", "2", "--resolution", "1", "--ics", "1",
                  "--s-end", "20", "--samples", "41", "--workers", "1", "--no-progress", "--out", str(out))
    assert result.returncode == 0, result.stderr
    loaded = ChaosMap.load(out)
    assert loaded.megno.shape == (1, 1, 1) and loaded.spec["s_end"] == "20"
    assert loaded.spec["engine"] == "heyoka" and "(heyoka)" in result.stdout


def test_cli_integrator_choice(tmp_path):
    """--integrator taylor is recorded in the map; an unknown integrator is one line and exit 2."""
    out = tmp_path / "m.npz"
    common = ("--a-range", "1", "1", "--b-range", "1", "1", "--resolution", "1", "--ics", "1", "--s-end", "5",
              "--samples", "11", "--workers", "1", "--no-progress", "--out", str(out))
    result = _cli(*common, "--integrator", "taylor")
    assert result.returncode == 0, result.stderr
    assert ChaosMap.load(out).spec["engine"] == "taylor"
    bad = _cli(*common, "--integrator", "rk4")
    assert bad.returncode == 2 and len(bad.stderr.strip().splitlines()) == 1 and "--integrator" in bad.stderr


# The CLI with compute_chunk replaced by one that blocks in the third chunk (after announcing it on stdout):
# the interrupt then always falls after exactly two finished chunks.
_BLOCK_IN_THIRD_CHUNK = """
import sys, time
import kovrod.chaosmap as chaosmap
original, calls = chaosmap.compute_chunk, []
def blocking(spec, index):
    calls.append(index)
    if len(calls) == 3:
        print("blocked", flush=True)
        while True:
            time.sleep(3600)
    return original(spec, index)
chaosmap.compute_chunk = blocking
raise SystemExit(chaosmap.main(sys.argv[1:]))
"""


def test_cli_sigint_keeps_finished_chunks(tmp_path):
    """A real Ctrl-C (SIGINT to the process group) while the third chunk is computed: exit 1, the two finished
    chunks on disk (exactly chunks 0 and 1), no map; rerunning the same command completes the map from them.
    The child signals on stdout when it blocks, so there is no wall-clock race."""
    out = tmp_path / "m.npz"
    args = ["--a-range", "1/2", "1", "--b-range", "1/2", "2", "--resolution", "3", "--ics", "1", "--s-end", "20",
            "--samples", "41", "--chunk-size", "1", "--workers", "1", "--no-progress", "--out", str(out)]
    # The child gets SIGINT's default disposition, as a terminal gives it: a caller that ignores SIGINT (a shell's
    # background job) would pass SIG_IGN on, and Python then installs no KeyboardInterrupt handler.
    process = subprocess.Popen([sys.executable, "-c", _BLOCK_IN_THIRD_CHUNK, *args], stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, text=True, start_new_session=True,
                               preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    try:
        assert process.stdout.readline() == "blocked\n"
    finally:
        os.killpg(process.pid, signal.SIGINT)
    _, stderr = process.communicate(timeout=60)
    folder = tmp_path / "m.npz.chunks"
    assert process.returncode == 1 and "rerun the same command" in stderr
    assert sorted(p.name for p in folder.glob("chunk-*.npz")) == ["chunk-00000.npz", "chunk-00001.npz"]
    assert not out.exists()
    rerun = _cli(*args)
    assert rerun.returncode == 0, rerun.stderr
    assert ChaosMap.load(out).megno.shape == (3, 3, 1) and not folder.exists()


def _main_error(capsys, *args):
    """Run the CLI in this process on a tiny map (one Lagrange rod, a = b = 1); return (status, stderr)."""
    base = ["--a-range", "1", "1", "--b-range", "1", "1", "--resolution", "1", "--ics", "1", "--s-end", "5",
            "--samples", "11", "--workers", "1", "--no-progress"]
    status = chaosmap.main([*base, *args])
    return status, capsys.readouterr().err


def test_cli_unusable_files_are_one_line_and_exit_2(tmp_path, capsys):
    """No traceback for: an --out that is not an .npz map, an --out inside a plain file, a damaged chunk
    spec.json.  Each gives exit 2 and one line naming the problem; the control (a fresh --out) succeeds."""
    text = tmp_path / "notes.npz"
    text.write_text("not a map")
    plain = tmp_path / "afile"
    plain.write_text("")
    damaged = tmp_path / "m.npz"
    (tmp_path / "m.npz.chunks").mkdir()
    (tmp_path / "m.npz.chunks" / "spec.json").write_text("{not json")
    for out, message in [(text, "is not a kovrod chaos map"), (plain / "x.npz", "NotADirectoryError"),
                         (damaged, "spec.json is not valid JSON")]:
        status, stderr = _main_error(capsys, "--out", str(out))
        assert status == 2 and message in stderr and len(stderr.strip().splitlines()) == 1, stderr
    assert _main_error(capsys, "--out", str(tmp_path / "fresh.npz"))[0] == 0


def test_orbit_cap():
    """10^6 orbits at most: 1000 x 1000 rods x 1 orbit is allowed in the spec, 1000 x 1000 x 2 is refused before
    anything is allocated (the message gives the count 2000000)."""
    assert MapSpec(("1/2", 1), (1, 2), (1000, 1000), ics=1).points == 10**6
    with pytest.raises(InputError, match="2000000 orbits, more than 1000000"):
        MapSpec(("1/2", 1), (1, 2), (1000, 1000), ics=2)
    with pytest.raises(InputError, match="more than"):
        MapSpec(("1/2", 1), (1, 2), (10**9, 10**9), ics=1)


def test_levels_in_the_cli_reach_the_spec():
    args = chaosmap._parser().parse_args(["--a-range", "1/4", "1", "--b-range", "1", "2", "--resolution", "3",
                                          "--mg", "1/2", "--energy", "2", "--out", "x.npz"])
    spec = chaosmap.spec_from_args(args)
    assert spec.levels == Levels(mg="1/2", energy=2) and spec.resolution == (3, 3)


def test_cli_numerical_failure_is_one_line_and_exit_3(tmp_path, monkeypatch, capsys):
    """An NumericalError escaping the map (here injected) is a numerical failure, not bad input: exit 3, one
    line naming where it stopped, no traceback."""

    def failing(*args, **kwargs):
        raise NumericalError("step size underflow; raise the precision", reached=12.5)

    monkeypatch.setattr(chaosmap, "chaos_map", failing)
    status = chaosmap.main(["--a-range", "1/2", "1", "--b-range", "1", "2", "--resolution", "2", "--no-progress",
                            "--out", str(tmp_path / "m.npz")])
    lines = capsys.readouterr().err.strip().splitlines()
    assert status == 3 and len(lines) == 1
    assert "numerical failure in the chaos map (stopped at s = 12.5): step size underflow" in lines[0]


def test_heyoka_compiles_once_per_process_not_per_chunk():
    """Two chunks in one process reuse one compiled batch integrator of the rod's variational equations
    (keyed by system, tolerance, SIMD size and thread): the second chunk compiles nothing."""
    import kovrod.numeric.backends as backends
    from kovrod.analysis.chaos import rod_variational_system

    spec = MapSpec(("1/2", 1), (1, 1), (4, 1), ics=1, s_end=5, samples=11, chunk_size=2, engine="heyoka")
    compute_chunk(spec, 0)
    mine = [k for k in backends._BATCH_INTEGRATORS if k[0] == rod_variational_system() and k[1] == repr(spec.tol)]
    integrators = [backends._BATCH_INTEGRATORS[k] for k in mine]
    compute_chunk(spec, 1)
    again = [k for k in backends._BATCH_INTEGRATORS if k[0] == rod_variational_system() and k[1] == repr(spec.tol)]
    assert len(mine) == 1 and again == mine and backends._BATCH_INTEGRATORS[mine[0]] is integrators[0]


# Damaged and mixed chunk folders.  TINY: 2 x 2 rods, one orbit each (s = 5), four chunks of one rod.
TINY_ARGS = ["--a-range", "1/2", "1", "--b-range", "1", "2", "--resolution", "2", "--ics", "1", "--s-end", "5",
             "--samples", "11", "--chunk-size", "1", "--workers", "1", "--no-progress"]
TINY = chaosmap.spec_from_args(chaosmap._parser().parse_args([*TINY_ARGS, "--out", "unused.npz"]))


@pytest.fixture(scope="module")
def tiny(tmp_path_factory):
    """The finished TINY map and the bytes of its four chunk files (each chunk computed and stored as a run does)."""
    folder = tmp_path_factory.mktemp("tiny")
    out = folder / "map.npz"
    store = chaosmap._Store(out, TINY)
    for index in range(TINY.chunk_count()):
        store.write(index, compute_chunk(TINY, index))
    chunks = {path.name: path.read_bytes() for path in sorted((folder / "map.npz.chunks").glob("chunk-*.npz"))}
    assert sorted(chunks) == [f"chunk-0000{i}.npz" for i in range(4)]
    return chaos_map(TINY, out, workers=1, progress=False), chunks


def _folder(tmp_path, chunks):
    """A chunk folder of TINY holding the given files (name -> bytes) and its spec.json."""
    out = tmp_path / "map.npz"
    folder = tmp_path / "map.npz.chunks"
    folder.mkdir()
    (folder / "spec.json").write_text(TINY.to_json())
    for name, data in chunks.items():
        (folder / name).write_bytes(data)
    return out, folder


def _refused(out, match, monkeypatch):
    """Resuming ``out`` is refused with ``match`` before any chunk is computed, and no map is written."""
    monkeypatch.setattr(chaosmap, "compute_chunk", lambda spec, index: pytest.fail("computed a chunk"))
    with pytest.raises(InputError, match=match):
        chaos_map(TINY, out, workers=1, progress=False)
    assert not out.exists()


def test_resume_from_intact_chunks_is_bit_identical(tiny, tmp_path, monkeypatch):
    """The control for the refusals below: the four chunk files as written assemble, without computing, into
    the map of the uninterrupted run, bit for bit."""
    reference, chunks = tiny
    out, folder = _folder(tmp_path, chunks)
    monkeypatch.setattr(chaosmap, "compute_chunk", lambda spec, index: pytest.fail("computed a chunk"))
    result = chaos_map(TINY, out, workers=1, progress=False)
    assert np.array_equal(result.megno, reference.megno) and np.array_equal(result.fli, reference.fli)
    assert not folder.exists()


def test_swapped_chunk_is_refused(tiny, tmp_path, monkeypatch):
    """chunk-00000.npz copied over chunk-00001.npz: refused, naming chunk-00001.npz and what it holds."""
    _, chunks = tiny
    out, _ = _folder(tmp_path, {**chunks, "chunk-00001.npz": chunks["chunk-00000.npz"]})
    _refused(out, r"chunk-00001\.npz holds chunk 0 \(grid points \[0, 1\]\), not chunk 1 .* copied over another",
             monkeypatch)


def test_chunk_of_another_spec_is_refused(tiny, tmp_path, monkeypatch):
    """A chunk of the same grid computed with s_end = 6 dropped into a folder of TINY chunks: refused by its
    spec digest, naming the file, though its index and shape fit."""
    _, chunks = tiny
    other = MapSpec(**{**TINY.__dict__, "s_end": 6})
    elsewhere = tmp_path / "other"
    assert chaos_map(other, elsewhere / "m.npz", workers=1, progress=False, max_chunks=1) is None
    foreign = (elsewhere / "m.npz.chunks" / "chunk-00000.npz").read_bytes()
    out, _ = _folder(tmp_path, {**chunks, "chunk-00000.npz": foreign})
    _refused(out, r"chunk-00000\.npz was computed for another map", monkeypatch)


def test_missing_spec_json_with_foreign_chunks(tmp_path, monkeypatch):
    """Chunks of a map with s_end = 6 whose spec.json is gone: the TINY map (s_end = 5) on the same --out refuses
    them (each chunk carries its spec) and leaves the folder as it was, so the s_end = 6 map still resumes."""
    other = MapSpec(**{**TINY.__dict__, "s_end": 6})
    out = tmp_path / "map.npz"
    assert chaos_map(other, out, workers=1, progress=False, max_chunks=2) is None
    (tmp_path / "map.npz.chunks" / "spec.json").unlink()
    _refused(out, r"chunk-00000\.npz was computed for another map.*choose another output file", monkeypatch)
    assert not (tmp_path / "map.npz.chunks" / "spec.json").exists()
    monkeypatch.undo()
    assert chaos_map(other, out, workers=1, progress=False).spec["s_end"] == "6"


def test_stray_and_recordless_files_are_refused(tiny, tmp_path, monkeypatch):
    """A chunk file of a larger grid (index 7 of a 4-chunk map) and a chunk without a record (an older format)."""
    reference, chunks = tiny
    out, folder = _folder(tmp_path, {**chunks, "chunk-00007.npz": chunks["chunk-00000.npz"]})
    _refused(out, r"chunk-00007\.npz is not a chunk of this map \(it has 4 chunks", monkeypatch)
    (folder / "chunk-00007.npz").unlink()
    np.savez_compressed(folder / "chunk-00002.npz", megno=reference.megno[1, 0][None], fli=reference.fli[1, 0][None],
                        drift=reference.drift[1, 0][None])
    _refused(out, r"chunk-00002\.npz has no chunk record", monkeypatch)


def test_flipped_bits_and_truncations_are_refused_or_harmless(tiny, tmp_path):
    """One bit flipped in every byte of a chunk file (bit i mod 8 of byte i), and the file cut at every fifth
    length: reading it either refuses it (InputError naming the file, never another exception) or, for bytes
    the zip format does not check (time stamps, unused fields), gives exactly the values written.  Most are
    refused."""
    reference, chunks = tiny
    out, folder = _folder(tmp_path, {})
    good = chunks["chunk-00001.npz"]
    path = folder / "chunk-00001.npz"
    store = chaosmap._Store(out, TINY)
    refused = harmless = 0
    damaged = [good[:i] + bytes([good[i] ^ (1 << i % 8)]) + good[i + 1:] for i in range(len(good))]
    cut = [good[:n] for n in range(0, len(good), 5)]
    for data in damaged + cut:
        path.write_bytes(data)
        try:
            values = store.read(1)
        except InputError as error:
            assert str(path) in str(error) and "delete it" in str(error)
            refused += 1
        else:
            assert all(values[name].tolist() == [[getattr(reference, name)[0, 1, 0]]]
                       for name in ("megno", "fli", "drift"))
            harmless += 1
    assert refused + harmless == len(damaged) + len(cut) and refused > 2 * harmless


def test_cli_damaged_chunk_is_one_line_exit_2(tiny, tmp_path, capsys):
    """Through the command line: a flipped bit in the compressed values (a zlib.error or bad CRC underneath)
    and a file cut in half are each one line, exit 2, naming the file; no map is written."""
    _, chunks = tiny
    good = chunks["chunk-00001.npz"]
    for data in (good[:200] + bytes([good[200] ^ 4]) + good[201:], good[: len(good) // 2]):
        out, folder = _folder(tmp_path, {**chunks, "chunk-00001.npz": data})
        status = chaosmap.main([*TINY_ARGS, "--out", str(out)])
        err = capsys.readouterr().err
        assert status == 2 and len(err.strip().splitlines()) == 1, err
        assert f"{folder / 'chunk-00001.npz'} is damaged" in err and "Traceback" not in err
        assert not out.exists()
        shutil.rmtree(folder)


# The CLI with compute_chunk replaced by one that announces its worker's pid on stdout and then blocks forever.
_BLOCK_IN_WORKERS = """
import os, sys, time
import kovrod.chaosmap as chaosmap
def blocking(spec, index):
    os.write(1, f"{os.getpid()}{chr(10)}".encode())  # one write: the two workers' lines never interleave
    while True:
        time.sleep(3600)
chaosmap.compute_chunk = blocking
raise SystemExit(chaosmap.main(sys.argv[1:]))
"""


def _announced(parent, count=2):
    """The process ids the blocked workers printed (skipping blank lines; at end of file, those read)."""
    pids = []
    while len(pids) < count and (line := parent.stdout.readline()):
        pids += [int(line)] if line.strip() else []
    return pids


@pytest.mark.skipif((os.cpu_count() or 1) < 2, reason="a pool of two workers needs two cores (the workers bound)")
@pytest.mark.parametrize("watch", ["kernel", "thread"])
def test_killed_parent_leaves_no_worker(tmp_path, watch):
    """SIGKILL to the process running a map on a pool of two workers (each blocked in its chunk): every process
    it started is gone within 30 s (the workers would otherwise block forever, holding the parent's pipes).
    Both ways a worker watches its parent: the kernel's parent-death signal (Linux) and, with that switched
    off, the thread polling os.getppid() (what other systems get)."""
    import psutil

    args = [*TINY_ARGS[:-3], "--workers", "2", "--no-progress", "--out", str(tmp_path / "m.npz")]
    script = _BLOCK_IN_WORKERS
    if watch == "thread":
        script = script.replace("chaosmap.compute_chunk = blocking", "chaosmap.compute_chunk = blocking\n"
                                "chaosmap._kernel_kills_on_parent_death = lambda: False")
    parent = subprocess.Popen([sys.executable, "-c", script, *args], stdout=subprocess.PIPE,
                              stderr=subprocess.DEVNULL, text=True)
    workers = []
    try:
        announced = set(_announced(parent))
        workers = psutil.Process(parent.pid).children(recursive=True)
        assert announced <= {worker.pid for worker in workers}
        parent.kill()
        parent.wait(timeout=30)
        gone, alive = psutil.wait_procs(workers, timeout=30)
        assert alive == [] and len(gone) == len(workers)
    finally:
        parent.kill()
        for worker in workers:
            if worker.is_running():
                worker.kill()
        parent.stdout.close()


@pytest.mark.skipif((os.cpu_count() or 1) < 2, reason="a pool of two workers needs two cores (the workers bound)")
def test_killed_worker_is_one_line_exit_1(tmp_path):
    """SIGKILL to one of two pool workers (an out-of-memory kill): the map stops with one line and exit 1 (the
    finished chunks kept, like an interrupt), and the other worker is stopped with the pool."""
    import psutil

    args = [*TINY_ARGS[:-3], "--workers", "2", "--no-progress", "--out", str(tmp_path / "m.npz")]
    parent = subprocess.Popen([sys.executable, "-c", _BLOCK_IN_WORKERS, *args], stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, text=True)
    try:
        first, second = (psutil.Process(pid) for pid in _announced(parent))
        first.kill()
        _, stderr = parent.communicate(timeout=60)
        assert parent.returncode == 1 and len(stderr.strip().splitlines()) == 1, stderr
        assert "a worker process died" in stderr and "rerun the same command" in stderr
        assert psutil.wait_procs([second], timeout=30)[1] == []
    finally:
        parent.kill()
        parent.communicate()


def test_worker_bound(tmp_path, capsys):
    """At most os.cpu_count() workers: one more is refused before any process starts or any file is written,
    in one line (exit 2) on the command line."""
    cores = os.cpu_count() or 1
    with pytest.raises(InputError, match=f"at most {cores} workers on this machine .*got {cores + 1}"):
        chaos_map(TINY, tmp_path / "m.npz", workers=cores + 1, progress=False)
    status = chaosmap.main([*TINY_ARGS[:-3], "--workers", str(cores + 1), "--no-progress",
                            "--out", str(tmp_path / "m.npz")])
    err = capsys.readouterr().err
    assert status == 2 and len(err.strip().splitlines()) == 1 and f"at most {cores} workers" in err
    assert list(tmp_path.iterdir()) == []


def test_sample_bound():
    """Lanes x samples x BYTES_PER_SAMPLE stays within CHUNK_MEMORY, the orbits of a chunk counted in lanes of 8:
    64 orbits per chunk (32 rods x 2) allow 2**30 / (256 * 64) = 65536 samples and refuse 65537; a map of fewer
    rods than the chunk size counts its own orbits, 4 (2 x 2 rods x 1), padded to 8 lanes: 524288 samples;
    10**8 samples of one orbit (8 lanes, about 191 GiB) are refused with what to pass."""
    base = {"a_range": ("1/2", 1), "b_range": (1, 2), "resolution": 8, "ics": 2, "chunk_size": 32}
    assert chaosmap.BYTES_PER_SAMPLE * 64 * 65536 == chaosmap.CHUNK_MEMORY and chaosmap.LANES == 8
    assert MapSpec(**base, samples=65536).samples == 65536
    with pytest.raises(InputError, match=r"65537 samples of the 64 orbits of a chunk \(64 lanes\) need about 1.0 GiB"
                                         ".*at most 65536 samples"):
        MapSpec(**base, samples=65537)
    small = {**base, "resolution": 2, "ics": 1}
    assert MapSpec(**small, samples=524288).samples == 524288
    with pytest.raises(InputError, match=r"of the 4 orbits of a chunk \(8 lanes\).*at most 524288 samples"):
        MapSpec(**small, samples=524289)
    with pytest.raises(InputError, match="need about 190.7 GiB"):
        MapSpec(("1", 1), (1, 1), 1, ics=1, samples=10**8)


def test_cli_sample_bound_is_one_line_exit_2(tmp_path, capsys):
    """--samples 100000000 (6 GB before the bound) is refused in one line before any file is written."""
    status = chaosmap.main([*TINY_ARGS, "--samples", "100000000", "--out", str(tmp_path / "m.npz")])
    err = capsys.readouterr().err
    assert status == 2 and len(err.strip().splitlines()) == 1, err
    assert "more than the 1 GiB a chunk may take; pass at most" in err and list(tmp_path.iterdir()) == []


def test_cli_all_orbits_failed_is_exit_3(tmp_path, capsys):
    """--s-end 1e9 on one rod: heyoka's step budget runs out between two samples, so no orbit is integrated.
    That is a numerical failure (exit 3, one line saying what to change), not a map with "mean regular
    fraction nan" and exit 0."""
    status, stderr = _main_error(capsys, "--s-end", "1e9", "--out", str(tmp_path / "m.npz"))
    assert status == 3 and len(stderr.strip().splitlines()) == 1, stderr
    assert "no orbit of the map (1 in all) could be integrated" in stderr and "shorten --s-end" in stderr


def test_cli_some_orbits_failed_is_exit_0_and_counted(tmp_path, monkeypatch, capsys):
    """One orbit of the 4 of TINY that cannot be integrated (injected at a = 1/2, b = 2) leaves a usable map:
    exit 0, and the summary line counts the NaN orbit instead of hiding it in the mean."""
    original = chaosmap.chaos_indicators

    def failing(a, b, x0, **kwargs):
        if np.any((np.asarray(a) == 0.5) & (np.asarray(b) == 2.0)):
            raise NumericalError("step size underflow (test)")
        return original(a, b, x0, **kwargs)

    monkeypatch.setattr(chaosmap, "chaos_indicators", failing)
    status = chaosmap.main([*TINY_ARGS, "--out", str(tmp_path / "m.npz")])
    out = capsys.readouterr().out
    assert status == 0 and "1 of 4 orbits not integrated (NaN)" in out
    assert np.isnan(ChaosMap.load(tmp_path / "m.npz").megno[0, 1, 0])


def test_damaged_map_file_is_refused_or_harmless(tiny, tmp_path):
    """A finished map with one bit flipped in every third byte (the zip format's CRC-32 guards each array):
    ChaosMap.load either refuses it (InputError naming the file, never a zlib.error or other traceback) or
    reads exactly the map written."""
    reference, _ = tiny
    path = tmp_path / "map.npz"
    reference.save(path)
    good = path.read_bytes()
    refused = 0
    for i in range(0, len(good), 3):
        path.write_bytes(good[:i] + bytes([good[i] ^ (1 << i % 8)]) + good[i + 1:])
        try:
            loaded = ChaosMap.load(path)
        except InputError as error:
            assert str(error).startswith(f"{path} is not a kovrod chaos map")
            refused += 1
        else:
            assert loaded.spec == reference.spec
            assert all(np.array_equal(getattr(loaded, name), getattr(reference, name))
                       for name in ("a", "b", "megno", "fli", "drift", "angles"))
    assert refused > len(good) // 6
