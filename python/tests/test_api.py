"""The module's functions against the CLI: the same numbers, the same messages, the input's numbering."""

import json
import threading
import time
import warnings

import numpy as np
import pytest

from conftest import BAD_INPUTS, cli_structure, erlangen, run_cli, shared_mesh, without_timings


def su11_from_json(entry):
    return np.array([[complex(*z) for z in row] for row in entry])


def edge_rows(V, F):
    """The positions' metric as 'i j length' rows, computed here (not by the library)."""
    edges = np.sort(np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), axis=1)
    edges = np.unique(edges, axis=0)
    return np.column_stack([edges, np.linalg.norm(V[edges[:, 0]] - V[edges[:, 1]], axis=1)])


# ---- reading and info ----

def test_read_mesh_gives_float64_positions_and_int64_triangles(builtin):
    V, F = erlangen.read_mesh(builtin("torus", 1000))
    assert V.dtype == np.float64 and V.ndim == 2 and V.shape[1] == 3
    assert F.dtype == np.int64 and F.ndim == 2 and F.shape[1] == 3
    assert F.min() == 0 and F.max() == len(V) - 1


def test_read_mesh_warns_when_it_triangulates_polygons(tmp_path):
    path = tmp_path / "quad.off"
    path.write_text("OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n")
    with pytest.warns(erlangen.ErlangenWarning, match="1 polygon with more than 3 sides was fan-triangulated"):
        V, F = erlangen.read_mesh(path)
    assert F.tolist() == [[0, 1, 2], [0, 2, 3]]


@pytest.mark.parametrize("name", ["nonmanifold_edge.obj", "two_components.obj", "unreferenced_vertex.obj",
                                  "nonorientable_moebius.obj"])
def test_info_is_the_cli_info(name):
    path = BAD_INPUTS / name
    cli = json.loads(run_cli("info", path, "--json").stdout)
    assert erlangen.info(path) == cli
    assert erlangen.info(*erlangen.read_mesh(path), source=str(path)) == cli


def test_info_of_a_shared_mesh_is_the_cli_info():
    path = shared_mesh("bunny_open.obj")
    assert erlangen.info(path) == json.loads(run_cli("info", path, "--json").stdout)


# ---- the structure against `erlangen structure` ----

def check_round_trip(path, folder):
    """structure() on read_mesh's arrays gives exactly the CLI's numbers; write() its files."""
    cli = cli_structure(path, folder / "cli")
    V, F = erlangen.read_mesh(path)
    s = erlangen.structure(V, F)
    assert s.ok and s.status == "ok" and s.reason == ""
    files = s.write(folder / "py")
    assert files == cli["files"]
    assert without_timings(s.to_dict()) == without_timings(cli)
    with open(folder / "py" / "structure.json") as f:
        assert without_timings(json.load(f)) == without_timings(cli)
    return s, cli


def test_hyperbolic_arrays_are_the_clis_numbers(builtin, tmp_path):
    s, cli = check_round_trip(builtin("genus", 2000), tmp_path)
    assert s.genus == 2 and s.geometry == "hyperbolic"
    g = s.group
    assert g.names == ["a1", "b1", "a2", "b2"]
    assert g.su11.shape == (4, 2, 2) and g.su11.dtype == np.complex128
    assert g.klein.shape == (4, 3, 3) and g.klein.dtype == np.float64
    for k, entry in enumerate(cli["fuchsian_group"]):
        assert np.array_equal(g.su11[k], su11_from_json(entry["su11"]))
        assert np.array_equal(g.klein[k], np.array(entry["klein"]))
        assert g.traces[k] == entry["trace"] and g.translation_lengths[k] == entry["translation_length"]
    assert s.relation_residual == cli["relation_residual"] < 1e-9
    assert s.relation == "a1 b1 a1^-1 b1^-1 a2 b2 a2^-1 b2^-1"
    assert s.basis.base_vertex == cli["fundamental_group"]["base_vertex"]
    assert [loop.name for loop in s.basis.loops] == g.names
    d = s.domain
    m = len(d.faces)
    assert d.poincare.shape == (m, 3, 2) and d.klein.shape == (m, 3, 2)
    # Per corner (polyscope's defined_on='corners'): each corner is its vertex's point.
    assert np.array_equal(d.poincare, d.vertex_poincare[d.faces])
    assert np.all(np.hypot(d.poincare[..., 0], d.poincare[..., 1]) < 1)
    assert d.input_face.shape == (m,) and d.mirror is None
    assert d.points.shape == (len(d.input_vertex), 3)
    charts = s.atlas.charts
    assert [c.name for c in charts] == [c["name"] for c in cli["atlas"]["charts"]]
    for chart in charts:
        assert chart.corners.min() >= 0 and chart.poincare[chart.corners].shape == (len(chart.faces), 3, 2)
    for t, entry in zip(s.atlas.transitions, cli["atlas"]["transitions"]):
        assert np.array_equal(t.klein, np.array(entry["klein"]))
    assert len(s.cover.words) == cli["universal_cover"]["tiles"] and s.cover.su11.shape[1:] == (2, 2)
    assert s.cover.words[0] == "1"  # the domain itself, the identity
    assert s.lattice is None and s.sphere is None and s.points is None


