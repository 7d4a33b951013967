"""Draws a scene description (``viewer.scene.Scene``) into a given framebuffer.

The renderer knows meshes, lines, text and cameras, and nothing about
states, modes, windows or panels.  Per view, in this order:

1. opaque mesh items, one instanced draw per kind of mesh (the depth test
   makes their order immaterial, but for surfaces of two kinds at exactly
   the same depth, where the first drawn wins), then opaque polylines,
   depth-tested and depth-writing;
2. grids (blended, and depth-writing so that crossing lines blend once);
3. transparent meshes and polylines sorted back to front (by the distance
   of their centres from the eye), without depth writes, so none of them
   hides another; meshes of one kind that follow one another in that order
   are one draw (instances are drawn in order, so they blend the same);
4. the hidden parts of ``xray`` items (key vectors inside the cubes): drawn
   again where the depth test finds something in front of them (depth
   func ">"), see-through (``scene.xray_alpha``);
5. labels and the view's caption, on top of everything.

The scene's caption is a band of wrapped text across the bottom of the
frame; the views share the frame above it, so it never hides the scene.

Normals go through the cofactor matrix of the model's 3x3 part, which is
defined for every matrix (a shear, a scale, a singular flattening); where
the matrix is invertible that is the inverse transpose (up to a scale the
shader normalises away).
"""

import math
from collections import OrderedDict
from typing import Any

import moderngl
import numpy as np

from .. import camera as cam
from .. import scene as sd
from ..typeset import is_display
from . import meshes
from .gl_matrix import set_matrix
from .shaders import load_program
from .text import text_mask, wrap_lines

# One point light, placed relative to the camera (up, right and behind it) so
# that the faces the class sees are lit from every orbit angle.
LIGHT_IN_EYE_SPACE = np.array([2.5, 4.0, 2.0])
AMBIENT, DIFFUSE, SPECULAR, SHININESS = 0.22, 0.72, 0.30, 32.0

# Where each mesh kind's centre lies in model space (for sorting transparent items).
MESH_CENTRES = {"cylinder": (0.0, 0.0, 0.5), "cone": (0.0, 0.0, 0.5)}
# SceneRenderer.render's lightings and their mesh programs: Phong or Gouraud shading, the same light
# and material
LIGHTING_PROGRAMS = {"per pixel": "phong_mesh", "per vertex": "vertex_lit_mesh"}
LIGHTINGS = tuple(LIGHTING_PROGRAMS)
_CACHE_SIZE = 256  # GL objects of each kind kept (texts, meshes, grids); the least used go first
_CAPTION_MARGIN = 8  # pixels between a view's corner and its caption


def normal_matrices(models):
    """The matrices that take model-space normals to world space, for model matrices (n, 4, 4): (n, 3, 3).

    Each is the cofactor matrix cof(A) = det(A) A^-T of A = M[:3, :3]
    (rows: a1 x a2, a2 x a0, a0 x a1 for the rows a0, a1, a2 of A), which
    exists even where A is singular; A is first divided by its largest entry
    so that the result stays in single precision's range.  The shader
    normalises, so the length does not matter; cof(A) points the opposite
    way where det A < 0, and a mirrored face is seen from its back: the
    shader turns every normal towards the eye, so neither sign matters for
    the picture.  Faces that a singular A flattens edge-on get the zero
    normal, which the shader also handles.  One batched computation for
    every mesh of a view: a frame has dozens.
    """
    A = np.asarray(models, dtype=np.float64)[:, :3, :3]
    scale = np.abs(A).max(axis=(1, 2))
    A = A / np.where(scale > 0.0, scale, 1.0)[:, None, None]
    a0, a1, a2 = A[:, 0], A[:, 1], A[:, 2]
    return np.stack([_cross(a1, a2), _cross(a2, a0), _cross(a0, a1)], axis=1)


def _cross(a, b):
    """Row-wise a x b of (n, 3) arrays: numpy's np.cross formula, without its axis handling (a view
    of a dozen meshes pays more for that than for the products)."""
    a0, a1, a2 = a[:, 0], a[:, 1], a[:, 2]
    b0, b1, b2 = b[:, 0], b[:, 1], b[:, 2]
    return np.stack([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0], axis=1)


