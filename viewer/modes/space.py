r"""The rotation spaces: where one orientation sits among all orientations, three ways at once.

Three views of the same state, side by side, each a map of the rotations into 3D
(all in radians, world units; x right, y up, z towards the class at the start):

* **the rotation-vector ball** (:func:`ball_points`): R = exp([v]x) -> v = theta u with
  theta in [0, pi], so every rotation lies in the ball |v| <= pi.  Inside it each rotation
  is one point; on its surface (half-turns, theta = pi) +pi u and -pi u are the same
  rotation, so a turn that passes pi leaves at one side and comes back at the other.
* **the unit quaternions** (:func:`quaternion_points`): q = (w, x, y, z) -> (x, y, z).
  The 3-sphere's half w >= 0 fills the unit ball (w = +sqrt(1 - x^2 - y^2 - z^2)), and so
  does its half w < 0: -q lands on the antipode of q.  Both are drawn, q and -q, solid
  where w >= 0 and as a ring where w < 0; the sphere |(x, y, z)| = 1 is w = 0, the
  half-turns, where q and -q both lie, opposite each other.
* **the Euler-angle box** (:func:`box_points`): the current convention's angles (a, b, c)
  -> (a, b - the middle of b's range, c) in the box of their canonical ranges
  (viewer.representations.euler_ranges), b vertical.  Its lock planes (ZYX: pitch = +-90)
  are drawn; near them, the whole line of triples that give the nearest locked
  orientation (:func:`lock_line`): there the rotation is fine, its Euler angles are not.

Points and paths come from the mode's ``paths`` setting:

* ``turn``: the orientation, and a steady turn about a fixed world axis (space plays it:
  R(tau) = Rot(n, omega tau) R_start, a formula of the time, no drift);
* ``lab``: the interpolation lab's two ends and each method shown, as a curve in every
  space, with each method's point at the lab's t (space plays t);
* ``gimbal``: the gimbal mode's sweep by the lock (space plays it; viewer.modes.gimbal).

While a motion plays, its last ``trail_s`` seconds follow the point, computed from the
motion's formula (so a headless picture at time t shows the trail the window shows).
Lessons add marks (named points and paths) through the ``marks`` setting.
"""

import dataclasses
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from .. import camera as cam
from .. import representations as rep
from .. import rotations as rot
from .. import scene as sd
from ..keys import KeyBinding
from ..messages import shown
from ..settings import Boolean, Choice, Number, Optional, SettingsError, Vector, setting
from . import gimbal, interpolate, parts

SPACES = ("ball", "sphere", "box")
PATHS = ("turn", "lab", "gimbal")
HALF_TURN_NEAR_DEG = 20.0  # the ball shows the two points of the half-turn this close to theta = pi
LOCK_LINE_DEG = 10.0  # the box shows the lock line this close to the lock (the gimbal meter's warning)
TRAIL_STEP_S = 1.0 / 30.0  # a trail's sample spacing, seconds
FEW = 16  # rotations placed one by one (the one-rotation paths: cheaper than a batch this small)
TURN_SAMPLES = 181  # the whole turn's path, one sample per 2 degrees
MAX_MARKS = 16  # a lesson's marks a frame
MAX_MARK_POINTS = 512  # rotations in one mark's path

NOW_COLOR = parts.ROTATION_VECTOR_COLOR  # the orientation's point, in every space
AXIS_RAY_COLOR = parts.ROTATION_AXIS_COLOR  # the ball's axis u
TRAIL_COLOR = (0.55, 0.15, 0.75, 0.85)
PATH_COLOR = (0.22, 0.22, 0.25, 0.9)  # the whole path of the motion, thin
RIM_COLOR = {"light": (0.40, 0.46, 0.60, 0.40), "dark": (0.7, 0.76, 0.9, 0.35)}
LOCK_COLOR = gimbal.HIGHLIGHT  # the lock planes
LOCK_LINE_COLOR = gimbal.LOST_COLOR  # the line of triples of one locked orientation
END_COLOR = (0.12, 0.12, 0.14)  # the lab's two ends
POINT_RADIUS = 0.11  # world units at UI scale 1, in a space of radius about pi (the quaternions' ball is scaled)
#: Each space's size, world units: its camera stands this many times farther than the orbit camera,
#: so every space fills its view as the cubes fill the explore mode's (4.6 from them, 1.35 their axes).
SPACE_RADIUS = {"ball": 1.4 * np.pi, "sphere": 1.4, "box": 1.35 * np.pi}
REFERENCE_RADIUS = 1.45
BOX_TILT_DEG = 20.0
TITLE_ROOM = 0.14
TITLES = {
    "ball": r"rotation vectors  $\mathbf{v} = \theta\,\mathbf{u}$",
    "sphere": r"quaternions  $q \mapsto (x, y, z)$",
    "box": "Euler angles {order}  $(a, b, c)$",
}


# --------------------------------------------------------------------------
# The maps (numpy only): rotations -> points of each space
# --------------------------------------------------------------------------


def ball_points(R):
    """v = theta u (radians) of rotations R (..., 3, 3): the rotation-vector ball, |v| <= pi."""
    return rot.matrix_to_rotvec(np.asarray(R, dtype=np.float64))


def quaternion_points(q):
    """(x, y, z) of quaternions q (..., 4), scalar first: the vector part; w's sign says which half."""
    return np.asarray(q, dtype=np.float64)[..., 1:]


def box_offset(order):
    """How far the box's middle coordinate is shifted: the middle of b's range (0, or pi/2 for proper orders)."""
    low, high = rep.euler_ranges(order)[1]
    return np.radians((low + high) / 2.0)


def box_points(angles_deg, order):
    """(a, b - middle, c) in radians of Euler triples (..., 3) in degrees: points of the Euler-angle box."""
    p = np.radians(np.asarray(angles_deg, dtype=np.float64)).copy()
    p[..., 1] -= box_offset(order)
    return p


