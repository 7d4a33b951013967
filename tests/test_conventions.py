"""Every "copy as code" snippet is run against its real library, and gives our rotation.

For seeded random orientations and the hard ones (identity, gimbal lock, a
half-turn), in all 24 Euler conventions, each Python snippet is executed
and its rotation read back in the library's own storage order; the three.js
snippets run under Node.js with the ``three`` package that
``python3 dev.py test`` installs (into ``.npm/``).  Double-precision targets
(PyGLM too, through ``glm.dquat``) must agree to 1e-12, mathutils (single
precision inside) to 1e-6.  The hard inputs of the command line (angles of
1e10 and 1e300 degrees, 1e-300, next to 180, gimbal lock, -0.0, next to the
identity) go through ``convert`` itself: every number it prints and every
snippet rebuild the rotation the input means to 1e-12.
"""

import contextlib
import io
import json
import math
import shutil
import subprocess
import sys

import numpy as np
import pytest
from hypothesis import example, given
from hypothesis import strategies as st

from subprocess_env import REPO_ROOT, run_viewer
from viewer import conventions
from viewer import rotations as rot

CONVENTIONS = [(order, intrinsic) for order in rot.EULER_ORDERS for intrinsic in (True, False)]
NPM = REPO_ROOT / ".npm"
SINGLE_PRECISION = ("mathutils",)  # float32 inside: 1e-6
EXACT = 1e-12  # every double-precision target, and every number convert prints


def orientations():
    rng = np.random.default_rng(20261216)
    q = rng.normal(size=(3, 4))
    cases = [rot.quat_to_matrix(v) for v in q]
    cases += [
        np.eye(3),
        rot.euler_to_matrix(np.radians([40.0, 90.0, 25.0]), "ZYX"),
        rot.axis_angle_to_matrix([0.0, 0.6, 0.8], np.pi),
    ]
    return cases


def read_back(target, r):
    """The library's rotation as a (3, 3) array, read in its own storage order."""
    if target == "scipy":
        return r.as_matrix()
    if target == "pyglm":
        return np.array([[r[column][row] for column in range(3)] for row in range(3)])  # column-major
    if target == "mathutils":
        return np.array([list(row) for row in r.to_matrix()])  # mathutils indexes m[row][column]
    return np.asarray(r, dtype=float)


def run_python(code):
    namespace = {}
    with contextlib.redirect_stdout(io.StringIO()):
        exec(compile(code, "<snippet>", "exec"), namespace)
    return namespace["r"]


@pytest.mark.parametrize("target", [t for t in conventions.TARGETS if t != "threejs"])
def test_every_python_snippet_rebuilds_the_rotation_in_its_library(target):
    tolerance = 1e-6 if target in SINGLE_PRECISION else EXACT
    for R in orientations():
        for order, intrinsic in CONVENTIONS:
            code = conventions.snippets(R, order, intrinsic)[target]
            got = read_back(target, run_python(code))
            assert np.abs(got - R).max() < tolerance, f"{target} {order} intrinsic={intrinsic}:\n{code}\n{got}\n{R}"


def test_blenders_euler_form_in_the_mathutils_snippet_is_the_same_rotation():
    """The commented Euler line, checked with mathutils' own axis rotations (its Euler class cannot take an
    order string in the standalone 3.3 build); the meaning of the modes with Euler's default mode, XYZ."""
    import math
    import re

    from mathutils import Euler, Matrix

    angles = (0.3, -0.7, 1.1)
    default = np.array([list(row) for row in Euler(angles).to_matrix()])  # mode 'XYZ': x first, about fixed axes
    np.testing.assert_allclose(default, rot.rot_z(1.1) @ rot.rot_y(-0.7) @ rot.rot_x(0.3), atol=1e-6)
    for R in orientations():
        for order, intrinsic in CONVENTIONS:
            code = conventions.snippets(R, order, intrinsic)["mathutils"]
            found = re.search(r"# r = Euler\(\[math.radians\(v\) for v in \[(.*)\]\], '(\w{3})'\)", code)
            if order[0] == order[2]:
                assert found is None and "no Euler form" in code
                continue
            per_axis = [math.radians(float(v)) for v in found.group(1).split(",")]
            mode = found.group(2)
            M = Matrix.Identity(3)
            for axis in mode:  # the first letter turns first, about the fixed axes
                M = Matrix.Rotation(per_axis["XYZ".index(axis)], 3, axis) @ M
            got = np.array([list(row) for row in M])
            assert np.abs(got - R).max() < 1e-6, f"Blender Euler {mode} for {order} intrinsic={intrinsic}"


