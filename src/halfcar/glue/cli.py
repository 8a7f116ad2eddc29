"""The ``halfcar`` command line: look up the systems, criteria and evaluation modes, evaluate one system,
check a data file, and build a named run of the pipeline.

Installed as the console script ``halfcar`` (``.venv/bin/halfcar``) and as ``python -m halfcar``.
Bad input (a data file, an option, a system id) ends in one message on stderr and exit status 1, without a
traceback; numbers follow the project's units (SI, accelerations in g, frequencies in Hz or rad/s as named).
"""

from __future__ import annotations

import os
import sys
from pathlib import Path
from typing import Any, Sequence

import click

from ..model.params import InputError, did_you_mean, read_yaml_document
from . import INTERRUPTED
from .step import STATUS_VARIABLE, write_status

# The checkout this package belongs to (src/halfcar/glue/cli.py -> the project folder).
CHECKOUT = Path(__file__).resolve().parents[3]


def project_folder() -> Path:
    """The project the command works on: the current folder if it holds the pipeline (a Snakefile and
    data/paper/), as when you follow the README, else the checkout this package belongs to."""
    here = Path.cwd().resolve()
    return here if (here / "Snakefile").is_file() and (here / "data" / "paper").is_dir() else CHECKOUT


def paper_file(name: str):
    """The default of a data file option: the project's ``data/paper/<name>`` (looked up when the command runs)."""
    return lambda: str(project_folder() / "data" / "paper" / name)