def box_half_sizes(order):
    """The box's half sizes (pi, pi/2, pi): the canonical ranges' half widths in radians."""
    return np.array([np.pi, np.pi / 2.0, np.pi])


def lock_values(order):
    """The middle angle's singular values in degrees (ZYX: -90 and 90; proper orders: 0 and 180)."""
    return tuple(float(v) for v in gimbal.singular_middle_angles(order))


@lru_cache(maxsize=64)
def _lock_direction(order, intrinsic, lock_deg):
    """s such that (1, 0, s) is the direction in (a, b, c) along which the angles change but the locked
    rotation does not.

    At the lock the first and last rotations turn about one line.  If they turn it the opposite ways,
    a turn of s = +1 in both cancels out: only a - c matters (ZYX at pitch +90).  If they turn it the
    same way, s = -1: only a + c matters (ZYX at pitch -90, ZXZ at b = 0).  Found by trying both.
    """
    base = np.radians([20.0, lock_deg, 35.0])
    R = rot.euler_to_matrix(base, order, intrinsic=intrinsic)
    for s in (1.0, -1.0):
        moved = rot.euler_to_matrix(base + np.radians(25.0) * np.array([1.0, 0.0, s]), order, intrinsic=intrinsic)
        if np.abs(moved - R).max() < 1e-9:
            return s
    raise AssertionError(f"no lock line for {order} at {lock_deg}")  # every order has one: a bug if reached


def lock_line(angles_deg, order, intrinsic, samples=241):
    """The triples (degrees, (n, 3)) that give the same orientation as the locked triple ``angles_deg``.

    ``angles_deg``'s middle angle must be singular (:func:`lock_values`).  The line is
    (a + s, b, c + sign * s) for s over two full turns, each outer angle wrapped to (-180, 180]:
    cut where it wraps (:func:`split_at_jumps`), its pieces cross the lock plane of the box.
    """
    a, b, c = (float(x) for x in angles_deg)
    sign = _lock_direction(order, bool(intrinsic), b)
    s = np.linspace(-360.0, 360.0, samples)
    return np.column_stack([rep.wrap180(a + s), np.full_like(s, b), rep.wrap180(c + sign * s)])


def split_at_jumps(points, limit):
    """``points`` (n, 3) cut into pieces wherever two neighbours lie more than ``limit`` apart:
    where a path leaves the ball at one side and comes back at the other, or an angle wraps."""
    points = np.asarray(points, dtype=np.float64)
    if len(points) < 2:
        return [points] if len(points) else []
    jumps = np.flatnonzero(np.linalg.norm(np.diff(points, axis=0), axis=1) > limit) + 1
    return [piece for piece in np.split(points, jumps) if len(piece) >= 2]


def continuous_signs(q):
    """Quaternions q (n, 4) with signs flipped so that neighbours have w0 w1 + x0 x1 + ... >= 0 (a path on S^3)."""
    q = np.array(q, dtype=np.float64)
    for k in range(1, len(q)):
        if q[k] @ q[k - 1] < 0:
            q[k] = -q[k]
    return q


def path_triples(R, order, intrinsic):
    """The Euler triples (degrees, (n, 3)) of rotations R (n, 3, 3) in their canonical ranges, in one batched
    call (viewer.rotations.matrix_to_euler): a path's; the point of the orientation uses the panels' triple,
    which at the lock keeps the angle typed (:func:`shown_triple`)."""
    return np.degrees(rot.matrix_to_euler(np.asarray(R, dtype=np.float64), order, intrinsic=intrinsic)).reshape(-1, 3)


def shown_quaternion(state):
    """The quaternion the panels show for the state (its sign: a file's, a typed one, -q pressed), or the
    readout's w >= 0 one."""
    q = state.given_quaternion()
    return q if q is not None else rot.matrix_to_quat(state.orientation)


def shown_triple(state):
    """The Euler triple the panels show (canonical: a triple kept at the lock stays itself)."""
    euler = state.euler
    angles = euler.angles_deg
    if angles is not None:
        given = rot.euler_to_matrix(np.radians(angles), euler.order, intrinsic=euler.intrinsic)
        if np.abs(given - state.orientation).max() < 1e-6 and rep.is_canonical(angles, euler.order):
            return np.array(angles, dtype=float)
    return rep.canonical_euler(state.orientation, angles, euler.order, euler.intrinsic)


def lock_distance_deg(triple, order):
    """How far (degrees) the triple's middle angle is from its nearest singular value."""
    return float(gimbal.lock_distance_deg(float(triple[1]), order))


def nearest_locked(triple, order):
    """The triple with its middle angle moved to the nearest singular value: the lock nearest it."""
    locked = np.array(triple, dtype=float)
    locked[1] = gimbal.nearest_lock(locked[1], order)
    return locked


# --------------------------------------------------------------------------
# The settings: the mode's section of the state
# --------------------------------------------------------------------------


