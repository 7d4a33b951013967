"""The conventions, stated exactly, and code that rebuilds an orientation in other libraries (pure, no GL).

Ours: active rotations of column vectors (v' = R v), right-handed,
quaternions (w, x, y, z) scalar first, Euler angles with an explicit
intrinsic/extrinsic choice.  :func:`conventions` says it in words for a
given Euler setting; :func:`snippets` gives, per target library, code that
rebuilds the same rotation there.  Each snippet binds ``r`` to the
library's own rotation object and prints its matrix; where a library
cannot express the Euler convention, the snippet uses its quaternion and
says so.  ``python -m viewer convert`` prints them; the tests run every one.
"""

from functools import lru_cache

import numpy as np

from . import rotations as rot

TARGETS = ("numpy", "scipy", "pytransform3d", "transforms3d", "pyglm", "mathutils", "threejs")
_AXIS = {"X": 0, "Y": 1, "Z": 2}


@lru_cache(maxsize=1024)  # the panel writes every snippet's numbers each frame an orientation moves
def number(x):
    """A float as code that reads back as the same double: the fewest significant digits, 15, 16 or 17,
    that do (17 always do), without numpy's type around it; 30.0 reads 30, and -0.0 reads 0."""
    x = float(x) + 0.0  # + 0.0: no "-0"
    return next(text for text in (f"{x:.15g}", f"{x:.16g}", f"{x:.17g}") if float(text) == x)


def _list(values):
    return "[" + ", ".join(number(v) for v in values) + "]"


def composition(order, intrinsic):
    """The Euler composition as a formula, e.g. "R = Rz(a) Ry(b) Rx(c)"."""
    factors = [f"R{axis.lower()}({name})" for axis, name in zip(order, "abc")]
    return "R = " + " ".join(factors if intrinsic else factors[::-1])


def as_intrinsic(order, angles, intrinsic):
    """The same rotation as intrinsic Euler angles: extrinsic ABC (a, b, c) is intrinsic CBA (c, b, a)."""
    return (order, tuple(angles)) if intrinsic else (order[::-1], tuple(angles)[::-1])


def conventions(order, intrinsic):
    """Lines that state our conventions for this Euler setting, and what the same numbers mean elsewhere."""
    kind = "intrinsic (about the body's turned axes)" if intrinsic else "extrinsic (about the fixed world axes)"
    first = order[2] if intrinsic else order[0]
    scipy_seq = order if intrinsic else order.lower()
    in_order, _ = as_intrinsic(order, (0, 0, 0), intrinsic)
    proper = order[0] == order[2]
    lines = [
        "Active rotations of column vectors: v' = R v; right-handed; angles in degrees on screen.",
        "Quaternions (w, x, y, z), scalar first; q and -q are one orientation.",
        f"Euler {order} {kind}: {composition(order, intrinsic)}; R applies {first} first to a vector.",
        f"scipy: Rotation.from_euler('{scipy_seq}', [a, b, c]) (upper case intrinsic, lower case extrinsic); "
        "as_quat() is (x, y, z, w).",
        "pytransform3d: wxyz quaternions, active matrices; matrix_from_euler(e, i, j, k, extrinsic).",
        f"transforms3d: euler2mat(..., axes='{'r' if intrinsic else 's'}{order.lower()}')"
        " ('r' rotating = intrinsic, 's' static = extrinsic); quaternions wxyz.",
        "PyGLM: glm.dquat(w, x, y, z) (double precision); matrices are column-major (m[column][row]).",
        (
            "Blender mathutils: Euler modes are extrinsic Tait-Bryan only, angles given per axis (x, y, z)"
            + (
                f"; this is mode '{order[::-1] if intrinsic else order}'"
                if not proper
                else "; not this order: use the quaternion"
            )
        ),
        (
            "three.js: Euler orders are intrinsic Tait-Bryan only, angles given per axis (x, y, z)"
            + (f"; this is order '{in_order}'" if not proper else "; not this order: use the quaternion")
            + "; Quaternion(x, y, z, w); Matrix4.elements is column-major."
        ),
    ]
    return lines


