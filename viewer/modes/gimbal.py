"""The gimbal mode: three nested rings that visibly lock, the lost direction, the Euler rates.

The scene: the rig, the lecture's cubes on the inner ring, the world and
the body axes (as in the explore mode, with their switches), the columns of
J as long arrows (the three rotation axes in the world), and the weakest
direction of turning, which at the lock is the lost direction.  The key
arrows reach past the rig and are seen through the cubes (``xray``).

The motions pass by the lock (:func:`pass_by`): the body turns at a steady
speed about one fixed world axis, on a path that comes within
``pass_distance_deg`` of the lock.  The canonical readout then shows what
gimbal lock is: the middle angle turns back short of the lock while the
outer two race through about 180 degrees, the faster the closer the pass.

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
from .. import representations as rep
from .. import rotations as rot
from .. import scene as sd
from ..keys import KeyBinding
from ..messages import fixed
from ..settings import Boolean, Choice, Number, Optional, Vector, setting
from . import parts

MOTIONS = ("none", "sweep", "lost", "build")
WARNING_DEG = 10.0  # the meter warns this close to the lock
LOCK_DEG = 1e-6  # ... and says "locked" this close (degrees)

RING_RADII = (1.18, 1.02, 0.86)  # outer, middle, inner (the cubes reach 0.77)
RATE_AXIS_LENGTHS = (1.45, 1.52, 1.59)  # J's columns: past the outer ring (1.18)
LOST_LENGTH = 1.7  # the weakest / lost direction, the longest arrow
LOST_CIRCLE_RADIUS = 0.22  # the circle of the turn about it, around its shaft
VIEW_DISTANCE = 5.6  # the camera that shows the rig, its arrows and their labels
LEAD_DEG = 25.0  # the turn about the lost direction starts this far before its closest pass
TUBE_RADIUS = 0.026  # world units
PIN_RADIUS, PIN_LENGTH = 0.018, 0.12
AXIS_INDEX = {"X": 0, "Y": 1, "Z": 2}  # an Euler order's letter -> the axis's index (parts.AXIS_NAMES are the labels)
HIGHLIGHT = (1.0, 0.60, 0.0)  # the rails beside the two rings whose axes coincide
LOST_COLOR = (0.80, 0.10, 0.78)  # the lost direction: magenta, a colour no axis has
TURN_AXIS_COLOR = (0.25, 0.25, 0.28)  # the fixed axis a motion turns the body about
LABEL_BOX = {"light": (1.0, 1.0, 1.0, 0.78), "dark": (0.10, 0.10, 0.12, 0.78)}
LABEL_TEXT = {"light": (0.08, 0.08, 0.10, 1.0), "dark": (0.93, 0.93, 0.95, 1.0)}


@dataclass
class GimbalSettings:
    """The gimbal mode's section of the state: which motion plays, and how."""

    motion: str = setting("none", Choice(*MOTIONS))  # sweep, lost or build, or none
    motion_time: float = setting(0.0, Number(0.0, 1e6))  # seconds since the motion began
    sweep_amplitude_deg: float = setting(25.0, Number(1.0, 89.0))  # the sweep turns this far either side of the pass
    sweep_period_s: float = setting(6.0, Number(0.5, 120.0))
    lost_speed_deg_per_s: float = setting(20.0, Number(-360.0, 360.0))
    lost_axis: tuple = setting((1.0, 0.0, 0.0), Vector(3))  # world axis of the turn, set when a motion starts
    build_step_s: float = setting(1.5, Number(0.2, 20.0))  # seconds per factor of the build-up
    show_rate_axes: bool = setting(False, Boolean())  # the columns of J as arrows (the pins show them too)
    pass_distance_deg: float = setting(4.0, Number(0.0, 45.0))  # how close sweep and turn pass the lock (0: through)
    #: where the motion passes the lock closest (w, x, y, z); found from the orientation when the motion starts
    pass_wxyz: tuple = setting(None, Optional(Vector(4)))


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

    sigma_min: float  # smallest singular value of J: 1 far from the lock, 0 at it
    distance_deg: float  # the middle angle's distance from its singular value
    locked: bool
    warning: bool  # within WARNING_DEG of the lock (locked included)
    lost_direction: np.ndarray  # unit world vector of the weakest turn (exactly lost at the lock)
    J: np.ndarray  # the Euler rate matrix it was read from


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

    angle_index: int  # which Euler angle turns it (0, 1, 2 for a, b, c)
    axis_letter: str  # the axis it turns about, in its parent's frame
    frame: np.ndarray  # G_k: its frame, (3, 3)
    axis: np.ndarray  # world direction of its hinge axis
    normal: np.ndarray  # world normal of its plane
    radius: float


