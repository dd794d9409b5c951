"""Batch runs of `structure` over many mesh files on Dask distributed (docs/python.md).

    python3 -m erlangen.batch INPUTS... -o OUT [--workers N] [--scheduler ADDRESS]
                              [--timeout S] [--resume]

INPUTS are mesh files or folders (their .obj, .off, .ply and .stl files). Each mesh is one Dask
task, which runs the mesh in a subprocess of its worker: a mesh that crashes (a segfault kills the
subprocess, not the worker), hangs past --timeout (the subprocess is killed) or is refused becomes
a row with its status and reason, never a dead batch. OUT/manifest.jsonl gets one JSON line per
mesh as each finishes, and each mesh's outputs go to OUT/<name>/ as `erlangen structure` writes
them. --resume skips the meshes already in the manifest, so a killed batch loses nothing finished
and repeats nothing. By default the meshes run on a LocalCluster of --workers processes with one
thread each (and OMP_NUM_THREADS=1); --scheduler tcp://HOST:PORT runs them on an existing cluster
whose workers can import erlangen.
"""

import argparse
import json
import os
import signal
import subprocess
import sys
import time

MESH_EXTENSIONS = (".obj", ".off", ".ply", ".stl")
MANIFEST = "manifest.jsonl"

# Every manifest row has these keys (None where they do not apply).
ROW_KEYS = ("file", "name", "status", "reason", "genus", "geometry", "vertices", "faces", "seconds",
            "relation_residual", "tau", "distortion", "warnings", "outputs")

# Single-threaded numerics in each mesh's process: the workers are the parallelism.
SINGLE_THREADED = {"OMP_NUM_THREADS": "1", "OPENBLAS_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}


def mesh_files(inputs):
    """The mesh files named by INPUTS (files as given, folders' mesh files sorted), absolute, once each."""
    files = []
    for item in inputs:
        if os.path.isdir(item):
            for entry in sorted(os.listdir(item)):
                path = os.path.join(item, entry)
                if os.path.isfile(path) and entry.lower().endswith(MESH_EXTENSIONS):
                    files.append(path)
        else:
            files.append(item)  # missing or unreadable files become rows with their reason
    seen, unique = set(), []
    for f in files:
        a = os.path.abspath(f)
        if a not in seen:
            seen.add(a)
            unique.append(a)
    return unique


def output_names(files):
    """Per file its folder under OUT: the file's stem, or its whole name when stems collide."""
    stems = {}
    for f in files:
        stem = os.path.splitext(os.path.basename(f))[0]
        stems[stem] = stems.get(stem, 0) + 1
    names = {}
    for f in files:
        base = os.path.basename(f)
        stem = os.path.splitext(base)[0]
        names[f] = stem if stems[stem] == 1 else base.replace(".", "_")
    return names


def read_manifest(path):
    """The rows of a manifest, dropping a last line a killed run left unfinished (and from the file)."""
    if not os.path.exists(path):
        return []
    with open(path, "rb") as f:
        data = f.read()
    rows, good = [], 0
    for line in data.split(b"\n"):
        if not line.strip():
            good += len(line) + 1
            continue
        try:
            rows.append(json.loads(line))
        except ValueError:
            break
        good += len(line) + 1
    good = min(good, len(data))
    if good < len(data) or (data and not data.endswith(b"\n")):
        # An interrupted write: keep the complete lines only, so the next row starts a line.
        with open(path, "wb") as f:
            f.write(data[:good].rstrip(b"\n") + (b"\n" if good else b""))
    return rows


def row_for(file, name, status, reason, seconds=None, **fields):
    row = dict.fromkeys(ROW_KEYS)
    row.update(file=file, name=name, status=status, reason=reason, seconds=seconds)
    row.update(fields)
    return row


def _child_environment():
    env = dict(os.environ)
    env.update(SINGLE_THREADED)
    # The subprocess imports this very package, wherever the worker found it.
    package_parent = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    env["PYTHONPATH"] = os.pathsep.join(p for p in (package_parent, env.get("PYTHONPATH")) if p)
    return env


def _die_with_parent():
    """In the mesh's subprocess before exec: killed when the worker that started it dies."""
    try:
        import ctypes

        ctypes.CDLL(None).prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        pass


def child_command(file, folder, options):
    """The subprocess that computes one mesh (run_one below, in a fresh interpreter)."""
    return [sys.executable, "-m", "erlangen.batch", "--run-one", file, folder, json.dumps(options)]


def run_mesh(file, name, out, timeout, options):
    """One mesh in a subprocess (the Dask task): its manifest row, whatever happens to it."""
    started = time.monotonic()
    command = child_command(file, os.path.join(out, name), options)
    try:
        done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=_child_environment(),
                              timeout=timeout, preexec_fn=_die_with_parent)
    except subprocess.TimeoutExpired:
        return row_for(file, name, "timeout", f"no result after {timeout:g} s (killed)", time.monotonic() - started)
    seconds = time.monotonic() - started
    if done.returncode < 0:
        try:
            signame = signal.Signals(-done.returncode).name
        except ValueError:
            signame = f"signal {-done.returncode}"
        return row_for(file, name, "crashed", f"the mesh's process died of {signame}", seconds)
    lines = done.stdout.decode(errors="replace").strip().splitlines()
    try:
        row = json.loads(lines[-1])
    except (IndexError, ValueError):
        stderr = done.stderr.decode(errors="replace").strip().splitlines()
        tail = stderr[-1] if stderr else f"exit status {done.returncode}, no output"
        return row_for(file, name, "failed", tail, seconds)
    row["seconds"] = seconds
    return row