class Marks:
    """A lesson's marks: a list of [label, [r, g, b], [[w, x, y, z], ...]] (a point is a path of one)."""

    def __call__(self, value, name):
        if isinstance(value, (str, bytes)) or not isinstance(value, (list, tuple)):
            raise SettingsError(f"field '{name}' must be a list of marks, got {shown(value)}")
        if len(value) > MAX_MARKS:
            raise SettingsError(f"field '{name}' holds at most {MAX_MARKS} marks, got {len(value)}")
        return tuple(self._mark(mark, f"{name}[{i}]") for i, mark in enumerate(value))

    def _mark(self, mark, name):
        if isinstance(mark, (str, bytes)) or not isinstance(mark, (list, tuple)) or len(mark) != 3:
            raise SettingsError(f"field '{name}' must be [label, [r, g, b], [[w, x, y, z], ...]], got {shown(mark)}")
        label, color, points = mark
        if not isinstance(label, str) or len(label) > 80:
            raise SettingsError(f"field '{name}[0]' must be a label of at most 80 characters, got {shown(label)}")
        color = Vector(3, Number(0.0, 1.0))(color, f"{name}[1]")
        if isinstance(points, (str, bytes)) or not isinstance(points, (list, tuple)) or not points:
            raise SettingsError(f"field '{name}[2]' must be a list of quaternions, got {shown(points)}")
        if len(points) > MAX_MARK_POINTS:
            raise SettingsError(f"field '{name}[2]' holds at most {MAX_MARK_POINTS} rotations, got {len(points)}")
        quaternions = tuple(Vector(4)(q, f"{name}[2][{k}]") for k, q in enumerate(points))
        if any(not any(q) for q in quaternions):
            raise SettingsError(f"field '{name}[2]' holds the zero quaternion, which is no rotation")
        return (label, color, quaternions)

    def describe(self):
        return "lists of marks"


@dataclass
class SpaceSettings:
    """The rotation spaces' section of the state: the spaces shown, what moves, the trail."""

    ball: bool = setting(True, Boolean())  # the rotation-vector ball
    sphere: bool = setting(True, Boolean())  # the unit quaternions
    box: bool = setting(True, Boolean())  # the Euler-angle box
    paths: str = setting("turn", Choice(*PATHS))  # what moves: a steady turn, the lab's methods, the gimbal sweep
    playing: bool = setting(False, Boolean())  # space plays / pauses it
    turn_axis: tuple = setting((0.0, 1.0, 0.0), Vector(3))  # the world axis of the steady turn
    turn_speed_deg_per_s: float = setting(45.0, Number(-720.0, 720.0))
    turn_time: float = setting(0.0, Number(0.0, 1e6))  # seconds since the turn began
    turn_from_wxyz: tuple = setting(None, Optional(Vector(4)))  # where it began (set when it starts)
    trail_s: float = setting(3.0, Number(0.0, 20.0))  # seconds of the motion the trail shows
    in_a_row: bool = setting(False, Boolean())  # three spaces in one row (a wide frame: a lesson's, a projector's)
    marks: tuple = setting((), Marks())  # a lesson's named points and paths

    def check_together(self, name):
        if float(np.linalg.norm(self.turn_axis)) < 1e-9:
            raise SettingsError(f"field '{name}.turn_axis' is (nearly) the zero vector, which is no axis")
        if self.turn_from_wxyz is not None and not any(self.turn_from_wxyz):
            raise SettingsError(f"field '{name}.turn_from_wxyz' is the zero quaternion, which is no rotation")

    def spaces(self):
        return tuple(s for s in SPACES if getattr(self, s)) or ("ball",)


def turn_angle_deg(settings, tau=None):
    """How far (degrees) the steady turn has gone at ``tau`` seconds (default: its time): omega tau."""
    return settings.turn_speed_deg_per_s * (settings.turn_time if tau is None else tau)


def turn_at(settings, taus):
    """(R (n, 3, 3), q (n, 4)) of the steady turn at times ``taus``: Rot(n, omega tau) R_start, and its
    quaternion (cos(phi/2), sin(phi/2) n) q_start, continuous: a full turn takes q_start to -q_start."""
    n = np.asarray(settings.turn_axis, dtype=float)
    n = n / np.linalg.norm(n)
    q_start = rot.quat_normalize(settings.turn_from_wxyz)
    half = np.radians(turn_angle_deg(settings, np.asarray(taus, dtype=float))) / 2.0
    turns = np.concatenate([np.cos(half)[:, None], np.sin(half)[:, None] * n], axis=1)
    q = rot.quat_multiply(turns, np.broadcast_to(q_start, turns.shape))
    return rot.quat_to_matrix(q), q


# --------------------------------------------------------------------------
# What each space shows: points and paths, as rotations (the same for every space)
# --------------------------------------------------------------------------


@dataclass(eq=False)
class Track:
    """One thing drawn in every space: a path of rotations (R (n, 3, 3) and quaternions (n, 4)), or a point.

    ``ball`` and ``box`` are its points in the ball and the box (:func:`ball_points`, :func:`box_points`),
    made for many tracks in one batched call (:func:`place`); a path that stays the same from frame to
    frame (the lab's, a turn's loop) is made once and keeps them, and its pieces (``pieces``)."""

    R: np.ndarray
    q: np.ndarray
    color: tuple
    width: float = 3.0
    label: str = ""
    point: bool = False  # a marker at its last rotation (its label there)
    triples: np.ndarray | None = None  # its Euler triples (degrees), when the path knows them better than R
    ball: np.ndarray | None = None
    box: np.ndarray | None = None
    pieces: dict = dataclasses.field(default_factory=dict)  # space -> the polyline's pieces (split_at_jumps)


def _track(R, q, color, **kw):
    return Track(
        np.asarray(R, dtype=np.float64).reshape(-1, 3, 3), np.asarray(q, dtype=np.float64).reshape(-1, 4), color, **kw
    )


def place(tracks, order, intrinsic):
    """Give every track its points in the ball and the box: one matrix_to_rotvec and one matrix_to_euler call
    for all the tracks that have none yet (a frame's points and trails)."""
    todo = [t for t in tracks if t.ball is None]
    if not todo:
        return
    R = np.concatenate([t.R for t in todo])
    need = [t for t in todo if t.triples is None]
    needed = np.concatenate([t.R for t in need]) if need else np.zeros((0, 3, 3))
    if len(R) <= FEW:  # a frame's points: one rotation at a time takes the math core's one-rotation paths
        v = np.array([ball_points(M) for M in R]).reshape(-1, 3)
        triples = np.array([path_triples(M, order, intrinsic)[0] for M in needed]).reshape(-1, 3)
    else:
        v = ball_points(R)
        triples = path_triples(needed, order, intrinsic) if need else np.zeros((0, 3))
    at = k = 0
    for t in todo:
        n = len(t.R)
        t.ball = v[at : at + n]
        at += n
        if t.triples is None:
            t.triples = triples[k : k + n]
            k += n
        t.box = box_points(t.triples, order)