def rig(angles_deg, order, intrinsic):
    """The three rings, outer first, for Euler angles (degrees) in ``order``.

    The rings' frames compose to the orientation: ``rig(...)[2].frame ==
    euler_to_matrix(radians(angles), order, intrinsic=intrinsic)``.
    """
    angles = np.radians(np.asarray(angles_deg, dtype=float))
    sequence = [0, 1, 2] if intrinsic else [2, 1, 0]  # angle indices, outer ring first
    letters = [order[n] for n in sequence]
    frame = np.eye(3)
    rings = []
    for k, n in enumerate(sequence):
        frame = frame @ rot.rot_about(letters[k], angles[n])
        own = np.eye(3)[AXIS_INDEX[letters[k]]]
        if k < 2:
            partner = np.eye(3)[AXIS_INDEX[letters[k + 1]]]
        else:  # the inner ring: the axis that is neither its own nor its parent's
            partner = np.eye(3)[3 - AXIS_INDEX[letters[2]] - AXIS_INDEX[letters[1]]]
        rings.append(Ring(n, letters[k], frame.copy(), frame @ own, frame @ parts.cross3(own, partner), RING_RADII[k]))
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


def label_anchors(rings, camera, avoid=()):
    """A point on each ring for its label, chosen so that the labels stand apart on screen.

    Greedy, outer ring first: of twelve points around the ring (none at its
    hinges), the one whose projection is farthest from the labels already
    placed, from the centre of the rig and from the world points ``avoid``
    (the other labels: the axes' tips, the lost direction's), with a small
    preference for points nearer the eye.  Measured in frame heights
    (viewer.camera.project_to_frame_heights), so the choice is the same in a
    frame of any size: room counts up to half the height, and a point a world
    unit nearer the eye is worth 1/48 of the height.
    """
    V = cam.orbit_view_matrix(camera)
    eye = np.linalg.inv(V)[:3, 3]

    def screen(points):
        return cam.project_to_frame_heights(points, V, camera.fovy_deg)

    taken = [screen(np.zeros(3))]
    taken += list(screen(np.asarray(avoid, float).reshape(-1, 3)))
    angles = np.radians(np.arange(15.0, 360.0, 30.0))
    anchors = []
    for ring in rings:
        in_plane = parts.cross3(ring.normal, ring.axis)
        points = ring.radius * (np.cos(angles)[:, None] * ring.axis + np.sin(angles)[:, None] * in_plane)
        on_screen = screen(points)
        room = np.min([np.linalg.norm(on_screen - t, axis=1) for t in taken], axis=0)
        nearness = -np.linalg.norm(points - eye, axis=1) / 48.0
        best = int(np.argmax(np.minimum(room, 0.5) + nearness))
        anchors.append(points[best])
        taken.append(on_screen[best])
    return anchors


def build_angles(angles_deg, settings):
    """The angles of the build-up at its time: the first factor turns, then the second, then the third."""
    if settings.motion != "build":
        return np.asarray(angles_deg, dtype=float)
    progress = settings.motion_time / settings.build_step_s
    weights = np.clip(progress - np.arange(3), 0.0, 1.0)
    return np.asarray(angles_deg, dtype=float) * weights


