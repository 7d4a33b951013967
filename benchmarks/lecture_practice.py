"""The lecture's own OpenGL practice code, transcribed as a speed anchor for the benchmarks.

    python benchmarks/lecture_practice.py [--size 1280x720] [--frames 300] [--frame-times times.txt]

What it is: the "[Practice] Euler Angles in OpenGL" program of the lecture
*Computer Graphics 9 - Orientation & Rotation* (Hanyang University CSE4020,
Yoonsang Lee; /work/shared/lecture/09-orientation-rotation.txt).  The slide
says "Start with the practice code from the lecture '7 - Lighting & Shading',
just replace render() function", so this file is
* the lecture 7 practice skeleton as the course hands it out: the globals
  ``gCamAng = 0.`` and ``gCamHeight = 1.``, ``createVertexArraySeparate()``
  (36 vertices of the cube [-1,1]^3 as interleaved (normal, position) rows,
  float32), ``drawCube_glDrawArray()``, ``drawFrame()``, ``key_callback()``
  (keys 1/3 turn the camera by -/+10 degrees, 2/W raise/lower it by 0.1) and
  ``main()`` with its ``poll_events(); render(); swap_buffers()`` loop;
* with the lecture 9 ``render()`` in place of lecture 7's: legacy
  fixed-function OpenGL, gluPerspective(45, 1, 1, 10), a camera orbiting the
  origin, the global frame, one white point light (position (4, 5, 6, 1),
  ambient .1, diffuse and specular 1), the ZYX Euler matrix
  M = Rz @ Ry @ Rx with xang = glfw.get_time() and yang = zang = 30 degrees,
  and four cubes (gray, red, green, blue) scaled by .25.
The OCR of the slides is garbled in places ("xanq", "qlTranslatef",
"GL LIGHTO", "drawCube glDrawArray"); those are read as the names the code
obviously means.  The slide after it ("Properties of Rotation Matrix") uses
the same render() with the light at (1, 2, 3, 1) and the light colours given
inline; this file follows the Euler-angles slide.  The commented-out lines
are the slide's own alternatives (the same rotation with glRotate).

Added for the benchmarks only (nothing of the lecture's code was changed;
gluPerspective keeps the lecture's aspect 1 and the viewport is the one GLFW
gives the window, so at 1280x720 the picture is stretched as in class):
* ``--size WxH``: the window size (default 640x640 as in the course);
* ``--frames N``: close the window after N frames;
* ``--frame-times FILE``: at exit, write one line per frame, the frame's time
  in ms ("%.3f"), measured like the viewer's --frame-times: from just after
  glfw.poll_events() to just after glfw.swap_buffers() (the swap is included
  because llvmpipe rasterises the queued draw calls there);
* errors (no display, GLFW init or window failure) print one line to stderr
  and exit with status 2.
Default window hints (no MSAA, a legacy/compatibility context), swap
interval 1 as in the course.
"""

import argparse
import ctypes
import os
import sys
import time

import glfw
import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import *

gCamAng = 0.0
gCamHeight = 1.0


def render():
    global gCamAng, gCamHeight
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)

    glEnable(GL_DEPTH_TEST)

    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45, 1, 1, 10)

    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()

    gluLookAt(5 * np.sin(gCamAng), gCamHeight, 5 * np.cos(gCamAng), 0, 0, 0, 0, 1, 0)

    # draw global frame
    drawFrame()

    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_RESCALE_NORMAL)

    # set light properties
    lightPos = (4.0, 5.0, 6.0, 1.0)
    glLightfv(GL_LIGHT0, GL_POSITION, lightPos)

    ambientLightColor = (0.1, 0.1, 0.1, 1.0)
    diffuseLightColor = (1.0, 1.0, 1.0, 1.0)
    specularLightColor = (1.0, 1.0, 1.0, 1.0)
    glLightfv(GL_LIGHT0, GL_AMBIENT, ambientLightColor)
    glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuseLightColor)
    glLightfv(GL_LIGHT0, GL_SPECULAR, specularLightColor)

    # ZYX Euler angles
    t = glfw.get_time()
    xang = t
    yang = np.radians(30)
    zang = np.radians(30)
    M = np.identity(4)
    Rx = np.array([[1, 0, 0], [0, np.cos(xang), -np.sin(xang)], [0, np.sin(xang), np.cos(xang)]])
    Ry = np.array([[np.cos(yang), 0, np.sin(yang)], [0, 1, 0], [-np.sin(yang), 0, np.cos(yang)]])
    Rz = np.array([[np.cos(zang), -np.sin(zang), 0], [np.sin(zang), np.cos(zang), 0], [0, 0, 1]])
    M[:3, :3] = Rz @ Ry @ Rx

    glMultMatrixf(M.T)

    # # The same ZYX Euler angles with OpenGL functions
    # glRotate(30, 0,0,1)
    # glRotate(30, 0,1,0)
    # glRotate(np.degrees(xang), 1,0,0)

    glScalef(0.25, 0.25, 0.25)

    # draw cubes
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, (0.5, 0.5, 0.5, 1.0))
    drawCube_glDrawArray()

    glTranslatef(2.5, 0, 0)
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, (1.0, 0.0, 0.0, 1.0))
    drawCube_glDrawArray()

    glTranslatef(-2.5, 2.5, 0)
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, (0.0, 1.0, 0.0, 1.0))
    drawCube_glDrawArray()

    glTranslatef(0, -2.5, 2.5)
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, (0.0, 0.0, 1.0, 1.0))
    drawCube_glDrawArray()

    glDisable(GL_LIGHTING)


