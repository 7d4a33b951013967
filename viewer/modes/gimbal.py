"""The gimbal mode: three nested rings that visibly lock, the lost direction, the Euler rates.

The scene: the rig, the lecture's cubes on the inner ring, the columns of J
as arrows (the three rotation axes in the world; they replace the world and
local axes of the explore mode, which would read as more axes), and near
the lock the lost direction.

The rig for Euler angles (a, b, c) in ``order`` (intrinsic, the lecture's
reading ``R = R1(a) R2(b) R3(c)``):

* the outer ring turns by a about the fixed axis e1:          G1 = R1(a)
* the middle ring, carried by the outer one, turns by b about e2: G2 = R1(a) R2(b)
* the inner ring, carried by the middle one, turns by c about e3: G3 = R1(a) R2(b) R3(c) = R,
  and carries the lecture's cubes.

Extrinsic angles, ``R = R3(c) R2(b) R1(a)``, are read about the fixed axes:
the same rig in the reversed order, the outer ring turning by c about e3.

Each ring lies in the plane of its own axis and its child's axis (the inner
ring: its axis and the axis that is neither its own nor its parent's), so at
zero angles a Tait-Bryan rig shows three perpendicular rings.  At the lock
(b = +-90 deg for Tait-Bryan orders, 0 or 180 deg for proper Euler orders)
the inner ring's axis lines up with the outer ring's: J, the Euler rate
matrix, loses rank, and the direction perpendicular to its columns can no
longer be turned about.
"""

from dataclasses import dataclass

import numpy as np

from .. import camera as cam
from .. import rotations as rot
from .. import scene as sd
from ..keys import KeyBinding
from ..messages import fixed
from ..settings import Boolean, Choice, Number, Vector, setting
from . import parts

MOTIONS = ("none", "sweep", "lost", "build")
WARNING_DEG = 10.0      # the meter warns this close to the lock
LOCK_DEG = 1e-6         # ... and says "locked" this close (degrees)

RING_RADII = (1.18, 1.02, 0.86)     # outer, middle, inner (the cubes reach 0.77)
TUBE_RADIUS = 0.026                 # world units
PIN_RADIUS, PIN_LENGTH = 0.018, 0.12
AXIS_NAMES = {"X": 0, "Y": 1, "Z": 2}
HIGHLIGHT = (1.0, 0.60, 0.0)       # the rails beside the two rings whose axes coincide
LOST_COLOR = (0.80, 0.10, 0.78)     # the lost direction: magenta, a colour no axis has
LABEL_BOX = {"light": (1.0, 1.0, 1.0, 0.78), "dark": (0.10, 0.10, 0.12, 0.78)}
LABEL_TEXT = {"light": (0.08, 0.08, 0.10, 1.0), "dark": (0.93, 0.93, 0.95, 1.0)}


@dataclass
class GimbalSettings:
    """The gimbal mode's section of the state: which motion plays, and how."""
    motion: str = setting("none", Choice(*MOTIONS))                  # sweep, lost or build, or none
    motion_time: float = setting(0.0, Number(0.0, 1e6))              # seconds since the motion began
    sweep_amplitude_deg: float = setting(25.0, Number(1.0, 89.0))    # the middle angle swings this far past the lock
    sweep_period_s: float = setting(6.0, Number(0.5, 120.0))
    lost_speed_deg_per_s: float = setting(30.0, Number(-360.0, 360.0))
    lost_axis: tuple = setting((1.0, 0.0, 0.0), Vector(3))           # world axis of the "lost" turn, set when it starts
    build_step_s: float = setting(1.5, Number(0.2, 20.0))            # seconds per factor of the build-up
    show_rate_axes: bool = setting(True, Boolean())                  # the columns of J as arrows


def singular_middle_angles(order):
    """The middle angles (degrees) at which ``order`` locks."""
    return (90.0, -90.0) if order[0] != order[2] else (0.0, 180.0)


