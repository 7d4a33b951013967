"""Reading and writing the viewer's files: bounded reads, all-or-nothing writes.

Reading (:func:`read_bounded`): only a regular file is read (a FIFO would
hang, ``/dev/zero`` would never end), and at most ``limit`` bytes of it.

Writing (:func:`write_files`, and :func:`write_atomically` for one file):

1. every output is checked before anything is written: the same file twice,
   a folder, a device, a FIFO or a socket, a missing or read-only folder are
   each an error (an ``OSError`` whose ``strerror`` says what is wrong);
2. each file's bytes go to a temporary file beside it (fsync'ed), and only
   when all of them are written are they renamed over their targets; if a
   rename fails, the targets already replaced get their old contents back,
   so either every output is new or none changed;
3. a symlink is written through to its target; a file that is replaced
   keeps its permission bits (and, where we may, its owner);
4. the temporary files are removed on every way out, Ctrl+C included; those
   left by a killed process (``.tmp-rotation-viewer-PID-...``, PID no longer
   running) are removed by the next write to the same folder;
5. no output is ever one of the command's inputs (``inputs=``: the lesson
   being exported), by any name: a symlink, ``..``, a hard link.

:class:`FolderWriter` writes many files into a folder as they are made (a
lesson's pictures), all or nothing at the end, holding one at a time.
"""

import errno
import os
import re
import secrets
import shutil
import stat
import sys
import tempfile
import time
from typing import NoReturn

TEMP_PREFIX = ".tmp-rotation-viewer-"
_TEMP_NAME = re.compile(re.escape(TEMP_PREFIX) + r"(\d+)-")
_STALE_SECONDS = 3600  # Windows: no cheap "is this PID running?", so a temporary file this old is stale

_KINDS = (
    (stat.S_ISDIR, errno.EISDIR, "is a folder, not a file"),
    (stat.S_ISFIFO, errno.EINVAL, "is a FIFO (a named pipe), not a regular file"),
    (stat.S_ISCHR, errno.EINVAL, "is a device, not a regular file"),
    (stat.S_ISBLK, errno.EINVAL, "is a device, not a regular file"),
    (stat.S_ISSOCK, errno.EINVAL, "is a socket, not a regular file"),
)


def _refuse(path, code, why) -> NoReturn:
    raise OSError(code, why, os.fspath(path))


def _check_kind(path, info):
    """OSError unless ``info`` (an os.stat result of ``path``) is a regular file."""
    for test, code, why in _KINDS:
        if test(info.st_mode):
            _refuse(path, code, why)
    if not stat.S_ISREG(info.st_mode):
        _refuse(path, errno.EINVAL, "is not a regular file")


# --------------------------------------------------------------------------
# Reading
# --------------------------------------------------------------------------


def read_bounded(path, limit, what="file"):
    """The bytes of the regular file ``path``, or OSError if it is none or has more than ``limit``."""
    path = os.fspath(path)
    _check_kind(path, os.stat(path))  # before open(): opening a FIFO for reading waits for a writer
    flags = os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_BINARY", 0)
    fd = os.open(path, flags)
    try:
        info = os.fstat(fd)
        _check_kind(path, info)  # it may have been swapped since the stat
        if info.st_size > limit:
            _refuse(path, errno.EFBIG, f"is {info.st_size:,} bytes; a {what} has at most {limit:,}")
        chunks, size = [], 0
        while size <= limit:
            chunk = os.read(fd, min(1 << 16, limit + 1 - size))
            if not chunk:
                break
            chunks.append(chunk)
            size += len(chunk)
        if size > limit:
            _refuse(path, errno.EFBIG, f"grew past {limit:,} bytes while it was read; a {what} has at most {limit:,}")
        return b"".join(chunks)
    finally:
        os.close(fd)


# --------------------------------------------------------------------------
# Writing
# --------------------------------------------------------------------------


