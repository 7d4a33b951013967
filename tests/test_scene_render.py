"""The renderer draws any scene description: the pixels are where the math puts them.

Each test builds a small viewer.scene.Scene by hand (no mode, no state),
renders it through the real EGL path and checks the picture against the
camera math (viewer.camera), not against golden images: sheared and
singular model matrices, transparency, polylines, labels and several views.
Flat (unlit) colours on a white background make the expected colours exact.
"""

import numpy as np
import pytest

from viewer import camera as cam
from viewer import scene as sd
from viewer.render.renderer import normal_matrices

SIZE = (256, 192)
WHITE = (1.0, 1.0, 1.0)
CORNERS = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], float)


def front_camera(distance=5.0, eye=None):
    eye = (0.0, 0.0, distance) if eye is None else eye
    return sd.ViewCamera(cam.look_at(eye, (0.0, 0.0, 0.0)))


def one_view(items, camera=None):
    return sd.Scene([sd.View(camera or front_camera(), items)], background=WHITE)


def project(points, camera, size=SIZE):
    w, h = size
    return cam.project_to_pixels(points, camera.view, camera.projection(w / h), w, h)


def convex_hull(points):
    """Counter-clockwise hull of 2D points (Andrew's monotone chain)."""
    pts = sorted(map(tuple, np.round(points, 9)))

    def turn(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    def half(sequence):
        chain = []
        for p in sequence:
            while len(chain) >= 2 and turn(chain[-2], chain[-1], p) <= 0:
                chain.pop()
            chain.append(p)
        return chain[:-1]

    return np.array(half(pts) + half(pts[::-1]))


def signed_distance_to_hull(hull, size=SIZE):
    """Per pixel centre: > 0 inside the convex polygon, the distance to its nearest edge (pixels)."""
    w, h = size
    ys, xs = np.mgrid[0:h, 0:w] + 0.5
    distance = np.full((h, w), np.inf)
    for a, b in zip(hull, np.roll(hull, -1, axis=0)):
        edge = b - a
        normal = np.array([-edge[1], edge[0]]) / np.linalg.norm(edge)  # inward in pixel coordinates
        distance = np.minimum(distance, (xs - a[0]) * normal[0] + (ys - a[1]) * normal[1])
    return distance if np.mean(distance > 0) < 0.5 else -distance  # orientation-proof


def red_mask(image):
    r, g, b = (image[..., c].astype(int) for c in range(3))
    return (r - np.maximum(g, b)) > 60


def normal_matrix(M):
    return normal_matrices(np.asarray(M, dtype=np.float64)[None])[0]


def test_normal_matrix_is_the_inverse_transpose_up_to_scale_or_the_cofactor_matrix():
    rng = np.random.default_rng(3)
    models = []
    for _ in range(20):
        M = np.eye(4)
        M[:3, :3] = rng.normal(size=(3, 3)) * 10.0 ** rng.uniform(-30, 30)
        models.append(M)
        N, inverse_transpose = normal_matrix(M), np.linalg.inv(M[:3, :3]).T
        factor = np.sum(N * inverse_transpose) / np.sum(inverse_transpose**2)  # det(A / max|A|)
        np.testing.assert_allclose(N, factor * inverse_transpose, rtol=1e-10, atol=1e-12 * np.abs(N).max())
        assert np.sign(factor) == np.sign(np.linalg.det(M[:3, :3]))  # the renderer culls by this sign
        assert 1e-6 < np.abs(N).max() < 10.0  # in single precision's range, whatever the scale
    np.testing.assert_allclose(normal_matrices(np.array(models)), [normal_matrix(M) for M in models], rtol=0, atol=0)
    flattened = np.diag([0.6, 0.6, 0.0, 1.0])
    np.testing.assert_allclose(normal_matrix(flattened), np.diag([0.0, 0.0, 1.0]), atol=1e-15)
    # Normals stay perpendicular to the transformed faces, (N n) . (A t) = 0 wherever n . t = 0,
    # for a shear, a singular (non-diagonal) matrix, and matrices either side of the switch-over.
    shear = np.eye(4)
    shear[0, 1] = 0.8
    singular = np.eye(4)
    singular[:3, :3] = [[1.0, 0.8, 0.0], [0.0, 0.0, 0.0], [0.0, 0.3, 1.0]]
    nearly = np.eye(4)
    nearly[:3, :3] = np.diag([1.0, 1.0, 1e-8]) @ rng.normal(size=(3, 3))
    barely = np.eye(4)
    barely[:3, :3] = np.diag([1.0, 1.0, 1e-10]) @ rng.normal(size=(3, 3))
    for M in (shear, singular, nearly, barely):
        A, N = M[:3, :3], normal_matrix(M)
        assert np.all(np.isfinite(N)) and np.abs(N).max() > 0
        for n in np.eye(3):
            for t in np.cross(n, np.eye(3)):  # directions in the face with normal n
                assert abs(np.dot(N @ n, A @ t)) <= 1e-9 * np.linalg.norm(N @ n) * np.linalg.norm(A @ t) + 1e-15
    # A maps everything into the plane y = 0: every face's normal becomes that plane's normal, +-y.
    np.testing.assert_allclose(normal_matrix(singular)[[0, 2]], 0.0, atol=1e-15)
    assert np.all(np.isfinite(normal_matrix(np.zeros((4, 4)))))


@pytest.mark.parametrize("unlit", [1.0, 0.0], ids=["flat", "lit"])
def test_a_sheared_cube_fills_the_projection_of_its_corners(draw, unlit):
    M = np.eye(4)
    M[:3, :3] = np.array([[1.0, 0.8, 0.0], [0.0, 1.0, 0.0], [0.0, 0.3, 1.0]]) * 0.5
    camera = front_camera(eye=(1.5, 2.0, 4.5))
    image = draw(one_view([sd.MeshItem("cube", M, (1.0, 0.0, 0.0), unlit=unlit)], camera))
    corners = (M[:3, :3] @ CORNERS.T).T
    inside = signed_distance_to_hull(convex_hull(project(corners, camera)))
    red = red_mask(image)
    assert red[inside > 1.5].all(), "holes inside the sheared silhouette"
    assert not red[inside < -1.5].any(), "red pixels outside the sheared silhouette"
    if not unlit:  # lit: the faces get different shades, none black (a NaN normal would be)
        shades = image[inside > 1.5][:, 0]
        assert shades.min() > 40 and len(np.unique(shades // 16)) >= 3


def test_a_singular_matrix_draws_the_flattened_cube_lit_without_nan(draw):
    """diag(0.6, 0.6, 0): the cube squashed into the x-y plane; its sides have zero normals."""
    M = np.diag([0.6, 0.6, 0.0, 1.0])
    camera = front_camera(eye=(1.0, 1.5, 4.0))
    image = draw(one_view([sd.MeshItem("cube", M, (1.0, 0.0, 0.0))], camera))
    square = (M[:3, :3] @ CORNERS.T).T
    inside = signed_distance_to_hull(convex_hull(project(square, camera)))
    red = red_mask(image)
    assert red[inside > 1.5].all() and not red[inside < -1.5].any()
    shades = image[inside > 1.5].astype(int)
    assert shades[:, 0].min() > 60, "the flattened face is not lit"
    assert np.ptp(shades[:, 0]) < 60, "one flat face: one shade (apart from the specular light)"
    # Nothing at all for the zero matrix, and no GL error.
    blank = draw(one_view([sd.MeshItem("cube", np.zeros((4, 4)), (1.0, 0.0, 0.0))]))
    assert (blank == 255).all()


def _flat_square(x, y, z, half, color):
    M = np.diag([half, half, 0.01, 1.0])
    M[:3, 3] = (x, y, z)
    return sd.MeshItem("cube", M, color, unlit=1.0)


def test_a_half_transparent_item_behind_an_opaque_one(draw):
    red = _flat_square(0.0, 0.0, 0.0, 0.5, (1.0, 0.0, 0.0, 1.0))
    blue = _flat_square(0.4, 0.0, -1.0, 0.8, (0.0, 0.0, 1.0, 0.5))  # behind red, sticking out right
    camera = front_camera()
    for items in ([red, blue], [blue, red]):  # list order does not matter
        image = draw(one_view(items, camera)).astype(int)
        ((x_red, y),) = np.round(project([(0.0, 0.0, 0.0)], camera)).astype(int)
        ((x_blue, _),) = np.round(project([(1.0, 0.0, -1.0)], camera)).astype(int)
        np.testing.assert_allclose(image[y, x_red], (255, 0, 0), atol=1)  # the opaque one is not tinted
        np.testing.assert_allclose(image[y, x_blue], (128, 128, 255), atol=2)  # half blue over white


def test_transparent_items_are_blended_back_to_front_whatever_their_list_order(draw):
    back = _flat_square(0.0, 0.0, -0.5, 0.6, (0.0, 0.0, 1.0, 0.5))
    front = _flat_square(0.0, 0.0, 0.5, 0.4, (1.0, 0.0, 0.0, 0.6))
    camera = front_camera()
    first, second = draw(one_view([front, back], camera)), draw(one_view([back, front], camera))
    assert first.tobytes() == second.tobytes()
    ((x, y),) = np.round(project([(0.0, 0.0, 0.5)], camera)).astype(int)
    behind = 0.5 * np.array([0, 0, 255]) + 0.5 * 255
    expected = 0.6 * np.array([255, 0, 0]) + 0.4 * behind
    np.testing.assert_allclose(first[y, x], expected, atol=3)


def test_a_polyline_lies_on_the_projection_of_its_points(draw):
    points = np.array([(-1.0, -0.5, 0.0), (1.0, 0.5, 0.0), (1.0, -0.6, 0.0)])
    camera = front_camera()
    width = 4.0
    image = draw(one_view([sd.Polyline(points, (0.0, 0.0, 0.0), width=width)], camera))
    dark = image.max(axis=-1) < 100
    pixels = project(points, camera)
    h, w = dark.shape
    ys, xs = np.mgrid[0:h, 0:w] + 0.5
    distance = np.full((h, w), np.inf)
    for a, b in zip(pixels[:-1], pixels[1:]):
        for s in np.linspace(0.0, 1.0, 25):
            x, y = a + s * (b - a)
            assert dark[int(y), int(x)], f"no line at pixel {(x, y)}"
        t = np.clip(((xs - a[0]) * (b - a)[0] + (ys - a[1]) * (b - a)[1]) / np.sum((b - a) ** 2), 0, 1)
        distance = np.minimum(distance, np.hypot(xs - a[0] - t * (b - a)[0], ys - a[1] - t * (b - a)[1]))
    assert not dark[distance > width].any(), "line pixels far from the projected segments"
    length = sum(np.linalg.norm(b - a) for a, b in zip(pixels[:-1], pixels[1:]))
    assert 0.7 * length * width < dark.sum() < 1.4 * length * width + 4 * width**2


def test_a_polyline_behind_an_opaque_cube_is_hidden_by_it(draw):
    cube = _flat_square(0.0, 0.0, 0.0, 0.4, (1.0, 0.0, 0.0))
    line = sd.Polyline([(-1.5, 0.0, -0.5), (1.5, 0.0, -0.5)], (0.0, 0.0, 0.0), width=5.0)
    camera = front_camera()
    image = draw(one_view([line, cube], camera))
    ((x, y),) = np.round(project([(0.0, 0.0, 0.0)], camera)).astype(int)
    ((x_out, y_out),) = np.round(project([(1.2, 0.0, -0.5)], camera)).astype(int)
    np.testing.assert_array_equal(image[y, x], (255, 0, 0))
    assert image[y_out, x_out].max() < 100


def test_an_xray_item_shows_see_through_where_a_body_hides_it_and_as_itself_elsewhere(draw):
    cube = _flat_square(0.0, 0.0, 0.0, 0.4, (1.0, 0.0, 0.0))
    camera = front_camera()
    ((x, y),) = np.round(project([(0.0, 0.0, 0.0)], camera)).astype(int)
    ((x_out, y_out),) = np.round(project([(1.2, 0.0, -0.5)], camera)).astype(int)
    for kind in ("line", "mesh"):
        if kind == "line":
            item = sd.Polyline([(-1.5, 0.0, -0.5), (1.5, 0.0, -0.5)], (0.0, 0.0, 0.0), width=5.0, xray=True)
        else:
            item = _flat_square(0.0, 0.0, -0.5, 1.5, (0.0, 0.0, 0.0))
            item.model[1, 1] = 0.05  # a thin black bar behind the cube
            item.xray = True
        image = draw(one_view([item, cube], camera)).astype(int)
        # Behind the cube: the black bar at XRAY_ALPHA over the red; beside it: black as drawn.
        expected = (1.0 - sd.XRAY_ALPHA) * np.array([255, 0, 0])
        np.testing.assert_allclose(image[y, x], expected, atol=2)
        assert image[y_out, x_out].max() < 100
        # Where nothing hides it, nothing is drawn twice: the cube's own pixels off the bar stay red.
        ((x_edge, y_edge),) = np.round(project([(0.0, 0.3, 0.0)], camera)).astype(int)
        np.testing.assert_array_equal(image[y_edge, x_edge], (255, 0, 0))
        item.xray = 0.8  # a number: the alpha it shows with where hidden
        image = draw(one_view([item, cube], camera)).astype(int)
        np.testing.assert_allclose(image[y, x], 0.2 * np.array([255, 0, 0]), atol=2)
    with pytest.raises(ValueError, match="xray"):
        sd.Polyline([(0.0, 0.0, 0.0), (1.0, 0.0, 0.0)], xray=1.5)


def test_a_polyline_on_the_grid_is_drawn_over_it_and_the_grid_hides_no_transparent_item_in_front(draw):
    camera = front_camera(eye=(2.0, 3.0, 4.0))
    on_grid_line = sd.Polyline([(0.0, 0.0, -1.5), (0.0, 0.0, 1.5)], (0.0, 0.0, 0.0), width=3.0)
    above = _flat_square(1.2, 0.3, -0.6, 0.25, (0.0, 0.0, 1.0, 0.5))
    image = draw(one_view([sd.Grid(color=(1.0, 0.0, 0.0, 1.0)), on_grid_line, above], camera))
    for z in np.linspace(-1.2, 1.2, 13):
        ((x, y),) = np.round(project([(0.0, 0.0, z)], camera)).astype(int)
        assert image[y, x].max() < 100, f"the grid hides the line at z = {z}: {image[y, x]}"
    ((x, y),) = np.round(project([(1.2, 0.3, -0.59)], camera)).astype(int)
    np.testing.assert_allclose(image[y, x], (128, 128, 255), atol=3)


@pytest.mark.parametrize("align", ["left", "center", "right"])
def test_a_label_is_drawn_at_the_projection_of_its_anchor(draw, align):
    camera = front_camera()
    anchor = (0.4, 0.3, 0.0)
    label = sd.Label("yaw 30", anchor, (0.0, 0.0, 0.0), size=20, align=align)
    image = draw(one_view([label], camera))
    ys, xs = np.nonzero(image.max(axis=-1) < 128)
    assert len(xs) > 40, "no text drawn"
    ((px, py),) = project([anchor], camera)
    assert abs((ys.min() + ys.max()) / 2 - py) < 5, (ys.min(), ys.max(), py)
    edge = {"left": xs.min(), "center": (xs.min() + xs.max()) / 2, "right": xs.max()}[align]
    assert abs(edge - px) < 4, (align, xs.min(), xs.max(), px)
    assert 30 < xs.max() - xs.min() < 90 and 10 < ys.max() - ys.min() < 26


def test_labels_are_drawn_over_the_scene_and_behind_the_camera_not_at_all(draw):
    cube = _flat_square(0.0, 0.0, 0.0, 0.6, (1.0, 0.0, 0.0))
    label = sd.Label("x", (0.0, 0.0, -3.0), (1.0, 1.0, 1.0), size=24, align="center")  # behind the cube
    behind = sd.Label("never seen", (0.0, 0.0, 9.0), (0.0, 0.0, 0.0), size=24)  # behind the eye
    image = draw(one_view([cube, label, behind]))
    h, w = image.shape[:2]
    centre = image[h // 2 - 8 : h // 2 + 8, w // 2 - 8 : w // 2 + 8]
    assert (centre.min(axis=-1) > 200).any(), "the white label is hidden by the cube"
    assert (image.max(axis=-1) < 100).sum() == 0, "a label behind the camera was drawn"


def test_a_label_by_the_edge_is_moved_inside_and_one_whose_point_is_outside_is_not_drawn(draw):
    camera = front_camera()
    ((x_edge, _),) = project([(2.6, 0.0, 0.0)], camera)
    assert SIZE[0] - 12 < x_edge < SIZE[0], "this test needs a point just inside the right edge"
    near_edge = sd.Label("a long label", (2.6, 0.0, 0.0), (0.0, 0.0, 0.0), size=20, align="left")
    image = draw(one_view([near_edge], camera))
    dark = np.nonzero((image.max(axis=-1) < 100).any(axis=0))[0]
    assert len(dark) > 60 and dark[-1] < SIZE[0] - 1, "the label is cut at the frame's edge"
    outside = sd.Label("a long label", (3.2, 0.0, 0.0), (0.0, 0.0, 0.0), size=20)
    assert (draw(one_view([outside], camera)).max(axis=-1) < 100).sum() == 0


def test_a_label_background_box_is_behind_its_text(draw):
    label = sd.Label("box", (0.0, 0.0, 0.0), (1.0, 1.0, 1.0), size=20, align="center", background=(0.0, 0.0, 0.0, 1.0))
    image = draw(one_view([label]))
    dark = image.max(axis=-1) < 30
    ys, xs = np.nonzero(dark)
    assert dark.sum() > 400 and (xs.max() - xs.min()) > 30
    box = image[ys.min() : ys.max() + 1, xs.min() : xs.max() + 1]
    assert (box.min(axis=-1) > 200).sum() > 20, "no white text inside the black box"


def test_two_views_side_by_side_each_show_their_own_camera(draw):
    size = (320, 160)
    red = _flat_square(0.6, 0.0, 0.0, 0.15, (1.0, 0.0, 0.0))
    red.model[:3, :3] = np.eye(3) * 0.15  # a cube, seen from both cameras
    from_z = front_camera()
    from_x = sd.ViewCamera(cam.look_at((5.0, 0.0, 0.0), (0.0, 0.0, 0.0)))
    scene = sd.Scene(
        [
            sd.View(from_z, [red], viewport=(0.0, 0.0, 0.5, 1.0), label="from +z"),
            sd.View(from_x, [red], viewport=(0.5, 0.0, 0.5, 1.0), background=(0.8, 0.9, 1.0)),
        ],
        background=WHITE,
    )
    image = draw(scene, size)
    half = (size[0] // 2, size[1])
    mask = red_mask(image)
    for camera, x0 in ((from_z, 0), (from_x, half[0])):
        part = mask[:, x0 : x0 + half[0]]
        ys, xs = np.nonzero(part)
        ((ex, ey),) = project([(0.6, 0.0, 0.0)], camera, half)
        assert np.hypot(xs.mean() - ex, ys.mean() - ey) < 1.5, (x0, xs.mean(), ys.mean(), ex, ey)
    left_centroid = np.nonzero(mask[:, : half[0]])[1].mean()
    assert left_centroid > half[0] / 2 + 20  # seen from +z, +x is to the right
    assert abs(np.nonzero(mask[:, half[0] :])[1].mean() - half[0] / 2) < 2  # from +x it is straight ahead
    np.testing.assert_allclose(image[5, -5], (204, 230, 255), atol=1)  # the right view's own background
    np.testing.assert_array_equal(image[-5, 5], (255, 255, 255))
    caption = image[:30, :80].max(axis=-1) < 128
    assert caption.sum() > 30, "the left view's caption is missing"


def test_an_inset_view_is_not_hidden_by_the_depth_of_the_view_below_it(draw):
    big = _flat_square(0.0, 0.0, 0.0, 2.0, (0.0, 0.0, 1.0))  # fills the whole frame, near the eye
    far_red = _flat_square(0.0, 0.0, -3.0, 1.0, (1.0, 0.0, 0.0))  # far away: depth greater than big's
    scene = sd.Scene(
        [sd.View(front_camera(), [big]), sd.View(front_camera(), [far_red], viewport=(0.6, 0.0, 0.4, 0.4))],
        background=WHITE,
    )
    image = draw(scene, (200, 200), samples=0)
    np.testing.assert_array_equal(image[40, 160], (255, 0, 0))  # the inset's cube is drawn
    np.testing.assert_array_equal(image[150, 40], (0, 0, 255))  # the big view is still there


def test_a_failed_render_leaves_no_gl_state_behind(draw, headless, monkeypatch):
    scene = one_view(
        [
            _flat_square(0.0, 0.0, 0.0, 0.5, (1.0, 0.0, 0.0)),
            _flat_square(0.2, 0.0, 0.5, 0.5, (0.0, 0.0, 1.0, 0.5)),
            sd.Grid(),
        ]
    )
    clean = draw(scene)
    renderer = headless.renderer

    def broken(*args):
        raise RuntimeError("deliberate")

    monkeypatch.setattr(renderer, "_distances", broken)  # fails with depth writes switched off
    with pytest.raises(RuntimeError):
        headless.render_scene(
            one_view([_flat_square(0.0, 0.0, 0.0, 0.5, (0.0, 0.0, 1.0, 0.4)), sd.Label("x", (0.0, 0.0, 0.0))]), SIZE
        )
    monkeypatch.undo()
    assert draw(scene).tobytes() == clean.tobytes()


def test_bad_items_are_refused_when_described():
    with pytest.raises(ValueError, match="unknown mesh"):
        sd.MeshItem("teapot", np.eye(4))
    with pytest.raises(ValueError, match=r"\(4, 4\)"):
        sd.MeshItem("cube", np.eye(3))
    with pytest.raises(ValueError, match=r"\(n, 3\)"):
        sd.Polyline([[0, 0], [1, 1]])
    with pytest.raises(ValueError, match="RGB or RGBA"):
        sd.MeshItem("cube", np.eye(4), (1, 0))
    with pytest.raises(ValueError, match="align"):
        sd.Label("a", (0, 0, 0), align="middle")
    with pytest.raises(ValueError, match="tube radius"):
        sd.MeshItem("torus", np.eye(4), mesh_args=(1.5,))
    with pytest.raises(ValueError, match="no mesh_args"):
        sd.MeshItem("cube", np.eye(4), mesh_args=(2,))


@pytest.mark.parametrize(
    "kind, args", [("cube", ()), ("cylinder", ()), ("cone", ()), ("sphere", ()), ("torus", ()), ("torus", (0.2,))]
)
def test_meshes_are_wound_counter_clockwise_seen_from_outside(kind, args):
    """Back-face culling relies on it: every triangle's winding agrees with its vertex normals."""
    from viewer.render import meshes

    vertices, indices = getattr(meshes, kind)(*args)
    positions, normals = vertices[:, :3].astype(float), vertices[:, 3:].astype(float)
    np.testing.assert_allclose(np.linalg.norm(normals, axis=1), 1.0, atol=1e-5)
    a, b, c = (positions[indices[:, k]] for k in range(3))
    winding = np.cross(b - a, c - a)
    area = np.linalg.norm(winding, axis=1)
    real = area > 1e-9  # the sphere's poles make zero-area triangles
    agreement = np.einsum("ij,ij->i", winding[real], normals[indices[real]].mean(axis=1))
    assert (agreement > 0).all(), f"{kind}: {(agreement <= 0).sum()} triangles wound the wrong way"


def test_a_sphere_projects_to_a_disc(draw):
    camera = front_camera()
    image = draw(
        one_view([sd.MeshItem("sphere", np.diag([0.7, 0.7, 0.7, 1.0]), (1.0, 0.0, 0.0), unlit=1.0)], camera), samples=0
    )
    red = red_mask(image)
    h, w = red.shape
    ys, xs = np.mgrid[0:h, 0:w] + 0.5
    # The silhouette of a sphere of radius r at distance d: a disc of angular radius asin(r / d).
    focal = (h / 2) / np.tan(np.radians(45.0) / 2)
    radius = focal * np.tan(np.arcsin(0.7 / 5.0))
    r = np.hypot(xs - w / 2, ys - h / 2)
    assert red[r < radius - 1.5].all() and not red[r > radius + 1.5].any()


def test_a_caption_takes_a_band_at_the_bottom_and_the_view_shares_the_rest(draw):
    cube = sd.MeshItem("cube", np.eye(4), (0.2, 0.4, 0.9), unlit=1.0)
    plain = draw(one_view([cube]))
    scene = one_view([cube])
    scene.caption = sd.Caption(
        text="R^T R = I",
        title="A title",
        size=0.08,
        background=(1.0, 0.9, 0.6, 1.0),
        color=(0, 0, 0, 1),
        title_color=(0.8, 0, 0, 1),
    )
    image = draw(scene)
    band = np.all(image == (255, 230, 153), axis=-1)
    rows = np.flatnonzero(band.mean(axis=1) > 0.5)  # rows mostly of the band's colour
    assert rows.max() == SIZE[1] - 1 and rows.min() > SIZE[1] * 0.6, "a band across the bottom"
    top = rows.min()
    below = image[top:]
    assert np.count_nonzero(np.all(below < 60, axis=-1)) > 20, "the text is drawn in the band"
    assert np.count_nonzero((below[..., 0] > 150) & (below[..., 1] < 60)) > 20, "the title in its own colour"
    blue = lambda img: np.flatnonzero(np.all(img == (51, 102, 230), axis=-1).any(axis=1))
    # The view now fits above the band: the cube is smaller and centred higher up.
    assert blue(image).max() < top and len(blue(image)) < len(blue(plain))
    centre = (blue(image).min() + blue(image).max()) / 2
    assert centre == pytest.approx(top / 2, abs=2)


def test_a_long_caption_shrinks_to_leave_the_scene_most_of_the_frame(draw):
    scene = one_view([])
    scene.caption = sd.Caption(text=" ".join(["words"] * 400), size=0.06, background=(0, 0, 0, 1))
    image = draw(scene)
    band_rows = np.flatnonzero(np.all(image < 30, axis=-1).mean(axis=1) > 0.5)
    assert 0.3 * SIZE[1] < len(band_rows) <= 0.4 * SIZE[1]


def test_a_caption_is_refused_a_size_that_is_not_a_fraction_of_the_frame():
    with pytest.raises(ValueError, match="fraction of the frame height"):
        sd.Caption(text="x", size=12)