def pieces(track, space):
    """The track's polyline in ``space``, cut where it jumps (kept with the track)."""
    if space not in track.pieces:
        points = {"ball": track.ball, "sphere": quaternion_points(track.q), "box": track.box}[space]
        limit = {"ball": np.pi, "sphere": 1.0, "box": np.pi}[space]
        track.pieces[space] = split_at_jumps(points, limit)
    return track.pieces[space]


def path_lines(track, space, ui_scale):
    """The track's polylines in ``space`` at ``ui_scale`` (kept with the track: a path that stays the same
    from frame to frame, the lab's or a turn's loop, makes its line items once)."""
    key = (space, "lines", ui_scale)
    if key not in track.pieces:
        width = track.width * ui_scale
        track.pieces[key] = [sd.Polyline(piece, track.color, width=width) for piece in pieces(track, space)]
    return track.pieces[key]


def turn_tracks(state, settings):
    """The steady turn: its whole loop (thin), its trail (the last seconds), nothing more."""
    started = settings.turn_from_wxyz is not None
    start = tuple(settings.turn_from_wxyz) if started else tuple(float(v) for v in shown_quaternion(state))
    speed = settings.turn_speed_deg_per_s
    if speed == 0:
        return []
    tracks = [_turn_loop(start, tuple(settings.turn_axis), state.euler.order, state.euler.intrinsic)]
    if started:
        tracks += _trail(settings.turn_time, settings.trail_s, lambda taus: turn_at(settings, taus))
    return tracks


@lru_cache(maxsize=8)
def _turn_loop(start_wxyz, axis, order, intrinsic):
    """The whole loop of a turn about ``axis`` from ``start_wxyz``: the same curve at every moment, made once."""
    loop = SpaceSettings(turn_axis=axis, turn_from_wxyz=start_wxyz, turn_speed_deg_per_s=1.0)
    R, q = turn_at(loop, np.linspace(0.0, 360.0, TURN_SAMPLES))
    track = _track(R, q, PATH_COLOR, width=2.0)
    place([track], order, intrinsic)
    return track


def _trail(now, seconds, at):
    """The last ``seconds`` of a motion up to ``now`` (never before it began), as a track."""
    span = min(seconds, now)
    if span <= 0:
        return []
    taus = np.linspace(now - span, now, max(2, int(span / TRAIL_STEP_S) + 1))
    R, q = at(taus)
    return [_track(R, q, TRAIL_COLOR, width=4.0)]


def gimbal_tracks(state):
    """The gimbal sweep (or turn) by the lock: its path (thin), its trail; a preview from here when none runs."""
    g = state.settings(gimbal.GimbalSettings)
    euler = state.euler
    running = g.pass_wxyz is not None and g.motion in ("sweep", "lost")
    if running:
        P, n = rot.quat_to_matrix(g.pass_wxyz), np.asarray(g.lost_axis, dtype=float)
    else:
        P, n = gimbal.pass_by(shown_triple(state), euler.order, euler.intrinsic, g.pass_distance_deg)
    motion = g.motion if running else "sweep"
    span = g.sweep_amplitude_deg if motion == "sweep" else 180.0
    key = (P.tobytes(), tuple(float(v) for v in n), span, euler.order, euler.intrinsic)
    tracks = [_gimbal_path(*key)]
    if running:
        timed = dataclasses.replace(g)

        def at(taus):
            phis = []
            for tau in taus:
                timed.motion_time = float(tau)
                phis.append(gimbal.motion_turn_deg(timed))
            R = rot.axis_angle_to_matrix(n, np.radians(phis)) @ P
            return R, continuous_signs(rot.matrix_to_quat(R))

        tracks += _trail(g.motion_time, state.settings(SpaceSettings).trail_s, at)
    return tracks


@lru_cache(maxsize=8)
def _gimbal_path(P_bytes, n, span_deg, order, intrinsic):
    """Rot(n, phi) P for phi in [-span, span] (viewer.modes.gimbal.pass_by): the motion's path, made once."""
    P = np.frombuffer(P_bytes).reshape(3, 3)
    R = rot.axis_angle_to_matrix(np.array(n), np.radians(np.linspace(-span_deg, span_deg, TURN_SAMPLES))) @ P
    track = _track(R, continuous_signs(rot.matrix_to_quat(R)), PATH_COLOR, width=2.5)
    place([track], order, intrinsic)
    return track


@lru_cache(maxsize=8)
def lab_paths(start_wxyz, end_wxyz, order, intrinsic, shortest, methods):
    """Each method's path from the lab's R0 to R1, a track each (made once per ends, placed in every space).

    matrix_lerp's matrices are not rotations: its path is drawn through the nearest ones.  quat_lerp's
    quaternion is not a unit one: the sphere draws it as it is, (1 - t) q0 + t q1, the chord under
    slerp's arc.
    """
    ends = interpolate.prepared(start_wxyz, end_wxyz, order, intrinsic, shortest)
    t = np.linspace(0.0, 1.0, interpolate.SAMPLES)
    out = {}
    by_quaternion = quaternion_methods_at(ends, t)
    for method in methods:
        M = ends.at(method, t)
        R = rot.orthonormalize(M) if method in ("matrix_lerp", "quat_lerp") else M
        if method in by_quaternion:
            q = by_quaternion[method]
        else:
            q = continuous_signs(rot.matrix_to_quat(R))
            if q[0] @ ends.q0 < 0:
                q = -q
        out[method] = _track(R, q, interpolate.COLORS[method], width=3.0)
    place(list(out.values()), order, intrinsic)
    return out