def drawCube_glDrawArray():
    global gVertexArraySeparate
    varr = gVertexArraySeparate
    glEnableClientState(GL_VERTEX_ARRAY)
    glEnableClientState(GL_NORMAL_ARRAY)
    glNormalPointer(GL_FLOAT, 6 * varr.itemsize, varr)
    glVertexPointer(3, GL_FLOAT, 6 * varr.itemsize, ctypes.c_void_p(varr.ctypes.data + 3 * varr.itemsize))
    glDrawArrays(GL_TRIANGLES, 0, int(varr.size / 6))


def createVertexArraySeparate():
    varr = np.array(
        [
            (0, 0, 1),  # v0 normal
            (-1, 1, 1),  # v0 position
            (0, 0, 1),  # v2 normal
            (1, -1, 1),  # v2 position
            (0, 0, 1),  # v1 normal
            (1, 1, 1),  # v1 position
            (0, 0, 1),  # v0 normal
            (-1, 1, 1),  # v0 position
            (0, 0, 1),  # v3 normal
            (-1, -1, 1),  # v3 position
            (0, 0, 1),  # v2 normal
            (1, -1, 1),  # v2 position
            (0, 0, -1),
            (-1, 1, -1),  # v4
            (0, 0, -1),
            (1, 1, -1),  # v5
            (0, 0, -1),
            (1, -1, -1),  # v6
            (0, 0, -1),
            (-1, 1, -1),  # v4
            (0, 0, -1),
            (1, -1, -1),  # v6
            (0, 0, -1),
            (-1, -1, -1),  # v7
            (0, 1, 0),
            (-1, 1, 1),  # v0
            (0, 1, 0),
            (1, 1, 1),  # v1
            (0, 1, 0),
            (1, 1, -1),  # v5
            (0, 1, 0),
            (-1, 1, 1),  # v0
            (0, 1, 0),
            (1, 1, -1),  # v5
            (0, 1, 0),
            (-1, 1, -1),  # v4
            (0, -1, 0),
            (-1, -1, 1),  # v3
            (0, -1, 0),
            (1, -1, -1),  # v6
            (0, -1, 0),
            (1, -1, 1),  # v2
            (0, -1, 0),
            (-1, -1, 1),  # v3
            (0, -1, 0),
            (-1, -1, -1),  # v7
            (0, -1, 0),
            (1, -1, -1),  # v6
            (1, 0, 0),
            (1, 1, 1),  # v1
            (1, 0, 0),
            (1, -1, 1),  # v2
            (1, 0, 0),
            (1, -1, -1),  # v6
            (1, 0, 0),
            (1, 1, 1),  # v1
            (1, 0, 0),
            (1, -1, -1),  # v6
            (1, 0, 0),
            (1, 1, -1),  # v5
            (-1, 0, 0),
            (-1, 1, 1),  # v0
            (-1, 0, 0),
            (-1, -1, -1),  # v7
            (-1, 0, 0),
            (-1, -1, 1),  # v3
            (-1, 0, 0),
            (-1, 1, 1),  # v0
            (-1, 0, 0),
            (-1, 1, -1),  # v4
            (-1, 0, 0),
            (-1, -1, -1),  # v7
        ],
        "float32",
    )
    return varr