def _overlap(a, b):
    """Whether the pixel rectangles a and b, (x, y, w, h), share a pixel."""
    return a[0] < b[0] + b[2] and b[0] < a[0] + a[2] and a[1] < b[1] + b[3] and b[1] < a[1] + a[3]


# A mesh item as an instance (shaders/phong_mesh.vert): its model matrix and normal matrix (by columns),
# its colour and its unlit mix, 30 floats.  A draw takes a run of items of one mesh (one instance each).
INSTANCE_LAYOUT = ("16f 9f 4f 1f/i", "i_model", "i_normal_matrix", "i_color", "i_unlit")
INSTANCE_FLOATS = 30
_INSTANCES_A_DRAW = 256  # the instance buffer's room; a longer run takes several draws
_ALPHA = 28  # the colour's alpha within an instance's floats


class _Mesh:
    def __init__(self, ctx, vertices, indices, instances):
        self.ctx, self.instances = ctx, instances
        self.vbo = ctx.buffer(vertices.tobytes())
        self.ibo = ctx.buffer(indices.tobytes())
        self.vaos = {}  # {program: its vertex array}, made on first use

    def vao(self, program):
        if program not in self.vaos:
            self.vaos[program] = self.ctx.vertex_array(
                program,
                [(self.vbo, "3f 3f", "in_position", "in_normal"), (self.instances, *INSTANCE_LAYOUT)],
                index_buffer=self.ibo,
            )
        return self.vaos[program]

    def release(self):
        for obj in (*self.vaos.values(), self.vbo, self.ibo):
            obj.release()


class _Cache:
    """At most ``_CACHE_SIZE`` GL objects made by ``make(key)``; the least recently used is released."""

    def __init__(self, make, release):
        self.make, self.release_one, self.items = make, release, OrderedDict()

    def get(self, key):
        if key in self.items:
            self.items.move_to_end(key)
        else:
            self.items[key] = self.make(key)
            if len(self.items) > _CACHE_SIZE:
                self.release_one(self.items.popitem(last=False)[1])
        return self.items[key]

    def release(self):
        for value in self.items.values():
            self.release_one(value)
        self.items.clear()


