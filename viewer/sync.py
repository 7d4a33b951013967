"""The panels' model: every edit goes through here, so all representations agree.

``OrientationSync`` owns the ViewerState's orientation on behalf of the
panels.  An edit in one panel (Euler angles, axis-angle, rotation vector,
quaternion, matrix, a composition step, the animation) becomes one new
rotation matrix; then :func:`viewer.representations.readout` writes it every
other way, continuously with what was shown before.  The panel that was
edited keeps exactly what the user typed (an axis-angle of 200 degrees stays
200, not 160 about the opposite axis).

Bad input (NaN, a zero quaternion, a zero axis, a matrix that is not a
rotation) never reaches the state: the edit is refused, the reason is kept in
``errors[panel]`` for the panel to show, and the last valid value stays.
No imgui in here; tests drive it directly.
"""

import dataclasses

import numpy as np

from . import representations as rep
from . import rotations as rot
from .messages import fixed, shown

PANELS = ("euler", "axis_angle", "rotvec", "quaternion", "matrix")


class OrientationSync:
    """The panels' model of one orientation: ``state`` has ``orientation`` (3x3), ``euler`` (EulerSettings)
    and ``given_quaternion()`` (the quaternion whose sign to show, or None): a ViewerState, or one end of
    the interpolation lab."""

    def __init__(self, state):
        self.state = state
        self.notes = {panel: "" for panel in PANELS}  # e.g. "axis normalised"
        self.errors = {panel: "" for panel in PANELS}  # why an edit was refused
        self.reload()

    # -- what the panels show --------------------------------------------------

    @property
    def euler_deg(self):
        """The Euler angles the panels show: canonical ranges unless ``state.euler.unwrapped``."""
        return self._edited.get("euler", self.readout.euler_deg)

    @property
    def euler_continuous_deg(self):
        """The Euler angles continued from the previous ones (unwrapped): what motions compute with."""
        return self.readout.euler_continuous_deg

    @property
    def axis_angle(self):
        return self._edited.get("axis_angle", (self.readout.axis, self.readout.angle_deg))

    @property
    def rotvec_deg(self):
        return self._edited.get("rotvec", self.readout.rotvec_deg)

    @property
    def quat(self):
        return self._edited.get("quaternion", self.readout.quat)

    @property
    def matrix_problems(self):
        """Why the matrix draft is not a rotation (empty when it is)."""
        try:
            return rep.matrix_check(self.matrix_draft)
        except rep.InvalidInput as exc:
            return [str(exc)]

    def euler_factors(self):
        """The elementary factors of the Euler panel, e.g. [("Rz(30.0)", Rz), ...], left to right."""
        factors = [
            (f"R{axis.lower()}({fixed(angle, 1)})", rot.rot_about(axis, np.radians(angle)))
            for axis, angle in zip(self.state.euler.order, self.euler_deg)
        ]
        return factors if self.state.euler.intrinsic else factors[::-1]

    # -- edits from the panels ---------------------------------------------------

    def _apply(self, R, source=None, typed=None, note="", keep_messages=False):
        """Make R the orientation; re-derive every panel but ``source``.

        ``keep_messages`` (the animation): leave the panels' notes, errors and
        an unapplied matrix draft alone, so they stay readable while it plays.
        """
        euler = self.state.euler
        readout = rep.readout(R, euler.order, euler.intrinsic, self._shown(), unwrapped=euler.unwrapped)
        if source == "euler":  # the angles as given are the continuous triple, and shown if they may be
            readout = dataclasses.replace(readout, euler_continuous_deg=np.array(typed, dtype=float))
            if not (euler.unwrapped or rep.is_canonical(typed, euler.order)):
                note = (
                    f"({', '.join(fixed(a, 1) for a in typed)}) reads "
                    f"({', '.join(fixed(a, 1) for a in readout.euler_deg)}) in the canonical ranges: "
                    f"the same orientation"
                )
                source = None  # shown as the readout
        self.state.orientation, self.readout = readout.matrix, readout
        self._edited = {source: typed} if source else {}
        self._remember_euler()
        self._keep_sign(self.quat)  # the sign the panel shows (continuous with the last one): the state keeps it
        if keep_messages:
            if not self.errors["matrix"]:
                self.matrix_draft = readout.matrix.copy()
            return
        for panel in PANELS:
            self.errors[panel] = ""
            if panel != source:
                self.notes[panel] = ""
        if source or note:
            self.notes[source or "euler"] = note
        if source != "matrix":
            self.matrix_draft = readout.matrix.copy()

    def _refuse(self, panel, exc):
        self.errors[panel] = str(exc)
        return False

    def set_euler(self, angles_deg, keep_messages=False):
        try:
            R = rep.matrix_from_euler(angles_deg, self.state.euler.order, self.state.euler.intrinsic)
        except ValueError as exc:
            return self._refuse("euler", exc)
        self._apply(R, "euler", np.array(angles_deg, dtype=float), keep_messages=keep_messages)
        return True

    def set_axis_angle(self, axis, angle_deg):
        try:
            R, unit_axis, note = rep.matrix_from_axis_angle(axis, angle_deg)
        except ValueError as exc:
            return self._refuse("axis_angle", exc)
        self._apply(R, "axis_angle", (unit_axis, float(angle_deg)), note)
        return True

    def set_rotvec(self, rotvec_deg):
        try:
            R = rep.matrix_from_rotvec(rotvec_deg)
        except ValueError as exc:
            return self._refuse("rotvec", exc)
        self._apply(R, "rotvec", np.array(rotvec_deg, dtype=float))
        return True

    def set_quaternion(self, q):
        try:
            R, note = rep.matrix_from_quaternion(q)
        except ValueError as exc:
            return self._refuse("quaternion", exc)
        self._apply(R, "quaternion", rot.quat_normalize(q), note)  # _apply keeps its sign in the state
        return True

    def negate_quaternion(self):
        """Show -q instead of q: the same orientation, so nothing else changes.

        Pressed again it shows q again; the note says which of the two is shown (q is the
        readout's quaternion, the one the other panels follow) and the sign of its w.
        """
        shown = -np.asarray(self.quat, dtype=float)
        self._edited["quaternion"] = shown
        self._keep_sign(shown)
        w = f"w {'<' if shown[0] < 0 else '>='} 0"
        if np.dot(shown, self.readout.quat) < 0:
            self.notes["quaternion"] = f"showing -q ({w}): the same orientation as q"
        else:
            self.notes["quaternion"] = f"showing q again ({w}): -q was the same orientation"

    def edit_matrix(self, M):
        """Change the matrix draft; it is applied only when it is a rotation."""
        try:
            M = np.array(M, dtype=float).reshape(3, 3)
            problems = rep.matrix_check(M)
        except (ValueError, TypeError) as exc:
            return self._refuse("matrix", exc)
        self.matrix_draft = M
        if problems:
            self.errors["matrix"] = "not a rotation, not applied: " + "; ".join(problems)
            return False
        self._apply(M, "matrix", M.copy())
        return True

    def project_matrix(self):
        """Replace the draft by the nearest rotation (SVD) and apply it."""
        R = rot.orthonormalize(self.matrix_draft)
        self.matrix_draft = R
        self._apply(R, "matrix", R.copy(), "projected to the nearest rotation")

    def set_matrix(self, R, keep_messages=False, quaternion=None):
        """Set the orientation from code (a lesson script, a mode's motion); R must be a rotation.

        ``quaternion``: R's quaternion with the sign to show (a motion that follows q continuously,
        so that a full turn shows -q); by default the readout's, continuous with the last one shown."""
        self._apply(rot.check_rotation_matrix(R), keep_messages=keep_messages)
        if quaternion is not None:
            q = rot.quat_normalize(np.asarray(quaternion, dtype=float))
            if np.dot(q, self.readout.quat) < 0:
                self.readout = dataclasses.replace(self.readout, quat=-self.readout.quat)
            self._keep_sign(self.readout.quat)

    def _keep_sign(self, q):
        """Keep the shown quaternion's sign in the state (a save writes it; the rotation spaces draw it)."""
        self.state.quaternion_wxyz = tuple(float(v) for v in q)

    def step(self, axis_index, step_deg, frame):
        """Composition: turn about a global (R <- S R) or local (R <- R S) axis."""
        self._apply(rep.step_rotation(self.state.orientation, axis_index, step_deg, frame))

    def set_convention(self, order=None, intrinsic=None, unwrapped=None):
        """Switch the Euler order / intrinsic flag / unwrapped readout: the same orientation, re-expressed."""
        if order is not None:
            if order not in rot.EULER_ORDERS:
                raise ValueError(f"unknown Euler order {shown(order)}; use one of {', '.join(rot.EULER_ORDERS)}")
            self.state.euler.order = order
        if intrinsic is not None:
            self.state.euler.intrinsic = bool(intrinsic)
        if unwrapped is not None:
            self.state.euler.unwrapped = bool(unwrapped)
        edited = {k: v for k, v in self._edited.items() if k != "euler"}
        euler = self.state.euler
        self.readout = rep.readout(
            self.state.orientation, euler.order, euler.intrinsic, self._shown(), unwrapped=euler.unwrapped
        )
        self._edited = edited
        self._remember_euler()

    def _shown(self):
        """The readout as the panels show it (typed values included): the reference for continuity."""
        axis, angle = self.axis_angle
        return dataclasses.replace(
            self.readout,
            euler_deg=np.asarray(self.euler_deg, dtype=float),
            euler_continuous_deg=self.readout.euler_continuous_deg,
            axis=np.asarray(axis, dtype=float),
            angle_deg=float(angle),
            quat=np.asarray(self.quat, dtype=float),
        )

    def _remember_euler(self):
        """Keep the shown Euler angles in the state, so a saved file reopens with them."""
        self.state.euler.angles_deg = tuple(float(a) for a in self.euler_deg)

    def reload(self):
        """Re-read the state (at start, after loading a file, or after a lesson changed it).

        The state's ``euler.angles_deg`` are shown if they give its matrix
        (they tell apart the Euler triples of one gimbal-locked matrix).
        """
        euler = self.state.euler
        self.readout = rep.readout(self.state.orientation, euler.order, euler.intrinsic, unwrapped=euler.unwrapped)
        self._edited = {}
        if euler.angles_deg is not None:
            given = rot.euler_to_matrix(np.radians(euler.angles_deg), euler.order, intrinsic=euler.intrinsic)
            if np.abs(given - self.readout.matrix).max() < 1e-6:
                angles = np.array(euler.angles_deg, dtype=float)
                self.readout = dataclasses.replace(self.readout, euler_continuous_deg=angles)
                if euler.unwrapped or rep.is_canonical(angles, euler.order):
                    self._edited["euler"] = angles
                else:  # at the lock the kept angle still tells the triples apart
                    self.readout = dataclasses.replace(
                        self.readout,
                        euler_deg=rep.canonical_euler(self.readout.matrix, angles, euler.order, euler.intrinsic),
                    )
        q = self.state.given_quaternion()
        if q is not None:  # a file's quaternion: its sign (w < 0 too) is the one shown, and kept after
            self.readout = dataclasses.replace(self.readout, quat=q)
        self.matrix_draft = self.readout.matrix.copy()
        for panel in PANELS:
            self.notes[panel] = self.errors[panel] = ""
        self._remember_euler()