def lock_distance_deg(middle_deg, order):
    """How far (degrees) the middle angle is from the nearest singular value."""
    return float(min(abs((middle_deg - s + 180.0) % 360.0 - 180.0) for s in singular_middle_angles(order)))


def nearest_lock(middle_deg, order):
    """The singular middle angle nearest to ``middle_deg`` (degrees), as a continuous angle."""
    candidates = [s + 360.0 * k for s in singular_middle_angles(order) for k in (-1, 0, 1)]
    return float(min(candidates, key=lambda s: abs(s - middle_deg)))


@dataclass(frozen=True)
class Meter:
    """How close the rig is to gimbal lock."""
    sigma_min: float        # smallest singular value of J: 1 far from the lock, 0 at it
    distance_deg: float     # the middle angle's distance from its singular value
    locked: bool
    warning: bool           # within WARNING_DEG of the lock (locked included)
    lost_direction: np.ndarray   # unit world vector of the weakest turn (exactly lost at the lock)
    J: np.ndarray                # the Euler rate matrix it was read from


def meter(angles_deg, order, intrinsic):
    """The lock meter of Euler angles (degrees).

    The lost direction is the left singular vector of J for the smallest
    singular value: at the lock it is perpendicular to all three columns.
    Its sign makes it point along col1 x col2 (deterministic).
    """
    J = rot.euler_rate_matrix(np.radians(angles_deg), order, intrinsic=intrinsic)
    U, sigma, _ = np.linalg.svd(J)
    lost = U[:, np.argmin(sigma)]
    reference = parts.cross3(J[:, 0], J[:, 1])
    if np.dot(lost, reference) < 0:
        lost = -lost
    distance = lock_distance_deg(angles_deg[1], order)
    return Meter(float(abs(sigma.min())), distance, distance <= LOCK_DEG, distance <= WARNING_DEG, lost, J)


def angle_names(order):
    """What the panel and the labels call the three angles."""
    if order == "ZYX":
        return ("yaw", "pitch", "roll")
    return ("a", "b", "c")


def shown_angles(state):
    """The Euler angles (degrees) the panels show for the state's orientation."""
    euler = state.euler
    if euler.angles_deg is not None:
        return np.array(euler.angles_deg, dtype=float)
    return np.degrees(rot.matrix_to_euler(state.orientation, euler.order, intrinsic=euler.intrinsic))


@dataclass(frozen=True)
class Ring:
    """One ring of the rig, in world space."""
    angle_index: int        # which Euler angle turns it (0, 1, 2 for a, b, c)
    axis_letter: str        # the axis it turns about, in its parent's frame
    frame: np.ndarray       # G_k: its frame, (3, 3)
    axis: np.ndarray        # world direction of its hinge axis
    normal: np.ndarray      # world normal of its plane
    radius: float


def rig(angles_deg, order, intrinsic):
    """The three rings, outer first, for Euler angles (degrees) in ``order``.

    The rings' frames compose to the orientation: ``rig(...)[2].frame ==
    euler_to_matrix(radians(angles), order, intrinsic=intrinsic)``.
    """
    angles = np.radians(np.asarray(angles_deg, dtype=float))
    sequence = [0, 1, 2] if intrinsic else [2, 1, 0]      # angle indices, outer ring first
    letters = [order[n] for n in sequence]
    frame = np.eye(3)
    rings = []
    for k, n in enumerate(sequence):
        frame = frame @ rot.rot_about(letters[k], angles[n])
        own = np.eye(3)[AXIS_NAMES[letters[k]]]
        if k < 2:
            partner = np.eye(3)[AXIS_NAMES[letters[k + 1]]]
        else:  # the inner ring: the axis that is neither its own nor its parent's
            partner = np.eye(3)[3 - AXIS_NAMES[letters[2]] - AXIS_NAMES[letters[1]]]
        rings.append(Ring(n, letters[k], frame.copy(), frame @ own, frame @ parts.cross3(own, partner),
                          RING_RADII[k]))
    return rings