def lab_tracks(state):
    """The lab's methods: each one's path and its point at the lab's t; its two ends."""
    lab = state.settings(interpolate.InterpolateSettings)
    euler = state.euler
    key = (tuple(lab.start_wxyz), tuple(lab.end_wxyz), euler.order, euler.intrinsic, lab.shortest)
    methods = lab.methods() or ("slerp",)
    paths = lab_paths(*key, methods)
    return [*(paths[m] for m in methods), *lab_points(key, methods, lab.t), *_lab_ends(key, methods)]


@lru_cache(maxsize=4)
def lab_points(key, methods, t):
    """Each method's point at t (its rotation, and its quaternion with the sign its path has there), made
    once per t in a few batched calls: the lab's matrices at t, one orthonormalize for the two methods
    that leave the rotations, one matrix_to_quat for the methods that are not quaternion ones."""
    ends = interpolate.prepared(*key)
    matrices, _ = interpolate.at_t(*key, t)
    R = np.array([matrices[m] for m in methods])
    off = [k for k, m in enumerate(methods) if m in ("matrix_lerp", "quat_lerp")]
    if off:
        R[off] = rot.orthonormalize(R[off])
    q = np.empty((len(methods), 4))
    by_quaternion = quaternion_methods_at(ends, t)
    for k, method in enumerate(methods):
        if method not in by_quaternion:  # one at a time: the math core's one-rotation path
            q[k] = rot.matrix_to_quat(R[k])
    paths = lab_paths(*key, methods)
    sample = int(round(t * (interpolate.SAMPLES - 1)))  # the path's sample nearest t: the sign it has there
    points = []
    for k, method in enumerate(methods):
        if method in by_quaternion:
            q[k] = by_quaternion[method]
        elif q[k] @ paths[method].q[sample] < 0:
            q[k] = -q[k]
        points.append(_track(R[k], q[k], interpolate.COLORS[method], point=True))
    place(points, key[2], key[3])
    return tuple(points)


@lru_cache(maxsize=4)
def _lab_ends(key, methods):
    """The lab's R0 and R1, labelled (placed once per ends)."""
    ends = interpolate.prepared(*key)
    tracks = tuple(
        _track(R, q, END_COLOR, point=True, label=name)
        for name, R, q in (("R0", ends.R0, ends.q0), ("R1", ends.R1, ends.q1))
    )
    place(list(tracks), key[2], key[3])
    return tracks


def quaternion_methods_at(ends, t):
    """{method: its quaternion at t} of the three quaternion methods (from the lab's q0 and q1, flipped as the
    lab flips): slerp's arc, nlerp's normalised chord, quat_lerp's chord itself (|q| < 1 inside the sphere)."""
    chord = rot.lerp_quat(ends.q0, ends.q1, t, shortest=False)
    return {
        "slerp": rot.quat_slerp(ends.q0, ends.q1, t, shortest=False),
        "nlerp": rot.quat_normalize(chord),
        "quat_lerp": chord,
    }


def mark_tracks(settings):
    """A lesson's marks: a path of one rotation is a labelled point; longer ones are labelled at their end."""
    tracks = []
    for label, color, quaternions in settings.marks:
        q = rot.quat_normalize(np.array(quaternions, dtype=float))
        R = rot.quat_to_matrix(q)
        tracks.append(_track(R, q, color, width=3.0, label=label, point=len(q) == 1))
    return tracks


def tracks(state, settings):
    """Everything the spaces show, as rotations, each placed in every space: the chosen paths, the
    orientation now (the lab: each method's point at t), the marks."""
    out = []
    if settings.paths == "lab":
        out += lab_tracks(state)
    else:
        out += turn_tracks(state, settings) if settings.paths == "turn" else gimbal_tracks(state)
        R = np.asarray(state.orientation, dtype=np.float64)
        out.append(
            _track(
                R, shown_quaternion(state), NOW_COLOR, point=True, label="now", triples=np.array([shown_triple(state)])
            )
        )
    out += mark_tracks(settings)
    place(out, state.euler.order, state.euler.intrinsic)
    return out


# --------------------------------------------------------------------------
# Drawing each space
# --------------------------------------------------------------------------


def _dot(center, radius, color, unlit=0.35):
    """A point's marker: a dot (a sphere of few facets, viewer.render.meshes.dot) at ``center``."""
    return sd.MeshItem("dot", parts.model_matrix(translation=center, scale=radius), color, unlit)


def _ring(center, radius, color, eye, width):
    """A circle around ``center`` facing ``eye``: the hollow marker of a quaternion with w < 0."""
    sight = np.asarray(center, dtype=float) - eye
    frame = parts.frame_along(sight)
    angles = np.linspace(0.0, 2.0 * np.pi, 25)
    circle = center + radius * (np.outer(np.cos(angles), frame[:, 0]) + np.outer(np.sin(angles), frame[:, 1]))
    return sd.Polyline(circle, color, width=width)


@lru_cache(maxsize=8)
def _great_circles(radius):
    """Three great circles of the sphere of ``radius`` (about y, z and x) as one line: the shape of the
    ball.  One polyline is one draw call: from the end of the second circle, (r, 0, 0), it runs a quarter
    of that circle again to (0, r, 0), where the third begins."""
    a = np.linspace(0.0, 2.0 * np.pi, 97)
    c, s, z = np.cos(a) * radius, np.sin(a) * radius, np.zeros_like(a)
    quarter = np.linspace(0.0, np.pi / 2.0, 25)
    back = np.column_stack([np.cos(quarter), np.sin(quarter), np.zeros_like(quarter)]) * radius
    return np.concatenate([np.column_stack([c, z, s]), np.column_stack([c, s, z]), back, np.column_stack([z, c, s])])