def check_outputs(paths, inputs=()):
    """The real paths to write for ``paths`` (symlinks resolved); OSError for the first that cannot be.

    An output that is one of ``inputs`` (the lesson file being exported, say), by any name (a symlink,
    ``..``, a hard link), is refused.  Call it before slow work, so that a bad output fails before a
    frame is rendered.
    """
    targets = []
    seen: dict[str, str] = {}  # normcase(real path) -> the path as given
    for path in paths:
        path = os.fspath(path)
        target = os.path.realpath(path)
        key = os.path.normcase(target)
        if key in seen:
            same = "is named twice" if seen[key] == path else f"is the same file as {seen[key]}"
            _refuse(path, errno.EINVAL, f"it {same}; every output must be a different file")
        seen[key] = path
        folder = os.path.dirname(target)
        if not os.path.isdir(folder):
            _refuse(path, errno.ENOENT, f"the folder {folder} does not exist")
        if not os.access(folder, os.W_OK):
            _refuse(path, errno.EACCES, f"the folder {folder} is not writable")
        try:
            info = os.stat(target)
        except FileNotFoundError:
            info = None
        if info is not None:
            _check_kind(path, info)
            _check_not_input(path, target, inputs)
        targets.append(target)
    return targets


def _check_not_input(path, target, inputs):
    """OSError if the existing file ``target`` (for ``path``) is one of ``inputs``."""
    for source in inputs:
        try:
            same = os.path.samefile(target, source)
        except OSError:
            continue  # an input that is gone cannot be overwritten
        if same:
            _refuse(
                path,
                errno.EINVAL,
                f"would overwrite {os.fspath(source)}, an input of this command; choose another name",
            )


def _pid_running(pid):
    if pid == os.getpid():
        return True
    try:
        os.kill(pid, 0)  # signal 0: only asks whether the process exists
    except (ProcessLookupError, OverflowError, ValueError):  # gone, or no PID at all (a crafted name)
        return False
    except OSError:  # PermissionError: it runs as another user
        return True
    return True


def remove_stale_temporaries(folder):
    """Remove the temporary files that a killed writer left in ``folder``; how many were removed."""
    removed = 0
    try:
        names = os.listdir(folder)
    except OSError:
        return 0
    for name in names:
        match = _TEMP_NAME.match(name)
        if not match:
            continue
        path = os.path.join(folder, name)
        if sys.platform == "win32":  # os.kill(pid, 0) would end the process there
            try:
                stale = time.time() - os.stat(path).st_mtime > _STALE_SECONDS
            except OSError:
                continue
        else:
            stale = not _pid_running(int(match.group(1)))
        if stale:
            try:
                if os.path.isdir(path) and not os.path.islink(path):
                    shutil.rmtree(path)  # a FolderWriter's folder (only ours carry the prefix)
                else:
                    os.unlink(path)
                removed += 1
            except OSError:
                pass
    return removed


def _temporary_beside(target, data):
    """A temporary file in ``target``'s folder holding ``data``, with ``target``'s mode; its path."""
    folder = os.path.dirname(target)
    fd, tmp = tempfile.mkstemp(dir=folder, prefix=f"{TEMP_PREFIX}{os.getpid()}-", suffix=os.path.splitext(target)[1])
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        try:
            old = os.stat(target)
        except FileNotFoundError:
            umask = os.umask(0)
            os.umask(umask)
            os.chmod(tmp, 0o666 & ~umask)  # mkstemp makes 0600; a new file gets the usual permissions
        else:
            if sys.platform != "win32":  # Windows has only a read-only bit, which would block the rename
                os.chmod(tmp, stat.S_IMODE(old.st_mode))
            if hasattr(os, "chown") and (old.st_uid, old.st_gid) != (os.getuid(), os.getgid()):
                try:
                    os.chown(tmp, old.st_uid, old.st_gid)
                except OSError:
                    pass  # only root may give a file away; it is then ours, with the old mode
    except BaseException:
        _unlink_quietly(tmp)
        raise
    return tmp


