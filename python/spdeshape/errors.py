"""The exceptions of spdeshape.

Every error from the native code is one of these; its message is the Rust library's, which
names the file, element or setting at fault and how to fix it.
"""

__all__ = ["Error", "FileError", "MeshError", "ParameterError", "SolverError", "MeshingError"]


class Error(Exception):
    """Base class of every spdeshape error."""


class FileError(Error, ValueError):
    """A file that cannot be read or written (missing, malformed, an unknown format)."""


class MeshError(Error, ValueError):
    """A mesh that breaks an invariant (an index out of range, a repeated index, a
    non-finite coordinate, a tet mesh without its gray-matter labels)."""


class ParameterError(Error, ValueError):
    """An argument out of range or of the wrong shape."""


class SolverError(Error, RuntimeError):
    """A numerical step that failed (a factorization, an eigensolver that did not converge)."""


class MeshingError(Error, RuntimeError):
    """Gray-matter meshing failed (surfaces that cannot be repaired, TetGen missing or failing)."""