def _shell(radius, background, ui_scale):
    """The ball of ``radius``: three great circles (its outline, :func:`_outline`, is drawn facing the camera).

    No see-through surface: a large blended sphere costs a software renderer (llvmpipe) more than the
    rest of the space, and the outline shows the ball as well."""
    return [sd.Polyline(_great_circles(float(radius)), RIM_COLOR[background], width=1.5 * ui_scale)]


def _outline(radius, eye, background, ui_scale):
    """The ball's silhouette seen from ``eye``: the circle where the lines of sight touch the sphere
    (radius r sqrt(1 - r^2/d^2), centred r^2/d towards the eye, d = |eye|)."""
    d = float(np.linalg.norm(eye))
    if d <= radius * 1.01:
        return []
    toward = np.asarray(eye, dtype=float) / d
    frame = parts.frame_along(toward)
    rho = radius * np.sqrt(1.0 - (radius / d) ** 2)
    a = np.linspace(0.0, 2.0 * np.pi, 97)
    circle = (radius**2 / d) * toward + rho * (np.outer(np.cos(a), frame[:, 0]) + np.outer(np.sin(a), frame[:, 1]))
    color = (*RIM_COLOR[background][:3], min(1.0, 2.0 * RIM_COLOR[background][3]))
    return [sd.Polyline(circle, color, width=2.5 * ui_scale)]


def _space_axes(reach, ui_scale, background, names=parts.AXIS_NAMES):
    """Thin x, y, z lines through the space (``reach`` each way: a number or three), labelled at their + ends."""
    items: list = []
    reach = np.broadcast_to(np.asarray(reach, dtype=float), (3,))
    for k in range(3):
        end = np.zeros(3)
        end[k] = reach[k]
        items.append(sd.Polyline([-end, end], (*parts.AXIS_COLORS[k], 0.8), width=1.5 * ui_scale))
        items.append(_label(names[k], end, ui_scale, background, parts.AXIS_COLORS[k], away_from=(0.0, 0.0, 0.0)))
    return items


def _label(text, at, ui_scale, background, color=None, away_from=None, size=0.8):
    """A label on its background box; on the dark background a colour is lightened (as the axes' labels
    are, viewer.modes.parts.axis_labels), so that the words stay readable."""
    box = parts.LABEL_BACKGROUNDS[background]
    ink = color if color is not None else (gimbal.LABEL_TEXT[background])
    if color is not None and background == "dark":
        ink = (*(0.55 * np.asarray(color[:3]) + 0.45), *color[3:])
    return sd.Label(
        text, at, ink, size=parts.AXIS_LABEL_SIZE * size * ui_scale, align="center", background=box, away_from=away_from
    )


def ball_items(state, settings, all_tracks, eye):
    """The rotation-vector ball: its surface, the tracks' points v = theta u; the orientation's axis ray;
    near a half-turn both of its surface points (+pi u, -pi u: one rotation)."""
    display = state.display
    s, bg = display.ui_scale, display.background
    items = list(_frame("ball", s, bg, state.euler.order)) + _outline(np.pi, eye, bg, s)
    for track in all_tracks:
        if not track.point:
            items += path_lines(track, "ball", s)
            if track.label:
                items.append(_label(track.label, track.ball[-1], s, bg, track.color))
            continue
        p = track.ball[-1]
        items.append(_dot(p, POINT_RADIUS * s, track.color))
        if track.label == "now":
            items += _now_in_ball(p, float(np.linalg.norm(p)), s, bg, eye)
        elif track.label:
            items.append(_label(track.label, p, s, bg, track.color, away_from=(0.0, 0.0, 0.0)))
    return items


@lru_cache(maxsize=16)
def _frame(space, ui_scale, background, order):
    """What a space shows whatever the orientation: its surface or edges, its axes, its lock planes (made once)."""
    s, bg = ui_scale, background
    items: list
    if space == "ball":
        items = _shell(np.pi, bg, s) + _space_axes(1.15 * np.pi, s, bg, ("vx", "vy", "vz"))
        items.append(_label("surface |v| = pi: the half-turns", (0.0, -1.22 * np.pi, 0.0), s, bg, size=0.7))
        return tuple(items)
    if space == "sphere":
        items = _shell(1.0, bg, s) + _space_axes(1.15, s, bg)
        items.append(_label("points: solid w >= 0, ring w < 0", (0.0, -1.25, 0.0), s, bg, size=0.7))
        return tuple(items)
    half = box_half_sizes(order)
    # The 12 edges as one line (one draw call): the bottom loop, up, the top loop, then the three other
    # upright edges, each reached along an edge already drawn.
    corner = {(x, y, z): np.array([x, y, z], dtype=float) * half for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)}
    walk = [(-1, -1, -1), (1, -1, -1), (1, -1, 1), (-1, -1, 1), (-1, -1, -1), (-1, 1, -1), (1, 1, -1), (1, 1, 1)]
    walk += [(-1, 1, 1), (-1, 1, -1), (1, 1, -1), (1, -1, -1), (1, -1, 1), (1, 1, 1), (-1, 1, 1), (-1, -1, 1)]
    items = [sd.Polyline([corner[c] for c in walk], RIM_COLOR[bg], width=1.5 * s)]
    names = gimbal.angle_names(order)
    ranges = rep.euler_ranges(order)
    ends = [f"{names[k]} {ranges[k][1]:+.0f}" for k in range(3)]
    items += _space_axes(half * np.array([1.12, 1.25, 1.12]), s, bg, ends)
    locks = lock_values(order)
    for value in locks:
        y = np.radians(value) - box_offset(order)
        plane = parts.model_matrix(translation=(0.0, y, 0.0)) @ np.diag([half[0], 0.004, half[2], 1.0])
        items.append(sd.MeshItem("cube", plane, (*LOCK_COLOR, 0.22), unlit=0.8))
    words = f"lock planes: {names[1]} {min(locks):.0f}, {max(locks):.0f}"
    items.append(_label(words, [0.0, -half[1], half[2]], s, bg, LOCK_COLOR, away_from=(0.0, 0.0, 0.0)))
    return tuple(items)


