"""The limits of the worker processes that run a lesson's or a student's code (numbers only).

The command line names them in its --help, so they live apart from the workers
(viewer.lesson_worker, viewer.grading): building the parser imports no worker.
"""

STEP_TIME_LIMIT = 5.0  # seconds a step's call may run (one frame of an animated step; lesson 08 computes 1 s once)
LOAD_TIME_LIMIT = 10.0  # seconds loading the file may run (its imports included), at least
LOAD_TIME_FACTOR = 2.0  # ... or this many times the step's limit, if that is longer

DEFAULT_SECONDS = 2.0  # a graded case's time limit (and the file's load's)
DEFAULT_MEMORY_MB = 1024  # each grading worker's address space
MIN_MEMORY_MB = 256  # below this the worker's own Python and numpy do not fit
