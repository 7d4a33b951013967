"""The lecture's cube scene, drawn from a ViewerState into a given framebuffer.

What is drawn (all sizes in world units):
* the global frame: x/y/z axes in red/green/blue, with arrowheads;
* the rotated object, the lecture's practice scene: ``glScalef(.25, .25, .25)``
  then a gray cube at the origin and red, green and blue cubes at 2.5 along
  the object's local x, y and z (so at 0.625 in world units after scaling);
* optionally the object's local frame (thinner, darker axes) and a ground grid.
"""

import moderngl
import numpy as np

from .. import camera as cam
from . import meshes
from .gl_matrix import model_matrix, set_matrix
from .shaders import load_program

# The lecture's practice code: glScalef(.25, .25, .25), cubes at 2.5 along each axis.
CUBE_SCALE = 0.25
CUBE_OFFSET = 2.5
CUBE_COLORS = {  # glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, ...)
    "gray": (0.5, 0.5, 0.5),
    "red": (1.0, 0.0, 0.0),
    "green": (0.0, 1.0, 0.0),
    "blue": (0.0, 0.0, 1.0),
}
#: Object-space centres of the four cubes before the 0.25 scale.
CUBE_CENTERS = {"gray": (0.0, 0.0, 0.0), "red": (CUBE_OFFSET, 0.0, 0.0),
                "green": (0.0, CUBE_OFFSET, 0.0), "blue": (0.0, 0.0, CUBE_OFFSET)}

AXIS_COLORS = ((0.86, 0.12, 0.12), (0.10, 0.62, 0.16), (0.12, 0.30, 0.90))   # x, y, z
LOCAL_AXIS_COLORS = ((0.55, 0.05, 0.05), (0.04, 0.38, 0.08), (0.05, 0.15, 0.55))
GLOBAL_AXIS_LENGTH, GLOBAL_AXIS_RADIUS = 1.35, 0.014
LOCAL_AXIS_LENGTH, LOCAL_AXIS_RADIUS = 1.15, 0.009

# A flat clear colour: on llvmpipe a full-screen gradient pass would cost as
# much as the whole scene, and a plain light gray projects just as well.
BACKGROUNDS = {"light": (0.93, 0.94, 0.955), "dark": (0.11, 0.115, 0.135)}
GRID_COLORS = {"light": (0.35, 0.38, 0.45, 0.6), "dark": (0.7, 0.72, 0.78, 0.4)}

# One point light, placed relative to the camera (up, right and behind it) so
# that the faces the class sees are lit from every orbit angle.
LIGHT_IN_EYE_SPACE = np.array([2.5, 4.0, 2.0])
AMBIENT, DIFFUSE, SPECULAR, SHININESS = 0.22, 0.72, 0.30, 32.0


def world_cube_centers(R):
    """World-space centres of the four cubes for the orientation R: {name: (3,)}."""
    R = np.asarray(R, dtype=np.float64)
    return {name: R @ (CUBE_SCALE * np.asarray(c)) for name, c in CUBE_CENTERS.items()}


# Rotations taking model +z (the direction of the cylinder and cone meshes)
# to the x, y and z axes; each is a cyclic permutation of the axes.
_AXIS_FRAMES = (
    np.array([[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]),   # z -> x
    np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0]]),   # z -> y
    np.eye(3),                                                      # z -> z
)


class _Mesh:
    def __init__(self, ctx, program, vertices, indices):
        self.vbo = ctx.buffer(vertices.tobytes())
        self.ibo = ctx.buffer(indices.tobytes())
        self.vao = ctx.vertex_array(program, [(self.vbo, "3f 3f", "in_position", "in_normal")],
                                    index_buffer=self.ibo)

    def release(self):
        for obj in (self.vao, self.vbo, self.ibo):
            obj.release()