def test_shared_genus2_off_round_trips(tmp_path):
    s, cli = check_round_trip(shared_mesh("genus2.off"), tmp_path)
    assert np.array_equal(s.group.su11[0], su11_from_json(cli["fuchsian_group"][0]["su11"]))


def test_flat_lattice_and_corners_are_the_clis(builtin, tmp_path):
    s, cli = check_round_trip(builtin("torus", 2000), tmp_path)
    assert s.genus == 1 and s.group is None
    assert s.lattice.tau == complex(*cli["lattice"]["tau"])
    assert s.lattice.tau_holomorphic_form == complex(*cli["lattice"]["tau_holomorphic_form"])
    assert s.lattice.periods.tolist() == [complex(*w) for w in cli["lattice"]["periods"]]
    d = s.domain
    assert d.flat.shape == (len(d.faces), 3, 2) and np.array_equal(d.flat, d.vertex_flat[d.faces])
    assert s.atlas.kind == "affine" and len(s.atlas.charts) == len(cli["atlas"]["charts"])


def test_spherical_points_and_cube_atlas_are_the_clis(builtin, tmp_path):
    path = builtin("sphere", 2000)
    s, cli = check_round_trip(path, tmp_path)
    V, F = erlangen.read_mesh(path)
    assert s.genus == 0 and s.geometry == "spherical"
    assert s.points.shape == V.shape and np.allclose(np.linalg.norm(s.points, axis=1), 1, atol=1e-12)
    assert s.distortion.angle_error_mean == cli["conformal_map"]["angle_error"]["mean"]
    assert [c.name for c in s.atlas.charts] == [c["name"] for c in cli["atlas"]["charts"]]
    for t, entry in zip(s.atlas.transitions, cli["atlas"]["transitions"]):
        assert np.array_equal(t.matrix, np.array(entry["matrix"]))
    assert s.sphere.faces.shape == F.shape and s.sphere.mirror is None
    assert s.domain is None and s.basis is None


def test_surfaces_with_boundary_are_doubled_inside_and_mapped_back(builtin, tmp_path):
    s, cli = check_round_trip(builtin("annulus", 1000), tmp_path)
    V, F = erlangen.read_mesh(builtin("annulus", 1000))
    assert s.doubled and s.genus == 1
    d = s.domain
    assert d.mirror.dtype == bool and d.mirror.any() and not d.mirror.all()
    # Both halves cover every input face.
    for half in (d.mirror, ~d.mirror):
        assert set(d.input_face[half].tolist()) == set(range(len(F)))
    assert s.metric.lengths.shape == (len(s.metric.edges),)
    disk = erlangen.structure(*erlangen.read_mesh(builtin("disk", 1000)))
    assert disk.doubled and disk.genus == 0 and disk.sphere.mirror.any()
    assert disk.points.shape == erlangen.read_mesh(builtin("disk", 1000))[0].shape


def test_shared_mesh_with_boundary_round_trips(tmp_path):
    s, cli = check_round_trip(shared_mesh("eight_hole.off"), tmp_path)
    assert s.doubled and s.genus == 4 and s.group.su11.shape == (8, 2, 2)