def build_scene(state, settings, t):
    """The rig around the lecture's cubes, the axes, the rate axes and the weakest direction (t: see the motions)."""
    euler, display = state.euler, state.display
    angles = build_angles(shown_angles(state), settings)
    rings = rig(angles, euler.order, euler.intrinsic)
    gauge = meter(angles, euler.order, euler.intrinsic)
    names = angle_names(euler.order)
    box = LABEL_BOX[display.background]
    label_size = 16 * display.ui_scale
    items = []
    R = rings[2].frame
    if display.show_global_axes:
        items += parts.global_axes(True, display.background, display.ui_scale)
    if display.show_cubes:
        items += parts.lecture_cubes(parts.model_matrix(R))
    if display.show_local_axes:
        items += parts.local_axes(R, display.background, True, display.ui_scale)
    parent_radius = None
    for ring in rings:
        color = parts.AXIS_COLORS[AXIS_INDEX[ring.axis_letter]]
        items.append(sd.MeshItem("torus", _ring_model(ring), color, mesh_args=(TUBE_RADIUS / ring.radius,)))
        # Hinge pins: along the ring's axis, out to its parent (the outer ring: to a fixed stand).
        reach = parent_radius if parent_radius else ring.radius + PIN_LENGTH
        for sign in (1.0, -1.0):
            items.append(
                _rod(
                    sign * ring.axis * (ring.radius - TUBE_RADIUS),
                    sign * ring.axis * reach,
                    PIN_RADIUS,
                    (0.35, 0.35, 0.38),
                )
            )
        parent_radius = ring.radius
    lost_tip = LOST_LENGTH * gauge.lost_direction
    others = [lost_tip]  # where other labels stand: the ring labels keep away from them
    if display.show_global_axes:
        others += list(parts.GLOBAL_AXIS_LENGTH * np.eye(3))
    if display.show_local_axes:
        others += list(parts.LOCAL_AXIS_LENGTH * R.T)
    for ring, anchor in zip(rings, label_anchors(rings, state.camera, others)):
        value = angles[ring.angle_index]
        items.append(
            sd.Label(
                f"{names[ring.angle_index]} {fixed(value, 1)}\N{DEGREE SIGN}",
                anchor,
                LABEL_TEXT[display.background],
                size=label_size,
                align="center",
                background=box,
            )
        )
    if gauge.warning:  # the two rings whose axes come together, the outer and the inner one: orange rails
        for ring in (rings[0], rings[2]):
            for offset in (-2.2 * TUBE_RADIUS, 2.2 * TUBE_RADIUS):
                rail = _ring_model(ring) @ np.diag([1.0 + offset / ring.radius] * 3 + [1.0])
                items.append(
                    sd.MeshItem(
                        "torus", rail, HIGHLIGHT, unlit=0.6, mesh_args=(0.5 * TUBE_RADIUS / (ring.radius + offset),)
                    )
                )
    if settings.show_rate_axes:  # J's columns, out past the rig, seen through the cubes
        for n in range(3):
            color = parts.AXIS_COLORS[AXIS_INDEX[euler.order[n]]]
            items += parts.arrow(
                parts.frame_along(gauge.J[:, n]), RATE_AXIS_LENGTHS[n], 0.016, color, unlit=0.4, xray=True
            )
    # The weakest direction, always: at the lock it is the lost one, away from it the hardest to turn about.
    items += parts.arrow(parts.frame_along(gauge.lost_direction), LOST_LENGTH, 0.024, LOST_COLOR, unlit=0.25, xray=True)
    # ... and the turn about it that the rings cannot make: a circle around it, which reads round
    # exactly when the arrow points at the class and shrinks to a dot.
    circle = rot.axis_angle_to_matrix(gauge.lost_direction, np.linspace(0.0, 2.0 * np.pi, 41)) @ (
        LOST_CIRCLE_RADIUS * parts.frame_along(gauge.lost_direction)[:, 0]
    )
    items.append(sd.Polyline(circle + 0.7 * lost_tip, LOST_COLOR + (1.0,), width=3.0 * display.ui_scale, xray=True))
    items.append(
        sd.Label(
            "lost direction" if gauge.locked else "weakest direction",
            lost_tip,
            LOST_COLOR + (1.0,),
            size=label_size,
            align="center",
            background=box,
            away_from=(0.0, 0.0, 0.0),
        )
    )
    if settings.motion in ("sweep", "lost") and settings.pass_wxyz is not None:  # the motion's fixed turn axis
        axis = np.asarray(settings.lost_axis, dtype=float)
        items.append(
            sd.Polyline([-1.75 * axis, 1.75 * axis], TURN_AXIS_COLOR + (0.9,), width=2.5 * display.ui_scale, xray=True)
        )
        end = -1.75 * axis if axis @ gauge.lost_direction >= 0 else 1.75 * axis  # the end away from the magenta label
        items.append(
            sd.Label(
                "turn axis",
                end,
                TURN_AXIS_COLOR + (1.0,),
                size=label_size,
                align="center",
                background=box,
                away_from=(0.0, 0.0, 0.0),
            )
        )
    if display.show_grid:
        items.append(parts.ground_grid(display.background))
    view = sd.View(sd.ViewCamera.orbit(state.camera), items)
    return sd.Scene([view], background=parts.BACKGROUNDS[display.background])


