"""Crash-safe run folders (``grouser run -o DIR``; grouser issue 17).

A run's files (result.h5, channels.csv, summary.json) are written into a staging folder beside
DIR, named ``.grouser-run-<pid>-<random>``, and only once all three are complete does the staging
folder take DIR's place: in one atomic exchange where Linux offers it (renameat2 with
RENAME_EXCHANGE), else by renaming DIR aside and the staging folder in. A reader, or a run killed
at any instant (``kill -9``), therefore sees either the old run's files or the new run's, never a
mix. Files in DIR that the run does not write (a plot, notes) are hard-linked into the new folder
first, so nothing of the user's is lost in the exchange.

Leftovers of killed runs (staging folders whose process is gone, and the hidden temporary files of
older grouser versions inside DIR) are removed at the next run into the same parent; an old DIR
set aside by a run killed between its two renames is put back.

``check_out_dir`` finds ``-o`` problems before a run starts: DIR exists and is not a folder, a
path under a file (``/dev/null/run``), a parent that is not writable, or DIR the current folder.
"""
from __future__ import annotations

import ctypes
import os
import re
import shutil
import uuid
from pathlib import Path

from ..errors import SpecError

PREFIX = ".grouser-run-"
_STAGE = re.compile(re.escape(PREFIX) + r"(\d+)-(old-)?([0-9a-f]{8})(?:-(.*))?$")
# Hidden temporary files of results/io.atomic_path, left inside DIR by runs killed mid-write.
_OLD_TMP = re.compile(r"^\.(result|channels|summary)\.[0-9a-f]{8}\.tmp\.(h5|csv|json)$")
RUN_FILES = ("result.h5", "channels.csv", "summary.json")


def check_out_dir(directory, option: str = "-o") -> Path:
    """DIR as an absolute path, after checking that a run can be written there; raises
    SpecError(option, DIR, ...) otherwise. Creates DIR's missing parents."""
    d = Path(os.path.abspath(directory))
    if d.exists() and not d.is_dir():
        raise SpecError(option, str(directory), "exists and is not a folder; name a folder for the run's files")
    cwd = Path.cwd().resolve()
    if d.exists() and (d.resolve() == cwd or d.resolve() in cwd.parents):
        raise SpecError(option, str(directory), "is the current folder (or one above it); name a folder "
                                                "for the run, e.g. out/run1")
    anc = d.parent
    while not anc.exists():
        anc = anc.parent
    if not anc.is_dir():
        raise SpecError(option, str(directory), f"lies under {anc}, which is not a folder")
    if not os.access(anc, os.W_OK | os.X_OK):
        raise SpecError(option, str(directory), f"{anc} is not writable")
    try:
        d.parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise SpecError(option, str(directory), f"cannot create {d.parent}: {exc.strerror or exc}") from None
    if not os.access(d.parent, os.W_OK | os.X_OK):
        raise SpecError(option, str(directory), f"{d.parent} is not writable")
    return d


def _alive(pid: int) -> bool:
    if pid == os.getpid():
        return True
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def clean_leftovers(directory) -> list[Path]:
    """Remove what killed runs left beside and inside DIR; returns what was removed or restored."""
    d = Path(directory)
    done = []
    parent = d.parent
    if parent.is_dir():
        for p in parent.iterdir():
            m = _STAGE.match(p.name)
            if not m or not p.is_dir() or _alive(int(m.group(1))):
                continue
            if p.is_symlink():
                p.unlink()
                done.append(p)
                continue
            target = parent / m.group(4) if m.group(2) and m.group(4) else None
            if target is not None and not target.exists():
                os.rename(p, target)      # set aside, never replaced: put it back
            else:
                shutil.rmtree(p, ignore_errors=True)
            done.append(p)
    if d.is_dir():
        for p in d.iterdir():
            if _OLD_TMP.match(p.name) and p.is_file():
                p.unlink(missing_ok=True)
                done.append(p)
    return done


def _exchange(a: Path, b: Path) -> bool:
    """Swap two paths atomically (Linux renameat2 RENAME_EXCHANGE); False where unsupported."""
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        fn = libc.renameat2
    except (OSError, AttributeError):
        return False
    at_fdcwd, rename_exchange = -100, 2
    rc = fn(at_fdcwd, os.fsencode(a), at_fdcwd, os.fsencode(b), rename_exchange)
    return rc == 0


def _carry_extras(old: Path, new: Path) -> None:
    # Hard links: the user's other files stay in the old folder until the exchange, and appear in
    # the new one without being copied.
    for p in old.iterdir():
        if p.name in RUN_FILES or _OLD_TMP.match(p.name) or (new / p.name).exists():
            continue
        if p.is_dir() and not p.is_symlink():
            shutil.copytree(p, new / p.name, symlinks=True, copy_function=_link_or_copy)
        else:
            _link_or_copy(p, new / p.name)


def _link_or_copy(src, dst):
    try:
        os.link(src, dst, follow_symlinks=False)
    except OSError:
        shutil.copy2(src, dst, follow_symlinks=False)
    return dst


def write_run_dir(result, directory, writer=None) -> dict[str, Path]:
    """Write the run folder DIR crash-safely (module docstring); returns the files by kind.
    ``writer(result, folder)`` writes the files (default results.io.write_run_dir)."""
    from .io import write_run_dir as write_files

    writer = writer or write_files
    d = Path(os.path.abspath(directory))
    d.parent.mkdir(parents=True, exist_ok=True)
    clean_leftovers(d)
    tag = f"{os.getpid()}-{uuid.uuid4().hex[:8]}"
    stage = d.parent / f"{PREFIX}{tag}"
    stage.mkdir()
    try:
        paths = writer(result, stage)
        if d.is_dir():
            _carry_extras(d, stage)
            if _exchange(stage, d):
                # stage now holds the old folder (or the old symlink, when DIR was one).
                stage.unlink() if stage.is_symlink() else shutil.rmtree(stage, ignore_errors=True)
            else:
                aside = d.parent / f"{PREFIX}{os.getpid()}-old-{uuid.uuid4().hex[:8]}-{d.name}"
                os.rename(d, aside)
                os.rename(stage, d)
                shutil.rmtree(aside, ignore_errors=True)
        else:
            os.rename(stage, d)
    finally:
        if stage.exists():
            shutil.rmtree(stage, ignore_errors=True)
    return {kind: d / Path(p).name for kind, p in paths.items()}