def _ring_model(ring):
    """Torus model matrix: model z -> the ring's normal, model x -> its hinge axis, scaled to its radius."""
    x, z = ring.axis, ring.normal
    return parts.model_matrix(np.column_stack([x, parts.cross3(z, x), z]), scale=ring.radius)


def _rod(start, end, radius, color, unlit=0.0):
    """A cylinder from ``start`` to ``end`` (world points)."""
    start, end = np.asarray(start, float), np.asarray(end, float)
    length = float(np.linalg.norm(end - start))
    M = parts.model_matrix(parts.frame_along(end - start), translation=start) @ np.diag([radius, radius, length, 1.0])
    return sd.MeshItem("cylinder", M, color, unlit)


def _direction_arrow(direction, length, radius, color, unlit=0.15):
    return parts.arrow(parts.frame_along(direction), length, radius, color, unlit)


def label_anchors(rings, camera, avoid=None):
    """A point on each ring for its label, chosen so that the labels stand apart on screen.

    Greedy, outer ring first: of twelve points around the ring (none at its
    hinges), the one whose projection is farthest from the labels already
    placed, from the centre of the rig and from ``avoid`` (a world point),
    with a small preference for points nearer the eye.
    """
    V, P = cam.view_projection(camera, 4.0 / 3.0)
    eye = np.linalg.inv(V)[:3, 3]
    taken = [cam.project_to_pixels(np.zeros(3), V, P, 640, 480)]
    if avoid is not None:
        taken.append(cam.project_to_pixels(np.asarray(avoid, float), V, P, 640, 480))
    angles = np.radians(np.arange(15.0, 360.0, 30.0))
    anchors = []
    for ring in rings:
        in_plane = parts.cross3(ring.normal, ring.axis)
        points = ring.radius * (np.cos(angles)[:, None] * ring.axis + np.sin(angles)[:, None] * in_plane)
        pixels = cam.project_to_pixels(points, V, P, 640, 480)
        room = np.min([np.linalg.norm(pixels - t, axis=1) for t in taken], axis=0)
        nearness = -0.1 * np.linalg.norm(points - eye, axis=1) * 100.0
        best = int(np.argmax(np.minimum(room, 240.0) + nearness))
        anchors.append(points[best])
        taken.append(pixels[best])
    return anchors


def build_angles(angles_deg, settings):
    """The angles of the build-up at its time: the first factor turns, then the second, then the third."""
    if settings.motion != "build":
        return np.asarray(angles_deg, dtype=float)
    progress = settings.motion_time / settings.build_step_s
    weights = np.clip(progress - np.arange(3), 0.0, 1.0)
    return np.asarray(angles_deg, dtype=float) * weights