def best_view(angles_deg, order, intrinsic, distance=VIEW_DISTANCE, fovy_deg=45.0):
    """An orbit camera (azimuth, elevation in degrees) that shows the rig's point.

    Searched on a grid, scored in frame heights (the same in a frame of any
    size, see viewer.camera.project_to_frame_heights): the four cubes stand
    apart (their closest pair of projected centres, counted up to 0.115 of
    the height), the weakest (lost) direction is seen broadside (its arrow's
    projected length, up to a third of the height), and no ring is seen
    edge-on (each ring's normal against the view direction); a little higher
    up reads better on ties.
    """
    rings = rig(angles_deg, order, intrinsic)
    centres = np.array(list(parts.world_cube_centers(rings[2].frame).values()))
    lost = LOST_LENGTH * meter(angles_deg, order, intrinsic).lost_direction
    best, best_score = (35.0, 20.0), -np.inf
    for elevation in (15.0, 25.0, 35.0, 50.0):
        for azimuth in np.arange(-180.0, 180.0, 10.0):
            eye = cam.orbit_eye(azimuth, elevation, distance)
            V = cam.look_at(eye, (0.0, 0.0, 0.0))
            on_screen = cam.project_to_frame_heights(np.vstack([centres, [np.zeros(3), lost]]), V, fovy_deg)
            gaps = [float(np.linalg.norm(on_screen[i] - on_screen[j])) for i in range(4) for j in range(i + 1, 4)]
            arrow = float(np.linalg.norm(on_screen[5] - on_screen[4]))
            view_dir = eye / np.linalg.norm(eye)
            face_on = min(abs(float(ring.normal @ view_dir)) for ring in rings)  # 0: edge-on
            # (weights of a score in pixels of a 480-high frame: 3 per px of gap, 0.6 per px of arrow)
            score = (
                1440.0 * min(min(gaps), 55.0 / 480.0)
                + 288.0 * min(arrow, 1.0 / 3.0)
                + 120.0 * min(face_on, 0.35)
                + 0.05 * elevation
            )
            if score > best_score:
                best, best_score = (float(azimuth), elevation), score
    return best


# --------------------------------------------------------------------------
# The lecture's exercise: lock, sweep through it, turn about the lost direction, build up
# --------------------------------------------------------------------------


def _settings(session):
    return session.state.settings(GimbalSettings)