class SceneRenderer:
    """Draws a ViewerState into a framebuffer; owns only GL resources, never a context."""

    def __init__(self, ctx):
        self.ctx = ctx
        self.mesh_program = load_program(ctx, "phong_mesh")
        self.grid_program = load_program(ctx, "ground_grid")
        for name, value in (("u_ambient", AMBIENT), ("u_diffuse", DIFFUSE),
                            ("u_specular", SPECULAR), ("u_shininess", SHININESS)):
            self.mesh_program[name].value = value  # the material and light never change
        self.cube = _Mesh(ctx, self.mesh_program, *meshes.cube())
        self.cylinder = _Mesh(ctx, self.mesh_program, *meshes.cylinder())
        self.cone = _Mesh(ctx, self.mesh_program, *meshes.cone())
        grid = meshes.grid_lines()
        self.grid_vbo = ctx.buffer(grid.tobytes())
        self.grid_vao = ctx.vertex_array(self.grid_program, [(self.grid_vbo, "3f", "in_position")])
        self.grid_fade_radius = float(np.abs(grid).max()) * 1.2

    # -- drawing ---------------------------------------------------------------

    def render(self, state, framebuffer, viewport=None):
        """Draw ``state`` into ``framebuffer`` (the whole of it, or ``viewport=(x, y, w, h)``)."""
        ctx = self.ctx
        framebuffer.use()
        x, y, w, h = viewport or (0, 0, *framebuffer.size)
        ctx.viewport = (x, y, w, h)
        ctx.scissor = (x, y, w, h)
        framebuffer.clear(*BACKGROUNDS[state.display.background], 1.0, depth=1.0, viewport=(x, y, w, h))
        ctx.scissor = None

        # The same matrices the tests project with: world -> eye space (V), eye -> clip space (P).
        V, P = cam.view_projection(state.camera, w / max(h, 1))
        eye = np.linalg.inv(V)[:3, 3]  # the camera position, world space

        ctx.enable(moderngl.DEPTH_TEST | moderngl.CULL_FACE)
        ctx.depth_func = "<"
        program = self.mesh_program
        set_matrix(program, "u_view", V)
        set_matrix(program, "u_projection", P)
        program["u_eye_position"].value = tuple(eye)
        light = np.linalg.inv(V) @ np.append(LIGHT_IN_EYE_SPACE, 1.0)
        program["u_light_position"].value = tuple(light[:3])

        R = np.asarray(state.orientation, dtype=np.float64)
        display = state.display
        if display.show_global_axes:
            for axis in range(3):
                self._draw_arrow(np.eye(3), axis, GLOBAL_AXIS_LENGTH, GLOBAL_AXIS_RADIUS,
                                 AXIS_COLORS[axis], unlit=0.35)
        if display.show_cubes:
            for name, center in CUBE_CENTERS.items():
                M = model_matrix(R) @ model_matrix(scale=CUBE_SCALE) @ model_matrix(translation=center)
                self._draw_mesh(self.cube, M, CUBE_COLORS[name])
        if display.show_local_axes:
            for axis in range(3):
                self._draw_arrow(R, axis, LOCAL_AXIS_LENGTH, LOCAL_AXIS_RADIUS,
                                 LOCAL_AXIS_COLORS[axis], unlit=0.2)
        ctx.disable(moderngl.CULL_FACE)
        if display.show_grid:
            self._draw_grid(V, P, display.background)
        ctx.disable(moderngl.DEPTH_TEST)

    def _draw_mesh(self, mesh, M, color, unlit=0.0):
        program = self.mesh_program
        set_matrix(program, "u_model", M)
        normal_matrix = np.linalg.inv(M[:3, :3]).T  # keeps normals perpendicular under scaling
        set_matrix(program, "u_normal_matrix", normal_matrix)
        program["u_color"].value = tuple(color)
        program["u_unlit"].value = unlit
        mesh.vao.render(moderngl.TRIANGLES)

    def _draw_arrow(self, R, axis, length, radius, color, unlit):
        """An arrow from the origin along R's column ``axis``: a shaft and a cone."""
        frame = np.asarray(R) @ _AXIS_FRAMES[axis]  # model +z -> the arrow's direction
        head_length, head_radius = 9.0 * radius, 3.2 * radius
        shaft = model_matrix(frame) @ np.diag([radius, radius, length - head_length, 1.0])
        self._draw_mesh(self.cylinder, shaft, color, unlit)
        head = (model_matrix(frame, translation=frame @ np.array([0.0, 0.0, length - head_length]))
                @ np.diag([head_radius, head_radius, head_length, 1.0]))
        self._draw_mesh(self.cone, head, color, unlit)

    def _draw_grid(self, V, P, background):
        ctx = self.ctx
        program = self.grid_program
        set_matrix(program, "u_view", V)
        set_matrix(program, "u_projection", P)
        program["u_color"].value = GRID_COLORS[background]
        program["u_fade_radius"].value = self.grid_fade_radius
        ctx.enable(moderngl.BLEND)
        ctx.blend_func = moderngl.SRC_ALPHA, moderngl.ONE_MINUS_SRC_ALPHA
        ctx.depth_mask = False  # lines never hide what is behind them
        self.grid_vao.render(moderngl.LINES)
        ctx.depth_mask = True
        ctx.disable(moderngl.BLEND)

    def release(self):
        for mesh in (self.cube, self.cylinder, self.cone):
            mesh.release()
        for obj in (self.grid_vao, self.grid_vbo, self.mesh_program, self.grid_program):
            obj.release()
