"""Lesson 3: gimbal lock, with a real gimbal rig (the gimbal mode).

python lessons/03_gimbal_lock.py
"""

import numpy as np

import viewer.modes.gimbal as gimbal
import viewer.modes.space as space
from viewer import rotations as rot
from viewer.lesson import Lesson

lesson = Lesson(
    "Gimbal lock",
    intro="Euler angles are three nested rings. When two rings line up, one direction "
    "of turning is lost: the angles lose a degree of freedom.",
)


@lesson.step
def three_rings(s):
    """Euler angles are a gimbal

    Each ring turns about one axis of ZYX: the outer ring is yaw (z), the middle
    ring pitch (y), the inner ring roll (x). The cubes ride on the inner ring."""
    s.mode("gimbal")
    s.euler("ZYX", 30, 40, 20)
    s.camera(*gimbal.best_view((30, 40, 20), "ZYX", True), distance=gimbal.VIEW_DISTANCE)


@lesson.step(snapshot=2.5)
def built_ring_by_ring(s):
    """Built ring by ring

    The rig is the product Rz Ry Rx made of metal: each ring carries the rings
    inside it. Watch the three factors come in, one at a time."""
    s.mode("gimbal", motion="build")
    s.euler("ZYX", 30, 40, 20)
    s.camera(*gimbal.best_view((30, 40, 20), "ZYX", True), distance=gimbal.VIEW_DISTANCE)


@lesson.step
def pitch_ninety(s):
    """Pitch 90 deg: the roll axis lines up with the yaw axis

    At pitch = 90 deg the inner ring's axis (roll, x') lies along the outer ring's
    (yaw, z), pointing the other way, and the outer and middle rings lie in one
    plane (the orange rails). Both turn about one line, so only yaw - roll
    matters: one degree of freedom is gone. The magenta arrow is the lost
    direction: no change of the three angles turns the body about it."""
    s.mode("gimbal")
    s.euler("ZYX", 40, 90, 25)
    s.camera(*gimbal.best_view((40, 90, 25), "ZYX", True), distance=gimbal.VIEW_DISTANCE)


@lesson.step(snapshot=1.25)
def the_lost_direction(s):
    """Turning past the lost direction

    The body turns steadily about the gray axis, on a path that passes 4 deg by
    the lock, where the gray axis is nearly the magenta one. The turn is even,
    yet there yaw and roll race while pitch turns back short of 90 deg: the
    rings must spin to follow a turn about the direction they are losing."""
    settings = gimbal.GimbalSettings(motion="lost")
    s.mode("gimbal", motion="lost")
    s.euler("ZYX", 40, 80, 25)
    s.camera(*gimbal.best_view((40, 86, 25), "ZYX", True), distance=gimbal.VIEW_DISTANCE)
    speed, closest = gimbal.race(
        (40, 80, 25), "ZYX", True, settings, 2 * gimbal.LEAD_DEG / settings.lost_speed_deg_per_s
    )
    s.say(
        f"The body turns at {settings.lost_speed_deg_per_s:.0f} deg/s; at the pass ({closest:.1f} deg from the "
        f"lock) yaw and roll turn at up to {speed:.0f} deg/s."
    )


@lesson.step(snapshot=1.5)
def sweep_through(s):
    """Sweeping by the lock

    The body swings back and forth past the lock. The orientation moves smoothly,
    yet the readout's pitch turns back before 90 deg and yaw and roll swing
    through about 180 deg in a moment: the same motion, written with angles
    that must race near the lock."""
    settings = gimbal.GimbalSettings(motion="sweep")
    s.mode("gimbal", motion="sweep")
    s.euler("ZYX", 40, 65, 25)
    s.camera(*gimbal.best_view((40, 86, 25), "ZYX", True), distance=gimbal.VIEW_DISTANCE)
    readouts = gimbal.motion_path(
        (40, 65, 25), "ZYX", True, settings, np.linspace(0.0, settings.sweep_period_s / 2, 181)
    )
    swing = np.ptp(np.unwrap(readouts[:, 0], period=360.0))
    s.say(
        f"Half a swing: pitch {readouts[:, 1].min():.0f} to {readouts[:, 1].max():.0f} deg, "
        f"yaw through {swing:.0f} deg."
    )


