"""Lesson 3: gimbal lock, with a real gimbal rig (the gimbal mode).

python lessons/03_gimbal_lock.py
"""

import numpy as np

import viewer.modes.gimbal as gimbal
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


if __name__ == "__main__":
    lesson.main()