def _backup(target):
    """A hard link to the file ``target`` is now (to restore it), or None if it does not exist."""
    if not os.path.exists(target):
        return None
    backup = os.path.join(os.path.dirname(target), f"{TEMP_PREFIX}{os.getpid()}-old-{secrets.token_hex(8)}")
    try:
        if sys.platform == "win32":  # a link keeps the old mtime, which Windows' stale test reads
            raise OSError(errno.EPERM, "copy instead")
        os.link(target, backup)  # fails rather than overwrite if the name is taken
    except OSError:  # no hard links here (FAT, some network drives): copy it instead
        with open(target, "rb") as f:
            data = f.read()
        _unlink_quietly(backup)
        backup = _temporary_beside(target, data)
    return backup


def _unlink_quietly(path):
    try:
        os.unlink(path)
    except OSError:
        pass


def _sync_folder(folder):
    if sys.platform == "win32":
        return
    try:
        fd = os.open(folder, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


def write_files(outputs, inputs=()):
    """Write every ``(path, bytes)`` of ``outputs``, all or nothing; the paths written.

    Raises OSError (with the path as ``filename``) and then no target has changed; an output that is
    one of ``inputs`` is refused (see :func:`check_outputs`).
    """
    outputs = [(os.fspath(path), data) for path, data in outputs]
    paths = [path for path, _ in outputs]
    targets = check_outputs(paths, inputs)
    for folder in {os.path.dirname(t) for t in targets}:
        remove_stale_temporaries(folder)
    temporaries: list[str] = []
    try:
        for (path, data), target in zip(outputs, targets):
            try:
                temporaries.append(_temporary_beside(target, data))
            except OSError as exc:
                raise OSError(exc.errno, exc.strerror, path) from None
        _replace_all(paths, targets, temporaries)
    finally:
        for path in temporaries:
            if os.path.lexists(path):
                _unlink_quietly(path)
    return paths


def _replace_all(paths, targets, temporaries):
    """Rename each temporary over its target; if one fails, the targets replaced get their old files back."""
    backups, done = [], []
    try:
        if len(paths) > 1:  # one file is replaced atomically; several need the old ones to undo
            for target in targets:
                backups.append(_backup(target))  # one by one: a Ctrl+C here leaves none behind
        for path, target, tmp in zip(paths, targets, temporaries):
            try:
                os.replace(tmp, target)
            except OSError as exc:
                raise OSError(exc.errno, exc.strerror, path) from None
            done.append(target)
        for folder in {os.path.dirname(t) for t in targets}:
            _sync_folder(folder)
    except BaseException as exc:
        kept = []
        for target, backup in zip(done, backups):  # undo: put the old files back, remove the new ones
            if backup is None:
                _unlink_quietly(target)
                continue
            try:
                os.replace(backup, target)
            except OSError:
                kept.append((target, backup))  # never delete the only copy of the old file
        if kept:
            backups = [b for b in backups if b not in {k for _, k in kept}]
            where = "; ".join(f"the old {t} is kept as {k}" for t, k in kept)
            code = exc.errno if isinstance(exc, OSError) else errno.EIO
            why = exc.strerror if isinstance(exc, OSError) and exc.strerror else str(exc) or type(exc).__name__
            raise OSError(code, f"{why}, and it could not be undone: {where}", getattr(exc, "filename", None)) from None
        raise
    finally:
        for backup in backups:
            if backup and os.path.lexists(backup):
                _unlink_quietly(backup)


class FolderWriter:
    """Files written into ``folder`` one at a time as they are made, all or nothing at the end.

    ``with FolderWriter(folder, inputs) as out: out.add(name, data) ...`` then ``out.commit()``;
    leaving the ``with`` without a commit (an error, Ctrl+C) leaves the folder as it was.  Only
    one file's bytes are held at a time, so memory stays flat with the number of files.

    * A folder that does not exist yet is made as a temporary folder beside it (``TEMP_PREFIX``...),
      the files go straight into it, and :meth:`commit` renames it to ``folder``.
    * Into a folder that exists, each file goes to a temporary file beside its target, and
      :meth:`commit` renames them all over their targets (undone if one fails), as :func:`write_files`.

    ``name`` is a plain file name (no folder part, not ``.`` or ``..``); a file that is one of
    ``inputs`` is never written (OSError).
    """

    def __init__(self, folder, inputs=()):
        self.given = os.fspath(folder)
        self.folder = os.path.abspath(self.given)
        self.inputs = [os.fspath(path) for path in inputs]
        self.temporary_folder = None  # the folder being filled, when ``folder`` is new
        self.paths: list[str] = []  # as given: folder/name
        self._targets: list[str] = []
        self._temporaries: list[str] = []
        self.committed = False

    def __enter__(self):
        if os.path.exists(self.folder) and not os.path.isdir(self.folder):
            _refuse(self.given, errno.ENOTDIR, "exists and is not a folder")
        parent = os.path.dirname(self.folder)
        if not os.path.isdir(self.folder):
            if not os.path.isdir(parent):
                _refuse(self.given, errno.ENOENT, f"the folder {parent} does not exist")
            remove_stale_temporaries(parent)
            name = os.path.basename(self.folder)[:40]
            try:
                self.temporary_folder = tempfile.mkdtemp(dir=parent, prefix=f"{TEMP_PREFIX}{os.getpid()}-{name}-")
            except OSError as exc:  # named as the user gave it, not as the temporary folder it would have been
                _refuse(self.given, exc.errno or errno.EACCES, f"no folder can be made in {parent} ({exc.strerror})")
            umask = os.umask(0)
            os.umask(umask)
            os.chmod(self.temporary_folder, 0o777 & ~umask)  # mkdtemp makes 0700; the folder gets the usual mode
        else:
            remove_stale_temporaries(self.folder)
        return self

    def add(self, name, data: bytes):
        """Write the file ``folder/name`` (to its temporary place until :meth:`commit`)."""
        if name in ("", ".", "..") or os.path.basename(name) != name or "/" in name or "\\" in name:
            raise ValueError(f"{name!r} is not a plain file name")
        path = os.path.join(self.given, name)
        if self.temporary_folder is not None:
            target = os.path.join(self.folder, name)
            if target in self._targets:
                _refuse(path, errno.EINVAL, "is named twice; every output must be a different file")
            tmp = os.path.join(self.temporary_folder, name)
            with open(tmp, "xb") as f:
                f.write(data)
                f.flush()
                os.fsync(f.fileno())
        else:
            (target,) = check_outputs([path], self.inputs)
            if os.path.normcase(target) in map(os.path.normcase, self._targets):
                _refuse(path, errno.EINVAL, "is named twice; every output must be a different file")
            try:
                tmp = _temporary_beside(target, data)
            except OSError as exc:
                raise OSError(exc.errno, exc.strerror, path) from None
        self.paths.append(path)
        self._targets.append(target)
        self._temporaries.append(tmp)
        return path

    def commit(self):
        """Put every file in its place; the paths written (as given)."""
        if self.temporary_folder is not None:
            _sync_folder(self.temporary_folder)
            if os.path.lexists(self.folder):  # made meanwhile: never merged into, never replaced
                _refuse(self.given, errno.EEXIST, "was made by someone else while the files were written")
            os.rename(self.temporary_folder, self.folder)
            _sync_folder(os.path.dirname(self.folder))
            self.temporary_folder = None
        else:
            _replace_all(self.paths, self._targets, self._temporaries)
        self.committed = True
        return list(self.paths)

    def __exit__(self, *exc):
        if self.temporary_folder is not None:
            shutil.rmtree(self.temporary_folder, ignore_errors=True)
        for tmp in self._temporaries:
            if not self.committed and os.path.lexists(tmp):
                _unlink_quietly(tmp)
        return False


def write_atomically(path, data: bytes):
    """Write ``data`` to ``path`` (see :func:`write_files`): never half a file, never a lost one."""
    write_files([(path, data)])