def misreadings(R, order, intrinsic, angles_deg=None, quat=None):
    """What the same numbers would be if handed to another library as they are: lines with the angle by which
    each misreading misses R (the usual conventions mix-ups).  ``quat``: R's quaternion, if known already."""
    R = rot.check_rotation_matrix(R, "the orientation")
    if angles_deg is None:
        angles_deg = np.degrees(rot.matrix_to_euler(R, order, intrinsic=intrinsic))
    angles = np.radians(np.asarray(angles_deg, dtype=float))
    q = rot.matrix_to_quat(R) if quat is None else np.asarray(quat, dtype=float)
    misread = (
        rot.euler_to_matrix(angles, order, intrinsic=not intrinsic),
        rot.quat_to_matrix(np.roll(q, 1)),  # their (x, y, z, w) = our four numbers
        np.asarray(R).T,
    )
    # This runs every frame while the orientation moves: one matrix a call takes the one-rotation path.
    off = [np.degrees(rot.geodesic_angle(R, M)) for M in misread]
    other = "extrinsic" if intrinsic else "intrinsic"
    seq = order.lower() if intrinsic else order  # the other letter case in scipy
    # Blender's Euler modes are extrinsic, three.js's intrinsic (both Tait-Bryan only, angles placed per
    # axis): the one of the other kind misreads.
    if order[0] == order[2]:
        library = ""
    else:
        library = (
            f", Blender's Euler mode {order!r}" if intrinsic else f", three.js order {order!r}"
        ) + " with the angles placed per axis"
    lines = [
        f"The same angles read {other} (scipy '{seq}'{library}): {off[0]:.1f} deg off.",
        f"Our quaternion (w, x, y, z) read as (x, y, z, w) (scipy's from_quat, three.js's Quaternion): "
        f"{off[1]:.1f} deg off.",
        f"The matrix read as row vectors (v' = v R, or a column-major array read row by row): "
        f"{off[2]:.1f} deg off (the inverse rotation).",
    ]
    return lines


def representations(R, order, intrinsic):
    """Every representation of R: {name: numbers} (angles in degrees, quaternion wxyz)."""
    axis, angle = rot.matrix_to_axis_angle(R)
    return {
        "matrix": np.asarray(R, dtype=float).tolist(),
        "euler": {
            "order": order,
            "intrinsic": bool(intrinsic),
            "angles_deg": np.degrees(rot.matrix_to_euler(R, order, intrinsic=intrinsic)).tolist(),
        },
        "axis_angle": {"axis": axis.tolist(), "angle_deg": float(np.degrees(angle))},
        "rotvec_deg": np.degrees(rot.matrix_to_rotvec(R)).tolist(),
        "quaternion_wxyz": rot.matrix_to_quat(R).tolist(),
        "quaternion_xyzw": rot.quat_to_xyzw(rot.matrix_to_quat(R)).tolist(),
    }


def code_for(state, euler_deg, target):
    """The snippet for ``target`` of a viewer state's orientation, with the Euler angles the panels show."""
    euler = state.euler
    return snippets(state.orientation, euler.order, euler.intrinsic, [float(a) for a in euler_deg])[target]