def _now_in_ball(p, theta, s, bg, eye):
    """The orientation's axis u as a ray through v to the surface, its label, and near theta = pi the twin."""
    if theta < 1e-9:
        return [_label("identity: v = 0", p, s, bg, NOW_COLOR)]
    u = p / theta
    items = [
        sd.Polyline([np.zeros(3), np.pi * u], (*AXIS_RAY_COLOR, 0.9), width=2.5 * s),
        _label(f"v  ({np.degrees(theta):.0f} deg about u)", p, s, bg, NOW_COLOR, away_from=(0.0, 0.0, 0.0)),
    ]
    if theta > np.pi - np.radians(HALF_TURN_NEAR_DEG):
        items.append(sd.Polyline([-np.pi * u, np.zeros(3)], (*AXIS_RAY_COLOR, 0.45), width=1.5 * s))
        items += [_ring(np.pi * u, 1.6 * POINT_RADIUS * s, AXIS_RAY_COLOR, eye, 2.5 * s)]
        items += [_ring(-np.pi * u, 1.6 * POINT_RADIUS * s, AXIS_RAY_COLOR, eye, 2.5 * s)]
        to_go = np.degrees(np.pi - theta)
        words = "+pi u = -pi u: one half-turn" if to_go < 0.5 else f"{to_go:.0f} deg to the half-turn"
        items.append(_label(words, -np.pi * u, s, bg, AXIS_RAY_COLOR, (0.0, 0.0, 0.0)))
    return items


def quaternion_text(q):
    """'(0.97, 0.00, 0.26, 0.00)': the four numbers of q as the sphere's labels print them."""
    return "(" + ", ".join(f"{v:.2f}".replace("-0.00", "0.00") for v in q) + ")"


def sphere_items(state, settings, all_tracks, eye):
    """The unit quaternions: the unit ball of (x, y, z) (its surface w = 0); each track's q; the orientation's -q."""
    display = state.display
    s, bg = display.ui_scale, display.background
    radius = POINT_RADIUS * s * SPACE_RADIUS["sphere"] / SPACE_RADIUS["ball"]  # the same on screen as in the ball
    items = list(_frame("sphere", s, bg, state.euler.order)) + _outline(1.0, eye, bg, s)
    for track in all_tracks:
        if not track.point:
            items += path_lines(track, "sphere", s)
            continue
        q = track.q[-1]
        for sign, name in ((1.0, "q"), (-1.0, "-q")) if track.label == "now" else ((1.0, ""),):
            point, w = sign * q[1:], sign * q[0]
            items.append(
                _dot(point, radius, track.color) if w >= 0 else _ring(point, 1.3 * radius, track.color, eye, 3.0 * s)
            )
            if track.label == "now":
                items.append(
                    _label(f"{name} = {quaternion_text(sign * q)}", point, s, bg, track.color, (0.0, 0.0, 0.0))
                )
        if track.label == "now":
            items.append(sd.Polyline([q[1:], -q[1:]], (*track.color[:3], 0.35), width=1.5 * s))
        elif track.label:
            items.append(_label(track.label, q[1:], s, bg, track.color, away_from=(0.0, 0.0, 0.0)))
    return items


def box_items(state, settings, all_tracks, eye):
    """The Euler-angle box: its edges, its lock planes, each track's triples; near the lock the lock line."""
    display, euler = state.display, state.euler
    s, bg = display.ui_scale, display.background
    items = list(_frame("box", s, bg, euler.order))
    for track in all_tracks:
        if not track.point:
            items += path_lines(track, "box", s)
            continue
        p = track.box[-1]
        items.append(_dot(p, POINT_RADIUS * s, track.color))
        if track.label == "now":
            triple = track.triples[-1]
            words = "(" + ", ".join(f"{a:.0f}" for a in triple) + ")"
            items.append(_label(words, p, s, bg, track.color, (0.0, 0.0, 0.0)))
            items += _lock_line_items(triple, euler.order, euler.intrinsic, s, bg)
        elif track.label:
            items.append(_label(track.label, p, s, bg, track.color, away_from=(0.0, 0.0, 0.0)))
    return items


def _lock_line_items(triple, order, intrinsic, s, bg):
    """Near the lock: the line of triples of the nearest locked orientation, and what it means."""
    distance = lock_distance_deg(triple, order)
    if distance > LOCK_LINE_DEG:
        return []
    locked = nearest_locked(triple, order)
    line = box_points(lock_line(locked, order, intrinsic), order)
    alpha = 1.0 - 0.6 * distance / LOCK_LINE_DEG
    items = [
        sd.Polyline(piece, (*LOCK_LINE_COLOR, alpha), width=3.5 * s, xray=True) for piece in split_at_jumps(line, np.pi)
    ]
    words = (
        "locked: this whole line is one orientation"
        if distance < gimbal.LOCK_DEG
        else f"{distance:.0f} deg from the lock, where this line is one orientation"
    )
    at = box_points(locked, order) * np.array([0.0, 1.0, 0.0]) - np.array([0.0, 0.0, box_half_sizes(order)[2]])
    items.append(_label(words, at, s, bg, LOCK_LINE_COLOR, away_from=at + np.array([0.0, 0.0, 1.0])))
    return items


DRAW = {"ball": ball_items, "sphere": sphere_items, "box": box_items}