def test_every_array_keeps_the_inputs_vertex_numbering(builtin):
    V, F = erlangen.read_mesh(builtin("genus", 2000))
    plain = erlangen.structure(V, F)
    # Three unreferenced vertices first: the surface drops them, the arrays keep the input's numbers.
    V3 = np.vstack([np.full((3, 3), 7.0), V])
    shifted = erlangen.structure(V3, F + 3)
    assert any("dropped 3 unreferenced vertices" in w for w in shifted.warnings)
    assert np.array_equal(shifted.group.su11, plain.group.su11)
    assert shifted.basis.base_vertex == plain.basis.base_vertex + 3
    for a, b in zip(shifted.basis.loops, plain.basis.loops):
        assert np.array_equal(a.vertices, np.where(b.vertices >= 0, b.vertices + 3, -1))
    assert np.array_equal(shifted.domain.input_vertex, np.where(plain.domain.input_vertex >= 0, plain.domain.input_vertex + 3, -1))
    u = shifted.metric.u
    assert u.shape == (len(V3),) and np.isnan(u[:3]).all() and np.array_equal(u[3:], plain.metric.u)
    assert np.array_equal(shifted.metric.edges, plain.metric.edges + 3)
    assert shifted.domain.points is not None and np.array_equal(shifted.domain.points, plain.domain.points)


def test_base_and_puncture_vertices_are_input_vertices(builtin):
    V, F = erlangen.read_mesh(builtin("torus", 1000))
    s = erlangen.structure(np.vstack([[0, 0, 0], V]), F + 1, base_vertex=11)
    assert s.basis.base_vertex == 11
    V, F = erlangen.read_mesh(builtin("sphere", 1000))
    s = erlangen.structure(np.vstack([[0, 0, 0], V]), F + 1, puncture_vertex=6)
    assert s.sphere.puncture_vertex == 6 and s.to_dict()["flow"]["puncture_vertex"] == 5


def test_progress_receives_the_stage_names(builtin):
    stages, iterations = [], []
    erlangen.structure(builtin("genus", 2000), progress=stages.append, on_iteration=iterations.append)
    assert stages[0] == "Ricci flow" and all(isinstance(s, str) and s for s in stages) and len(stages) >= 5
    assert iterations and set(iterations[0]) == {"iteration", "max_curvature_error", "energy", "step", "seconds"}


def test_write_without_figures(builtin, tmp_path):
    s = erlangen.structure(builtin("genus", 2000))
    files = s.write(tmp_path / "out", figures=False)
    assert "structure.json" in files and "atlas.json" in files and not any(f.endswith(".png") for f in files)
    assert s.to_dict()["files"] == files
    assert "viewer.html" in files and (tmp_path / "out" / "viewer.html").exists()
    assert "viewer.html" not in s.write(tmp_path / "bare", figures=False, viewer=False)


# ---- the metric against `erlangen flow` ----

def test_uniformize_is_the_clis_flow(builtin, tmp_path):
    path = builtin("genus", 2000)
    run_cli("flow", path, "-o", tmp_path, "-q")
    cli = {}
    for line in (tmp_path / "lengths.txt").read_text().splitlines():
        if not line.startswith("#"):
            i, j, length = line.split()
            cli[(int(i), int(j))] = float(length)
    u = erlangen.uniformize(*erlangen.read_mesh(path))
    assert u.converged and u.status == "ok" and u.geometry == "hyperbolic" and u.scheme == "vertex-scaling"
    assert u.edges.dtype == np.int64 and u.edges.shape == (len(cli), 2) and (u.edges[:, 0] < u.edges[:, 1]).all()
    assert {(int(i), int(j)): length for (i, j), length in zip(u.edges, u.lengths)} == cli
    with open(tmp_path / "metric.json") as f:
        metric = json.load(f)
    document = u.to_dict()
    assert without_timings({k: v for k, v in document.items() if k != "files"}) == \
        without_timings({k: v for k, v in metric.items() if k != "files"})
    assert u.iterations == metric["iterations"] and len(u.history) == len(metric["history"])
    assert u.history[-1]["max_curvature_error"] == u.max_curvature_error
    u.write_lengths(tmp_path / "again.txt")
    assert (tmp_path / "again.txt").read_text().splitlines()[1:] == (tmp_path / "lengths.txt").read_text().splitlines()[1:]