def test_every_threejs_snippet_rebuilds_the_rotation_under_node(tmp_path):
    node = shutil.which("node")
    assert node, "Node.js is not installed; python3 dev.py test installs it (apt-get install nodejs npm)"
    assert (NPM / "node_modules" / "three").is_dir(), "three.js is missing: python3 dev.py test installs it into .npm/"
    (tmp_path / "node_modules").symlink_to(NPM / "node_modules", target_is_directory=True)
    blocks, expected = [], []
    for R in orientations():
        for order, intrinsic in CONVENTIONS:
            code = conventions.snippets(R, order, intrinsic)["threejs"]
            body = code.split("import * as THREE from 'three';\n", 1)[1].replace(
                "console.log(m.elements);", "out.push(m.elements);"
            )
            blocks.append("{\n" + body + "}\n")
            expected.append((order, intrinsic, R))
    script = tmp_path / "snippets.mjs"
    script.write_text(
        "import * as THREE from 'three';\nconst out = [];\n" + "".join(blocks) + "console.log(JSON.stringify(out));\n",
        encoding="utf-8",
    )
    result = subprocess.run([node, str(script)], capture_output=True, text=True, timeout=120, cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    for elements, (order, intrinsic, R) in zip(json.loads(result.stdout), expected):
        m = np.array(elements).reshape(4, 4).T  # elements are column-major: elements[4 * column + row]
        assert np.abs(m[:3, :3] - R).max() < EXACT, f"three.js {order} intrinsic={intrinsic}"


def test_the_given_angles_are_kept_at_gimbal_lock():
    R = rot.euler_to_matrix(np.radians([40.0, 90.0, 25.0]), "ZYX")
    code = conventions.snippets(R, "ZYX", True, angles_deg=[40.0, 90.0, 25.0])["scipy"]
    assert "[40, 90, 25]" in code
    assert np.abs(read_back("scipy", run_python(code)) - R).max() < EXACT


def test_the_conventions_say_the_composition_and_each_librarys_reading():
    lines = conventions.conventions("ZYX", False)
    text = "\n".join(lines)
    assert "R = Rx(c) Ry(b) Rz(a)" in text and "'zyx'" in text and "axes='szyx'" in text
    assert "mode 'ZYX'" in text and "order 'XYZ'" in text  # Blender: extrinsic as it is; three.js: intrinsic form
    assert "use the quaternion" in "\n".join(conventions.conventions("ZXZ", True))


def test_convert_prints_everything_and_one_target_ready_to_run(tmp_path):
    result = run_viewer("convert", "--euler", "ZXZ", "10", "20", "30")
    assert result.returncode == 0, result.stderr
    for word in (
        "matrix:",
        "Euler ZXZ intrinsic (deg): (10.000000, 20.000000, 30.000000)",
        "quaternion (w, x, y, z)",
        *(f"--- {t} ---" for t in conventions.TARGETS),
    ):
        assert word in result.stdout, word
    result = run_viewer("convert", "--quat", "0.9", "0.1", "0.3", "-0.2", "--to", "scipy")
    assert result.returncode == 0 and result.stdout.startswith("from scipy.spatial.transform import Rotation")
    ran = subprocess.run([sys.executable, "-c", result.stdout], capture_output=True, text=True, timeout=60)
    R = rot.quat_to_matrix([0.9, 0.1, 0.3, -0.2])
    printed = np.array([float(v) for v in ran.stdout.replace("[", " ").replace("]", " ").split()]).reshape(3, 3)
    assert np.abs(printed - R).max() < 1e-6
    result = run_viewer("convert", "--axis-angle", "1", "1", "0", "180", "--json")
    data = json.loads(result.stdout)
    assert set(data["snippets"]) == set(conventions.TARGETS)
    np.testing.assert_allclose(
        data["representations"]["matrix"], rot.axis_angle_to_matrix([1, 1, 0], np.pi), atol=1e-12
    )


@pytest.mark.parametrize(
    "args, message",
    [
        (["--to", "blender3d"], "--to must be one of numpy, scipy"),
        (["--quat", "0", "0", "0", "0"], "quaternion"),
        (["--euler", "ZYQ", "1", "2", "3"], "order"),
        (["--order", "ABC"], "--order must be one of"),
        (["--euler", "ZYX", "1", "2", "3", "--order", "XYZ"], "--euler has its own"),
    ],
)
def test_convert_refuses_bad_input_with_one_line(args, message):
    result = run_viewer("convert", *args)
    assert result.returncode == 2 and message in result.stderr and result.stderr.count("\n") == 1, result.stderr


def test_the_misreadings_are_what_scipy_makes_of_the_same_numbers():
    import re

    from scipy.spatial.transform import Rotation

    def degrees_in(line):
        return float(re.search(r"([0-9.]+) deg off", line).group(1))

    for R in orientations()[:3]:
        for order, intrinsic in CONVENTIONS:
            angles = np.degrees(rot.matrix_to_euler(R, order, intrinsic=intrinsic))
            euler, quat, transpose = conventions.misreadings(R, order, intrinsic, angles)
            other = Rotation.from_euler(order.lower() if intrinsic else order, angles, degrees=True).as_matrix()
            assert degrees_in(euler) == pytest.approx(np.degrees(rot.geodesic_angle(R, other)), abs=0.06)
            as_xyzw = Rotation.from_quat(rot.matrix_to_quat(R)).as_matrix()  # scipy reads (x, y, z, w)
            assert degrees_in(quat) == pytest.approx(np.degrees(rot.geodesic_angle(R, as_xyzw)), abs=0.06)
            row_vectors = (Rotation.from_matrix(R).inv() * Rotation.from_matrix(R.T)).magnitude()
            assert degrees_in(transpose) == pytest.approx(np.degrees(row_vectors), abs=0.06)
            if order[0] == order[2]:  # neither Blender nor three.js has a proper Euler order to misread
                assert "Blender" not in euler and "three.js" not in euler


@pytest.mark.parametrize("target", ["scipy", "pytransform3d", "transforms3d"])
def test_the_commented_quaternion_alternative_runs_too(target):
    """Each snippet's "# the same from the quaternion" line, uncommented, gives the same rotation."""
    for R in orientations():
        code = conventions.snippets(R, "ZYX", True)[target]
        lines = code.splitlines()
        at = next(i for i, line in enumerate(lines) if "the same from the quaternion" in line)
        alternative = [line[2:] for line in lines[at + 1 :] if line.startswith("# ")]
        rebuilt = "\n".join([line for line in lines if not line.startswith("#") and "print" not in line] + alternative)
        assert np.abs(read_back(target, run_python(rebuilt)) - R).max() < EXACT, rebuilt


# ---------------------------------------------------------------------------
# Digits: what convert prints rebuilds the rotation the input means, to 1e-12
# ---------------------------------------------------------------------------


def reduced(degrees):
    """An angle in degrees reduced exactly, independently of the viewer: IEEE remainder, into (-180, 180]."""
    r = math.remainder(degrees, 360.0)
    return 180.0 if r == -180.0 else r


def meant(args):
    """The rotation a convert command line means, computed here from the exactly reduced angles."""
    kind, count = args[0], {"--euler": 4, "--quat": 4, "--axis-angle": 4, "--rotvec": 3}[args[0]]
    numbers = args[1 : 1 + count]  # then --extrinsic, --order ORDER
    if kind == "--euler":
        order, *angles = numbers
        intrinsic = "--extrinsic" not in args
        return rot.euler_to_matrix(np.radians([reduced(float(a)) for a in angles]), order, intrinsic=intrinsic)
    values = [float(v) for v in numbers]
    if kind == "--quat":
        return rot.quat_to_matrix(values)
    if kind == "--axis-angle":
        return rot.axis_angle_to_matrix(values[:3], np.radians(reduced(values[3])))
    length = max(abs(v) for v in values)  # --rotvec, its length the angle: here always along one axis
    return rot.axis_angle_to_matrix(values, np.radians(reduced(length)))


HARD_INPUTS = [
    ["--euler", "ZYX", "1e10", "0", "0"],
    ["--euler", "XYZ", "1e10", "-1e10", "3e10", "--extrinsic"],
    ["--euler", "ZXZ", "1e300", "7.77e200", "-1e300"],
    ["--euler", "YXZ", "12345678901234567", "-9.87654321e15", "4.5e16"],  # 15 digits would miss by degrees
    ["--euler", "ZYX", "1e-300", "-1e-300", "5e-324"],
    ["--euler", "ZYX", "179.99999999999997", "89.99999999999999", "-179.99999999999997"],
    ["--euler", "XYZ", "180", "0", "-180"],
    ["--euler", "ZYX", "40", "90", "25"],  # gimbal lock: the given angles are kept
    ["--euler", "ZXZ", "30", "180", "40", "--extrinsic"],
    ["--euler", "YZY", "-170.123456789012345", "1e-9", "10.1"],
    ["--quat", "-0.0", "1", "-0.0", "0"],
    ["--quat", "1", "-0.0", "-0.0", "-0.0"],
    ["--quat", "1", "1e-9", "-1e-9", "1e-12", "--order", "XZX"],
    ["--quat", "1e-300", "2e-300", "-3e-300", "4e-300", "--order", "XYZ"],
    ["--quat", "0.9", "0.1", "0.3", "-0.2", "--order", "ZXZ"],
    ["--axis-angle", "1", "1", "0", "1e10"],
    ["--axis-angle", "0", "0", "1", "1e-300"],
    ["--axis-angle", "1", "2", "3", "179.99999999999997"],
    ["--rotvec", "1e10", "0", "0"],
    ["--rotvec", "0", "-1e300", "0"],
    ["--rotvec", "0", "0", "1e-300"],
]


def convert_json(args):
    result = run_viewer("convert", *args, "--json")
    assert result.returncode == 0, result.stderr
    return json.loads(result.stdout)


def rebuilt_from_representations(reps):
    """Each representation convert prints, turned back into a matrix by our functions."""
    euler = reps["euler"]
    return {
        "matrix": np.array(reps["matrix"]),
        "euler": rot.euler_to_matrix(np.radians(euler["angles_deg"]), euler["order"], intrinsic=euler["intrinsic"]),
        "axis_angle": rot.axis_angle_to_matrix(reps["axis_angle"]["axis"], np.radians(reps["axis_angle"]["angle_deg"])),
        "rotvec_deg": rot.rotvec_to_matrix(np.radians(reps["rotvec_deg"])),
        "quaternion_wxyz": rot.quat_to_matrix(reps["quaternion_wxyz"]),
        "quaternion_xyzw": rot.quat_to_matrix(rot.quat_from_xyzw(reps["quaternion_xyzw"])),
    }


def convert_json_here(args):
    """``convert ARGS --json`` through the command line's own main, in this process (convert draws nothing;
    the subprocess path is tested by convert_json's callers), so the 21 hard inputs cost no 21 starts."""
    from viewer.commands import main

    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        code = main(["convert", *args, "--json"])
    assert code in (0, None), (args, code)
    return json.loads(out.getvalue())


@pytest.fixture(scope="module")
def converted():
    """{input: (the rotation it means, convert's JSON)} for the hard inputs."""
    return {" ".join(args): (meant(args), convert_json_here(args)) for args in HARD_INPUTS}


def test_every_representation_convert_prints_rebuilds_the_input_to_1e_12(converted):
    for args, (R, data) in converted.items():
        assert rot.is_rotation_matrix(R)
        for name, M in rebuilt_from_representations(data["representations"]).items():
            assert np.abs(M - R).max() < EXACT, f"convert {args}: {name} is {np.abs(M - R).max():.1e} off"


@pytest.mark.parametrize("target", [t for t in conventions.TARGETS if t != "threejs"])
def test_every_snippet_convert_prints_rebuilds_the_input_in_its_library(target, converted):
    tolerance = 1e-6 if target in SINGLE_PRECISION else EXACT
    for args, (R, data) in converted.items():
        code = data["snippets"][target]
        got = read_back(target, run_python(code))
        assert np.abs(got - R).max() < tolerance, f"convert {args} --to {target}:\n{code}\n{got}\n{R}"


def test_every_threejs_snippet_convert_prints_rebuilds_the_input_under_node(converted, tmp_path):
    node = shutil.which("node")
    assert node and (NPM / "node_modules" / "three").is_dir(), "Node.js and three: python3 dev.py test installs them"
    (tmp_path / "node_modules").symlink_to(NPM / "node_modules", target_is_directory=True)
    blocks = []
    for _, data in converted.values():
        body = data["snippets"]["threejs"].split("import * as THREE from 'three';\n", 1)[1]
        blocks.append("{\n" + body.replace("console.log(m.elements);", "out.push(m.elements);") + "}\n")
    script = tmp_path / "hard.mjs"
    script.write_text(
        "import * as THREE from 'three';\nconst out = [];\n" + "".join(blocks) + "console.log(JSON.stringify(out));\n"
    )
    result = subprocess.run([node, str(script)], capture_output=True, text=True, timeout=120, cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    for elements, (args, (R, _)) in zip(json.loads(result.stdout), converted.items()):
        m = np.array(elements).reshape(4, 4).T
        assert np.abs(m[:3, :3] - R).max() < EXACT, f"convert {args} --to threejs"


@pytest.mark.parametrize("args", [HARD_INPUTS[2], HARD_INPUTS[10]], ids=" ".join)
def test_the_text_output_carries_the_same_code_as_the_json(args, converted):
    """What a reader copies from the full text output (and from --to) is the code that was checked."""
    text = run_viewer("convert", *args).stdout
    snippets = converted[" ".join(args)][1]["snippets"]
    for target in conventions.TARGETS:
        assert f"--- {target} ---\n{snippets[target]}" in text, target
        assert run_viewer("convert", *args, "--to", target).stdout == snippets[target], target


def test_a_huge_angle_is_printed_reduced_exactly_with_a_note():
    code = run_viewer("convert", "--euler", "ZYX", "1e10", "0", "0", "--to", "scipy").stdout
    assert "[-80, 0, 0]" in code and "10000000000" in code.splitlines()[0]  # 1e10 = 27777777 turns + 280 deg
    assert "reduced exactly into (-180, 180]" in code.splitlines()[0]
    data = convert_json(["--euler", "ZYX", "1e10", "0", "0"])
    assert "-80" in data["note"] and data["snippets"]["numpy"].startswith("# the --euler angles")
    assert "note" not in convert_json(["--euler", "ZYX", "180", "-90", "-179.5"])  # in range: nothing to reduce
    # the huge angle means the same rotation whichever way it is given
    matrices = [
        convert_json(args)["representations"]["matrix"]
        for args in (
            ["--euler", "XYZ", "1e10", "0", "0"],
            ["--axis-angle", "1", "0", "0", "1e10"],
            ["--rotvec", "1e10", "0", "0"],
        )
    ]
    np.testing.assert_allclose(matrices[1:], [matrices[0]] * 2, atol=1e-15)
    np.testing.assert_allclose(matrices[0], rot.rot_x(np.radians(-80.0)), atol=1e-15)


@given(st.floats(allow_nan=False, allow_infinity=False))
@example(0.1 + 0.2)
@example(-0.0)
@example(179.99999999999997)
@example(5e-324)
def test_every_printed_number_reads_back_as_the_same_double(x):
    text = conventions.number(x)
    assert float(text) == x and text != "-0"
    assert len(text.replace("-", "").replace(".", "").split("e")[0].lstrip("0")) <= 17
    if x == round(x) and abs(x) < 1e15:
        assert "." not in text and "e" not in text  # 30.0 reads 30


def test_what_the_conventions_page_says_the_old_way_missed():
    """docs/conventions.md: "15 digits made 12345678901234567 degrees 32 degrees off, and radians first made
    1e300 degrees 176 degrees off"; both measured here, and what convert does now misses neither."""
    page = " ".join((REPO_ROOT / "docs" / "conventions.md").read_text(encoding="utf-8").split())
    a = 12345678901234567.0
    fifteen_digits_off = abs(reduced(float(f"{a:.15g}")) - reduced(a))
    radians_first_off = abs(reduced(math.degrees(math.remainder(math.radians(1e300), 2 * math.pi))) - reduced(1e300))
    assert f"12345678901234567 degrees {fifteen_digits_off:.0f} degrees off" in page
    assert f"1e300 degrees {radians_first_off:.0f} degrees off" in page
    assert float(conventions.number(a)) == a
    R = rot.euler_to_matrix(np.radians([reduced(1e300), 0, 0]), "XYZ")
    assert (
        np.abs(np.array(convert_json(["--euler", "XYZ", "1e300", "0", "0"])["representations"]["matrix"]) - R).max()
        < EXACT
    )
