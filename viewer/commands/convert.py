"""``python -m viewer convert``: every representation of one orientation, and code for other libraries."""

from .. import rotations as rot
from ..messages import fixed, shown
from .common import CommandError
from .options import add_orientation_options, orientation_from_args, reduced_deg


def add_parser(commands):
    from ..conventions import TARGETS

    convert = commands.add_parser(
        "convert",
        help="print every representation of an orientation, and code for other libraries",
        description="Print one orientation (the same options as snapshot; default: the lecture's ZYX 30 30 0) "
        "in every representation, our conventions, and code that rebuilds it in "
        + ", ".join(TARGETS)
        + ". Angles are in degrees.",
    )
    add_orientation_options(convert)
    convert.add_argument(
        "--order", metavar="ORDER", help="the Euler order of the output when the input is not --euler (default ZYX)"
    )
    convert.add_argument("--to", metavar="NAME", help="only this target's code, ready to run: " + ", ".join(TARGETS))
    convert.add_argument("--json", action="store_true", help="machine-readable output")
    convert.set_defaults(run=run)


def run(args):
    """Every representation of one orientation and code that rebuilds it in other libraries."""
    import json

    from .. import conventions
    from ..state import lecture_orientation

    if args.to is not None and args.to not in conventions.TARGETS:
        raise CommandError(f"--to must be one of {', '.join(conventions.TARGETS)}, got {shown(args.to)}")
    chosen = orientation_from_args(args)
    R, euler = chosen if chosen is not None else (lecture_orientation(), None)
    if euler and args.order:
        raise CommandError("--order is the output's order for --quat, --axis-angle and --rotvec; --euler has its own")
    order, intrinsic = euler or (args.order or "ZYX", not args.extrinsic)
    if order not in rot.EULER_ORDERS:
        raise CommandError(f"--order must be one of {' '.join(rot.EULER_ORDERS)}, got {shown(order)}")
    angles, note = None, None
    if args.euler:  # the angles given are kept (at gimbal lock many triples are one matrix), reduced exactly
        given = [float(a) for a in args.euler[1:]]
        angles = [float(a) for a in reduced_deg(given)]
        if angles != given:
            note = (
                f"the --euler angles {' '.join(map(conventions.number, given))} (deg), reduced exactly into "
                f"(-180, 180], are {' '.join(map(conventions.number, angles))}; the code below uses those"
            )
    code = conventions.snippets(R, order, intrinsic, angles)
    if note:
        code = {target: _commented(note, target) + snippet for target, snippet in code.items()}
    if args.json:
        data = {
            "representations": conventions.representations(R, order, intrinsic),
            "conventions": conventions.conventions(order, intrinsic),
            "misreadings": conventions.misreadings(R, order, intrinsic, angles),
        }
        if note:
            data["note"] = note
        data["snippets"] = {args.to: code[args.to]} if args.to else code
        print(json.dumps(data, indent=2))
    elif args.to:
        print(code[args.to], end="")
    else:
        _print_every_representation(R, order, intrinsic, angles, code, note)
    return 0


def _commented(note, target):
    return ("// " if target == "threejs" else "# ") + note + "\n"


def _print_every_representation(R, order, intrinsic, angles, code, note):
    from .. import conventions

    reps = conventions.representations(R, order, intrinsic)
    fmt = lambda values: "(" + ", ".join(fixed(v, 6) for v in values) + ")"
    print("matrix:")
    for row in reps["matrix"]:
        print("  " + fmt(row))
    kind = "intrinsic" if intrinsic else "extrinsic"
    print(f"Euler {order} {kind} (deg): {fmt(reps['euler']['angles_deg'])}")
    print(f"axis-angle: axis {fmt(reps['axis_angle']['axis'])}, angle {reps['axis_angle']['angle_deg']:.6f} deg")
    print(f"rotation vector (deg): {fmt(reps['rotvec_deg'])}")
    print(f"quaternion (w, x, y, z): {fmt(reps['quaternion_wxyz'])}")
    if note:
        print(f"note: {note}")
    print("(--json prints every number in full, 17 significant digits where needed)")
    print("\nconventions:")
    for line in conventions.conventions(order, intrinsic):
        print("  " + line)
    print("\nthe same numbers, misread:")
    for line in conventions.misreadings(R, order, intrinsic, angles):
        print("  " + line)
    for target, snippet in code.items():
        print(f"\n--- {target} ---\n{snippet}", end="")