class SceneRenderer:
    """Draws Scenes into framebuffers; owns only GL resources, never a context."""

    def __init__(self, ctx):
        self.ctx = ctx
        # The meshes' programs by lighting (LIGHTING_PROGRAMS), each compiled when first used: per
        # vertex is only for the frames that move on a software renderer (see render()), which a
        # headless picture never draws.
        self.mesh_programs: dict = {}
        self._lighting = "per pixel"  # of the frame being drawn
        self.grid_program = load_program(ctx, "ground_grid")
        self.line_program = load_program(ctx, "polyline")
        self.text_program = load_program(ctx, "text_label")
        self._instances = ctx.buffer(reserve=_INSTANCES_A_DRAW * INSTANCE_FLOATS * 4, dynamic=True)
        self._meshes = _Cache(self._make_mesh, _Mesh.release)
        self._grids = _Cache(self._make_grid, lambda grid: [obj.release() for obj in grid[1::-1]])
        self._texts = _Cache(self._make_text, lambda texture: texture.release())
        self._quad = ctx.vertex_array(self.text_program, [])
        self._line_vbo = None
        self._line_vao: moderngl.VertexArray  # made with _line_vbo, in _draw_polyline

    # -- resources, made on first use ------------------------------------------------

    def _lit_program(self):
        """The mesh program of the frame's lighting, compiled on first use."""
        if self._lighting not in self.mesh_programs:
            program = load_program(self.ctx, LIGHTING_PROGRAMS[self._lighting])
            for uniform, value in (
                ("u_ambient", AMBIENT),
                ("u_diffuse", DIFFUSE),
                ("u_specular", SPECULAR),
                ("u_shininess", SHININESS),
            ):
                program[uniform].value = value  # the material and light never change
            self.mesh_programs[self._lighting] = program
        return self.mesh_programs[self._lighting]

    def _make_mesh(self, key):
        kind, args = key
        vertices, indices = getattr(meshes, kind)(*args)
        return _Mesh(self.ctx, vertices, indices, self._instances)

    def _make_grid(self, key):
        lines = meshes.grid_lines(*key)
        vbo = self.ctx.buffer(lines.tobytes())
        vao = self.ctx.vertex_array(self.grid_program, [(vbo, "3f", "in_position")])
        return vbo, vao, float(np.abs(lines).max()) * 1.2  # the fade radius, world units

    def _make_text(self, key):
        mask = text_mask(*key)
        most = int(self.ctx.info["GL_MAX_TEXTURE_SIZE"])  # a longer line is cut at the texture's edge
        mask = np.ascontiguousarray(mask[:most, :most])
        texture = self.ctx.texture((mask.shape[1], mask.shape[0]), 1, mask.tobytes(), alignment=1)
        texture.filter = (moderngl.NEAREST, moderngl.NEAREST)
        return texture

    # -- drawing ---------------------------------------------------------------------

    def render(self, scene, framebuffer, viewport=None, cleared=False, lighting="per pixel"):
        """Draw ``scene`` (a viewer.scene.Scene) into ``framebuffer``.

        Into the whole of it, or into the rectangle ``viewport = (x, y, w, h)``
        (pixels, rows counted from the bottom), leaving the rest untouched:
        the window draws its scene straight beside the panels this way.
        ``cleared``: the caller has just cleared the framebuffer to the
        scene's background and depth 1 (a whole framebuffer clears far
        faster than a rectangle of it on a software renderer).
        ``lighting``: "per pixel" (Phong shading: every picture that is
        kept, saved or compared) or "per vertex" (Gouraud shading, as the
        lecture's fixed-function OpenGL: the same light and material at a
        fraction of the cost a pixel on a software renderer, for the frames
        that move there; highlights are softer).
        """
        if lighting not in LIGHTINGS:
            raise ValueError(f"lighting must be one of {LIGHTINGS}, got {lighting!r}")
        self._lighting = lighting
        ctx = self.ctx
        framebuffer.use()
        x0, y0, width, height = viewport or (0, 0, *framebuffer.size)
        ctx.viewport = (x0, y0, width, height)
        if not cleared:
            whole = (x0, y0, width, height) == (0, 0, *framebuffer.size)
            framebuffer.clear(
                *scene.background[:3], 1.0, depth=1.0, viewport=None if whole else (x0, y0, width, height)
            )
        ctx.scissor = (x0, y0, width, height)  # wide lines and labels stay inside the rectangle
        try:
            caption = (
                scene.caption if scene.caption is not None and (scene.caption.text or scene.caption.title) else None
            )
            band, lines = self.caption_plan(caption, width, height) if caption else (0, [])
            drawn: list[tuple] = []  # the pixel rectangles of the views drawn so far
            for view in scene.views:  # the views share the frame above the caption's band
                rect = view.pixel_rect(width, height - band)
                fresh = not any(_overlap(rect, other) for other in drawn)
                self._render_view(view, framebuffer, width, height - band, bottom=y0 + band, left=x0, fresh=fresh)
                drawn.append(rect)
            if caption:
                self._draw_caption(caption, band, lines, (x0, y0, width, height))
        finally:  # also after an error: the next frame starts from a clean GL state
            framebuffer.depth_mask = True
            framebuffer.color_mask = (True, True, True, True)
            framebuffer.use()
            ctx.scissor = None
            ctx.disable(moderngl.DEPTH_TEST | moderngl.CULL_FACE | moderngl.BLEND)

    def _render_view(self, view, framebuffer, width, height, bottom=0, left=0, fresh=False):
        """Draw ``view`` into the ``width`` x ``height`` area whose lowest row is ``bottom``, first column ``left``."""
        ctx = self.ctx
        x, top, w, h = view.pixel_rect(width, height)
        x += left
        y = bottom + height - top - h  # OpenGL counts rows from the bottom
        ctx.viewport = (x, y, w, h)
        # Each view starts with a clear depth buffer: an inset is not hidden by the view below it.
        # A view that overlaps none drawn before it has one already (render() cleared the frame): no
        # second pass over it (a rectangle's clear costs a software renderer a pass over its pixels).
        if view.background is not None:
            framebuffer.clear(*view.background[:3], 1.0, depth=1.0, viewport=(x, y, w, h))
        elif not fresh:
            framebuffer.color_mask = (False, False, False, False)
            framebuffer.clear(depth=1.0, viewport=(x, y, w, h))
            framebuffer.color_mask = (True, True, True, True)
            framebuffer.use()  # moderngl applies a framebuffer's masks when it is bound

        # world -> eye space (V), eye -> clip space (P): the matrices the tests project with.
        V = view.camera.view
        P = view.camera.projection(w / max(h, 1))
        eye = view.camera.eye  # world space

        ctx.enable(moderngl.DEPTH_TEST)
        ctx.depth_func = "<"
        program = self._lit_program()
        set_matrix(program, "u_view", V)
        set_matrix(program, "u_projection", P)
        program["u_eye_position"].value = tuple(eye)
        light = np.linalg.inv(V) @ np.append(LIGHT_IN_EYE_SPACE, 1.0)
        program["u_light_position"].value = tuple(light[:3])

        kinds: dict[type, list] = {sd.MeshItem: [], sd.Grid: [], sd.Polyline: [], sd.Label: []}
        for item in view.items:
            kinds[type(item)].append(item)
        meshes_, grids, lines, labels = kinds.values()
        instances, runs = self._mesh_instances(meshes_)
        opaque: dict[tuple, list] = {}  # the opaque meshes by kind: one draw each, whatever their order
        for n, item in enumerate(meshes_):
            if item.color[3] >= 1.0:
                opaque.setdefault(runs[n], []).append(n)
        for run, numbers in opaque.items():
            self._draw_meshes(run, instances[numbers])
        ctx.disable(moderngl.CULL_FACE)

        for line in lines:  # opaque lines write depth too: the grid does not cross over them
            if line.color[3] >= 1.0:
                self._draw_polyline(line, V, P, (w, h))
        ctx.enable(moderngl.BLEND)
        # Colours blend by alpha; the target's alpha stays 1 (the window shows no holes).
        ctx.blend_func = (moderngl.SRC_ALPHA, moderngl.ONE_MINUS_SRC_ALPHA, moderngl.ONE, moderngl.ONE_MINUS_SRC_ALPHA)
        # The grid writes depth too: where its lines cross they blend once, not twice.
        for grid in grids:
            self._draw_grid(grid, V, P)
        framebuffer.depth_mask = False  # from here on nothing hides what is behind it
        # (the mesh's number or None for a polyline, the item)
        see_through: list[tuple[int | None, Any]] = [(n, m) for n, m in enumerate(meshes_) if m.color[3] < 1.0]
        see_through += [(None, p) for p in lines if p.color[3] < 1.0]
        distances = self._distances([item for _, item in see_through], eye)
        order = sorted(range(len(see_through)), key=lambda k: -distances[k])
        self._draw_in_order([see_through[k] for k in order], instances, runs, V, P, (w, h))
        xray: list[tuple[int | None, Any]] = [(n, m) for n, m in enumerate(meshes_) if m.xray]
        xray += [(None, p) for p in lines if p.xray]
        if xray:  # only where something nearer hides them: the depth test passes for farther fragments
            ctx.depth_func = ">"
            self._draw_in_order(xray, instances, runs, V, P, (w, h), xray=True)
            ctx.depth_func = "<"
        framebuffer.depth_mask = True

        ctx.disable(moderngl.DEPTH_TEST)
        self._draw_labels(labels, V, P, (x, y, w, h))
        if view.label:
            caption = sd.Label(view.label, (0.0, 0.0, 0.0), view.label_color, view.label_size)
            self._draw_text(caption, _CAPTION_MARGIN, h - _CAPTION_MARGIN, (x, y, w, h), from_top=True)
        ctx.disable(moderngl.BLEND)

    @staticmethod
    def _distances(items, eye):
        """How far each item's centre is from the eye: a mesh's centre (MESH_CENTRES) through its model
        matrix, a polyline's mean point."""
        centres = [
            item.model[:3] @ (*MESH_CENTRES.get(item.mesh, (0.0, 0.0, 0.0)), 1.0)
            if isinstance(item, sd.MeshItem)
            else item.points.mean(axis=0)
            for item in items
        ]
        return np.linalg.norm(np.array(centres) - eye, axis=1).tolist() if centres else []

    @staticmethod
    def _mesh_instances(items):
        """A view's mesh items as instances: (the (n, INSTANCE_FLOATS) float32 records, each item's run
        key (mesh, mesh arguments, keeps the winding)).

        The matrices of all of them in one batch (numpy per item costs more than the draw itself).
        """
        if not items:
            return np.zeros((0, INSTANCE_FLOATS), "f4"), []
        models = np.array([item.model for item in items], dtype=np.float64)
        normals = normal_matrices(models)
        # det A = a0 . (a1 x a2), the first row of the cofactor matrix: > 0 where the winding is kept.
        winding = (np.einsum("ij,ij->i", models[:, 0, :3], normals[:, 0]) > 0.0).tolist()
        records = np.empty((len(items), INSTANCE_FLOATS), "f4")
        records[:, :16] = models.transpose(0, 2, 1).reshape(-1, 16)  # GLSL reads columns
        records[:, 16:25] = normals.transpose(0, 2, 1).reshape(-1, 9)
        records[:, 25:] = [(*item.color, item.unlit) for item in items]
        runs = [(item.mesh, tuple(item.mesh_args), winding[n]) for n, item in enumerate(items)]
        return records, runs

    def _draw_in_order(self, entries, instances, runs, V, P, viewport_size, xray=False):
        """Draw (mesh number or None, item) entries in their order: a run of meshes of one kind in
        one draw (what follows one another blends in the same order), polylines one by one.
        ``xray``: at the alpha they are seen with where something hides them."""
        k = 0
        while k < len(entries):
            number, item = entries[k]
            if number is None:
                self._draw_polyline(item, V, P, viewport_size, alpha=sd.xray_alpha(item) if xray else None)
                k += 1
                continue
            end = k + 1
            while end < len(entries) and entries[end][0] is not None and runs[entries[end][0]] == runs[number]:
                end += 1
            records = instances[[n for n, _ in entries[k:end]]]
            if xray:
                records[:, _ALPHA] = [sd.xray_alpha(m) for _, m in entries[k:end]]
            self._draw_meshes(runs[number], records)
            self.ctx.disable(moderngl.CULL_FACE)
            k = end

    def _draw_meshes(self, run, records):
        """One draw of the instances ``records`` of the mesh of ``run`` (mesh, arguments, keeps the winding)."""
        mesh, args, keeps_winding = run
        # Culling back faces is right only where the matrix keeps the winding (det > 0).
        if keeps_winding:
            self.ctx.enable(moderngl.CULL_FACE)
        else:
            self.ctx.disable(moderngl.CULL_FACE)
        vao = self._meshes.get((mesh, args)).vao(self.mesh_programs[self._lighting])
        for start in range(0, len(records), _INSTANCES_A_DRAW):
            chunk = records[start : start + _INSTANCES_A_DRAW]
            self._instances.orphan()  # fresh storage: the draws before still read the old one
            self._instances.write(chunk.tobytes())
            vao.render(moderngl.TRIANGLES, instances=len(chunk))

    def _draw_grid(self, grid, V, P):
        program = self.grid_program
        _, vao, fade_radius = self._grids.get((grid.half_size, grid.step))
        set_matrix(program, "u_view", V)
        set_matrix(program, "u_projection", P)
        program["u_color"].value = grid.color
        program["u_fade_radius"].value = fade_radius
        vao.render(moderngl.LINES)

    def _draw_polyline(self, line, V, P, viewport_size, alpha=None):
        if len(line.points) < 2:
            return
        # Segments as pairs of endpoints: (p0 p1) (p1 p2) ...
        segments = np.repeat(line.points, 2, axis=0)[1:-1].astype("f4")
        data = segments.tobytes()
        if self._line_vbo is None or self._line_vbo.size < len(data):
            if self._line_vbo is not None:
                self._line_vao.release()
                self._line_vbo.release()
            self._line_vbo = self.ctx.buffer(reserve=max(len(data), 4096), dynamic=True)
            self._line_vao = self.ctx.vertex_array(self.line_program, [(self._line_vbo, "3f", "in_position")])
        self._line_vbo.write(data)
        program = self.line_program
        set_matrix(program, "u_view", V)
        set_matrix(program, "u_projection", P)
        program["u_viewport_size"].value = tuple(float(v) for v in viewport_size)
        program["u_width"].value = float(line.width)
        program["u_color"].value = line.color if alpha is None else (*line.color[:3], alpha)
        self._line_vao.render(moderngl.LINES, vertices=len(segments))

    def _draw_labels(self, labels, V, P, viewport):
        """Each label's text at its point's pixel (points projected in one batch), unless behind the camera."""
        if not labels:
            return
        _, _, w, h = viewport
        # Every position, then every away_from point (a label without one repeats its position).
        points = np.array(
            [label.position for label in labels]
            + [label.position if label.away_from is None else label.away_from for label in labels],
            dtype=np.float64,
        )
        in_front = (points[: len(labels)] @ (P @ V)[3, :3] + (P @ V)[3, 3]) > 0.0  # clip w > 0
        pixels = cam.project_to_pixels(points, V, P, w, h).tolist()  # from the top-left
        for n, label in enumerate(labels):
            if not in_front[n]:
                continue  # behind the camera
            px, py = pixels[n]
            if label.away_from is not None:
                px, py = self._beyond(label, (px, py), pixels[len(labels) + n])
            dx, dy = label.offset
            inside = 0.0 <= px <= w and 0.0 <= py <= h  # its point is in the view: the whole box is too
            self._draw_text(label, px + dx, h - (py + dy), viewport, keep_inside=inside)

    def _beyond(self, label, anchor, start):
        """Where ``label``'s anchor goes so that its box lies just beyond ``anchor``, seen from ``start``."""
        dx, dy = anchor[0] - start[0], anchor[1] - start[1]
        length = math.hypot(dx, dy)
        if length < 1e-6:
            return anchor
        ux, uy = dx / length, dy / length
        tw, th = self._texts.get((label.text, max(int(round(label.size)), 6))).size
        half_w, half_h = tw / 2.0 + max(2, int(th * 0.15)), th / 2.0 + 2
        reach = min(half_w / abs(ux) if ux else math.inf, half_h / abs(uy) if uy else math.inf) + 3.0
        shift = {"left": -tw / 2.0, "center": 0.0, "right": tw / 2.0}[label.align]  # the box's centre, then
        return anchor[0] + reach * ux + shift, anchor[1] + reach * uy

    def _draw_text(self, label, anchor_x, anchor_y, viewport, from_top=False, keep_inside=False):
        """Draw ``label``'s text with its anchor at viewport pixel (anchor_x, anchor_y), y up.

        The anchor is the text's left, centre or right end (``label.align``),
        half-way up its line (or at its top, ``from_top``).  ``keep_inside``
        moves the box just enough to stay whole inside the viewport (a label
        by the frame's edge is read, not cut).
        """
        x, y, w, h = viewport
        texture = self._texts.get((label.text, max(int(round(label.size)), 6)))
        tw, th = texture.size
        shift = {"left": 0.0, "center": tw / 2.0, "right": float(tw)}[label.align]
        rise = th if from_top else th / 2.0
        left, bottom = round(anchor_x - shift), round(anchor_y - rise)  # whole pixels: texel = pixel
        if keep_inside:
            pad = max(2, int(th * 0.15))
            left = min(max(left, pad), max(pad, w - tw - pad))
            bottom = min(max(bottom, pad), max(pad, h - th - pad))
        program = self.text_program
        program["u_viewport_size"].value = (float(w), float(h))
        program["u_viewport_origin"].value = (float(x), float(y))
        text_rect = (left, bottom, left + tw, bottom + th)
        if label.background is not None:  # one quad: the box, the text composed over it in the shader
            pad = max(2, int(th * 0.15))
            program["u_rect"].value = (left - pad, bottom - pad // 2, left + tw + pad, bottom + th + pad // 2)
            program["u_box_color"].value = label.background
        else:
            program["u_rect"].value = text_rect
            program["u_box_color"].value = (0.0, 0.0, 0.0, 0.0)
        program["u_text_rect"].value = text_rect
        program["u_color"].value = label.color
        program["u_use_mask"].value = 1
        program["u_mask"].value = 0
        texture.use(0)
        self._quad.render(moderngl.TRIANGLE_STRIP, vertices=4)

    def _caption_layout(self, caption, width, height):
        """The caption's lines [(text, size px, colour)], title first, shrunk (then cut) until the band fits 40 % of the frame.

        Linear in the text: lines are measured one by one, and those below the band are never drawn
        (at the smallest size the last line that fits ends in " …")."""
        margin = 2 * _CAPTION_MARGIN
        room = height * 0.4 - 2 * _CAPTION_MARGIN
        size = max(caption.size * height, caption.min_size)
        while True:
            px = max(int(round(size)), 6)
            title_px = max(int(round(px * 1.25)), 6)
            rows: list[tuple] = []
            used, full = 0, False
            for line, line_px, color in self._caption_rows(caption, px, title_px, width - 2 * margin):
                used += self._texts.get((line, line_px)).size[1]
                if used > room and rows:
                    full = True
                    break
                rows.append((line, line_px, color))
            if not full:
                return rows
            if size <= caption.min_size:  # still too long at the smallest size: cut it, and say so
                line, px, color = rows[-1]
                rows[-1] = (line + " \u2026", px, color)
                return rows
            size = max(size * 0.85, caption.min_size)

    def _caption_rows(self, caption, px, title_px, room):
        """The caption's lines, title first, one at a time: (text, size px, colour)."""
        if caption.title:
            for line in wrap_lines(caption.title, title_px, room):
                yield line, title_px, caption.title_color
        if caption.text:
            for line in wrap_lines(caption.text, px, room):
                yield line, self._display_size(line, px, room), caption.color

    def _display_size(self, line, px, room):
        """The size for a caption line: ``px``, or for display math wider than the ``room`` the size at
        which it fits (a line of three matrices in a small frame is set smaller, not cut at both sides)."""
        if not is_display(line):
            return px
        width = self._texts.get((line, px)).size[0]
        return px if width <= room else max(int(px * room / width), 6)

    def _band_height(self, rows):
        return sum(self._texts.get((line, px)).size[1] for line, px, _ in rows) + 2 * _CAPTION_MARGIN

    def caption_plan(self, caption, width, height):
        """Where the caption's lines go in a ``width`` x ``height`` frame: (band height, [(text, size px,
        colour, anchor x, top y, align)]), pixels with y up from the frame's bottom; display math is
        centred, other lines start at the left margin.  What :meth:`render` draws (and the HTML page)."""
        rows = self._caption_layout(caption, width, height)
        band = self._band_height(rows)
        lines, top = [], band - _CAPTION_MARGIN
        for line, px, color in rows:
            if line and is_display(line):  # display math: centred on its line
                lines.append((line, px, color, width / 2.0, top, "center"))
            elif line:
                lines.append((line, px, color, 2 * _CAPTION_MARGIN, top, "left"))
            top -= self._texts.get((line, px)).size[1]
        return band, lines

    def _draw_caption(self, caption, band, lines, frame):
        """The caption's band across the bottom of the whole ``frame`` (x, y, w, h), its lines from the top down."""
        ctx = self.ctx
        x0, y0, width, height = frame
        ctx.viewport = frame
        ctx.disable(moderngl.DEPTH_TEST)
        ctx.enable(moderngl.BLEND)
        ctx.blend_func = (moderngl.SRC_ALPHA, moderngl.ONE_MINUS_SRC_ALPHA, moderngl.ONE, moderngl.ONE_MINUS_SRC_ALPHA)
        program = self.text_program
        program["u_viewport_size"].value = (float(width), float(height))
        program["u_viewport_origin"].value = (float(x0), float(y0))
        program["u_rect"].value = (0.0, 0.0, float(width), float(band))
        program["u_box_color"].value = caption.background
        program["u_use_mask"].value = 0
        self._quad.render(moderngl.TRIANGLE_STRIP, vertices=4)
        for line, px, color, x, top, align in lines:
            self._draw_text(sd.Label(line, (0.0, 0.0, 0.0), color, px, align=align), x, top, frame, from_top=True)
        ctx.disable(moderngl.BLEND)

    def release(self):
        for cache in (self._meshes, self._grids, self._texts):
            cache.release()
        if self._line_vbo is not None:
            self._line_vao.release()
            self._line_vbo.release()
        self._quad.release()
        self._instances.release()
        for program in (*self.mesh_programs.values(), self.grid_program, self.line_program, self.text_program):
            program.release()
