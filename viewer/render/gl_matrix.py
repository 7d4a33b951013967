"""The one place where numpy matrices become GLSL uniforms.

numpy stores matrices row by row; GLSL reads a mat4 column by column.  Writing
``M.T`` in row-major order is ``M`` in column-major order, so the shader sees
exactly the ``M`` that the numpy code computed (the classic transposition bug
lives, and is tested, here).
"""

import numpy as np


def matrix_bytes(M):
    """Bytes of a (4, 4) or (3, 3) matrix for a GLSL mat4 / mat3 uniform."""
    M = np.asarray(M, dtype=np.float64)
    if M.shape not in ((4, 4), (3, 3)):
        raise ValueError(f"expected a (4, 4) or (3, 3) matrix, got shape {M.shape}")
    return np.ascontiguousarray(M.T, dtype="f4").tobytes()


def set_matrix(program, name, M):
    """Set the mat4/mat3 uniform ``name`` of ``program`` to the numpy matrix M."""
    program[name].write(matrix_bytes(M))
