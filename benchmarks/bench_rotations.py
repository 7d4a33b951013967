"""Time viewer.rotations against scipy on 10^6 random rotations, in one run.

    python benchmarks/bench_rotations.py [--n 1000000] [--repeat 9]

Prints the best-of-``repeat`` time of each conversion for both libraries (their
runs taking turns) and
the ratio ours / scipy (goal: <= 1.0).  scipy's numbers include building its
``Rotation`` object, because that is what a user of scipy has to do too.
Not a test: run by hand and copy the table into docs/benchmarks.md (replacing the old one).
"""

import argparse
import platform
import time

import numpy as np
import scipy
from scipy.spatial.transform import Rotation

import viewer.rotations as rot


def best_times(functions, repeat):
    """The best of ``repeat`` runs of each function, run in turn (ours, scipy, ours, ...).

    Taking turns keeps a noisy shared machine from slowing one library's runs and not the other's.
    """
    best = [float("inf")] * len(functions)
    for _ in range(repeat):
        for k, fn in enumerate(functions):
            start = time.perf_counter()
            fn()
            best[k] = min(best[k], time.perf_counter() - start)
    return best


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=10**6)
    parser.add_argument("--repeat", type=int, default=9)
    args = parser.parse_args()

    r0 = Rotation.random(args.n, random_state=1)
    r1 = Rotation.random(args.n, random_state=2)
    q_xyzw = r0.as_quat()
    q = rot.quat_from_xyzw(q_xyzw)
    q1 = rot.quat_from_xyzw(r1.as_quat())
    M = r0.as_matrix()
    euler = r0.as_euler("ZYX")
    rotvec = r0.as_rotvec()
    t = np.random.default_rng(3).random(args.n)

    def scipy_slerp():
        # Pairwise slerp q0 (q0^-1 q1)^t, the same formula as ours.
        return (r0 * Rotation.from_rotvec((r0.inv() * r1).as_rotvec() * t[:, None])).as_quat()

    cases = [
        ("quat -> matrix", lambda: rot.quat_to_matrix(q), lambda: Rotation.from_quat(q_xyzw).as_matrix()),
        ("matrix -> quat", lambda: rot.matrix_to_quat(M), lambda: Rotation.from_matrix(M).as_quat()),
        (
            "euler ZYX -> matrix",
            lambda: rot.euler_to_matrix(euler, "ZYX"),
            lambda: Rotation.from_euler("ZYX", euler).as_matrix(),
        ),
        ("matrix -> euler ZYX", lambda: rot.matrix_to_euler(M, "ZYX"), lambda: Rotation.from_matrix(M).as_euler("ZYX")),
        ("rotvec -> matrix", lambda: rot.rotvec_to_matrix(rotvec), lambda: Rotation.from_rotvec(rotvec).as_matrix()),
        ("matrix -> rotvec", lambda: rot.matrix_to_rotvec(M), lambda: Rotation.from_matrix(M).as_rotvec()),
        ("quat slerp", lambda: rot.quat_slerp(q, q1, t), scipy_slerp),
    ]

    print(
        f"n = {args.n:,}, best of {args.repeat}; numpy {np.__version__}, scipy {scipy.__version__}, "
        f"Python {platform.python_version()}, {platform.machine()}"
    )
    print(f"| {'operation':<22} | {'ours (ms)':>10} | {'scipy (ms)':>10} | {'ours / scipy':>12} |")
    print(f"|{'-' * 24}|{'-' * 12}|{'-' * 12}|{'-' * 14}|")
    for name, ours, theirs in cases:
        a, b = best_times((ours, theirs), args.repeat)
        print(f"| {name:<22} | {a * 1e3:>10.1f} | {b * 1e3:>10.1f} | {a / b:>12.2f} |")


if __name__ == "__main__":
    main()