# As the Makefile exports them: reproducible bytes, no GUI backend, one BLAS thread per job.
RUN_ENV = {"SOURCE_DATE_EPOCH": "1700000000", "PYTHONHASHSEED": "0", "MPLBACKEND": "Agg", "OPENBLAS_NUM_THREADS": "1",
           "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}
KINDS = ("vehicle", "road", "weights", "bump", "study")


class Group(click.Group):
    """Every error a user can cause, a bad option as much as a bad file, is one line on stderr and exit status 1; under
    make the line goes to make's status file instead, for make to show (:mod:`halfcar.glue.step`)."""

    def main(self, args: Sequence[str] | None = None, prog_name: str | None = None, complete_var: str | None = None,
             standalone_mode: bool = True, **extra: Any):
        message = ""
        try:
            code = super().main(args, prog_name or "halfcar", complete_var, standalone_mode=False, **extra)
        except InputError as exc:
            message, code = f"halfcar: {exc}", 1
        except StepFailed as exc:  # Snakemake's own messages are above; an interrupted run has said its line
            message, code = exc.outcome.message, exc.outcome.code
        except Refused as exc:
            message, code = exc.message, 1
        except click.ClickException as exc:
            where = exc.ctx.command_path if getattr(exc, "ctx", None) is not None else "halfcar"
            hint = f" (see: {where} --help)" if isinstance(exc, click.UsageError) else ""
            message, code = f"{where}: {exc.format_message()}{hint}", 1
        except click.Abort:
            message, code = "halfcar: aborted", 1
        code = code if isinstance(code, int) else 0
        if os.environ.get(STATUS_VARIABLE) and code != INTERRUPTED:
            write_status(os.environ[STATUS_VARIABLE], code, message)
        elif message:
            click.echo(message, err=True)
        if standalone_mode:
            sys.exit(code)
        return code


def _table(rows: list[dict], columns: Sequence[str]) -> str:
    """A plain text table, columns padded to their widths (the last one unpadded)."""
    cells = [[str(c) for c in columns]] + [[_cell(r[c]) for c in columns] for r in rows]
    widths = [max(len(row[i]) for row in cells) for i in range(len(columns))]
    lines = ["  ".join(v.ljust(w) for v, w in zip(row, widths)).rstrip() for row in cells]
    lines.insert(1, "  ".join("-" * w for w in widths))
    return "\n".join(lines)


def _cell(value: Any) -> str:
    if isinstance(value, float):
        return f"{value:.4g}"
    if isinstance(value, bool):
        return "yes" if value else "no"
    return str(value)


def _data_file():
    return click.Path(exists=True, dir_okay=False, path_type=Path)


@click.group(name="halfcar", cls=Group, context_settings={"help_option_names": ["-h", "--help"], "max_content_width": 100})
@click.version_option(package_name="halfcar", prog_name="halfcar")
def cli():
    """halfcar: the half-car models, LQR preview designs and road PSDs of "Preview Control of Slow-active
    Suspension Systems".

    Units: SI (m, s, kg, N); RMS of tyre and suspension deflections in m, of the human perceived acceleration
    (HPA) in g (9.81 m/s^2); speeds in m/s, preview times in s.

    \b
    Examples:
      halfcar systems
      halfcar evaluate sa_ic_cr_la --speed 20 --mode exact --preview 0.2
      halfcar check my_car.yaml
      halfcar run my_car.yaml --name my_car
    """


@cli.command(short_help="The systems: id, label, plant, wheelbase and look-ahead preview; what each part of a label means.")
def systems():
    """The systems table: id, label, plant, wheelbase preview (none, pade: the paper's Padé delay model, exact: the
    exact delay L / v) and look-ahead preview (over t_p ahead of the front wheel); then what each part of a label
    (SA+IC+Cr+LA) stands for. Either the id or the label names a system (halfcar evaluate SA+IC)."""
    from ..model.systems import LABEL_PARTS, label_parts, load_systems

    table = load_systems()
    rows = [{"id": s.id, "label": s.label, "plant": s.plant,
             "wheelbase": s.wheelbase if s.pade_order is None else f"{s.wheelbase} (order {s.pade_order})",
             "look-ahead": s.look_ahead} for s in table.values()]
    click.echo(_table(rows, ["id", "label", "plant", "wheelbase", "look-ahead"]))
    used = {part for s in table.values() for part in label_parts(s)}
    parts = [{"part": part, "meaning": meaning} for part, meaning in LABEL_PARTS.items() if part in used]
    click.echo("\nThe parts of a label:\n" + _table(parts, ["part", "meaning"]))


@cli.command(short_help="The paper's criteria, and apart from them the metrics beyond the paper: name, meaning, unit.")
def criteria():
    """The paper's performance criteria (section 3.1, Table 5), which its statements and the claims ledger read;
    then, apart, the metrics the tables report beyond the paper (WK: ISO 2631-1's weighted seat acceleration).
    Name, meaning and the unit of the RMS."""
    from ..model.criteria import CRITERIA, METRIC_TABLE

    row = lambda c: {"name": c.name, "meaning": c.label, "unit": c.unit}  # noqa: E731
    click.echo("The paper's criteria (the claims read these):\n"
               + _table([row(c) for c in METRIC_TABLE if c.name in CRITERIA], ["name", "meaning", "unit"]))
    click.echo("\nBeyond the paper (reported in the tables, read by no claim):\n"
               + _table([row(c) for c in METRIC_TABLE if c.name not in CRITERIA], ["name", "meaning", "unit"]))


@cli.command(short_help="The evaluation modes paper, pade, exact and their roads.")
def modes():
    """The evaluation modes (paper, pade, exact) and the road each evaluates the systems on. The passive reference
    of every mode is on a correlated road (that is what reproduces Table 5)."""
    from ..analysis.evaluation import MODE_MEANINGS

    import textwrap

    width = max(map(len, MODE_MEANINGS)) + 2
    click.echo("mode".ljust(width) + "road")
    for mode, text in MODE_MEANINGS.items():
        click.echo(textwrap.fill(text, 100, initial_indent=mode.ljust(width), subsequent_indent=" " * width))


def _system(name: str):
    """The system called ``name`` (an id or a label, ``sa_ic`` or ``SA+IC``); an unknown one is an InputError with
    the closest id or label."""
    from ..model.systems import by_name, load_systems

    table = load_systems()
    found = by_name(name, table)
    if found is None:
        names = [n for s in table.values() for n in (s.id, s.label)]
        raise InputError("SYSTEM", "system", name, f"unknown system;{did_you_mean(name, names)} "
                         f"known are {list(table)}, or their labels (halfcar systems lists them)")
    return found


def _csv_target(ctx, param, value: Path | None) -> Path | None:
    """``--csv FILE`` must be in an existing folder: the command writes one file and creates no folder."""
    if value is not None and not value.parent.is_dir():
        raise click.BadParameter(f"the folder {str(value.parent)!r} does not exist (halfcar writes no folder: make it first)")
    return value


def _warn(message: str) -> None:
    click.echo(f"halfcar: warning: {message}", err=True)


@cli.command(short_help="RMS of one or more systems (m, g) and their improvement over passive (%, positive is better).")
@click.argument("systems", nargs=-1, required=True, metavar="SYSTEM...")
@click.option("--speed", type=float, default=20.0, show_default=True, metavar="V",
              help="vehicle speed, m/s (the paper evaluates 5-30 m/s; outside, a warning says why it is doubtful)")
@click.option("--mode", type=click.Choice(["paper", "pade", "exact"]), default="exact", show_default=True,
              help="evaluation mode: the road the system and the passive reference are on (halfcar modes)")
@click.option("--preview", type=float, default=0.2, show_default=True, metavar="T",
              help="look-ahead preview time t_p, s (used by look-ahead systems only)")
@click.option("--vehicle", type=_data_file(), default=paper_file("vehicle.yaml"), show_default="data/paper/vehicle.yaml",
              help="vehicle file, data/paper/vehicle.yaml keys (SI units)")
@click.option("--road", type=_data_file(), default=paper_file("road.yaml"), show_default="data/paper/road.yaml",
              help="road file: alpha (1/m) and sigma2 (m^2), iso8608_class (A-H) or Gd_n0 (m^3)")
@click.option("--weights", type=_data_file(), default=paper_file("weights.yaml"), show_default="data/paper/weights.yaml",
              help="LQR weights file, data/paper/weights.yaml keys")
@click.option("--csv", "csv_path", type=click.Path(dir_okay=False, path_type=Path), metavar="FILE", callback=_csv_target,
              help="also write the table to FILE (CSV, one row per system and criterion), in an existing folder")
def evaluate(systems, speed, mode, preview, vehicle, road, weights, csv_path):
    """RMS of each SYSTEM (an id or a label of `halfcar systems`: sa_ic or SA+IC) over 0.1-30 Hz at --speed on the
    road of --mode, and its improvement over the passive car in the same mode, in % (positive is better: the RMS
    is lower than the passive car's). Table per system: criterion, value, unit, improvement_pct."""
    from ..model.case import Case
    from ..model.criteria import TABLE
    from ..analysis.evaluation import evaluate as evaluate_system, improvement_pct
    from ..model.params import ComputationError, check_preview_time, speed_caveat

    rows_of = [_system(name) for name in systems]
    check_preview_time(preview, "--preview")
    case = Case.from_files(vehicle, road, weights)
    point = case.at(speed, "--speed")
    caveat = speed_caveat(point.speed, case.vehicle.wheelbase)
    if caveat:
        _warn(f"--speed {speed:g} m/s is {caveat}")
    out = []
    try:
        passive = evaluate_system("passive", point, 0.0, (mode,))[mode].rms
        for sys_row in dict.fromkeys(rows_of):
            rms = evaluate_system(sys_row, point, preview, (mode,))[mode].rms
            gain = improvement_pct(rms, passive)
            out.append((sys_row, [{"criterion": c.name, "value": rms[c.name], "unit": c.unit, "improvement_pct": gain[c.name]}
                                  for c in TABLE]))
    except ComputationError as exc:  # a car or weights with no usable design: bad input, not a bug
        raise click.ClickException(f"{exc} (vehicle {vehicle}, weights {weights})") from None
    for i, (sys_row, rows) in enumerate(out):
        tp = f", t_p = {preview:g} s" if sys_row.look_ahead else ""
        click.echo(("\n" if i else "") + f"{sys_row.id} ({sys_row.label}) at {speed:g} m/s{tp}, {mode} mode; RMS over "
                   f"{case.band_hz[0]:g}-{case.band_hz[1]:g} Hz, improvement over passive in the same mode (%, positive is better)")
        click.echo(_table([{**r, "improvement_pct": f"{r['improvement_pct']:+.1f}"} for r in rows],
                          ["criterion", "value", "unit", "improvement_pct"]))
    if csv_path is not None:
        import pandas as pd

        from .io import write_csv

        table = pd.concat([pd.DataFrame(rows).assign(system=sys_row.id, mode=mode, speed_m_s=speed,
                                                     preview_s=preview if sys_row.look_ahead else 0.0)
                           for sys_row, rows in out], ignore_index=True)
        write_csv(csv_path, table)
        click.echo(f"halfcar: wrote {csv_path}", err=True)


# Keys that tell a data file's kind when --kind is not given.
KIND_KEYS = {
    "vehicle": {"a", "b", "k1", "k2", "kt1", "kt2", "m", "I", "m1", "m2", "d", "c1", "c2", "omega_c_hz", "zeta_c"},
    "road": {"alpha", "sigma2", "iso8608_class", "Gd_n0"},
    "weights": {"slow_active", "fully_active"},
    "bump": {"h", "Lb", "Lb1"},
    "study": {"population", "rho_r", "chunk_size", "n_freq"},
}
# Keys of the pipeline's run settings (workflow/config.yaml), which `check` recognises to refuse: not a data file.
CONFIG_KEYS = {"run", "speeds", "preview_times", "band_hz", "bump_speed", "rho_r_candidates", "fanout", "monte_carlo"}
KIND_WORDS = {"vehicle": ("vehicle", "car"), "road": ("road",), "weights": ("weight",), "bump": ("bump",), "study": ("stud",)}


def guess_kind(path: Path, data: Any) -> str:
    """The kind of a data file: the kind whose keys it shares most, else a word in its name (``my_road.yaml``). The
    pipeline's run settings are refused: they are not a data file."""
    if hasattr(data, "keys") and len(CONFIG_KEYS & set(map(str, data.keys()))) >= 2:
        raise InputError(path, "<file>", path.name, "is the pipeline's run settings (like workflow/config.yaml), not a data "
                         f"file: halfcar check reads {', '.join(KINDS)} files; Snakemake checks the settings at every start "
                         "(.venv/bin/snakemake -n does only that, and lists the jobs)")
    if hasattr(data, "keys"):
        shared = {kind: len(KIND_KEYS[kind] & set(map(str, data.keys()))) for kind in KINDS}
        best = max(shared.values())
        if best and list(shared.values()).count(best) == 1:
            return max(shared, key=shared.get)
    name = str(path).lower()
    for kind in KINDS:
        if any(word in name for word in KIND_WORDS[kind]):
            return kind
    raise InputError(path, "<file>", path.name, f"cannot tell what kind of data file this is: give --kind, one of {list(KINDS)}")


def check_file(path: Path, kind: str | None = None) -> str:
    """Check one data file as the pipeline would; return its kind and what it holds (one line)."""
    from ..model.params import load_bump, load_road, load_vehicle, load_weights
    from ..model.models import check_passive_stable

    kind = kind or guess_kind(path, read_yaml_document(path, "data"))
    if kind == "vehicle":
        vehicle = load_vehicle(path)
        check_passive_stable(vehicle, str(path))
        return f"vehicle, m = {vehicle.m:g} kg, wheelbase {vehicle.wheelbase:g} m, passive car stable"
    if kind == "road":
        road = load_road(path)
        return f"road: {road.origin}"
    if kind == "weights":
        load_weights(path)
        return "weights of both families"
    if kind == "bump":
        bump = load_bump(path)
        return f"bump, h = {bump.h:g} m, Lb = {bump.Lb:g} m"
    import yaml

    from .studies import load_study

    root = project_folder()
    config = yaml.safe_load((root / "workflow" / "config.yaml").read_text())
    study = load_study(path, {**config, **{key: root / config[key] for key in ("vehicle", "road", "weights", "ambiguities")}})
    what = {"readings": "variants of the paper car's readings", "weights": "designs (system and weights, passive cars)"}.get(
        study["population"]["kind"], "cars around the paper's car")
    return f"study of {len(study['cars'])} {what}, {study['chunks']} chunk(s)"


@cli.command(short_help="Check a data file: ok, or one message naming file, key and value.")
@click.argument("file", type=click.Path(exists=True, dir_okay=False, path_type=Path))
@click.option("--kind", type=click.Choice(KINDS), help="what FILE is (default: guessed from its keys or its name)")
def check(file, kind):
    """Check a data file (vehicle, road, weights, bump or study) as the pipeline would: print "ok" and exit 0, or
    print the one-line message naming the file, key and value and exit 1. Units as in data/paper/*.yaml."""
    what = check_file(file, kind)
    click.echo(f"ok: {file}: {what}")


def _for_snakemake(path: Path, project: Path) -> str:
    """A data file's path as the run sees it (Snakemake runs in the project folder): relative if inside it."""
    absolute = path.resolve()
    try:
        return str(absolute.relative_to(project))
    except ValueError:
        return str(absolute)


def run_command(project: Path, vehicle: Path, name: str, road: Path | None = None, weights: Path | None = None,
                speed: float | None = None, cores: int = 2, dry_run: bool = False) -> list[str]:
    """The Snakemake command line of a named run: the target ``all`` before ``--config`` (which takes every word after
    it as key=value)."""
    config = [f"vehicle={_for_snakemake(vehicle, project)}", f"run={name}"]
    config += [f"road={_for_snakemake(road, project)}"] if road is not None else []
    config += [f"weights={_for_snakemake(weights, project)}"] if weights is not None else []
    config += [f"speed={speed:g}"] if speed is not None else []
    return [sys.executable, "-m", "snakemake", f"-c{cores}", *(["-n"] if dry_run else []),
            "all", "--config", *config]


# A named run's inputs as the user gives them: `halfcar run` takes options, `make run` variables; a refusal names the
# one typed.
RUN_WORDS = {"vehicle": ("VEHICLE", "VEHICLE"), "name": ("--name", "RUN"), "road": ("--road", "ROAD"),
             "weights": ("--weights", "WEIGHTS"), "speed": ("--speed", "SPEED")}
RUN_EXAMPLE = {False: "halfcar run my_car.yaml --name my_car", True: "make run VEHICLE=my_car.yaml RUN=my_car"}


def via_make() -> bool:
    """Whether ``make`` runs this command (the Makefile names a status file for its steps)."""
    return bool(os.environ.get(STATUS_VARIABLE))


class Refused(click.ClickException):
    """A named run refused before Snakemake starts, naming the input as the user typed it: ``make run: SPEED=0: ...``
    under make, ``halfcar run: --speed '0': ...`` otherwise."""

    def __init__(self, what: str, value: Any, allowed: str):
        make = via_make()
        word = RUN_WORDS[what][make]
        super().__init__(f"{'make' if make else 'halfcar'} run: {word}={value}: {allowed}" if make
                         else f"halfcar run: {word} {value!r}: {allowed}")


class StepFailed(click.ClickException):
    """Snakemake stopped: its messages are above, this is the one line that sums them up (see halfcar.glue.step)."""

    def __init__(self, outcome):
        super().__init__(outcome.message)
        self.outcome = outcome


def _run_file(what: str, value: str, kind: str) -> Path:
    """A data file of the run, checked as the pipeline will check it (so that a refusal names VEHICLE=, ROAD= ...)."""
    path = Path(value)
    if not path.is_file():
        raise Refused(what, value, f"no such file (a {kind} file, keys as in data/paper/{kind}.yaml)")
    try:
        check_file(path, kind)
    except InputError as exc:
        raise Refused(what, value, f"{exc.key} = {exc.value!r}: {exc.allowed}") from None
    return path


def _run_speed(value: str, vehicle: Path) -> float:
    """The run's speed (m/s), checked where a car meets a speed (:meth:`halfcar.model.case.Case.at`: the road and
    weights of the case do not enter the check)."""
    from ..model.case import Case
    from ..model.params import load_road, load_vehicle, load_weights

    paper = project_folder() / "data" / "paper"
    try:
        return Case(load_vehicle(vehicle), load_road(paper / "road.yaml"), load_weights(paper / "weights.yaml")).at(float(value)).speed
    except (ValueError, InputError):
        raise Refused("speed", value, "must be a finite number > 0 (m/s; the paper evaluates 5-30 m/s)") from None


def _run_name(value: str) -> str:
    from .settings import PAPER_RUN, RUN_NAME

    make = via_make()
    if not value:
        raise Refused("name", value, f"the run needs a name: letters, digits, - and _ (it builds into report/runs/<name>/), "
                      f"e.g. {RUN_EXAMPLE[make]}")
    if not RUN_NAME.match(value):
        raise Refused("name", value, "must be letters, digits, - and _ only (it names the folder report/runs/<name>/)")
    if value == PAPER_RUN:
        raise Refused("name", value, "is the paper replication's own run, which your car must not overwrite: give yours "
                      f"another name, e.g. {RUN_EXAMPLE[make]}")
    return value


@cli.command(short_help="Build a named run for your car into report/runs/NAME/.")
@click.argument("vehicle", required=False, default="")
@click.option("--name", default="", help="the run's name (letters, digits, - and _): it builds into report/runs/NAME/")
@click.option("--road", default="", metavar="FILE",
              help="road file: alpha (1/m) and sigma2 (m^2), iso8608_class (A-H) or Gd_n0 (m^3) [default: the paper's]")
@click.option("--weights", default="", metavar="FILE", help="LQR weights file [default: the paper's]")
@click.option("--speed", default="", metavar="V",
              help="nominal speed, m/s [default: 20]; any speed > 0, the sweeps keep their grid (the paper evaluates 5-30 m/s: "
                   "outside, a warning says why the results are doubtful)")
@click.option("--cores", type=click.IntRange(1), default=2, show_default=True, help="cores Snakemake may use")
@click.option("-n", "--dry-run", is_flag=True, help="only check the input and list the jobs the run would do")
def run(vehicle, name, road, weights, speed, cores, dry_run):
    """Build a named run of the pipeline for VEHICLE (a data/paper/vehicle.yaml-style file): its report, tables and
    figures under report/runs/NAME/, beside the paper's, which it never touches. The same as
    `make run VEHICLE=... RUN=...`; prints the report's path at the end. The inputs are checked before Snakemake starts;
    Ctrl-C stops the run with one line (the finished jobs are kept: the same command again finishes it)."""
    from . import step

    project = project_folder()
    if not (project / "Snakefile").is_file():
        raise click.ClickException(f"no Snakefile in {project}: run `halfcar run` in the project's folder")
    if not vehicle:
        raise Refused("vehicle", vehicle, f"the run needs your car: a file with the keys of data/paper/vehicle.yaml, "
                      f"e.g. {RUN_EXAMPLE[via_make()]}")
    name = _run_name(name)
    files = {"vehicle": _run_file("vehicle", vehicle, "vehicle"),
             "road": _run_file("road", road, "road") if road else None,
             "weights": _run_file("weights", weights, "weights") if weights else None}
    command = run_command(project, files["vehicle"], name, files["road"], files["weights"],
                          _run_speed(speed, files["vehicle"]) if speed else None, cores, dry_run)
    if not via_make():
        click.echo("halfcar: running " + " ".join(command[2:]), err=True)
    outcome = step.run(command, cwd=project, env={**RUN_ENV, **os.environ})
    if outcome.code != 0:
        raise StepFailed(outcome)
    if dry_run:
        return
    report = Path("report/runs") / name / "report.md"
    pdf = report.with_suffix(".pdf")
    shown = f"{report}" + (f" and {pdf}" if (project / pdf).is_file() else "")
    click.echo(f"halfcar: the report is {shown}" + ("" if Path.cwd().resolve() == project else f" (in {project})"))


def main() -> None:
    """The console script."""
    cli(prog_name="halfcar")