def _headline(s):
    """The headline numbers of a structure: relation residual, tau, distortion."""
    fields = {}
    if s.geometry == "hyperbolic" and s.ok:
        fields["relation_residual"] = s.relation_residual
    elif s.lattice is not None:
        fields["tau"] = [s.lattice.tau.real, s.lattice.tau.imag]
    elif s.distortion is not None:
        d = s.distortion
        fields["distortion"] = {"angle_error_mean": d.angle_error_mean, "angle_error_max": d.angle_error_max,
                                "max_log_cross_ratio_error": d.max_log_cross_ratio_error, "inverted_faces": d.inverted_faces}
    return fields


def run_one(file, folder, options):
    """The subprocess: structure() on one file, its outputs written, its row printed as JSON."""
    import warnings

    import erlangen

    name = os.path.basename(folder)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        try:
            s = erlangen.structure(file, check=False, **options)
        except erlangen.InputError as e:
            print(json.dumps(row_for(file, name, "invalid_input", str(e))))
            return 0
        except erlangen.SolverError as e:
            print(json.dumps(row_for(file, name, getattr(e, "status", "failed"), str(e))))
            return 0
    fields = dict(genus=s.genus, geometry=s.geometry, vertices=s.vertices, faces=s.faces, warnings=s.warnings)
    if not s.ok:
        print(json.dumps(row_for(file, name, s.status, f"{file}: {s.reason}", **fields)))
        return 0
    fields.update(_headline(s))
    s.write(folder)
    fields["outputs"] = name
    print(json.dumps(row_for(file, name, "ok", "", **fields)))
    return 0


class Progress:
    """A one-line progress bar on a terminal (nothing otherwise)."""

    def __init__(self, total, stream=sys.stderr):
        self.total, self.stream, self.done, self.failed = total, stream, 0, 0
        self.started = time.monotonic()
        self.active = total > 0 and hasattr(stream, "isatty") and stream.isatty()
        self.draw()

    def update(self, row):
        self.done += 1
        self.failed += row["status"] != "ok"
        self.draw()

    def draw(self):
        if not self.active:
            return
        width = 30
        filled = width * self.done // max(self.total, 1)
        elapsed = time.monotonic() - self.started
        self.stream.write(f"\r[{'#' * filled}{'.' * (width - filled)}] {self.done}/{self.total} "
                          f"({self.failed} not ok) {elapsed:.0f} s ")
        self.stream.flush()

    def close(self):
        if self.active:
            self.stream.write("\n")
            self.stream.flush()


def _headline_text(row):
    if row.get("relation_residual") is not None:
        return f"relation residual {row['relation_residual']:.2g}"
    if row.get("tau") is not None:
        return f"tau {round(row['tau'][0], 6) + 0.0:.6f}{row['tau'][1]:+.6f}i"
    if row.get("distortion") is not None:
        return f"angle error {row['distortion']['angle_error_mean']:.3g}"
    return ""


def summary_table(rows, stream=sys.stdout):
    """The rows as a table, then the count per status."""
    header = ("mesh", "status", "genus", "faces", "seconds", "result")
    table = [header]
    for row in sorted(rows, key=lambda r: r["name"]):
        result = _headline_text(row) if row["status"] == "ok" else (row.get("reason") or "")
        table.append((row["name"], row["status"], "" if row.get("genus") is None else str(row["genus"]),
                      "" if row.get("faces") is None else str(row["faces"]),
                      "" if row.get("seconds") is None else f"{row['seconds']:.1f}", result[:90]))
    widths = [max(len(r[k]) for r in table) for k in range(len(header) - 1)]
    for r in table:
        stream.write("  ".join(r[k].ljust(widths[k]) for k in range(len(widths))) + "  " + r[-1] + "\n")
    counts = {}
    for row in rows:
        counts[row["status"]] = counts.get(row["status"], 0) + 1
    stream.write(", ".join(f"{n} {status}" for status, n in sorted(counts.items())) + f"; {len(rows)} meshes\n")