def drawFrame():
    glBegin(GL_LINES)
    glColor3ub(255, 0, 0)
    glVertex3fv(np.array([0.0, 0.0, 0.0]))
    glVertex3fv(np.array([1.0, 0.0, 0.0]))
    glColor3ub(0, 255, 0)
    glVertex3fv(np.array([0.0, 0.0, 0.0]))
    glVertex3fv(np.array([0.0, 1.0, 0.0]))
    glColor3ub(0, 0, 255)
    glVertex3fv(np.array([0.0, 0.0, 0]))
    glVertex3fv(np.array([0.0, 0.0, 1.0]))
    glEnd()


def key_callback(window, key, scancode, action, mods):
    global gCamAng, gCamHeight
    if action == glfw.PRESS or action == glfw.REPEAT:
        if key == glfw.KEY_1:
            gCamAng += np.radians(-10)
        elif key == glfw.KEY_3:
            gCamAng += np.radians(10)
        elif key == glfw.KEY_2:
            gCamHeight += 0.1
        elif key == glfw.KEY_W:
            gCamHeight += -0.1


# ---- benchmark additions: options, errors, frame times -------------------------------------


def parse_size(text):
    try:
        width, height = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected WxH, e.g. 1280x720, not {text!r}") from None
    if width <= 0 or height <= 0:
        raise argparse.ArgumentTypeError(f"the size must be positive, not {text!r}")
    return width, height


def positive_int(text):
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number, not {text!r}") from None
    if value <= 0:
        raise argparse.ArgumentTypeError(f"expected a number > 0, not {text!r}")
    return value


def parse_args(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--size",
        type=parse_size,
        default=(640, 640),
        metavar="WxH",
        help="window size (default 640x640, as in the course)",
    )
    parser.add_argument(
        "--frames",
        type=positive_int,
        default=None,
        metavar="N",
        help="close the window after N frames (default: run until closed)",
    )
    parser.add_argument(
        "--frame-times", default=None, metavar="FILE", help="at exit, write each frame's time in ms, one per line"
    )
    return parser.parse_args(argv)


def fail(message):
    """The one line on stderr and exit status 2 for every runtime error."""
    print(f"lecture_practice: {message}", file=sys.stderr)
    sys.exit(2)


gGlfwErrors = []


def error_callback(error_code, description):
    if isinstance(description, bytes):
        description = description.decode("utf-8", "replace")
    gGlfwErrors.append(f"GLFW error {error_code:#x}: {description}")


def last_glfw_error():
    return gGlfwErrors[-1] if gGlfwErrors else "no GLFW error reported"


def write_frame_times(path, frame_times):
    with open(path, "w") as f:
        f.write("".join("%.3f\n" % t for t in frame_times))


# ---- main(): the course's, with the additions marked -----------------------------------------

gVertexArraySeparate = None


def main(argv=None):
    global gVertexArraySeparate
    args = parse_args(argv)  # added
    width, height = args.size  # added

    # added: fail clearly, with one line, where GLFW would only warn
    if sys.platform.startswith(("linux", "freebsd", "openbsd", "netbsd")) and not (
        os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")
    ):
        fail("no display: DISPLAY (or WAYLAND_DISPLAY) is not set; run under X or Xvfb")
    glfw.set_error_callback(error_callback)

    if not glfw.init():
        fail(f"glfw.init() failed: {last_glfw_error()}")  # the course: return
    window = glfw.create_window(width, height, "Lecture9 - Euler Angles in OpenGL", None, None)
    if not window:
        glfw.terminate()
        fail(f"glfw.create_window() failed: {last_glfw_error()}")  # the course: return
    glfw.make_context_current(window)
    glfw.set_key_callback(window, key_callback)
    glfw.swap_interval(1)

    gVertexArraySeparate = createVertexArraySeparate()

    frame_times = []  # added
    try:
        while not glfw.window_should_close(window):
            glfw.poll_events()
            start = time.perf_counter()  # added
            render()
            glfw.swap_buffers(window)
            frame_times.append((time.perf_counter() - start) * 1e3)  # added
            if args.frames is not None and len(frame_times) >= args.frames:  # added
                glfw.set_window_should_close(window, True)
    finally:
        glfw.terminate()
        if args.frame_times:  # added
            try:
                write_frame_times(args.frame_times, frame_times)
            except OSError as exc:
                fail(f"cannot write the frame times to {args.frame_times}: {exc.strerror}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
