"""``python -m viewer snapshot``: the scene rendered headless to a PNG, as the window shows it."""

from ..messages import shown
from ..state import MSAA_CHOICES, UI_SCALE_RANGE
from .common import CommandError, check_outputs, headless_renderer, rendered, report, write
from .options import (
    add_mode_option,
    add_mode_options,
    add_orientation_options,
    add_state_option,
    seconds,
    size,
    state_from_args,
)


def add_parser(commands):
    snap = commands.add_parser(
        "snapshot",
        help="render the scene headless (no display) to a PNG",
        description="Render the viewer's scene headless (EGL on Linux, CGL on macOS, WGL on Windows) to a "
        "PNG, as the window shows it. "
        "Angles are in degrees.",
    )
    snap.add_argument("--out", metavar="FILE.png", help="the PNG to write")
    snap.add_argument(
        "--html", metavar="FILE.html", help="a web page of the scene: live 3D (drag to turn it), offline in any browser"
    )
    snap.add_argument("--size", type=size, default=(640, 480), metavar="WxH", help="default 640x480")
    add_state_option(snap, "start from a saved viewer state, or a shipped example by name: ")
    add_mode_option(snap)
    snap.add_argument(
        "--time",
        type=seconds,
        default=0.0,
        metavar="SECONDS",
        help="draw the frame this many seconds on: the mode's animation, if playing, moves on",
    )
    add_orientation_options(snap)
    view = snap.add_argument_group("camera (orbit around the origin)")
    view.add_argument("--azimuth", type=float, help="degrees about the world y axis, from +z to +x")
    view.add_argument("--elevation", type=float, help="degrees above the x-z plane")
    view.add_argument("--distance", type=float, help="distance from the origin")
    view.add_argument("--fov", type=float, help="vertical field of view in degrees (default 45)")
    look = snap.add_argument_group("display")
    look.add_argument("--no-global-axes", action="store_true", help="hide the world x/y/z axes")
    look.add_argument("--no-local-axes", action="store_true", help="hide the object's own axes")
    look.add_argument("--no-grid", action="store_true", help="hide the ground grid")
    look.add_argument("--no-cubes", action="store_true", help="hide the four cubes")
    look.add_argument("--background", choices=("light", "dark"))
    look.add_argument("--samples", type=int, choices=MSAA_CHOICES, help="MSAA samples (default 4)")
    look.add_argument(
        "--ui-scale",
        type=float,
        metavar="S",
        help=f"text size of the labels, captions and panels, {UI_SCALE_RANGE[0]:g} to "
        f"{UI_SCALE_RANGE[1]:g} (2 for a lecture hall)",
    )
    add_mode_options(snap)
    snap.add_argument(
        "--panels", action="store_true", help="draw the side panels too: the full window as the viewer shows it"
    )
    snap.add_argument("--save-state", metavar="FILE.json", help="also save the state that was drawn")
    snap.set_defaults(run=run)


def run(args):
    if not (args.out or args.html):
        raise CommandError(
            "snapshot needs --out FILE.png, --html FILE.html or both; see python -m viewer snapshot --help"
        )
    if args.html and args.panels:
        raise CommandError("--panels draws the window's panels, which the page has not: leave it off with --html")
    if args.html and not args.html.lower().endswith((".html", ".htm")):
        raise CommandError(f"--html writes a web page: give it a name that ends in .html, got {shown(args.html)}")
    state = state_from_args(args)
    outputs = [path for path in (args.out, args.html, args.save_state) if path]
    check_outputs(outputs)  # before the slow part: a bad path fails at once

    import json

    from ..headless import png_bytes
    from ..state_file import state_to_dict

    renderer = headless_renderer()
    files = []
    try:
        if args.out:
            png = rendered(
                lambda: png_bytes(renderer.render(state, args.size, panels=args.panels, time=args.time)),
                args.size,
                state.display.msaa_samples,
            )
            files.append((args.out, png))
        if args.html:
            from ..session import session_at
            from ..web_export import state_page

            session = session_at(state, args.time)
            files.append((args.html, rendered(lambda: state_page(renderer, session, args.size), args.size)))
    finally:
        renderer.release()
    if args.save_state:
        files.append((args.save_state, (json.dumps(state_to_dict(state), indent=2) + "\n").encode("utf-8")))
    write(files)
    report(f"wrote {' and '.join(outputs)} ({args.size[0]}x{args.size[1]})")
    return 0