@lesson.step
def other_orders(s):
    """Every order locks somewhere

    ZXZ locks when its middle angle is 0 or 180 deg: then both z turns are about
    one line, and only their sum (at 0) or difference (at 180) matters. No choice
    of three axes escapes it; quaternions and matrices have no lock."""
    s.mode("gimbal")
    s.euler("ZXZ", 40, 0, 25)
    s.camera(*gimbal.best_view((40, 0, 25), "ZXZ", True), distance=gimbal.VIEW_DISTANCE)


#: The lock-line step: a sweep like sweep_through's, wider and through the lock itself (pass distance 0).
LINE_FROM = (0.0, 65.0, -50.0)  # ZYX, degrees: where the sweep is placed from (its path across the views)
LINE_SWEEP = gimbal.GimbalSettings(motion="sweep", pass_distance_deg=0.0, sweep_amplitude_deg=80.0, sweep_period_s=8.0)
LINE_AT_LOCK_S = LINE_SWEEP.sweep_period_s / 4  # phi(t) = -A cos(2 pi t / T) = 0: the sweep at the lock


def sweep_rotation(P, n, t):
    """Where the sweep has the body t seconds in: R(t) = Rot(n, phi(t)) P (viewer.modes.gimbal's formula)."""
    timed = gimbal.GimbalSettings(**{**vars(LINE_SWEEP), "motion_time": t})
    return rot.axis_angle_to_matrix(n, np.radians(gimbal.motion_turn_deg(timed))) @ P


@lesson.step(seconds=LINE_SWEEP.sweep_period_s / 2, snapshot=LINE_AT_LOCK_S)
def the_lock_line(s, t):
    """The lock line: many angles, one orientation

    The three spaces of all rotations (the ball of rotation vectors, the unit quaternions, the
    box of ZYX angles) while the body sweeps through the lock and back. Ball and quaternions
    show a smooth path. In the box (right) the lock planes are pitch = 90 and -90 deg; near them
    the magenta line appears: every triple on it is the same orientation, the locked one, as
    there only yaw - roll matters. The sweep comes up to the plane at one point of the line and
    leaves it from another (the notes): its angles jump, the body does not."""
    P, n = gimbal.pass_by(LINE_FROM, "ZYX", True, LINE_SWEEP.pass_distance_deg)
    s.mode(
        "gimbal",
        motion="sweep",
        pass_distance_deg=LINE_SWEEP.pass_distance_deg,
        sweep_amplitude_deg=LINE_SWEEP.sweep_amplitude_deg,
        sweep_period_s=LINE_SWEEP.sweep_period_s,
        pass_wxyz=rot.matrix_to_quat(P),
        lost_axis=n,
        motion_time=t,
    )
    s.mode("space", paths="gimbal", in_a_row=True)  # the gimbal's sweep (set above) drawn in every space, its trail too
    s.camera(distance=5.6)
    s.orientation = sweep_rotation(P, n, t)
    moments = (LINE_AT_LOCK_S - 1e-3, LINE_AT_LOCK_S, LINE_AT_LOCK_S + 1e-3)  # just before, at, just after
    before, locked, after = (sweep_rotation(P, n, moment) for moment in moments)
    arrives, at_lock, leaves = space.path_triples(np.array([before, locked, after]), "ZYX", True)
    s.say(
        f"The sweep comes up at {triple(arrives)}, the readout at the lock is {triple(at_lock)}, and it leaves "
        f"from {triple(leaves)}: yaw - roll = {arrives[0] - arrives[2]:.0f}, {at_lock[0] - at_lock[2]:.0f} and "
        f"{leaves[0] - leaves[2]:.0f} deg."
    )
    line = space.lock_line(space.nearest_locked(at_lock, "ZYX"), "ZYX", True)
    spread = max(rot.geodesic_angle(rot.euler_to_matrix(np.radians(a), "ZYX"), locked) for a in line)
    s.say(
        f"The {len(line)} triples of the line drawn turn the body at most {np.degrees(spread):.0e} deg from the "
        f"locked orientation; arriving and leaving, the body is {np.degrees(rot.geodesic_angle(before, after)):.2f} "
        "deg apart."
    )


def triple(angles):
    """'(-50, 90, -65)': a ZYX triple in degrees, as the box labels it."""
    return "(" + ", ".join(str(round(a)) for a in angles) + ")"


if __name__ == "__main__":
    lesson.main()
