"""``python -m viewer check [PATH ...]``: grade exercise files, case by case, or a self-check of the math.

With PATHs it is an autograder (viewer.grading): each file (a folder: every
``.py`` in it) runs in worker processes of its own, each case under a time
and a memory limit, and the verdict is decided here, where the student's
code never runs.  The report is text (a line a case), JSON or JUnit XML, to
stdout or ``--out FILE``; ``--summary`` adds a table, a row a submission.
"""

import argparse
import io
import json
import os
import sys

from .. import __version__
from .common import STDERR, CommandError, check_outputs, lesson_failed, write

EXIT_CODES = """exit codes:
  0  every case of every file passes
  1  some case fails (a wrong answer, an exception, past the time or memory limit, sys.exit, ...)
  2  a usage error, or a file that is no exercise to grade (missing, does not load, no exercises)"""

FORMATS = ("text", "json", "junit")


def _positive_seconds(text):
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"the time limit must be a number of seconds, got {text[:60]!r}") from None
    if not (0.0 < value <= 600.0):  # also refuses nan and inf
        raise argparse.ArgumentTypeError(f"the time limit must be from 0 to 600 seconds, got {text[:60]!r}")
    return value


def _megabytes(text):
    from ..worker_limits import MIN_MEMORY_MB

    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"the memory limit must be a whole number of MB, got {text[:60]!r}") from None
    if value != 0 and not (MIN_MEMORY_MB <= value <= 1 << 22):
        raise argparse.ArgumentTypeError(f"the memory limit must be 0 (none) or {MIN_MEMORY_MB} to 4194304 MB")
    return value


def _jobs(text):
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"--jobs takes a whole number, got {text[:60]!r}") from None
    if not (1 <= value <= 256):
        raise argparse.ArgumentTypeError(f"--jobs must be from 1 to 256, got {value}")
    return value


