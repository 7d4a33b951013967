"""Lesson 3: gimbal lock, with a real gimbal rig (the gimbal mode).

    python lessons/03_gimbal_lock.py
"""

import numpy as np

from viewer import rotations as rot
from viewer.lesson import Lesson

lesson = Lesson("Gimbal lock",
                intro="Euler angles are three nested rings. When two rings line up, one direction "
                      "of turning is lost: the angles lose a degree of freedom.")


@lesson.step
def three_rings(s):
    """Euler angles are a gimbal

    Each ring turns about one axis of ZYX: the outer ring is yaw (z), the middle
    ring pitch (y), the inner ring roll (x). The cubes ride on the inner ring."""
    s.mode("gimbal")
    s.euler("ZYX", 30, 40, 20)


@lesson.step(snapshot=2.5)
def built_ring_by_ring(s):
    """Built ring by ring

    The rig is the product Rz Ry Rx made of metal: each ring carries the rings
    inside it. Watch the three factors come in, one at a time."""
    s.mode("gimbal", motion="build")
    s.euler("ZYX", 30, 40, 20)


@lesson.step
def pitch_ninety(s):
    """Pitch 90 deg: the outer and inner rings line up

    At pitch = 90 deg the roll axis lies along the yaw axis (pointing the other
    way): both rings turn about one line, so only yaw - roll matters. One degree
    of freedom is gone; the meter turns red: locked."""
    s.mode("gimbal")
    s.euler("ZYX", 40, 90, 25)


@lesson.step(snapshot=1.0)
def the_lost_direction(s):
    """The lost direction

    The body turns steadily about the magenta axis. Near the lock the rings must
    spin wildly to follow (see the Euler rates in the panel); at the lock no
    combination of ring speeds can do it."""
    # At pitch 90 the rings turn about z and Rz(yaw) y only; the direction they
    # cannot make is at right angles to both: Rz(yaw) x.
    lost = rot.rot_z(np.radians(40.0)) @ np.array([1.0, 0.0, 0.0])
    s.mode("gimbal", motion="lost", lost_axis=lost)
    s.euler("ZYX", 40, 80, 25)


@lesson.step(snapshot=1.5)
def sweep_through(s):
    """Sweeping through the lock

    The pitch swings through 90 deg and back. The orientation moves smoothly, yet
    the yaw and roll read-outs jump: many angle triples, one orientation."""
    s.mode("gimbal", motion="sweep")
    s.euler("ZYX", 40, 65, 25)


@lesson.step
def other_orders(s):
    """Every order locks somewhere

    ZXZ locks when its middle angle is 0 or 180 deg: then both z turns are about
    one line, and only their sum (at 0) or difference (at 180) matters. No choice
    of three axes escapes it; quaternions and matrices have no lock."""
    s.mode("gimbal")
    s.euler("ZXZ", 40, 0, 25)


if __name__ == "__main__":
    lesson.main()