def build_scene(state, t):
    """The rig around the lecture's cubes, the rate axes and the lost direction (t: see the motions)."""
    settings = state.mode_settings["gimbal"]
    euler, display = state.euler, state.display
    angles = build_angles(shown_angles(state), settings)
    rings = rig(angles, euler.order, euler.intrinsic)
    gauge = meter(angles, euler.order, euler.intrinsic)
    names = angle_names(euler.order)
    items = []
    R = rings[2].frame
    if display.show_cubes:
        items += parts.lecture_cubes(parts.model_matrix(R))
    parent_radius = None
    for ring in rings:
        color = parts.AXIS_COLORS[AXIS_NAMES[ring.axis_letter]]
        items.append(sd.MeshItem("torus", _ring_model(ring), color, mesh_args=(TUBE_RADIUS / ring.radius,)))
        # Hinge pins: along the ring's axis, out to its parent (the outer ring: to a fixed stand).
        reach = parent_radius if parent_radius else ring.radius + PIN_LENGTH
        for sign in (1.0, -1.0):
            items.append(_rod(sign * ring.axis * (ring.radius - TUBE_RADIUS), sign * ring.axis * reach,
                              PIN_RADIUS, (0.35, 0.35, 0.38)))
        parent_radius = ring.radius
    lost_tip = 1.5 * gauge.lost_direction if gauge.warning else None
    for ring, anchor in zip(rings, label_anchors(rings, state.camera, lost_tip)):
        value = angles[ring.angle_index]
        items.append(sd.Label(f"{names[ring.angle_index]} {fixed(value, 1)}\N{DEGREE SIGN}", anchor,
                              LABEL_TEXT[display.background], size=16 * display.ui_scale, align="center",
                              background=LABEL_BOX[display.background]))
    if gauge.warning:  # the two rings whose axes come together, the outer and the inner one: orange rails
        for ring in (rings[0], rings[2]):
            for offset in (-2.2 * TUBE_RADIUS, 2.2 * TUBE_RADIUS):
                rail = _ring_model(ring) @ np.diag([1.0 + offset / ring.radius] * 3 + [1.0])
                items.append(sd.MeshItem("torus", rail, HIGHLIGHT, unlit=0.6,
                                         mesh_args=(0.5 * TUBE_RADIUS / (ring.radius + offset),)))
    if settings.show_rate_axes:
        J = gauge.J
        for n in range(3):
            color = parts.AXIS_COLORS[AXIS_NAMES[euler.order[n]]]
            items += _direction_arrow(J[:, n], 0.98 + 0.06 * n, 0.014, color, unlit=0.4)
    if gauge.warning:
        items += _direction_arrow(gauge.lost_direction, 1.45, 0.02, LOST_COLOR)
        text = "lost direction" if gauge.locked else "weakest direction"
        items.append(sd.Label(text, 1.5 * gauge.lost_direction, LOST_COLOR + (1.0,), size=16 * display.ui_scale,
                              align="center", offset=(0.0, -14.0 * display.ui_scale),
                              background=LABEL_BOX[display.background]))
    if display.show_grid:
        items.append(parts.ground_grid(display.background))
    view = sd.View(sd.ViewCamera.orbit(state.camera), items)
    return sd.Scene([view], background=parts.BACKGROUNDS[display.background])


def best_view(R, distance=5.2):
    """An orbit camera (azimuth, elevation in degrees) from which the four cubes of R stand apart.

    Searched on a grid: the view whose closest pair of projected cube
    centres is farthest apart (all four cubes and the rings then show).
    """
    centres = np.array(list(parts.world_cube_centers(R).values()))
    best, best_score = (35.0, 20.0), -1.0
    for elevation in (15.0, 25.0, 35.0, 50.0):
        for azimuth in np.arange(-180.0, 180.0, 10.0):
            eye = cam.orbit_eye(azimuth, elevation, distance)
            V = cam.look_at(eye, (0.0, 0.0, 0.0))
            P = cam.perspective(45.0, 4.0 / 3.0, 0.1, 100.0)
            pixels = cam.project_to_pixels(centres, V, P, 640, 480)
            gaps = [np.linalg.norm(pixels[i] - pixels[j]) for i in range(4) for j in range(i + 1, 4)]
            score = min(gaps) + 0.05 * elevation  # ties: a little higher up reads better
            if score > best_score:
                best, best_score = (float(azimuth), elevation), score
    return best


# --------------------------------------------------------------------------
# The lecture's exercise: lock, sweep through it, turn about the lost direction, build up
# --------------------------------------------------------------------------

def _settings(session):
    return session.state.mode_settings["gimbal"]


def show_all_cubes(session):
    """Turn the orbit camera to where the four cubes and the rings all show."""
    camera = session.state.camera
    camera.azimuth_deg, camera.elevation_deg = best_view(session.state.orientation)
    camera.distance = max(camera.distance, 5.2)
    camera.target = (0.0, 0.0, 0.0)