def add_parser(commands):
    from ..worker_limits import DEFAULT_MEMORY_MB, DEFAULT_SECONDS

    check = commands.add_parser(
        "check",
        help="grade exercise files (check PATH ...), or without PATH a self-check of the math",
        description="With PATHs: grade the exercises of lesson files (a folder: every .py in it), each file "
        "in worker processes of its own, each case under a time and a memory limit; one line per case "
        "with a hint for each wrong answer. Without: print the version and a self-check of the math core.",
        epilog=EXIT_CODES,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    check.add_argument("paths", nargs="*", metavar="PATH", help="lesson files with exercises, or folders of them")
    check.add_argument("--format", choices=FORMATS, help="the report: text (default), json or junit (JUnit XML)")
    check.add_argument("--out", metavar="FILE", help="write the report to FILE (default: standard output)")
    check.add_argument("--summary", metavar="FILE", help="a table a row a file: FILE.csv or FILE.md")
    check.add_argument("--jobs", type=_jobs, metavar="N", help="files graded at once (default: the cores)")
    check.add_argument(
        "--time-limit", type=_positive_seconds, metavar="SECONDS", help=f"per case (default {DEFAULT_SECONDS:g})"
    )
    check.add_argument(
        "--memory-limit",
        type=_megabytes,
        metavar="MB",
        help=f"per worker process, 0 for none (default {DEFAULT_MEMORY_MB}; not enforced on Windows)",
    )
    check.add_argument("--traceback", action="store_true", help="print the Python traceback of a file's error")
    check.set_defaults(run=run)


GRADING_OPTIONS = ("format", "out", "summary", "jobs", "time_limit", "memory_limit")


def run(args):
    if args.paths:
        return grade(args)
    given = [f"--{name.replace('_', '-')}" for name in GRADING_OPTIONS if getattr(args, name) is not None]
    if given:
        raise CommandError(f"{', '.join(given)} grade exercise files: give a PATH (a file or a folder)")
    from ..selfcheck import run_self_check

    print(f"rotation-viewer {__version__}: self-check of the math core (viewer.rotations)")
    return 0 if run_self_check() else 1


def submissions(paths):
    """The files to grade: each PATH, or every .py of a folder (sorted), each once; CommandError if none."""
    found = []
    for path in paths:
        if os.path.isdir(path):
            inside = sorted(
                os.path.join(path, name)
                for name in os.listdir(path)
                if name.endswith(".py") and os.path.isfile(os.path.join(path, name))
            )
            if not inside:
                raise CommandError(f"{path}: no .py files in this folder")
            found += inside
        elif not os.path.exists(path):
            raise CommandError(f"{path}: no such lesson file")
        elif not os.path.isfile(path):
            raise CommandError(f"{path}: not a regular file")
        else:
            found.append(path)
    unique: dict[str, str] = {}
    for path in found:
        unique.setdefault(os.path.realpath(path), path)
    return list(unique.values())


def _check_not_inputs(outputs, inputs):
    """CommandError when an output would replace an input file (also through a link) or another output."""
    seen: dict[str, str] = {}
    for option, path in outputs:
        real = os.path.realpath(path)
        if real in seen:
            raise CommandError(f"{option} {path} is also {seen[real]}: give two different files")
        seen[real] = option
        for source in inputs:
            if os.path.realpath(source) == real:
                raise CommandError(f"{option} {path} is one of the files to grade: it would be overwritten")


def grade(args):
    from ..grading import DEFAULT_MEMORY_MB, DEFAULT_SECONDS, Grader, Limits

    paths = submissions(args.paths)
    fmt = args.format or "text"
    if args.summary and not args.summary.lower().endswith((".csv", ".md")):
        raise CommandError(f"--summary {args.summary}: the table is FILE.csv or FILE.md")
    outputs = [(option, path) for option, path in (("--out", args.out), ("--summary", args.summary)) if path]
    _check_not_inputs(outputs, paths)
    check_outputs([path for _, path in outputs])
    limits = Limits(
        DEFAULT_SECONDS if args.time_limit is None else args.time_limit,
        DEFAULT_MEMORY_MB if args.memory_limit is None else args.memory_limit,
    )
    grader = Grader(limits, quiet=len(paths) > 1)  # one file: its prints go to stderr, as when run
    graded = _grade_with_progress(grader, paths, args.jobs or os.cpu_count() or 1)
    for submission in graded:
        if submission.error is not None:
            lesson_failed(submission.error, args)
    report = {"text": text_report, "json": json_report, "junit": junit_report}[fmt](graded, limits)
    files = [(args.out, report.encode("utf-8"))] if args.out else []
    if args.summary:
        files.append((args.summary, summary_table(graded, args.summary).encode("utf-8")))
    if files:
        write(files)
    if not args.out:
        print(report, end="")
    if any(submission.error is not None for submission in graded):
        return 2
    return 0 if all(submission.ok for submission in graded) else 1


def _grade_with_progress(grader, paths, jobs):
    """Every file graded; a progress bar on stderr for several (tqdm shows it only on a terminal)."""
    if len(paths) == 1:
        return grader.grade_all(paths, jobs)
    from tqdm import tqdm

    bar = tqdm(total=len(paths), desc="grading", unit="file", file=sys.stderr, disable=None)
    STDERR["mid_line"] = not bar.disable
    try:
        return grader.grade_all(paths, jobs, progress=lambda: bar.update(1))
    finally:
        bar.close()
        STDERR["mid_line"] = False


def check_file(path, out=print, limits=None):
    """Grade one lesson file and print its text report a line at a time; 0 if all pass, else 1.

    A file that does not load, or declares no exercise, raises LessonError."""
    from ..grading import Grader, Limits

    submission = Grader(limits or Limits()).grade(path)
    if submission.error is not None:
        raise submission.error
    for line in _text_lines(submission):
        out(line)
    return 0 if submission.ok else 1


# --------------------------------------------------------------------------
# The reports
# --------------------------------------------------------------------------


def _text_lines(submission):
    from ..exercises import TOLERANCE_RAD

    lines, exercise = [], None
    for case in submission.cases:
        if case.exercise is not exercise:
            exercise = case.exercise
            lines.append(f"{exercise.title}: {exercise.signature}")
        result = case.result
        lines.append(
            f"  {'PASS' if result.passed else 'FAIL'}  {result.case.name}"
            + ("" if result.passed else f": {result.message}")
        )
    lines.append(
        f"{submission.passed} of {submission.total} cases pass (rotations compared by geodesic angle, tolerance "
        f"{TOLERANCE_RAD:g} rad; q and -q count as one)"
    )
    return lines


def text_report(graded, limits):
    """Today's lines a case; for several files each under its name, and a last line that counts them."""
    from ..grading import clean

    if len(graded) == 1:
        return "" if graded[0].error else "\n".join(_text_lines(graded[0])) + "\n"
    lines = []
    for submission in graded:
        lines.append(f"== {clean(submission.path, 1000)} ==")
        lines += [f"error: {submission.error}"] if submission.error else _text_lines(submission)
        lines.append("")
    lines.append(f"{sum(s.ok for s in graded)} of {len(graded)} files pass every case")
    return "\n".join(lines) + "\n"


def json_report(graded, limits):
    """One JSON object: the limits, and each file's and each case's result, hint and time."""
    from ..exercises import TOLERANCE_RAD
    from ..grading import memory_limit_note

    def case_entry(case):
        return {
            "exercise": case.exercise.name,
            "case": case.result.case.name,
            "result": "pass" if case.result.passed else "fail",
            "hint": case.result.message,
            "seconds": round(case.seconds, 6),
        }

    report = {
        "tool": f"rotation-viewer {__version__} check",
        "tolerance_rad": TOLERANCE_RAD,
        "time_limit_seconds": limits.seconds,
        "memory_limit_mb": limits.memory_mb,
        "memory_limit_note": memory_limit_note(limits.memory_mb),
        "ok": all(s.ok for s in graded),
        "files_passing": sum(s.ok for s in graded),
        "submissions": [
            {
                "file": s.path,
                "ok": s.ok,
                "passed": s.passed,
                "total": s.total,
                "seconds": round(s.seconds, 6),
                "error": None if s.error is None else str(s.error),
                "cases": [case_entry(case) for case in s.cases],
            }
            for s in graded
        ],
    }
    return json.dumps(report, indent=2) + "\n"


def junit_report(graded, limits):
    """JUnit XML as CI systems read it: a testsuite a file, a testcase a case, <failure> with the hint;
    a file that does not load is a testsuite with one <error>."""
    import xml.etree.ElementTree as ET  # here: only a junit report needs it (every command's start imports this module)

    from ..grading import clean

    suites = ET.Element("testsuites", name="rotation-viewer check")
    totals = {"tests": 0, "failures": 0, "errors": 0, "time": 0.0}
    for s in graded:
        name = clean(s.path, 1000)
        stem = os.path.splitext(os.path.basename(name))[0]
        failures = s.total - s.passed
        errors = int(s.error is not None)
        suite = ET.SubElement(
            suites,
            "testsuite",
            name=name,
            tests=str(s.total + errors),
            failures=str(failures),
            errors=str(errors),
            time=f"{s.seconds:.3f}",
        )
        if s.error is not None:
            case = ET.SubElement(suite, "testcase", classname=stem, name="load", time="0")
            ET.SubElement(case, "error", message=clean(str(s.error)), type="LessonError").text = clean(
                s.error.details or str(s.error), 20000
            )
        for c in s.cases:
            case = ET.SubElement(
                suite,
                "testcase",
                classname=f"{stem}.{c.exercise.name}",
                name=c.result.case.name,
                time=f"{c.seconds:.6f}",
            )
            if not c.result.passed:
                ET.SubElement(case, "failure", message=c.result.message, type="WrongAnswer").text = c.result.message
        totals["tests"] += s.total + errors
        totals["failures"] += failures
        totals["errors"] += errors
        totals["time"] += s.seconds
    for key, value in totals.items():
        suites.set(key, f"{value:.3f}" if key == "time" else str(value))
    ET.indent(suites)
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(suites, encoding="unicode") + "\n"


def summary_table(graded, path):
    """A row a file (file, passed/total, seconds, the first failing case) as CSV or Markdown, by ``path``'s end."""
    from ..grading import clean

    rows = [
        (clean(s.path, 1000), f"{s.passed}/{s.total}", f"{s.seconds:.3f}", clean(s.first_failure())) for s in graded
    ]
    header = ("file", "passed", "seconds", "first failing case")
    if path.lower().endswith(".csv"):
        import csv

        text = io.StringIO()
        writer = csv.writer(text, lineterminator="\n")
        writer.writerow(header)
        writer.writerows(rows)
        return text.getvalue()
    lines = ["| " + " | ".join(header) + " |", "|---|---|---|---|"]
    lines += ["| " + " | ".join(cell.replace("|", "\\|") for cell in row) + " |" for row in rows]
    return "\n".join(lines) + "\n"
