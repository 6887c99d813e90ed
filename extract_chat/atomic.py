"""Write a file so that a crash never leaves half of it: temp file, fsync, rename.

One helper for every file people keep (templates, scenes, datasets, the embedding
cache). The temporary file sits in the target's folder (a rename across file systems is
not atomic); the result gets the mode of the file it replaces, or the usual mode for a
new file (mkstemp's private 0600 would surprise people).
"""

from __future__ import annotations

import os
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import IO


@contextmanager
def atomic_open(path: str | os.PathLike, mode: str = "w") -> Iterator[IO]:
    """Open `path` for writing; it is replaced only when the block ends without error.

    `mode` is "w" (UTF-8 text) or "wb". Raises OSError (the caller words the message)."""
    path = Path(path)
    folder = path.parent if str(path.parent) else Path(".")
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=folder)
    try:
        with os.fdopen(fd, mode, **({} if "b" in mode else {"encoding": "utf-8"})) as f:
            yield f
            f.flush()
            os.fsync(f.fileno())
        if path.exists():
            os.chmod(tmp, path.stat().st_mode & 0o777)
        else:
            umask = os.umask(0)
            os.umask(umask)
            os.chmod(tmp, 0o666 & ~umask)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
