"""Shared fixtures of the Python suite: the built package, the CLI it is compared with, the meshes.

Run from the repository with `/usr/bin/python3 -m pytest python/tests` after building into build/
(or set ERLANGEN_BUILD to another build folder). Tests on ../shared/data/meshes skip cleanly when
that folder is absent.
"""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
BUILD = Path(os.environ.get("ERLANGEN_BUILD", REPO / "build")).resolve()
CLI = BUILD / "erlangen"
SHARED_MESHES = (REPO / ".." / "shared" / "data" / "meshes").resolve()
BAD_INPUTS = REPO / "tests" / "data" / "bad"

# The package as built (build/python/erlangen); importing it must work, or every test fails loudly.
if str(BUILD / "python") not in sys.path:
    sys.path.insert(0, str(BUILD / "python"))
import erlangen  # noqa: E402


def package_environment():
    """The environment subprocesses need to import the built package."""
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(p for p in (str(BUILD / "python"), env.get("PYTHONPATH")) if p)
    return env


def shared_mesh(name):
    """A mesh of ../shared/data/meshes, or a clean skip when the folder (or the file) is absent."""
    path = SHARED_MESHES / name
    if not path.is_file():
        pytest.skip(f"{path} is absent")
    return path


def run_cli(*args, check=True):
    done = subprocess.run([str(CLI), *map(str, args)], capture_output=True, text=True)
    if check and done.returncode != 0:
        raise AssertionError(f"erlangen {' '.join(map(str, args))}: exit {done.returncode}: {done.stderr}")
    return done


def without_timings(document):
    """A JSON document with every timing ("seconds" and "timings" keys, *_seconds fields) removed."""
    if isinstance(document, dict):
        return {k: without_timings(v) for k, v in document.items() if k not in ("seconds", "timings") and not k.endswith("_seconds")}
    if isinstance(document, list):
        return [without_timings(v) for v in document]
    return document


def cli_structure(mesh, folder, *flags):
    """`erlangen structure MESH -o FOLDER` and its structure.json."""
    run_cli("structure", mesh, "-o", folder, "-q", *flags)
    with open(Path(folder) / "structure.json") as f:
        return json.load(f)


@pytest.fixture(scope="session")
def builtin(tmp_path_factory):
    """Built-in surfaces written by `erlangen generate` (cached per session): builtin(kind, faces)."""
    folder = tmp_path_factory.mktemp("builtin")
    made = {}

    def make(kind, faces=2000, **flags):
        key = (kind, faces, tuple(sorted(flags.items())))
        if key not in made:
            path = folder / f"{kind}_{faces}_{len(made)}.obj"
            extra = [a for k, v in sorted(flags.items()) for a in (f"--{k.replace('_', '-')}", str(v))]
            run_cli("generate", kind, "--faces", faces, *extra, "-o", path, "-q")
            made[key] = path
        return made[key]

    return make


def pytest_report_header(config):
    return f"erlangen {erlangen.__file__}, CLI {CLI}, shared meshes {SHARED_MESHES if SHARED_MESHES.is_dir() else 'absent'}"
