"""viewer.files: bounded reading and all-or-nothing writing, as a careless or hostile user meets them.

No GL here: these are the rules every output of the viewer goes through
(snapshot, lesson exports, state files, screenshots, the status file).
"""

import os
import signal
import stat
import subprocess
import sys
import time

import pytest

from subprocess_env import viewer_env
from viewer import files
from viewer.files import TEMP_PREFIX, check_outputs, read_bounded, write_atomically, write_files

POSIX = os.name == "posix"


def leftovers(folder):
    return sorted(p.name for p in folder.iterdir() if p.name.startswith(".tmp-"))


class HalfWrite:
    """A file that writes half of what it is given, then fails like a full disk."""

    def __init__(self, f):
        self.f = f

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.f.close()
        return False

    def fileno(self):
        return self.f.fileno()

    def flush(self):
        self.f.flush()

    def write(self, data):
        self.f.write(data[: len(data) // 2])
        self.f.flush()
        raise OSError(28, "No space left on device")


# --------------------------------------------------------------------------
# Reading
# --------------------------------------------------------------------------


def test_read_bounded_reads_a_regular_file_and_through_a_symlink(tmp_path):
    target = tmp_path / "state.json"
    target.write_bytes(b"0123456789")
    assert read_bounded(target, 10) == b"0123456789"
    if POSIX:
        (tmp_path / "link.json").symlink_to(target)
        assert read_bounded(tmp_path / "link.json", 10) == b"0123456789"


def test_read_bounded_refuses_a_file_over_the_limit(tmp_path):
    target = tmp_path / "big.json"
    target.write_bytes(b"x" * 11)
    with pytest.raises(OSError, match="is 11 bytes; a state file has at most 10"):
        read_bounded(target, 10, "state file")


@pytest.mark.skipif(not POSIX, reason="FIFOs and /dev/zero are POSIX")
def test_read_bounded_refuses_a_fifo_at_once_and_never_waits_for_a_writer(tmp_path):
    fifo = tmp_path / "pipe.json"
    os.mkfifo(fifo)
    start = time.monotonic()
    with pytest.raises(OSError, match="FIFO"):
        read_bounded(fifo, 1 << 20)
    assert time.monotonic() - start < 5  # a plain open() would block here until the test timed out


@pytest.mark.skipif(not os.path.exists("/dev/zero"), reason="no /dev/zero")
def test_read_bounded_refuses_devices_and_folders(tmp_path):
    with pytest.raises(OSError, match="is a device"):
        read_bounded("/dev/zero", 1 << 20)
    with pytest.raises(OSError, match="is a folder"):
        read_bounded(tmp_path, 1 << 20)
    with pytest.raises(FileNotFoundError):
        read_bounded(tmp_path / "missing.json", 1 << 20)


# --------------------------------------------------------------------------
# Checking the outputs before anything is written
# --------------------------------------------------------------------------


def test_check_outputs_refuses_the_same_file_twice_also_through_a_symlink(tmp_path):
    with pytest.raises(OSError, match="named twice"):
        check_outputs([tmp_path / "a.png", tmp_path / "a.png"])
    with pytest.raises(OSError, match="is the same file as"):
        check_outputs([tmp_path / "a.png", tmp_path / "sub" / ".." / "a.png"])
    if POSIX:
        (tmp_path / "link.png").symlink_to(tmp_path / "a.png")
        with pytest.raises(OSError, match="is the same file as"):
            check_outputs([tmp_path / "a.png", tmp_path / "link.png"])


@pytest.mark.skipif(not POSIX, reason="FIFOs and device nodes are POSIX")
@pytest.mark.parametrize("kind", ["folder", "fifo", "device", "missing folder"])
def test_check_outputs_refuses_what_is_not_a_regular_file(tmp_path, kind):
    path = {
        "folder": tmp_path,
        "fifo": tmp_path / "pipe.png",
        "device": "/dev/null",
        "missing folder": tmp_path / "nowhere" / "a.png",
    }[kind]
    if kind == "fifo":
        os.mkfifo(path)
    needle = {"folder": "is a folder", "fifo": "FIFO", "device": "is a device", "missing folder": "does not exist"}[
        kind
    ]
    with pytest.raises(OSError, match=needle) as caught:
        write_atomically(path, b"data")
    assert caught.value.filename == os.fspath(path)
    if kind == "fifo":
        assert stat.S_ISFIFO(os.stat(path).st_mode), "the FIFO was replaced"
    assert stat.S_ISCHR(os.stat("/dev/null").st_mode), "/dev/null was replaced"


# --------------------------------------------------------------------------
# Symlinks, modes, owners
# --------------------------------------------------------------------------


@pytest.mark.skipif(not POSIX, reason="symlinks need privileges on Windows")
def test_a_symlink_is_written_through_to_its_target(tmp_path):
    target = tmp_path / "real" / "picture.png"
    target.parent.mkdir()
    target.write_bytes(b"old")
    link = tmp_path / "picture.png"
    link.symlink_to(target)
    write_atomically(link, b"new")
    assert link.is_symlink() and os.readlink(link) == str(target)
    assert target.read_bytes() == b"new"
    assert leftovers(tmp_path) == [] and leftovers(target.parent) == []


@pytest.mark.skipif(not POSIX, reason="POSIX permission bits")
def test_a_replaced_file_keeps_its_mode_and_a_new_one_gets_the_umask(tmp_path):
    old = tmp_path / "kept.json"
    old.write_bytes(b"old")
    os.chmod(old, 0o640)
    write_atomically(old, b"new")
    assert stat.S_IMODE(os.stat(old).st_mode) == 0o640 and old.read_bytes() == b"new"
    umask = os.umask(0o022)
    try:
        write_atomically(tmp_path / "fresh.json", b"new")
    finally:
        os.umask(umask)
    assert stat.S_IMODE(os.stat(tmp_path / "fresh.json").st_mode) == 0o644


@pytest.mark.skipif(not POSIX or os.geteuid() != 0, reason="only root can give a file to another user")
def test_root_replacing_another_users_file_keeps_its_owner(tmp_path):
    path = tmp_path / "theirs.json"
    path.write_bytes(b"old")
    os.chown(path, 1234, 5678)
    write_atomically(path, b"new")
    info = os.stat(path)
    assert (info.st_uid, info.st_gid) == (1234, 5678)


# --------------------------------------------------------------------------
# Failures half-way: nothing lost, nothing half-written, no temporary files
# --------------------------------------------------------------------------


@pytest.mark.parametrize("failure", ["write", "fsync", "replace", "interrupt"])
def test_write_atomically_failing_midway_keeps_the_old_file(tmp_path, monkeypatch, failure):
    target = tmp_path / "picture.png"
    target.write_bytes(b"the good old picture")
    (tmp_path / "neighbour.txt").write_text("untouched")

    def fail(*args, **kwargs):
        raise KeyboardInterrupt() if failure == "interrupt" else OSError(5, "Input/output error")

    if failure == "write":
        real_fdopen = os.fdopen
        monkeypatch.setattr(files.os, "fdopen", lambda *a, **k: HalfWrite(real_fdopen(*a, **k)))
    else:
        monkeypatch.setattr(files.os, "replace" if failure == "replace" else "fsync", fail)

    expected = KeyboardInterrupt if failure == "interrupt" else OSError
    with pytest.raises(expected):
        write_atomically(target, b"new picture, " * 1000)
    monkeypatch.undo()
    assert target.read_bytes() == b"the good old picture"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["neighbour.txt", "picture.png"]


def test_write_atomically_failing_creates_no_file(tmp_path, monkeypatch):
    def fail(*args, **kwargs):
        raise OSError(5, "Input/output error")

    monkeypatch.setattr(files.os, "fsync", fail)
    with pytest.raises(OSError):
        write_atomically(tmp_path / "new.png", b"data")
    monkeypatch.undo()
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("failing_rename", [1, 2, 3])
def test_several_outputs_are_all_new_or_all_as_they_were(tmp_path, monkeypatch, failing_rename):
    """The k-th rename fails: the outputs renamed before it get their old contents back."""
    old = {"a.png": b"old a", "b.json": b"old b"}  # c.md does not exist yet
    for name, data in old.items():
        (tmp_path / name).write_bytes(data)
    real_replace, calls = os.replace, []

    def replace(src, dst):
        calls.append(dst)
        if len(calls) == failing_rename:
            raise OSError(28, "No space left on device")
        return real_replace(src, dst)

    monkeypatch.setattr(files.os, "replace", replace)
    outputs = [(tmp_path / "a.png", b"new a"), (tmp_path / "b.json", b"new b"), (tmp_path / "c.md", b"new c")]
    with pytest.raises(OSError, match="No space") as caught:
        write_files(outputs)
    monkeypatch.undo()
    assert caught.value.filename == os.fspath(outputs[failing_rename - 1][0])
    assert {p.name: p.read_bytes() for p in tmp_path.iterdir()} == old
    write_files(outputs)
    assert {p.name: p.read_bytes() for p in tmp_path.iterdir()} == {
        "a.png": b"new a",
        "b.json": b"new b",
        "c.md": b"new c",
    }


def test_a_bad_output_among_several_stops_all_before_any_is_written(tmp_path):
    (tmp_path / "a.png").write_bytes(b"old a")
    with pytest.raises(OSError, match="is a folder"):
        write_files([(tmp_path / "a.png", b"new a"), (tmp_path, b"x")])
    assert (tmp_path / "a.png").read_bytes() == b"old a" and leftovers(tmp_path) == []


# --------------------------------------------------------------------------
# Stale temporary files of a killed writer
# --------------------------------------------------------------------------


def test_stale_temporaries_of_dead_processes_are_removed_by_the_next_write(tmp_path):
    dead = subprocess.run(
        [sys.executable, "-c", "import os; print(os.getpid())"], capture_output=True, text=True, check=True
    )
    dead_pid = int(dead.stdout)
    stale = tmp_path / f"{TEMP_PREFIX}{dead_pid}-abcd.png"
    ours = tmp_path / f"{TEMP_PREFIX}{os.getpid()}-efgh.png"  # a writer still running: left alone
    foreign = tmp_path / ".tmp-something-else.png"  # not ours: left alone
    for path in (stale, ours, foreign):
        path.write_bytes(b"half")
    if sys.platform == "win32":
        old = time.time() - 2 * files._STALE_SECONDS
        os.utime(stale, (old, old))
    write_atomically(tmp_path / "picture.png", b"new")
    assert not stale.exists() and ours.exists() and foreign.exists()


KILLED_WRITER = """
import sys
from viewer.files import write_atomically
folder, n = sys.argv[1], 0
print("ready", flush=True)
while True:
    n += 1
    write_atomically(folder + "/state.json", (b"%08d" % n) * 200_000)
"""


@pytest.mark.skipif(not POSIX, reason="SIGKILL is POSIX")
def test_a_writer_killed_at_any_moment_never_leaves_half_a_file(tmp_path):
    """SIGKILL a process that writes 1.6 MB files in a loop, at several moments: each time the file is
    whole (one of the versions), and the next write cleans up the killed writer's temporary file."""
    target = tmp_path / "state.json"
    for delay in (0.05, 0.13, 0.21, 0.34):
        writer = subprocess.Popen(
            [sys.executable, "-c", KILLED_WRITER, str(tmp_path)], env=viewer_env(), stdout=subprocess.PIPE, text=True
        )
        assert writer.stdout.readline().strip() == "ready"
        time.sleep(delay)
        writer.send_signal(signal.SIGKILL)
        writer.wait()
        writer.stdout.close()
        if target.exists():
            data = target.read_bytes()
            assert len(data) == 1_600_000 and data == data[:8] * 200_000, "a half-written file"
        write_atomically(tmp_path / "other.json", b"{}")
        assert leftovers(tmp_path) == [], "the killed writer's temporary file was not cleaned up"


def test_a_rollback_that_cannot_put_a_file_back_keeps_the_old_copy_and_says_where(tmp_path, monkeypatch):
    (tmp_path / "a.json").write_bytes(b"old a")
    real_replace, calls = os.replace, []

    def replace(src, dst):
        calls.append(os.path.basename(dst))
        if len(calls) == 2:  # the second output fails ...
            raise OSError(28, "No space left on device")
        if len(calls) == 3:  # ... and putting a.json back fails too
            raise PermissionError(13, "Permission denied")
        return real_replace(src, dst)

    monkeypatch.setattr(files.os, "replace", replace)
    with pytest.raises(OSError, match="could not be undone: the old .*a.json is kept as") as caught:
        write_files([(tmp_path / "a.json", b"new a"), (tmp_path / "b.png", b"new b")])
    monkeypatch.undo()
    kept = [p for p in tmp_path.iterdir() if p.name.startswith(TEMP_PREFIX)]
    assert len(kept) == 1 and kept[0].read_bytes() == b"old a", "the only copy of the old file was deleted"
    assert str(kept[0]) in str(caught.value)


def test_a_temporary_name_with_no_real_pid_never_breaks_a_write(tmp_path):
    odd = tmp_path / f"{TEMP_PREFIX}99999999999999999999999-x.png"
    odd.write_bytes(b"?")
    write_atomically(tmp_path / "picture.png", b"new")
    assert (tmp_path / "picture.png").read_bytes() == b"new" and not odd.exists()
