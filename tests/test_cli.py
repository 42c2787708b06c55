"""The command line, run as a user runs it: in a subprocess."""

import json
import os
import subprocess
import sys

import pytest
from sympy.parsing.sympy_parser import parse_expr

from kovrod.models.kirchhoff import static_system
from kovrod.core.system import canonical


def derive(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "kovrod.derive", *args], capture_output=True, text=True,
                          cwd=cwd, timeout=300)


def test_static_and_integrals_at_the_kovalevskaya_point():
    result = derive("static", "integrals", "--a", "1/2", "--b", "1")
    assert result.returncode == 0, result.stderr
    assert "[proved] conserved (C4)" in result.stdout
    # static: divergence, swap, Hamiltonian, 2 Casimirs, Jacobi = 6; integrals: H and 2 Casimirs
    # conserved, C4 conserved, C1-C3 = derived (3), six brackets, independence = 14.
    assert result.stdout.splitlines()[-1] == ("20 checks: 20 proved, 0 paper claims that differ, "
                                              "0 negative controls refuted as designed, 0 undecided")


def test_json_schema_and_parseable_expressions():
    result = derive("static", "integrals", "--a", "0.5", "--b", "1", "--format", "json")
    assert result.returncode == 0, result.stderr
    document = json.loads(result.stdout)
    assert set(document) >= {"kovrod", "static", "integrals", "summary"}
    static = document["static"]
    assert static["parameters"] == {"a": "1/2", "b": "1"}
    assert static["variables"] == ["k1", "k2", "k3", "g1", "g2", "g3"]
    system = static_system("1/2", 1)
    names = {v.name: v for v in system.variables}
    for name, text in static["rhs"].items():
        assert canonical(parse_expr(text, local_dict=names) - system.field[names[name]]) == 0
    for target in ("static", "integrals"):
        for check in document[target]["checks"]:
            assert {"kind", "subjects", "status", "method", "detail"} <= set(check)
            assert check["status"] in {"proved", "refuted", "undecided"}
    subjects = [c["subjects"] for c in document["integrals"]["checks"] if c["kind"] == "involution"]
    assert len(subjects) == 6 and ["C1", "C4"] in subjects


def test_refutation_off_the_point_still_exits_zero():
    result = derive("integrals", "--a", "1/3", "--b", "1")
    assert result.returncode == 0
    assert "[refuted] conserved (C4)" in result.stdout


@pytest.mark.parametrize(
    "args, message",
    [
        (["--a", "0"], "--a: a must be positive, got 0"),
        (["--a", "-1"], "--a: a must be positive, got -1"),
        (["--b=-1/2"], "--b: b must be positive, got -1/2"),
        (["--b", "-1/2"], "--b: b must be positive, got -1/2"),  # a value, not an unknown option "-1/2"
        (["--a", "-.25"], "--a: a must be positive, got -1/4"),
        (["--c", "-1"], "--c: the wave speed must satisfy c^2 != 1"),
        (["--a", "abc"], "--a: expected an exact number"),
        (["--b", "__import__('os').system('touch PWNED')"], "--b: expected an exact number"),
        (["nosuchtarget"], "unknown target 'nosuchtarget'"),
        (["--format", "pdf"], "invalid choice"),
    ],
)
def test_bad_input_gives_one_line_and_exit_2(args, message, tmp_path):
    result = derive("static", *args, cwd=tmp_path) if args[0].startswith("--") else derive(*args, cwd=tmp_path)
    assert result.returncode == 2
    assert result.stdout == ""
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and message in lines[0]
    assert "Traceback" not in result.stderr
    assert not (tmp_path / "PWNED").exists()


def test_out_writes_atomically_and_deterministically(tmp_path):
    first = derive("static", "--a", "1/2", "--b", "1", "--format", "json", "--out", str(tmp_path / "x" / "y"))
    assert first.returncode == 0 and first.stdout == f"wrote {tmp_path / 'x' / 'y' / 'kovrod.json'}\n"
    written = (tmp_path / "x" / "y" / "kovrod.json").read_bytes()
    second = derive("static", "--a", "1/2", "--b", "1", "--format", "json")
    assert second.stdout.encode() == written
    assert [p.name for p in (tmp_path / "x" / "y").iterdir()] == ["kovrod.json"]


def test_out_into_a_file_is_a_one_line_error_and_files_get_plain_permissions(tmp_path):
    blocker = tmp_path / "afile"
    blocker.write_text("")
    result = derive("static", "--out", str(blocker / "sub"))
    assert result.returncode == 4 and "Traceback" not in result.stderr  # the system refused: not bad input (2)
    assert len(result.stderr.strip().splitlines()) == 1 and "cannot write into" in result.stderr
    written = derive("static", "--out", str(tmp_path / "ok"))
    assert written.returncode == 0
    mask = os.umask(0)
    os.umask(mask)
    assert (tmp_path / "ok" / "kovrod.txt").stat().st_mode & 0o777 == 0o666 & ~mask  # as a plain open() would