def view_cameras(state, spaces):
    """Each space's camera: the orbit camera, standing as much farther off as the space is bigger than the
    cubes' scene (its view matrix with the translation scaled: the same directions, the eye f times as far);
    the box's looks down BOX_TILT_DEG more, onto its lock plane (seen level, a flat plane is a line)."""
    camera = state.camera
    base = cam.orbit_view_matrix(camera)
    out = {}
    for space in spaces:
        factor = SPACE_RADIUS[space] / REFERENCE_RADIUS
        if space == "box":
            tilted = dataclasses.replace(camera, elevation_deg=min(camera.elevation_deg + BOX_TILT_DEG, 80.0))
            view = cam.orbit_view_matrix(tilted)
        else:
            view = base
        view = view.copy()
        view[:3, 3] *= factor
        # the camera looks TITLE_ROOM of the space's size above its centre: the space sits a little low in its
        # view, and the title band at the top stays clear of its axis labels
        view[:3, 3] -= view[:3, :3] @ np.array([0.0, TITLE_ROOM * SPACE_RADIUS[space], 0.0])
        out[space] = sd.ViewCamera(view, camera.fovy_deg, camera.near, max(camera.far, 10.0 * factor))
    return out


def layout(spaces, in_a_row=False):
    """Viewports (x, y, w, h from the top-left, fractions of the frame): one space fills the frame, two sit
    side by side; three make two rows, the ball and the quaternions above, the box (wide, as its outer
    angles' ranges are twice its middle one's) across the whole row below; or, ``in_a_row``, one row."""
    n = len(spaces)
    if n < 3 or in_a_row:
        return [(k / n, 0.0, 1.0 / n, 1.0) for k in range(n)]
    return [(0.0, 0.0, 0.5, 0.5), (0.5, 0.0, 0.5, 0.5), (0.0, 0.5, 1.0, 0.5)]


def build_scene(state, settings, t):
    """One view per space shown, each with its map's formula as its caption."""
    display = state.display
    all_tracks = tracks(state, settings)
    spaces = settings.spaces()
    text = parts.BACKGROUNDS["dark" if display.background == "light" else "light"] + (1.0,)
    views = []
    cameras = view_cameras(state, spaces)
    for space, viewport in zip(spaces, layout(spaces, settings.in_a_row)):
        camera = cameras[space]
        items = DRAW[space](state, settings, all_tracks, camera.eye)
        views.append(
            sd.View(
                camera,
                items,
                viewport=viewport,
                label=TITLES[space].replace("{order}", state.euler.order),
                label_size=16.0 * display.ui_scale,
                label_color=text,
            )
        )
    return sd.Scene(views, background=parts.BACKGROUNDS[display.background])


# --------------------------------------------------------------------------
# The clock: the turn, the lab's t, the gimbal sweep
# --------------------------------------------------------------------------


def start_turn(session, settings):
    """Begin the steady turn from the orientation shown now (its quaternion's sign too)."""
    settings.turn_from_wxyz = tuple(float(v) for v in shown_quaternion(session.state))
    settings.turn_time = 0.0


def advance(session, settings, dt):
    """Move the chosen motion on by ``dt`` seconds while it plays."""
    if not settings.playing or dt <= 0:
        return
    state = session.state
    if settings.paths == "turn":
        if settings.turn_from_wxyz is None:
            start_turn(session, settings)
        settings.turn_time += dt
        R, q = turn_at(settings, [settings.turn_time])
        session.sync.set_matrix(R[0], keep_messages=True, quaternion=q[0])  # its sign: after a full turn -q
    elif settings.paths == "lab":
        lab = state.settings(interpolate.InterpolateSettings)
        lab.t = float((lab.t + lab.speed_per_s * dt) % 1.0)
    else:
        g = state.settings(gimbal.GimbalSettings)
        if g.motion not in ("sweep", "lost"):
            gimbal.start(session, "sweep")
        gimbal.advance(session, g, dt)


def is_animating(settings):
    return settings.playing


def play(settings):
    settings.playing = True


def status(state, settings):
    """What the window's status file reports: the spaces' points of the orientation now."""
    R = np.asarray(state.orientation, dtype=float)
    triple = shown_triple(state)
    return {
        "paths": settings.paths,
        "playing": settings.playing,
        "rotvec": [float(v) for v in ball_points(R)],
        "quaternion": [float(v) for v in shown_quaternion(state)],
        "euler_box": [float(v) for v in box_points(triple, state.euler.order)],
        "lock_distance_deg": lock_distance_deg(triple, state.euler.order),
    }


def _toggle_play(ui, key, shift):
    settings = ui.state.settings(SpaceSettings)
    settings.playing = not settings.playing
    if settings.playing and settings.paths == "turn":
        start_turn(ui.session, settings)


def _negate(ui, key, shift):
    ui.session.sync.negate_quaternion()


KEYS = (
    KeyBinding(("space",), "space", "play / pause: the turn, the lab's t or the gimbal sweep", _toggle_play),
    KeyBinding(("N",), "N", "show -q instead of q (the same orientation)", _negate),
)


# --------------------------------------------------------------------------
# The command line: --paths, --spaces (added to `snapshot` by the CLI through the registry)
# --------------------------------------------------------------------------


def _space_list(text):
    import argparse

    names = [n.strip() for n in text.split(",") if n.strip()]
    unknown = [n for n in names if n not in SPACES]
    if unknown or not names:
        raise argparse.ArgumentTypeError(
            f"unknown space {shown((unknown or [text])[0])}; the spaces are {', '.join(SPACES)}"
        )
    return names


def add_arguments(group):
    group.add_argument(
        "--paths", choices=PATHS, help="what moves in the spaces: a steady turn, the lab's methods, the gimbal sweep"
    )
    group.add_argument(
        "--spaces", type=_space_list, metavar="S1,S2", help="the spaces shown, comma-separated: " + ",".join(SPACES)
    )


def apply_arguments(state, args):
    """Take --paths and --spaces into the state (either chooses this mode)."""
    if args.paths is None and args.spaces is None:
        return
    state.mode = "space"
    settings = state.settings(SpaceSettings)
    if args.paths:
        settings.paths = args.paths
    if args.spaces:
        for space in SPACES:
            setattr(settings, space, space in args.spaces)