def test_uniformize_refuses_genus_0(builtin):
    with pytest.raises(erlangen.InputError, match="genus 0: structure\\(\\) maps it to the sphere"):
        erlangen.uniformize(builtin("sphere", 1000))


# ---- intrinsic input ----

def test_intrinsic_lengths_without_positions(builtin, tmp_path):
    V, F = erlangen.read_mesh(builtin("genus", 2000))
    rows = edge_rows(V, F)
    embedded = erlangen.structure(V, F)
    intrinsic = erlangen.structure(None, F, lengths=rows)
    assert intrinsic.to_dict()["flow"]["metric_source"] == "lengths"
    assert np.allclose(intrinsic.group.traces, embedded.group.traces, rtol=1e-9, atol=0)
    assert intrinsic.relation_residual < 1e-9
    assert intrinsic.domain.points is None and intrinsic.basis.loops[0].points is None
    # The same rows in another order and orientation, and as a --lengths file: the same metric.
    shuffled = rows[np.random.default_rng(1).permutation(len(rows))][:, [1, 0, 2]]
    assert np.array_equal(erlangen.structure(None, F, lengths=shuffled).group.su11, intrinsic.group.su11)
    np.savetxt(tmp_path / "lengths.txt", rows, fmt=["%d", "%d", "%.17g"])
    assert np.array_equal(erlangen.structure(None, F, lengths=tmp_path / "lengths.txt").group.su11, intrinsic.group.su11)
    # The flow of the same metric given as rows: the same uniformization metric, on the same edges.
    u = erlangen.uniformize(V, F)
    again = erlangen.uniformize(None, F, lengths=rows)
    assert again.converged and np.array_equal(again.edges, u.edges)
    assert np.allclose(again.lengths, u.lengths, rtol=1e-9, atol=0)


def test_intrinsic_metric_on_a_sphere(builtin):
    V, F = erlangen.read_mesh(builtin("sphere", 1000))
    s = erlangen.structure(None, F, lengths=edge_rows(V, F))
    assert s.ok and np.allclose(np.linalg.norm(s.points, axis=1), 1, atol=1e-12)


# ---- errors ----

@pytest.mark.parametrize("name", ["bad_token.obj", "truncated.off", "nan_coordinate.obj", "index_out_of_range.obj",
                                  "nonmanifold_edge.obj", "zero_area_face.off", "two_components.obj",
                                  "nonorientable_moebius.obj", "unknown_extension.xyz"])
def test_errors_carry_the_clis_one_line_messages(name):
    path = BAD_INPUTS / name
    cli = run_cli("structure", path, "-o", "/nonexistent/never-written", check=False)
    assert cli.returncode == 1
    message = cli.stderr.strip().removeprefix("erlangen: error: ")
    with pytest.raises(erlangen.InputError) as error:
        erlangen.structure(path)
    if name == "two_components.obj":  # each names its own way to choose: the flag, the keyword
        message = message.replace("--component N (0 is the largest) or --component largest",
                                  "component=N (0 is the largest) or component='largest'")
    assert str(error.value) == message and "\n" not in message
    assert isinstance(error.value, ValueError)


def test_the_error_classes(builtin):
    assert issubclass(erlangen.InputError, ValueError) and issubclass(erlangen.SolverError, RuntimeError)
    assert issubclass(erlangen.TopologyError, erlangen.InputError)
    assert issubclass(erlangen.GeometryError, erlangen.InputError)
    with pytest.raises(erlangen.TopologyError, match="non-manifold edge"):
        erlangen.structure(BAD_INPUTS / "nonmanifold_edge.obj")
    with pytest.raises(erlangen.GeometryError, match="zero area"):
        erlangen.structure(BAD_INPUTS / "zero_area_face.off")
    with pytest.raises(erlangen.InputError, match="bad number 'abc'"):
        erlangen.read_mesh(BAD_INPUTS / "bad_token.obj")
    with pytest.raises(erlangen.InputError, match="cannot open"):
        erlangen.read_mesh(BAD_INPUTS / "does_not_exist.obj")
    with pytest.raises(erlangen.InputError, match="unknown surface kind|cube"):
        erlangen.generate("cube")