def test_huge_exponents_are_refused_quickly():
    result = derive("static", "--a", "1e99999999")
    assert result.returncode == 2 and "at most 60 digits" in result.stderr


def test_parameters_are_bounded_by_digits_and_refused_in_well_under_a_second():
    """--a 1e999 used to hang twistless for minutes: now one line naming the limit, before any derivation."""
    for text, digits in (("1e999", "1000"), ("1" * 33 + "/" + "1" * 32, "65")):
        result = derive("twistless", "--a", text)
        assert result.returncode == 2 and result.stdout == ""
        lines = result.stderr.strip().splitlines()
        assert len(lines) == 1 and "at most 60 digits" in lines[0] and f"this one has {digits}" in lines[0]
        assert len(lines[0]) < 220  # the offending text is echoed cut short


def test_numerical_failure_has_its_own_exit_status_and_one_line():
    """numeric --a 1e-9: valid input, but the orbit cannot be integrated in the time budget -> exit 3."""
    result = derive("numeric", "--a", "1e-9", "--b", "1")
    assert result.returncode == 3 and result.stdout == ""
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in result.stderr
    assert "numerical failure in target numeric" in lines[0] and "at s = " in lines[0]
    assert "increase time_budget" in lines[0] or "tighten" in lines[0] or "raise" in lines[0]


@pytest.mark.parametrize("args, note", [(["static", "--c", "1/2"], "--c is not used by static"),
                                        (["static", "--weight", "4", "--c", "2"], "--c, --weight are not used"),
                                        (["audit", "--a", "1/2"], "--a is not used by audit")])
def test_unused_options_are_noted_in_one_line(args, note):
    result = derive(*args)
    assert result.returncode == 0
    notes = [line for line in result.stderr.splitlines() if "note:" in line]
    assert len(notes) == 1 and note in notes[0]
    assert "note:" not in derive("static", "--a", "1/2").stderr


def test_the_option_table_matches_what_each_target_reads(repo_root):
    """kovrod.targets.OPTIONS must name exactly the query fields each target module reads."""
    import re

    from kovrod.targets import OPTIONS, TARGETS

    for name, (module, _) in TARGETS.items():
        source = (repo_root / (module.replace(".", "/") + ".py")).read_text()
        assert set(re.findall(r"query\.(a|b|c|weight|budget|branch|nu|tau)\b", source)) == set(OPTIONS[name]), name


def test_a_clone_named_kovrod_in_the_current_folder_is_explained(tmp_path, repo_root):
    """Reproduces the editable install: its import hook comes after the search of the current folder, so a
    folder ./kovrod without __init__.py becomes a namespace package.  One line says what is wrong."""
    (tmp_path / "kovrod").mkdir()
    program = f"""
import importlib.machinery, runpy, sys
class Editable:  # what pip install -e puts at the end of sys.meta_path
    @staticmethod
    def find_spec(name, path=None, target=None):
        if name.startswith("kovrod."):
            return importlib.machinery.PathFinder.find_spec(name, [{str(repo_root / 'kovrod')!r}])
sys.meta_path.insert(sys.meta_path.index(importlib.machinery.PathFinder) + 1, Editable)
sys.argv = ["derive", "static"]
runpy.run_module("kovrod.derive", run_name="__main__")
"""
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    result = subprocess.run([sys.executable, "-c", program], capture_output=True, text=True, cwd=tmp_path, env=env,
                            timeout=120)
    assert result.returncode == 2 and "Traceback" not in result.stderr
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and "hides the installed kovrod package" in lines[0]


@pytest.mark.slow
def test_chaos_on_a_stiff_rod_is_a_numerical_failure_not_a_traceback():
    """derive chaos --a 1e-6 --b 1 used to end in an NumericalError traceback (about a minute of work)."""
    result = derive("chaos", "--a", "1e-6", "--b", "1")
    assert result.returncode == 3 and "Traceback" not in result.stderr
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and "numerical failure in target chaos" in lines[0] and "at s = " in lines[0]


def test_version():
    from kovrod import __version__

    result = derive("--version")
    assert result.returncode == 0 and result.stdout.strip() == f"kovrod {__version__}"


def test_out_lists_every_file_it_wrote(tmp_path):
    result = derive("static", "--a", "1/2", "--b", "1", "--format", "latex", "--out", str(tmp_path))
    listed = sorted(line.removeprefix("wrote ") for line in result.stdout.splitlines())
    assert listed == sorted(str(p) for p in tmp_path.iterdir()) == [
        str(tmp_path / name) for name in ("kovrod.sty", "kovrod.tex", "static.tex")]