def show_all_cubes(session):
    """Turn the orbit camera to where the four cubes, the rings and the lost direction all show."""
    camera, euler = session.state.camera, session.state.euler
    camera.azimuth_deg, camera.elevation_deg = best_view(shown_angles(session.state), euler.order, euler.intrinsic)
    camera.distance = max(camera.distance, VIEW_DISTANCE)
    camera.target = (0.0, 0.0, 0.0)


def lock(session):
    """Set the middle angle to its nearest singular value (pitch 90 for ZYX): the lecture's exercise."""
    angles = np.array(session.sync.euler_deg, dtype=float)
    angles[1] = nearest_lock(angles[1], session.state.euler.order)
    _settings(session).motion = "none"
    session.sync.set_euler(angles)
    show_all_cubes(session)


def pass_by(angles_deg, order, intrinsic, distance_deg):
    """(P, n): where a steady turn passes the lock closest, and the world axis it turns about.

    P is the rig with the outer and inner angles of ``angles_deg`` and the
    middle angle ``distance_deg`` short of its nearest singular value (on the
    side of the canonical range: pitch 90 - d for ZYX).  n is the inner ring's
    axis crossed with the middle ring's, both in the world at P: turning
    about n moves the inner axis straight across the meridian through the
    lock, so the path R(phi) = Rot(n, phi) P comes closest to the lock at
    phi = 0, ``distance_deg`` away.  At the lock itself (d = 0) n is
    perpendicular to all three of the rings' axes: the lost direction.
    """
    angles = np.array(angles_deg, dtype=float)
    lock_at = nearest_lock(angles[1], order)
    low, high = (0.0, 180.0) if order[0] == order[2] else (-90.0, 90.0)
    inward = 1.0 if wrap_to_range(lock_at, low, high) <= (low + high) / 2.0 else -1.0
    angles[1] = wrap_to_range(lock_at, low, high) + inward * distance_deg
    rings = rig(angles, order, intrinsic)
    n = parts.cross3(rings[2].axis, rings[1].axis)
    return rings[2].frame, n / np.linalg.norm(n)


def wrap_to_range(angle_deg, low, high):
    """The angle (degrees) plus a multiple of 360 that lies in [low, high] (the nearest end if none does)."""
    angle = (angle_deg - low) % 360.0 + low
    return angle if angle <= high + 1e-9 else (low if angle - high > low + 360.0 - angle else high)


def motion_turn_deg(settings):
    """How far (degrees) the motion has turned the body from its closest pass, at its time.

    The turn ("lost"):  phi(t) = speed t - LEAD_DEG, steady, starting before the pass;
    the sweep:          phi(t) = -A cos(2 pi t / T), back and forth through the pass.
    """
    t = settings.motion_time
    if settings.motion == "lost":
        return settings.lost_speed_deg_per_s * t - np.sign(settings.lost_speed_deg_per_s or 1.0) * LEAD_DEG
    return -settings.sweep_amplitude_deg * np.cos(2.0 * np.pi * t / settings.sweep_period_s)


def motion_path(angles_deg, order, intrinsic, settings, times):
    """What the Euler readout shows (canonical degrees, (n, 3)) at ``times`` (seconds) of the sweep or the
    turn started from ``angles_deg`` with ``settings``: the same path as the window's, without a session.

    Lessons and tests measure the race with it: ``np.diff`` of the (unwrapped) outer angles over the
    times' steps is their speed.
    """
    P, n = pass_by(angles_deg, order, intrinsic, settings.pass_distance_deg)
    timed = GimbalSettings(**{**vars(settings)})
    shown, previous = [], None
    for t in np.asarray(times, dtype=float):
        timed.motion_time = float(t)
        R = rot.axis_angle_to_matrix(n, np.radians(motion_turn_deg(timed))) @ P
        previous = rep.canonical_euler(R, previous, order, intrinsic)
        shown.append(previous)
    return np.array(shown)


