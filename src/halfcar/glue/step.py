"""A pipeline step as ``make`` and ``halfcar run`` run it: Snakemake's messages as they come, and one line of our own
when the step fails or is interrupted.

:func:`run` starts a command (Snakemake) and relays its standard error, through a pseudo-terminal when ours is one (so
Snakemake still colours its lines). On Ctrl-C the terminal interrupts Snakemake and its jobs, which stop and clean up as
usual (finished outputs stay, unfinished ones are removed); what they print from then on (each interrupted job's error
block, Snakemake's summary) is dropped, and one line says what happened instead. A step that fails keeps Snakemake's
messages, except that a last line of ours (``halfcar: <file>: <key> = <value>: ...``, the start-up check's) becomes
the step's message.

Under ``make`` the Makefile names a status file (:data:`STATUS_VARIABLE`): the step writes its exit status and message
there instead of printing the message, and ``make`` stops with that message as its only line (the Makefile explains
why: make would add a line of its own to a failing command's).

``python -m halfcar.glue.step COMMAND...`` runs one step (``make`` runs Snakemake so).
"""

from __future__ import annotations

import io
import os
import signal
import subprocess
import sys
from collections.abc import Sequence
from . import INTERRUPTED

# (What a no-op `make` pays for this module is its imports: no dataclasses, pathlib or typing here, 40 ms of them.)

STATUS_VARIABLE = "HALFCAR_MAKE_STATUS"
OURS = b"halfcar: "
# Snakemake's first line, naming the profile make passes anyway.
DROPPED = (b"Using workflow specific profile", b"Using profile")
INTERRUPT_MESSAGE = ("halfcar: interrupted: the jobs that finished are kept and the unfinished ones removed; building "
                     "again goes on from there")


class Outcome:
    """How a step ended: its exit ``code`` and ``message`` (one line, empty when it succeeded or said nothing more;
    an interrupted step has said its line already)."""

    def __init__(self, code: int, message: str = "", interrupted: bool = False):
        self.code, self.message, self.interrupted = code, message, interrupted


class Relay:
    """Copies a stream line by line to ``out``, holding back a line of ours until another follows: the last one of a
    failed step is its message, not printed twice."""

    def __init__(self, out: io.BufferedIOBase):
        self.out, self.pending, self.held = out, b"", None

    def feed(self, chunk: bytes) -> None:
        *lines, self.pending = (self.pending + chunk).split(b"\n")
        for line in lines:
            self._line(line + b"\n")
        self.out.flush()

    def _line(self, line: bytes) -> None:
        if self.held is not None:
            self.out.write(self.held)
            self.held = None
        if line.startswith(DROPPED):
            return
        if line.startswith(OURS) and not line.startswith(OURS + b"warning"):
            self.held = line
        else:
            self.out.write(line)

    def close(self) -> bytes | None:
        """End of the stream: the line held back, if any (not yet written)."""
        if self.pending:
            self._line(self.pending)
            self.pending = b""
        held, self.held = self.held, None
        self.out.flush()
        return held


def _stream_pair() -> tuple[int, int]:
    """(read end, write end) for the command's stderr: a pseudo-terminal when ours is a terminal, else a pipe."""
    if not sys.stderr.isatty():
        return os.pipe()
    import pty
    import termios

    reader, writer = pty.openpty()
    attrs = termios.tcgetattr(writer)
    attrs[1] &= ~termios.OPOST  # the bytes as written: no "\n" to "\r\n" on the way
    termios.tcsetattr(writer, termios.TCSANOW, attrs)
    return reader, writer


def run(command: Sequence[str], cwd: str | os.PathLike | None = None, env: dict | None = None) -> Outcome:
    """Run ``command`` with its standard error relayed (see the module); its stdin and stdout are ours.

    Ctrl-C (SIGINT, SIGHUP) reaches the command from the terminal, as it reaches this process: here it only stops the
    relay. SIGTERM sent to this process alone is passed on to the command.
    """
    reader, writer = _stream_pair()
    proc = subprocess.Popen(list(command), cwd=cwd, env=env, stderr=writer)
    os.close(writer)
    signals: list[int] = []

    def on_signal(signum, frame):
        signals.append(signum)
        if signum == signal.SIGTERM:
            proc.send_signal(signal.SIGTERM)

    previous = {s: signal.signal(s, on_signal) for s in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP)}
    relay = Relay(sys.stderr.buffer)
    try:
        while True:
            try:
                chunk = os.read(reader, 1 << 16)
            except OSError:  # the pseudo-terminal's other end closed: the command and its jobs are done
                break
            if not chunk:
                break
            if not signals:
                relay.feed(chunk)
            elif relay is not None:  # said once, while the jobs are still being stopped
                relay = None
                print(INTERRUPT_MESSAGE, file=sys.stderr, flush=True)
        code = proc.wait()
    finally:
        os.close(reader)
        for s, handler in previous.items():
            signal.signal(s, handler)
    if signals:
        if relay is not None:
            print(INTERRUPT_MESSAGE, file=sys.stderr, flush=True)
        return Outcome(INTERRUPTED, interrupted=True)
    held = relay.close()
    if code == 0:
        if held:
            sys.stderr.buffer.write(held)
        return Outcome(0)
    if held:
        return Outcome(code, held.decode(errors="replace").strip())
    return Outcome(code, f"halfcar: {program(command)} stopped (exit status {code}): its messages above say why")


def program(command: Sequence[str]) -> str:
    """What a command runs, as a message names it: ``snakemake`` for ``.venv/bin/snakemake ...`` and for
    ``python -m snakemake ...``."""
    if len(command) > 2 and command[1] == "-m":
        return command[2]
    return os.path.basename(command[0])


def report(outcome: Outcome, status_file: str | None = None) -> int:
    """Say how a step ended and return its exit status: the message on stderr, or, under ``make`` (``status_file``), the
    status and message into that file for make to show. An interrupted step has spoken for itself, and make, interrupted
    too, stops without reading the file."""
    if status_file and not outcome.interrupted:
        write_status(status_file, outcome.code, outcome.message)
    elif outcome.message:
        print(outcome.message, file=sys.stderr)
    return outcome.code


def write_status(path: str | os.PathLike, code: int, message: str) -> None:
    """``<code> <message>`` on one line, as the Makefile's ``step_result`` reads it."""
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    with open(path, "w") as fh:
        fh.write(f"{code} {' '.join(message.split())}\n")


def main(argv: Sequence[str] | None = None) -> int:
    """``python -m halfcar.glue.step COMMAND...``: run one step; under make, its status goes to the status file."""
    command = list(sys.argv[1:] if argv is None else argv)
    if not command:
        print("usage: python -m halfcar.glue.step COMMAND [ARG...]", file=sys.stderr)
        return 2
    return report(run(command), os.environ.get(STATUS_VARIABLE))


if __name__ == "__main__":
    sys.exit(main())