def run_batch(files, out, workers=1, scheduler=None, timeout=None, resume=False, options=None, stream=sys.stderr):
    """Runs every file not yet in OUT/manifest.jsonl (all of them without `resume`); returns all rows."""
    from distributed import Client, LocalCluster, as_completed

    options = options or {}
    os.makedirs(out, exist_ok=True)
    manifest = os.path.join(out, MANIFEST)
    previous = read_manifest(manifest) if resume else []
    if not resume and os.path.exists(manifest):
        os.remove(manifest)
    done_files = {row["file"] for row in previous}
    names = output_names(files)
    todo = [f for f in files if f not in done_files]
    rows = [row for row in previous if row["file"] in set(files)]
    if resume and previous:
        stream.write(f"resuming: {len(files) - len(todo)} of {len(files)} meshes already in {manifest}\n")
    if not todo:
        return rows

    cluster = None
    if scheduler:
        client = Client(scheduler)
    else:
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, host="127.0.0.1",
                               dashboard_address=None, env=dict(SINGLE_THREADED))
        client = Client(cluster)
    progress = Progress(len(todo), stream)
    try:
        futures = [client.submit(run_mesh, f, names[f], out, timeout, options, key=f"erlangen-{names[f]}-{i}", pure=False,
                                 retries=0)
                   for i, f in enumerate(todo)]
        with open(manifest, "a") as m:
            for future in as_completed(futures):
                try:
                    row = future.result()
                except Exception as e:  # the task itself failed (its worker died): still a row
                    key = future.key
                    f = todo[int(key.rsplit("-", 1)[1])]
                    row = row_for(f, names[f], "failed", f"the Dask task failed: {type(e).__name__}: {e}")
                m.write(json.dumps(row) + "\n")
                m.flush()
                os.fsync(m.fileno())
                rows.append(row)
                progress.update(row)
    finally:
        progress.close()
        client.close()
        if cluster is not None:
            cluster.close()
    return rows


def parse_arguments(argv):
    parser = argparse.ArgumentParser(prog="python3 -m erlangen.batch", description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("inputs", nargs="+", help="mesh files or folders of mesh files")
    parser.add_argument("-o", "--output", required=True, help="output folder: manifest.jsonl and one folder per mesh")
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1,
                        help="LocalCluster worker processes, one thread each (default: the CPU count)")
    parser.add_argument("--scheduler", help="address of an existing Dask scheduler, e.g. tcp://10.0.0.1:8786")
    parser.add_argument("--timeout", type=float, default=None, help="seconds per mesh before it is killed (default: none)")
    parser.add_argument("--resume", action="store_true", help="skip the meshes already in OUT/manifest.jsonl")
    parser.add_argument("--scheme", help="the flow's scheme (structure()'s scheme=)")
    parser.add_argument("--tolerance", type=float, help="the flow's tolerance")
    parser.add_argument("--quad-precision", choices=["when-needed", "always"])
    parser.add_argument("--group-path", choices=["when-needed", "words", "direct"])
    parser.add_argument("--layers", type=int, help="universal cover: word length")
    args = parser.parse_args(argv)
    if args.workers < 1:
        parser.error("--workers must be at least 1")
    if args.timeout is not None and args.timeout <= 0:
        parser.error("--timeout must be positive")
    return args


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if argv and argv[0] == "--run-one":
        return run_one(argv[1], argv[2], json.loads(argv[3]))
    args = parse_arguments(argv)
    options = {k: v for k, v in (("scheme", args.scheme), ("tolerance", args.tolerance),
                                 ("quad_precision", args.quad_precision), ("group_path", args.group_path),
                                 ("layers", args.layers)) if v is not None}
    files = mesh_files(args.inputs)
    if not files:
        sys.stderr.write("erlangen.batch: no mesh files in the inputs\n")
        return 2
    started = time.monotonic()
    rows = run_batch(files, args.output, workers=args.workers, scheduler=args.scheduler, timeout=args.timeout,
                     resume=args.resume, options=options)
    summary_table(rows)
    sys.stdout.write(f"wall time {time.monotonic() - started:.1f} s, manifest {os.path.join(args.output, MANIFEST)}\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