def snippets(R, order="ZYX", intrinsic=True, angles_deg=None, quat=None):
    """{target: code that rebuilds R in that library}; Euler angles in ``order`` (given, or from R);
    ``quat``: R's quaternion (either sign), if known already."""
    R = rot.check_rotation_matrix(R, "the orientation")
    if angles_deg is None:
        angles_deg = np.degrees(rot.matrix_to_euler(R, order, intrinsic=intrinsic))
    a = [float(v) for v in angles_deg]
    w, x, y, z = (float(v) for v in (rot.matrix_to_quat(R) if quat is None else quat))
    proper = order[0] == order[2]
    kind = "intrinsic" if intrinsic else "extrinsic"
    in_order, in_angles = as_intrinsic(order, a, intrinsic)
    ex_order, ex_angles = (order[::-1], a[::-1]) if intrinsic else (order, a)  # the same as extrinsic angles
    code = {}
    code["numpy"] = (
        "import numpy as np\n"
        "from viewer import rotations as rot  # runs where the viewer is installed (its .venv)\n"
        f"# Euler {order}, {kind}: {composition(order, intrinsic)}\n"
        f"r = rot.euler_to_matrix(np.radians({_list(a)}), {order!r}, intrinsic={bool(intrinsic)})\n"
        "print(r)\n"
    )
    code["scipy"] = (
        "from scipy.spatial.transform import Rotation\n"
        f"# upper-case letters: intrinsic; lower-case: extrinsic. This is {kind} {order}.\n"
        f"r = Rotation.from_euler({(order if intrinsic else order.lower())!r}, {_list(a)}, degrees=True)\n"
        f"# the same from the quaternion; scipy's order is (x, y, z, w):\n"
        f"# r = Rotation.from_quat({_list([x, y, z, w])})\n"
        "print(r.as_matrix())\n"
    )
    i, j, k = (_AXIS[c] for c in order)
    code["pytransform3d"] = (
        "import numpy as np\n"
        "import pytransform3d.rotations as pr\n"
        f"# axes {order} as indices ({i}, {j}, {k}); extrinsic={not intrinsic}: {kind}\n"
        f"r = pr.matrix_from_euler(np.radians({_list(a)}), {i}, {j}, {k}, extrinsic={not intrinsic})\n"
        f"# the same from the quaternion (w, x, y, z):\n"
        f"# r = pr.matrix_from_quaternion({_list([w, x, y, z])})\n"
        "print(r)\n"
    )
    code["transforms3d"] = (
        "import numpy as np\n"
        "from transforms3d.euler import euler2mat\n"
        f"# axes: 'r' + axes = rotating (intrinsic), 's' + axes = static (extrinsic)\n"
        f"r = euler2mat(*np.radians({_list(a)}), axes={(('r' if intrinsic else 's') + order.lower())!r})\n"
        f"# the same from the quaternion (w, x, y, z):\n"
        f"# from transforms3d.quaternions import quat2mat; r = quat2mat({_list([w, x, y, z])})\n"
        "print(r)\n"
    )
    code["pyglm"] = (
        "from pyglm import glm  # PyGLM 2.8+ (older: import glm)\n"
        "# glm.dquat takes (w, x, y, z), in double precision (glm.quat: single); glm matrices are\n"
        "# column-major: r[column][row]\n"
        f"r = glm.mat3_cast(glm.dquat({number(w)}, {number(x)}, {number(y)}, {number(z)}))\n"
        "print(r)\n"
    )
    # mathutils: the quaternion runs in every mathutils (the standalone 3.3 build for Python < 3.13
    # refuses every Euler order string); Blender's Euler mode for the same rotation is given beside it.
    mathutils = (
        "from mathutils import Quaternion\n"
        f"r = Quaternion(({number(w)}, {number(x)}, {number(y)}, {number(z)}))  # (w, x, y, z), as ours\n"
    )
    if proper:
        mathutils += f"# Blender's Euler modes are Tait-Bryan only: {order} has no Euler form there\n"
    else:
        per_axis = [0.0, 0.0, 0.0]
        for axis, angle in zip(ex_order, ex_angles):
            per_axis[_AXIS[axis]] = angle
        mathutils += (
            f"# the same in Blender's Euler mode '{ex_order}' (about the fixed axes {ex_order[0]}, then "
            f"{ex_order[1]}, then {ex_order[2]}; the angles per axis x, y, z); this is {kind} {order}:\n"
            f"# from mathutils import Euler; import math\n"
            f"# r = Euler([math.radians(v) for v in {_list(per_axis)}], {ex_order!r})\n"
        )
    code["mathutils"] = mathutils + "print(r.to_matrix())\n"
    if proper:
        three = (
            f"// three.js Euler orders are Tait-Bryan only: {order} is given as its quaternion (x, y, z, w)\n"
            f"const r = new THREE.Quaternion({number(x)}, {number(y)}, {number(z)}, {number(w)});\n"
            "const m = new THREE.Matrix4().makeRotationFromQuaternion(r);\n"
        )
    else:
        per_axis = [0.0, 0.0, 0.0]
        for axis, angle in zip(in_order, in_angles):
            per_axis[_AXIS[axis]] = angle
        xs, ys, zs = (f"THREE.MathUtils.degToRad({number(v)})" for v in per_axis)
        three = (
            f"// three.js Euler '{in_order}' is intrinsic: R = R{in_order[0].lower()} R{in_order[1].lower()} "
            f"R{in_order[2].lower()}, angles per axis (x, y, z). This is {kind} {order}.\n"
            f"const r = new THREE.Euler({xs}, {ys}, {zs}, {in_order!r});\n"
            "const m = new THREE.Matrix4().makeRotationFromEuler(r);\n"
        )
    code["threejs"] = (
        "// save as r.mjs where three.js is installed (npm install three), then: node r.mjs\n"
        "import * as THREE from 'three';\n"
        + three
        + "console.log(m.elements);  // column-major: elements[4 * column + row]\n"
    )
    return code
