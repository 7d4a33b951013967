"""``python -m viewer check [PATH]``: a lesson file's exercises, case by case, or a self-check of the math."""

from .. import __version__
from .common import lesson_failed


def add_parser(commands):
    check = commands.add_parser(
        "check",
        help="check an exercise (check PATH), or without PATH a self-check of the math",
        description="With PATH: run the exercise cases of a lesson file (one line per case, a hint for "
        "each wrong answer; exit code 1 if any fails). Without: print the version and a "
        "self-check of the math core.",
    )
    check.add_argument("path", nargs="?", metavar="PATH", help="a lesson file with exercises")
    check.add_argument("--traceback", action="store_true", help="print the Python traceback of an error")
    check.set_defaults(run=run)


def run(args):
    if args.path:
        from ..lesson_player import LessonError

        try:
            return check_file(args.path)
        except LessonError as exc:
            return lesson_failed(exc, args)
    from ..selfcheck import run_self_check

    print(f"rotation-viewer {__version__}: self-check of the math core (viewer.rotations)")
    return 0 if run_self_check() else 1


def check_file(path, out=print):
    """Run every exercise of a lesson file (viewer.exercises), a line a case; 0 if all pass, else 1."""
    from ..exercises import TOLERANCE_RAD
    from ..lesson_player import LessonError, load_lesson

    lesson = load_lesson(path)
    if not lesson.exercises:
        raise LessonError(path, None, "this lesson has no exercises (lesson.exercise(name, function))")
    failed = total = 0
    for attempt in lesson.exercises:
        exercise = attempt.exercise
        out(f"{exercise.title}: {exercise.signature}")
        for case in exercise.cases:
            result = attempt.run(case)
            total += 1
            failed += not result.passed
            out(
                f"  {'PASS' if result.passed else 'FAIL'}  {case.name}"
                + ("" if result.passed else f": {result.message}")
            )
    out(
        f"{total - failed} of {total} cases pass (rotations compared by geodesic angle, tolerance "
        f"{TOLERANCE_RAD:g} rad; q and -q count as one)"
    )
    return 1 if failed else 0
