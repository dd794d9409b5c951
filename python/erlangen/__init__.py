"""Erlangen: uniformization metrics and geometric structures of triangle meshes.

A thin binding of the C++ library (docs/python.md): meshes in as NumPy arrays V (n x 3 float)
and F (m x 3 int) or as a file, results out as arrays in the input's vertex and face numbering.

    >>> import erlangen
    >>> V, F = erlangen.read_mesh("genus2.off")
    >>> s = erlangen.structure(V, F)
    >>> s.group.su11.shape, s.relation_residual      # ((4, 2, 2), 1e-13)

Functions: read_mesh, info, generate, uniformize, structure. Errors: InputError (a ValueError;
TopologyError and GeometryError are InputErrors) and SolverError (a RuntimeError). Batch runs
over many files on Dask: python3 -m erlangen.batch --help.
"""

from ._erlangen import (  # noqa: F401
    ErlangenWarning,
    GeometryError,
    InputError,
    SolverError,
    Structure,
    TopologyError,
    Uniformization,
    generate,
    info,
    read_mesh,
    structure,
    uniformize,
)

__version__ = "0.1.0"

__all__ = [
    "read_mesh",
    "info",
    "generate",
    "uniformize",
    "structure",
    "Structure",
    "Uniformization",
    "InputError",
    "TopologyError",
    "GeometryError",
    "SolverError",
    "ErlangenWarning",
]