def test_solver_errors_unless_check_is_off(builtin):
    path = builtin("genus", 2000)
    with pytest.raises(erlangen.SolverError, match="did not converge") as error:
        erlangen.structure(path, max_iterations=1)
    assert error.value.status == "not_converged" and error.value.result.status == "not_converged"
    assert str(error.value).startswith(str(path) + ": ")
    s = erlangen.structure(path, max_iterations=1, check=False)
    assert not s.ok and s.status == "not_converged" and "did not converge" in s.reason
    assert s.group is None and s.domain is None and s.metric is not None and not s.metric.converged
    with pytest.raises(erlangen.SolverError):
        s.to_dict()
    with pytest.raises(erlangen.SolverError):
        s.write("/nonexistent/never-written")
    with pytest.raises(erlangen.SolverError, match="did not converge"):
        erlangen.uniformize(path, max_iterations=1)
    u = erlangen.uniformize(path, max_iterations=1, check=False)
    assert u.status == "not_converged" and not u.converged and u.iterations == 1


def test_options_that_do_not_fit_are_input_errors(builtin):
    genus2, sphere = builtin("genus", 2000), builtin("sphere", 1000)
    cases = [
        (genus2, dict(base_vertex=10 ** 9), "base_vertex=1000000000 is not a vertex of the surface"),
        (genus2, dict(puncture_vertex=0), "the puncture vertex applies to genus 0 only"),
        (genus2, dict(layers=9), "layers must be in 0..6"),
        (genus2, dict(scheme="nope"), "nope"),
        (genus2, dict(method="nope"), "unknown method 'nope'"),
        (genus2, dict(tolerance=-1), "tolerance must be positive"),
        (genus2, dict(quad_precision="sometimes"), "unknown quad precision 'sometimes'"),
        (sphere, dict(scheme="circle-packing"), "the circle-packing scheme: genus 0"),
    ]
    for path, options, message in cases:
        with pytest.raises(erlangen.InputError, match=message):
            erlangen.structure(path, **options)
    with pytest.raises(TypeError):
        erlangen.structure(genus2, no_such_option=1)


def test_wrong_shapes_and_dtypes_are_refused_clearly(builtin):
    V, F = erlangen.read_mesh(builtin("torus", 1000))
    cases = [
        ((V[:, :2], F), f"V must be an n x 3 array of vertex positions, got shape \\({len(V)}, 2\\)"),
        ((V, F[:, :2]), "F must be an m x 3 array of vertex indices"),
        ((V, F.astype(float)), "F must be an array of integer vertex indices \\(int32 or int64\\), got dtype float64"),
        ((V.astype(str), F), "V must be an array of real numbers"),
        ((V.ravel(), F), f"got shape \\({V.size},\\)"),
        ((V, F + len(V)), "mesh: face 0 uses vertex index"),
        ((np.where(np.arange(len(V))[:, None] == 4, np.nan, V), F), "mesh: vertex 4 has a non-finite coordinate \\(nan\\)"),
    ]
    for (v, f), message in cases:
        with pytest.raises(erlangen.InputError, match=message):
            erlangen.structure(v, f)
    with pytest.raises(erlangen.InputError, match="lengths must be an E x 3 array"):
        erlangen.structure(None, F, lengths=np.ones((10, 2)))
    with pytest.raises(erlangen.InputError, match="without V"):
        erlangen.structure(None, F)
    with pytest.raises(TypeError, match="F .* is required"):
        erlangen.structure(V)


