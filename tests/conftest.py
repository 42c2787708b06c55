"""Shared test configuration."""

import os
from typing import NoReturn

import pytest
from hypothesis import settings


def in_ci() -> bool:
    """Whether the tests run in CI: ``CI`` set to anything but ``""``, ``0`` or ``false`` (.ci/run sets ``CI=true``)."""
    return os.environ.get("CI", "").lower() not in ("", "0", "false")


def missing(ci_message: str, message: str) -> NoReturn:
    """A tool or package a test needs is missing: fail in CI with ``ci_message`` (CI installs everything, so a
    skip there would pass unnoticed), skip elsewhere with ``message`` as the reason (listed by ``pytest -ra``)."""
    if in_ci():
        pytest.fail(ci_message)
    pytest.skip(message)


settings.register_profile("ci", max_examples=25, deadline=None)
settings.register_profile("dev", max_examples=10, deadline=None)
settings.load_profile("ci" if in_ci() else "dev")


@pytest.fixture(scope="session")
def repo_root():
    from pathlib import Path

    return Path(__file__).resolve().parent.parent


@pytest.fixture(scope="session")
def executed_notebook(repo_root):
    """Execute a notebook of notebooks/ once per session (nbclient, the inline backend) and return it.

    The notebook test and the documentation build share the executed notebooks.  A notebook writes
    figures only into a folder named by ``KOVROD_FIGURES``, which the kernel does not inherit here; that
    it wrote nothing into the repository (notebooks/, benchmarks/) is asserted after each run.
    """
    import nbclient
    import nbformat

    def files():
        return {path: path.stat().st_mtime_ns for folder in ("notebooks", "benchmarks")
                for path in (repo_root / folder).rglob("*") if path.is_file() and "__pycache__" not in path.parts}

    done = {}

    def execute(name):
        if name not in done:
            path = repo_root / "notebooks" / name
            notebook = nbformat.read(path, as_version=4)
            os.environ.pop("KOVROD_FIGURES", None)  # the kernel inherits this process's environment
            before = files()
            client = nbclient.NotebookClient(notebook, timeout=600, kernel_name="python3",
                                             resources={"metadata": {"path": str(path.parent)}})
            client.execute()
            after = files()
            changed = sorted(str(p.relative_to(repo_root)) for p in before.keys() | after.keys()
                             if before.get(p) != after.get(p))
            assert changed == [], f"{name} wrote into the repository: {changed}"
            done[name] = notebook
        return done[name]
    return execute


@pytest.fixture
def fresh_python():
    """Run ``program`` (``python -c``) in a fresh interpreter, where no other test has loaded modules or
    filled caches; assert it succeeded and return its standard output."""
    import subprocess
    import sys

    def run(program):
        result = subprocess.run([sys.executable, "-c", program], capture_output=True, text=True, timeout=300)
        assert result.returncode == 0, result.stderr
        return result.stdout
    return run


@pytest.fixture(scope="session")
def derived():
    """Run ``python -m kovrod.derive *argv`` in this process, once per argument list per session, and return
    ``(status, standard output, standard error)``.

    Each target's report is computed once per query and rendered in every format asked for (the command
    imports the target's module and calls its ``report``; here that call is memoised for the session),
    and the targets share the module caches with the tests that call the same functions directly.  The
    command itself, in a fresh interpreter, is tested by test_cli and test_reference (byte for byte).
    """
    import contextlib
    import importlib
    import io
    import types

    import kovrod.derive as command

    reports = {}

    def memoised(name):
        module = importlib.import_module(name)

        def report(query):
            if (name, query) not in reports:
                reports[name, query] = module.report(query)
            return reports[name, query]
        return types.SimpleNamespace(report=report)

    done = {}

    def derive(*argv):
        if argv not in done:
            out, err = io.StringIO(), io.StringIO()
            command.importlib = types.SimpleNamespace(import_module=memoised)
            try:
                with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
                    status = command.run(list(argv))
            finally:
                command.importlib = importlib
            done[argv] = (status, out.getvalue(), err.getvalue())
        return done[argv]
    return derive
