"""Every public function of viewer.rotations returns plain arrays and leaves its inputs alone.

Plain: C-contiguous float64 (a negative-stride view, as the extrinsic
matrix_to_euler once returned, is refused by np.frombuffer and some
serialisers; scipy fixed the same defect in its gh-13584).  Inputs:
read-only arrays are accepted (so nothing is written into them), and
strided, non-contiguous views give the same answers as their copies.
"""

import inspect

import numpy as np
import pytest

from viewer import rotations as rot

RNG = np.random.default_rng(20261216)
R, R2 = (rot.quat_to_matrix(RNG.normal(size=(5, 4))) for _ in range(2))
Q, Q2 = (rot.quat_normalize(RNG.normal(size=(5, 4))) for _ in range(2))
V, E, ANGLES, T = RNG.normal(size=(5, 3)), RNG.normal(size=(5, 3)), RNG.normal(size=5), np.full(5, 0.3)

#: name -> (its array arguments, keyword variants)
CALLS = {
    "axis_angle_to_matrix": ((V, ANGLES), [{}]),
    "axis_angle_to_quat": ((V, ANGLES), [{}]),
    "check_rotation_matrix": ((R,), [{}]),
    "euler_rate_matrix": ((E, "ZYX"), [{}, {"intrinsic": False}]),
    "euler_to_matrix": ((E, "ZXZ"), [{}, {"intrinsic": False}]),
    "geodesic_angle": ((R, R2), [{}]),
    "is_gimbal_locked": ((E, "ZYX"), [{}]),
    "is_rotation_matrix": ((R,), [{}]),
    "lerp_euler": ((E, E[::-1], T), [{}]),
    "lerp_matrix": ((R, R2, T), [{}]),
    "lerp_quat": ((Q, Q2, T), [{}]),
    "lerp_rotvec": ((V, V[::-1], T), [{}]),
    "matrix_to_axis_angle": ((R,), [{}]),
    "matrix_to_euler": ((R, "ZYX"), [{}, {"intrinsic": False}]),
    "matrix_to_quat": ((R,), [{}]),
    "matrix_to_rotvec": ((R,), [{}]),
    "nlerp": ((Q, Q2, T), [{}]),
    "orthonormalize": ((R,), [{}]),
    "quat_conjugate": ((Q,), [{}]),
    "quat_from_xyzw": ((Q,), [{}]),
    "quat_inverse": ((Q,), [{}]),
    "quat_multiply": ((Q, Q2), [{}]),
    "quat_normalize": ((Q,), [{}]),
    "quat_rotate": ((Q, V), [{}]),
    "quat_slerp": ((Q, Q2, T), [{}, {"shortest": False}]),
    "quat_to_axis_angle": ((Q,), [{}]),
    "quat_to_matrix": ((Q,), [{}]),
    "quat_sandwich_matrix": ((Q,), [{}]),
    "quat_to_xyzw": ((Q,), [{}]),
    "rot_about": (("Y", ANGLES), [{}]),
    "rot_x": ((ANGLES,), [{}]),
    "rot_y": ((ANGLES,), [{}]),
    "rot_z": ((ANGLES,), [{}]),
    "rotation_defects": ((R,), [{}]),
    "rotvec_to_matrix": ((V,), [{}]),
    "skew": ((V,), [{}]),
    "slerp": ((R, R2, T), [{}, {"shortest": False}]),
}


def test_every_public_function_is_listed():
    public = {
        name
        for name, f in inspect.getmembers(rot, inspect.isfunction)
        if not name.startswith("_") and f.__module__.startswith(rot.__name__ + ".")
    }
    assert public == set(CALLS)


def read_only(a):
    if not isinstance(a, np.ndarray):
        return a
    a = a.copy()
    a.setflags(write=False)
    return a


def strided(a):
    """The same values in a non-contiguous view (every other element of a bigger array)."""
    if not isinstance(a, np.ndarray):
        return a
    wide = np.zeros(a.shape[:-1] + (2 * a.shape[-1],))
    wide[..., ::2] = a
    return wide[..., ::2]


def outputs(result):
    return [np.asarray(r) for r in (result if isinstance(result, tuple) else (result,))]


@pytest.mark.parametrize("name", sorted(CALLS))
@pytest.mark.parametrize("batch", [True, False], ids=["batch", "single"])
def test_outputs_are_plain_and_inputs_untouched(name, batch):
    args, variants = CALLS[name]
    if not batch:
        args = tuple(a[0] if isinstance(a, np.ndarray) else a for a in args)
    for kwargs in variants:
        frozen = tuple(read_only(a) for a in args)
        before = [a.copy() for a in frozen if isinstance(a, np.ndarray)]
        results = outputs(getattr(rot, name)(*frozen, **kwargs))
        for out in results:
            if out.dtype.kind == "f":
                assert out.dtype == np.float64, (name, kwargs, out.dtype)
            assert out.flags.c_contiguous, (name, kwargs, out.strides)
            if name != "check_rotation_matrix":  # it returns a plain input as it is, by design
                assert not any(np.shares_memory(out, a) for a in frozen if isinstance(a, np.ndarray)), name
        after = [a for a in frozen if isinstance(a, np.ndarray)]
        assert all(np.array_equal(x, y) for x, y in zip(before, after))
        again = outputs(getattr(rot, name)(*(strided(a) for a in args), **kwargs))
        for x, y in zip(results, again):
            np.testing.assert_array_equal(x, y)
            assert y.flags.c_contiguous, (name, "from strided inputs", y.strides)