def lock(session):
    """Set the middle angle to its nearest singular value (pitch 90 for ZYX): the lecture's exercise."""
    angles = np.array(session.sync.euler_deg, dtype=float)
    angles[1] = nearest_lock(angles[1], session.state.euler.order)
    _settings(session).motion = "none"
    session.sync.set_euler(angles)
    show_all_cubes(session)


def start(session, motion):
    """Start ``motion`` ("sweep", "lost", "build" or "none") from the orientation shown now."""
    if motion not in MOTIONS:
        raise ValueError(f"motion must be one of {', '.join(MOTIONS)}, got {motion!r}")
    settings = _settings(session)
    settings.motion, settings.motion_time = motion, 0.0
    session.history.clear()
    euler = session.state.euler
    angles = np.array(session.sync.euler_deg, dtype=float)
    if motion == "lost":  # the turn keeps the axis it starts with, even as the lock moves away
        settings.lost_axis = tuple(float(v) for v in meter(angles, euler.order, euler.intrinsic).lost_direction)
    if motion == "sweep":  # start where the sweep starts: the amplitude below the lock
        angles[1] = nearest_lock(angles[1], euler.order) - settings.sweep_amplitude_deg
        session.sync.set_euler(angles, keep_messages=True)


def advance(session, dt):
    """Move the current motion on by ``dt`` seconds."""
    settings = _settings(session)
    if settings.motion == "none" or dt <= 0:
        return
    settings.motion_time += dt
    t = settings.motion_time
    euler, sync = session.state.euler, session.sync
    if settings.motion == "sweep":
        # The middle angle swings through the lock: b(t) = lock - A cos(2 pi t / T).
        angles = np.array(sync.euler_deg, dtype=float)
        centre = nearest_lock(angles[1], euler.order)
        angles[1] = centre - settings.sweep_amplitude_deg * np.cos(2.0 * np.pi * t / settings.sweep_period_s)
        sync.set_euler(angles, keep_messages=True)
    elif settings.motion == "lost":
        # A constant angular velocity about a fixed world axis: R <- R_axis(speed dt) R.
        step = rot.axis_angle_to_matrix(settings.lost_axis, np.radians(settings.lost_speed_deg_per_s * dt))
        sync.set_matrix(step @ session.state.orientation, keep_messages=True)
    elif settings.motion == "build" and t > 3.0 * settings.build_step_s + 1.0:
        settings.motion = "none"  # built, and shown for a second: done


def is_animating(state):
    return state.mode_settings["gimbal"].motion != "none"


def play(state):
    """--play in the gimbal mode: the sweep through the lock."""
    settings = state.mode_settings["gimbal"]
    settings.motion, settings.motion_time = "sweep", 0.0


def status(state):
    """What the window's status file reports of this mode (tests read the meter there)."""
    gauge = meter(shown_angles(state), state.euler.order, state.euler.intrinsic)
    return {"sigma_min": gauge.sigma_min, "distance_deg": gauge.distance_deg, "locked": gauge.locked,
            "warning": gauge.warning, "lost_direction": [float(v) for v in gauge.lost_direction],
            "motion": state.mode_settings["gimbal"].motion}


def _toggle(motion):
    def action(ui, key, shift):
        start(ui.session, "none" if ui.state.mode_settings["gimbal"].motion == motion else motion)
    return action


KEYS = (
    KeyBinding(("L",), "L", "gimbal lock: middle angle to its singular value", lambda ui, key, shift: lock(ui.session)),
    KeyBinding(("W", "space"), "W or space", "sweep the middle angle through the lock", _toggle("sweep")),
    KeyBinding(("T",), "T", "turn about the lost direction", _toggle("lost")),
    KeyBinding(("B",), "B", "build up: the three factor rotations in turn", _toggle("build")),
    KeyBinding(("V",), "V", "camera that shows all four cubes", lambda ui, key, shift: show_all_cubes(ui.session)),
)