def test_bad_lengths_rows_are_refused_with_their_row(builtin):
    V, F = erlangen.read_mesh(builtin("torus", 1000))
    rows = edge_rows(V, F)
    twice = np.vstack([rows, rows[:1]])
    with pytest.raises(erlangen.InputError, match=f"mesh: lengths row {len(rows)}: edge .* is given twice \\(first at row 0\\)"):
        erlangen.structure(None, F, lengths=twice)
    with pytest.raises(erlangen.InputError, match=f"mesh: lengths: 1 of {len(rows)} edges have no length"):
        erlangen.structure(None, F, lengths=rows[1:])
    bad = rows.copy()
    bad[3, 2] = -1
    with pytest.raises(erlangen.InputError, match="lengths row 3: the length of edge .* must be positive and finite, not -1"):
        erlangen.structure(None, F, lengths=bad)
    bad = rows.copy()
    bad[2, 1] = 0.5
    with pytest.raises(erlangen.InputError, match="lengths row 2: the vertex index 0.5 is not an integer"):
        erlangen.structure(None, F, lengths=bad)
    bad = rows.copy()
    bad[0, 2] = 100
    with pytest.raises(erlangen.GeometryError, match="violate the triangle inequality"):
        erlangen.structure(None, F, lengths=bad)


# ---- dtypes and orders ----

def test_any_integer_dtype_and_memory_order_gives_the_same_result(builtin):
    V, F = erlangen.read_mesh(builtin("torus", 1000))
    reference = erlangen.uniformize(V, F).lengths
    variants = [
        (V, F.astype(np.int32)),
        (V, F.astype(np.uint32)),
        (np.asfortranarray(V), np.asfortranarray(F)),
        (V[:, [0, 1, 2]], F[::-1][::-1]),             # copies and reversed views
        (np.hstack([V, V])[:, :3], F.astype(np.int16)),  # non-contiguous rows
        (V.tolist(), F.tolist()),                      # plain lists
    ]
    for v, f in variants:
        assert np.array_equal(erlangen.uniformize(v, f).lengths, reference)
    # Single precision positions are widened: a slightly different metric, but a metric.
    assert erlangen.uniformize(V.astype(np.float32), F).converged


# ---- the GIL ----

def test_the_gil_is_released_two_structures_run_at_once(builtin):
    path = builtin("genus", 8000, genus=3)
    V, F = erlangen.read_mesh(path)
    events = {0: [], 1: []}
    barrier = threading.Barrier(2)
    results = {}

    def run(k):
        barrier.wait()
        results[k] = erlangen.structure(V, F, on_iteration=lambda it: events[k].append(time.perf_counter()),
                                        progress=lambda stage: events[k].append(time.perf_counter()))

    threads = [threading.Thread(target=run, args=(k,)) for k in (0, 1)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert results[0].ok and results[1].ok
    assert np.array_equal(results[0].group.su11, results[1].group.su11)
    # With the GIL held through a computation the other could not start before it ended: the two
    # runs' callbacks would not interleave.
    (a0, a1), (b0, b1) = (min(events[0]), max(events[0])), (min(events[1]), max(events[1]))
    assert a0 < b1 and b0 < a1, "the two computations did not overlap in time"


def test_warnings_of_the_input_are_reported(builtin):
    V, F = erlangen.read_mesh(builtin("sphere", 1000))
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # reported in the result, not as Python warnings
        s = erlangen.structure(np.vstack([V, [[5.0, 5.0, 5.0]]]), F)
    assert s.warnings == ["mesh: dropped 1 unreferenced vertices"]
    assert repr(s) == "<erlangen.Structure genus 0, spherical, ok>"
    assert np.isnan(s.points[-1]).all() and not np.isnan(s.points[:-1]).any()


def test_one_component_of_several(builtin):
    Vs, Fs = erlangen.read_mesh(builtin("sphere", 2000))
    Vt, Ft = erlangen.read_mesh(builtin("torus", 1000))
    V, F = np.vstack([Vt, Vs + 5]), np.vstack([Ft, Fs + len(Vt)])
    with pytest.raises(erlangen.TopologyError, match="the mesh has 2 connected components"):
        erlangen.structure(V, F)
    sphere = erlangen.structure(V, F, component="largest")
    assert sphere.genus == 0 and np.isnan(sphere.points[:len(Vt)]).all() and not np.isnan(sphere.points[len(Vt):]).any()
    assert sphere.sphere.input_face.min() == len(Ft)
    torus = erlangen.structure(V, F, component=1)
    assert torus.genus == 1 and np.array_equal(torus.metric.edges, erlangen.uniformize(Vt, Ft).edges)
    with pytest.raises(erlangen.InputError, match="component must be 'largest' or a component number"):
        erlangen.structure(V, F, component="big")
