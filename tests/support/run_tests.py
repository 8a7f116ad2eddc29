"""``make test``: the whole suite in two pytest processes side by side, one per core.

The tests that read the session's pipeline build (marker ``shared_build``, set by tests/conftest.py for
every test using the ``built_project`` fixture) run in one process, so the build is made once; every other
test runs in the second. Their lines are shown as they come, each with its part's name; each part ends
with pytest's ``--durations`` table, and the exit status is the first failing part's (0 when both pass).
Arguments are passed to both, for example ``python tests/support/run_tests.py -x``.
"""

from __future__ import annotations

import os
import subprocess
import sys
import threading
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
PARTS = {"build": "shared_build", "other": "not shared_build"}


def run(argv: list[str]) -> int:
    started = time.perf_counter()
    procs, threads = {}, []
    lock = threading.Lock()

    def relay(name: str, stream) -> None:
        for line in stream:
            with lock:
                sys.stdout.write(f"[{name}] {line}")
                sys.stdout.flush()

    for name, expression in PARTS.items():
        cmd = [sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", "--durations=15", "-m", expression, *argv]
        procs[name] = subprocess.Popen(cmd, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                                       bufsize=1, env={**os.environ, "PYTHONUNBUFFERED": "1"})
        threads.append(threading.Thread(target=relay, args=(name, procs[name].stdout), daemon=True))
        threads[-1].start()
    codes = {name: proc.wait() for name, proc in procs.items()}
    for thread in threads:
        thread.join()
    # pytest exits 5 when a part selects no test (a -k that matches only the other part's tests)
    failed = [name for name, code in codes.items() if code not in (0, 5)]
    print(f"make test: parts {', '.join(f'{n} (exit {c})' for n, c in codes.items())}; "
          f"{time.perf_counter() - started:.0f} s wall; {'FAILED: ' + ', '.join(failed) if failed else 'all passed'}")
    if all(code == 5 for code in codes.values()):
        return 5
    return next((codes[name] for name in failed), 0)


if __name__ == "__main__":
    sys.exit(run(sys.argv[1:]))