def test_progress_on_a_terminal_and_nothing_otherwise(monkeypatch, capsys):
    """With standard error a terminal tqdm draws a bar naming the target; piped, standard error stays empty."""
    import io

    from kovrod.derive import run

    piped = derive("static", "--a", "1/2", "--b", "1")
    assert piped.returncode == 0 and piped.stderr == ""

    class Terminal(io.StringIO):
        def isatty(self):
            return True

    terminal = Terminal()
    monkeypatch.setattr(sys, "stderr", terminal)
    assert run(["static", "--a", "1/2", "--b", "1"]) == 0
    # The bar names the target and counts targets (tqdm may skip the final 1/1 frame: leave=False clears it).
    assert "static" in terminal.getvalue() and "/1 [" in terminal.getvalue()


def test_symbolic_targets_do_not_import_numpy(fresh_python):
    """The default run is symbolic: numpy (about a third of sympy's import time) is loaded only by numerical targets."""
    program = ("import io, contextlib, sys; from kovrod.derive import run; "
               "out = io.StringIO(); contextlib.redirect_stdout(out).__enter__(); "
               "status = run(['static', 'integrals', '--a', '1/2', '--b', '1']); "
               "sys.__stdout__.write(f'{status} {\"numpy\" in sys.modules}')")
    assert fresh_python(program) == "0 False"


def test_out_on_a_full_disk_replaces_nothing_and_leaves_no_temporary(tmp_path, monkeypatch, capsys):
    """All files go to temporaries first, then are renamed: ENOSPC while writing the second file (injected)
    leaves the first one as it was, removes every temporary and exits 4 (an OS error, not bad input).  An
    existing file keeps its mode; a temporary left by a killed run is removed."""
    import errno

    import kovrod.cli
    from kovrod.derive import run

    old = tmp_path / "kovrod.tex"
    old.write_text("old")
    old.chmod(0o640)
    (tmp_path / ".kovrod.tex.killed.tmp").write_text("left by a SIGKILL")
    real_fdopen, opened = os.fdopen, []

    def filling(handle, mode):
        stream = real_fdopen(handle, mode)
        opened.append(stream)
        if len(opened) == 2:
            def full(data):
                raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
            stream.write = full
        return stream

    monkeypatch.setattr(kovrod.cli.os, "fdopen", filling)
    assert run(["static", "--a", "1/2", "--b", "1", "--format", "latex", "--out", str(tmp_path)]) == 4
    assert "No space left on device" in capsys.readouterr().err
    assert old.read_text() == "old" and sorted(p.name for p in tmp_path.iterdir()) == ["kovrod.tex"]
    monkeypatch.setattr(kovrod.cli.os, "fdopen", real_fdopen)
    assert run(["static", "--a", "1/2", "--b", "1", "--format", "latex", "--out", str(tmp_path)]) == 0
    assert old.read_text() != "old" and old.stat().st_mode & 0o777 == 0o640
    assert sorted(p.name for p in tmp_path.iterdir()) == ["kovrod.sty", "kovrod.tex", "static.tex"]


def test_interrupt_is_one_line_and_exit_130(monkeypatch, capsys):
    import kovrod.derive

    def interrupted(argv):
        raise KeyboardInterrupt

    monkeypatch.setattr(kovrod.derive, "run", interrupted)
    monkeypatch.setattr(sys, "argv", ["derive", "static"])
    with pytest.raises(SystemExit) as done:
        kovrod.derive.main()
    assert done.value.code == 130
    assert capsys.readouterr().err == "python -m kovrod.derive: interrupted; no --out file was replaced in part\n"


@pytest.mark.parametrize("signal_name", ["SIGINT", "SIGTERM"])
def test_a_signal_during_a_long_target_is_one_line(signal_name, tmp_path):
    """A real signal to a running search (weight 8 over the plane takes well over the wait): one line, exit 130,
    nothing in --out (timeout: a hang guard only)."""
    import signal
    import time

    process = subprocess.Popen([sys.executable, "-m", "kovrod.derive", "search", "--weight", "8", "--out",
                                str(tmp_path)], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    time.sleep(6)
    process.send_signal(getattr(signal, signal_name))
    out, err = process.communicate(timeout=120)
    assert process.returncode == 130 and out == "" and "Traceback" not in err
    assert err.strip().splitlines() == ["python -m kovrod.derive: interrupted; no --out file was replaced in part"]
    assert list(tmp_path.iterdir()) == []


def test_an_unwritable_or_empty_out_is_refused_before_any_target_runs(tmp_path):
    """--out into a folder that cannot be made fails at once (exit 4; it once ran every default target first),
    and an empty --out is bad input (it once wrote to standard output)."""
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    result = derive("audit", "--out", str(blocker / "sub"))
    assert result.returncode == 4 and result.stdout == "" and result.stderr.count("\n") == 1
    assert "cannot write into" in result.stderr and "== audit" not in result.stdout
    empty = derive("static", "--a", "1/2", "--b", "1", "--out", "")
    assert empty.returncode == 2 and empty.stdout == "" and "--out needs a folder name" in empty.stderr
