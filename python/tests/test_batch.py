"""python3 -m erlangen.batch: one row per mesh whatever happens to it, a killed batch resumed."""

import json
import os
import signal
import subprocess
import sys
import time

import pytest

from conftest import BAD_INPUTS, package_environment, run_cli, shared_mesh
from erlangen import batch

BATCH = [sys.executable, "-m", "erlangen.batch"]


def manifest_rows(out):
    path = out / "manifest.jsonl"
    if not path.exists():
        return []
    rows = []
    for line in path.read_text().splitlines():
        try:
            rows.append(json.loads(line))
        except ValueError:  # a line the kill cut short
            pass
    return rows


def test_a_killed_batch_resumes_with_every_mesh_exactly_once(tmp_path):
    # The slower meshes last, so that the kill after the third row leaves work to resume.
    meshes = [shared_mesh(name) for name in ("torus.obj", "spot.obj", "eight.off", "genus2.off", "cow.off", "eight_hole.off")]
    bad = tmp_path / "broken.off"
    bad.write_text("OFF\n3 1 0\n0 0 0\n1 0 0\n")  # ends after 2 of its 3 vertices
    inputs = [str(meshes[0]), str(bad)] + [str(m) for m in meshes[1:]]
    out = tmp_path / "out"
    command = BATCH + inputs + ["-o", str(out), "--workers", "2", "--timeout", "120"]
    # Its own session: the kill takes the scheduler, the workers and the meshes' processes with it.
    first = subprocess.Popen(command, env=package_environment(), stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                             start_new_session=True)
    deadline = time.monotonic() + 120
    while len(manifest_rows(out)) < 3 and first.poll() is None and time.monotonic() < deadline:
        time.sleep(0.05)
    os.killpg(first.pid, signal.SIGKILL)
    first.wait()
    before = manifest_rows(out)
    assert 3 <= len(before) < len(inputs), f"{len(before)} rows when killed"

    second = subprocess.run(command + ["--resume"], env=package_environment(), capture_output=True, text=True, timeout=180)
    assert second.returncode == 0, second.stderr
    rows = manifest_rows(out)
    assert sorted(row["file"] for row in rows) == sorted(os.path.abspath(f) for f in inputs)
    assert rows[:len(before)] == before  # nothing finished was lost or repeated
    assert f"resuming: {len(before)} of {len(inputs)} meshes already in" in second.stderr

    by_name = {row["name"]: row for row in rows}
    broken = by_name["broken"]
    cli = run_cli("info", bad, check=False)
    assert broken["status"] == "invalid_input"
    assert broken["reason"] == cli.stderr.strip().removeprefix("erlangen: error: ")
    assert "ends after 2 of 3 vertices" in broken["reason"]
    for name in ("torus", "spot", "eight", "genus2", "cow", "eight_hole"):
        row = by_name[name]
        assert row["status"] == "ok", row
        assert set(row) == set(batch.ROW_KEYS)
        assert (out / name / "structure.json").is_file()
        with open(out / name / "structure.json") as f:
            assert json.load(f)["topology"]["faces"] == row["faces"]
    assert by_name["genus2"]["relation_residual"] < 1e-9 and by_name["genus2"]["genus"] == 2
    assert by_name["torus"]["tau"][1] > 0
    assert by_name["spot"]["distortion"]["inverted_faces"] == 0
    # The summary table: one line per mesh and the counts.
    assert "6 ok" in second.stdout and "1 invalid_input" in second.stdout and "7 meshes" in second.stdout

    # Resumed again: nothing left to do, nothing repeated.
    third = subprocess.run(command + ["--resume"], env=package_environment(), capture_output=True, text=True, timeout=60)
    assert third.returncode == 0 and len(manifest_rows(out)) == len(inputs)


def test_an_existing_scheduler_runs_the_same_tasks(builtin, tmp_path):
    from distributed import LocalCluster

    with LocalCluster(n_workers=1, threads_per_worker=1, processes=False, protocol="tcp://", host="127.0.0.1",
                      dashboard_address=None) as cluster:
        assert cluster.scheduler_address.startswith("tcp://127.0.0.1:")
        out = tmp_path / "out"
        inputs = [str(builtin("torus", 1000)), str(BAD_INPUTS / "nonmanifold_edge.obj")]
        rows = batch.run_batch(inputs, str(out), scheduler=cluster.scheduler_address, timeout=60)
    assert sorted(row["status"] for row in rows) == ["invalid_input", "ok"]
    assert [row["status"] for row in manifest_rows(out)] == [row["status"] for row in rows]


def run_fake(monkeypatch, tmp_path, code, timeout=30):
    """run_mesh with the mesh's process replaced by `code`."""
    monkeypatch.setattr(batch, "child_command", lambda file, folder, options: [sys.executable, "-c", code])
    return batch.run_mesh(str(tmp_path / "m.off"), "m", str(tmp_path), timeout, {})


def test_a_crash_is_a_row(monkeypatch, tmp_path):
    row = run_fake(monkeypatch, tmp_path, "import os, signal; os.kill(os.getpid(), signal.SIGSEGV)")
    assert row["status"] == "crashed" and row["reason"] == "the mesh's process died of SIGSEGV"
    assert set(row) == set(batch.ROW_KEYS)


def test_a_hang_past_the_timeout_is_a_row(monkeypatch, tmp_path):
    started = time.monotonic()
    row = run_fake(monkeypatch, tmp_path, "import time; time.sleep(60)", timeout=0.5)
    assert row["status"] == "timeout" and row["reason"] == "no result after 0.5 s (killed)"
    assert time.monotonic() - started < 10


def test_a_process_that_fails_without_a_row_is_a_row(monkeypatch, tmp_path):
    row = run_fake(monkeypatch, tmp_path, "import sys; sys.stderr.write('first\\nMemoryError: out of memory\\n'); sys.exit(3)")
    assert row["status"] == "failed" and row["reason"] == "MemoryError: out of memory"


def test_a_half_written_manifest_line_is_dropped(tmp_path):
    path = tmp_path / "manifest.jsonl"
    path.write_text('{"file": "/a.off", "status": "ok"}\n{"file": "/b.o')
    assert batch.read_manifest(str(path)) == [{"file": "/a.off", "status": "ok"}]
    assert path.read_text() == '{"file": "/a.off", "status": "ok"}\n'


def test_inputs_and_output_names(tmp_path):
    for name in ("b.obj", "a.off", "a.ply", "notes.txt"):
        (tmp_path / name).write_text("")
    files = batch.mesh_files([str(tmp_path), str(tmp_path / "b.obj")])
    assert [os.path.basename(f) for f in files] == ["a.off", "a.ply", "b.obj"]
    assert sorted(batch.output_names(files).values()) == ["a_off", "a_ply", "b"]


def test_usage_errors():
    done = subprocess.run(BATCH + ["x.off", "-o", "/tmp/never", "--workers", "0"], env=package_environment(),
                          capture_output=True, text=True)
    assert done.returncode == 2 and "--workers must be at least 1" in done.stderr
    with pytest.raises(SystemExit):
        batch.parse_arguments([])