def race(angles_deg, order, intrinsic, settings, seconds, dt=1.0 / 60.0):
    """(outer angles' top speed in deg/s, the middle angle's closest distance to the lock in degrees) over
    the first ``seconds`` of the motion: the numbers a caption about the race states."""
    readouts = motion_path(angles_deg, order, intrinsic, settings, np.arange(0.0, seconds + dt / 2, dt))
    outer = np.unwrap(readouts[:, [0, 2]], period=360.0, axis=0)
    speed = float(np.abs(np.diff(outer, axis=0)).max() / dt)
    closest = min(lock_distance_deg(b, order) for b in readouts[:, 1])
    return speed, closest


def _place(session):
    """Find the motion's pass (:func:`pass_by`) from the orientation shown now, and go to its start."""
    settings, euler = _settings(session), session.state.euler
    P, n = pass_by(session.sync.euler_deg, euler.order, euler.intrinsic, settings.pass_distance_deg)
    settings.pass_wxyz = tuple(float(v) for v in rot.matrix_to_quat(P))
    settings.lost_axis = tuple(float(v) for v in n)
    _follow(session)


def _follow(session):
    """The body where the motion has it now: R = Rot(n, phi(t)) P (one formula, no drift over time)."""
    settings = _settings(session)
    P = rot.quat_to_matrix(settings.pass_wxyz)
    R = rot.axis_angle_to_matrix(settings.lost_axis, np.radians(motion_turn_deg(settings))) @ P
    session.sync.set_matrix(R, keep_messages=True)


def start(session, motion):
    """Start ``motion`` ("sweep", "lost", "build" or "none") from the orientation shown now."""
    if motion not in MOTIONS:
        raise ValueError(f"motion must be one of {', '.join(MOTIONS)}, got {motion!r}")
    settings = _settings(session)
    settings.motion, settings.motion_time, settings.pass_wxyz = motion, 0.0, None
    session.history.clear()
    if motion in ("sweep", "lost"):
        _place(session)


def advance(session, settings, dt):
    """Move the current motion on by ``dt`` seconds."""
    if settings.motion == "none" or dt <= 0:
        return
    if settings.motion in ("sweep", "lost") and settings.pass_wxyz is None:
        _place(session)  # set by a lesson step or a state file: placed at its first frame
    settings.motion_time += dt
    if settings.motion in ("sweep", "lost"):
        _follow(session)
    elif settings.motion == "build" and settings.motion_time > 3.0 * settings.build_step_s + 1.0:
        settings.motion = "none"  # built, and shown for a second: done


def history(session):
    """What the Euler-rates plot draws: the panels' Euler angles (degrees), one sample per advance."""
    return tuple(float(a) for a in session.sync.euler_deg)


def is_animating(settings):
    return settings.motion != "none"


def play(settings):
    """--play in the gimbal mode: the sweep by the lock (placed at its first frame)."""
    settings.motion, settings.motion_time, settings.pass_wxyz = "sweep", 0.0, None


def status(state, settings):
    """What the window's status file reports of this mode (tests read the meter there)."""
    gauge = meter(shown_angles(state), state.euler.order, state.euler.intrinsic)
    return {
        "sigma_min": gauge.sigma_min,
        "distance_deg": gauge.distance_deg,
        "locked": gauge.locked,
        "warning": gauge.warning,
        "lost_direction": [float(v) for v in gauge.lost_direction],
        "motion": settings.motion,
    }


def _toggle(motion):
    def action(ui, key, shift):
        start(ui.session, "none" if ui.state.settings(GimbalSettings).motion == motion else motion)

    return action


KEYS = (
    KeyBinding(("L",), "L", "gimbal lock: middle angle to its singular value", lambda ui, key, shift: lock(ui.session)),
    KeyBinding(("W", "space"), "W or space", "sweep the middle angle through the lock", _toggle("sweep")),
    KeyBinding(("T",), "T", "turn about the lost direction", _toggle("lost")),
    KeyBinding(("B",), "B", "build up: the three factor rotations in turn", _toggle("build")),
    KeyBinding(("V",), "V", "camera that shows all four cubes", lambda ui, key, shift: show_all_cubes(ui.session)),
)
