"""Command-line interface: `python -m solver {steady,tack,summary,batch} ...` (see --help).

Exit status: 0 on success (also when the physics failed: the run is then stored with
status 'failed'), 2 for bad input (one line naming the parameter; nothing is written),
3 when the output cannot be written (a full disk: one line; no partial file, and the
checkpoint is kept), 1 for an unexpected error (a bug). `batch` returns the largest
status of its runs.
"""
import argparse
import errno
import json
import os
import re
import shlex
import sys
import tempfile
import traceback
from pathlib import Path

from .numerics import NUMERICS, SETTINGS, Numerics, model_text
from .ranges import DEFAULTS as RUN, PARAMETERS, InputError as RunInputError, named

class InputError(RunInputError):
    """Bad user input: reported as one line naming the flag (`flag`), exit status 2."""


def flag(key):
    """The flag of a parameter or numerics key: t_f -> --tf, tack_time -> --tack-time."""
    return {"t_f": "--tf", "t_i": "--ti"}.get(key, "--" + key.replace("_", "-"))


class OutputError(Exception):
    """The result or checkpoint could not be written (a full disk): one line, exit status 3."""


EXIT_OUTPUT = 3
#: Write errors of the machine, not of the program: a full disk or quota, a failing disk.
DISK_ERRNOS = {errno.ENOSPC, errno.EDQUOT, errno.EFBIG, errno.EIO}


class _Parser(argparse.ArgumentParser):
    """argparse with one-line errors (InputError), no abbreviated flags, no repeated flags."""

    #: values like -1e-3, -.5, -inf are numbers, not flags (argparse only knows -1 and -0.5)
    _NEGATIVE = re.compile(r"^-(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$|^-(inf|infinity|nan)$", re.I)

    def __init__(self, *args, **kwargs):
        kwargs.setdefault("allow_abbrev", False)
        super().__init__(*args, **kwargs)
        self._negative_number_matcher = self._NEGATIVE

    def error(self, message):
        # "argument --R1: --R1 must be > 0" -> "--R1 must be > 0"
        m = re.match(r"argument (\S+): (\S+)(.*)$", message, re.S)
        if m and m.group(2) in m.group(1).split("/"):
            message = m.group(2) + m.group(3)
        raise InputError(" ".join(message.split()))

    def parse_known_args(self, args=None, namespace=None):
        seen = {}
        for tok in (sys.argv[1:] if args is None else list(args)):
            if tok == "--":
                break
            if tok in self._subparser_names():
                break           # the rest belongs to a subcommand's parser
            action = self._option_string_actions.get(tok.split("=", 1)[0])
            if action is None or action.dest in ("help", "version"):
                continue
            if action.dest in seen:
                self.error(f"{tok.split('=', 1)[0]} given more than once")
            seen[action.dest] = tok
        return super().parse_known_args(args, namespace)

    def _subparser_names(self):
        names = set()
        for a in self._actions:
            if isinstance(a, argparse._SubParsersAction):
                names.update(a.choices)
        return names


class _Version(argparse.Action):
    """--version: package version and git commit (looked up only when asked)."""

    def __init__(self, option_strings, dest=argparse.SUPPRESS, default=argparse.SUPPRESS,
                 help="print the solver version and git commit, then exit"):
        super().__init__(option_strings, dest=dest, default=default, nargs=0, help=help)

    def __call__(self, parser, namespace, values, option_string=None):
        from . import __version__
        from .io import git_commit

        print(f"solver {__version__} (git {git_commit()})")
        parser.exit(0)


def _ranged(flag, key, rng=None):
    """argparse type of a number flag: in the range `rng` (default: that of `key`,
    `solver.ranges` and `solver.numerics`), or a one-line error naming the flag."""
    rng = (NUMERICS | PARAMETERS)[key] if rng is None else rng

    def conv(text):
        try:
            v = int(text) if rng.integer else float(text)
        except ValueError:
            kind = "an integer" if rng.integer else "a number"
            raise argparse.ArgumentTypeError(f"{flag} must be {kind}, got {text!r}") from None
        try:
            return rng.check(flag, v)
        except ValueError as exc:
            raise argparse.ArgumentTypeError(str(exc)) from None
    return conv


def _text(key):
    """The range of a parameter in a help text, named by its flag: '0 < --tf <= 100000'."""
    return PARAMETERS[key].text(flag(key))


#: What each public setting's flag adds to the table's help (`solver.numerics.Numerics`).
MODE_HELP = {"fixed": " (only with --fixed-step; e.g. {default:g})",
             "adaptive": " (not with --fixed-step; default {default:g})"}


def _default_text(s):
    if s.mode is not None:
        return MODE_HELP[s.mode].format(default=s.default)
    if s.kind is bool:
        return f" (default: {'on' if s.default else 'off'})"
    return f" (default {s.default if s.kind is str else format(s.default, 'g')})"


def add_numerics_flags(g, table=SETTINGS):
    """One flag per public setting of the table (`solver.numerics.Setting`), default None
    (not given); `numerics_of` fills in the table's defaults."""
    for s in table:
        if not s.public:
            continue
        kw = dict(default=None, help=s.help + _default_text(s))
        if s.kind is bool:
            kw["action"] = argparse.BooleanOptionalAction
        elif s.kind is str:
            kw["choices"] = s.choices
        else:
            kw["type"] = _ranged(s.flag, s.name, s.range)
        g.add_argument(s.flag, **kw)


def _add_numerics(p):
    g = p.add_argument_group(
        "model and resolution (defaults: the presets', from the convergence study, "
        "docs/model.md; --R2 0 is the paper's membrane without bending rigidity)")
    add_numerics_flags(g)
    g.add_argument("--wake-save-dt", type=_ranged("--wake-save-dt", "wake_save_dt"),
                   default=RUN.wake_save_dt,
                   help="interval between saved snapshots of the free sheet (group "
                        f"/wake_snapshots, docs/hdf5.md; 0: none; default {RUN.wake_save_dt:g})")
    g.add_argument("--quiet", action="store_true", help="no progress lines on stderr")
    c = p.add_argument_group("restart (docs/reliability.md)")
    c.add_argument("--checkpoint", default=None,
                   help="checkpoint file (default: OUTPUT.ckpt); if it exists and matches the "
                        "parameters, the run resumes from it; removed when the run ends")
    c.add_argument("--checkpoint-every", type=_ranged("--checkpoint-every", "checkpoint_every"),
                   default=RUN.checkpoint_every,
                   help=f"wall-clock seconds between checkpoints (default {RUN.checkpoint_every:g})")
    c.add_argument("--no-checkpoint", action="store_true", help="do not write checkpoints")


def program_name():
    """How this program was called: `sail-tacking` (the installed command) or
    `python -m solver`."""
    name = Path(sys.argv[0]).name if sys.argv and sys.argv[0] else ""
    return "python -m solver" if name in ("", "__main__.py", "-c") else name


def build_parser():
    p = _Parser(prog=program_name(),
                description="Membrane / vortex-sheet solver for 'Sail dynamics during tacking "
                            "maneuvers'. Lengths in half-chords, time in L/U, A in degrees.")
    p.add_argument("--version", action=_Version)
    sub = p.add_subparsers(dest="command", required=True, parser_class=_Parser)

    s = sub.add_parser("steady", help="steady shape: ramp of eq. (13), eq:transientVartheta, from the flat state, then a direct steady solve",
                       description=f"Ramp Theta(t) = -(1-exp(-(t/{RUN.eta:g})^3)) A from the flat membrane "
                                   "to --tf, then polish with a direct Newton solve of the steady "
                                   "wake-free equations (converged to 1e-11, docs/method.md).")
    s.add_argument("--R3", type=_ranged("--R3", "R3"), required=True, help=f"stretching rigidity {_text('R3')} (eq. (4), eq:membrane)")
    s.add_argument("--T0", type=_ranged("--T0", "T0"), required=True, help=f"pretension {_text('T0')} (eq. (4), eq:membrane)")
    s.add_argument("--A", type=_ranged("--A", "A"), required=True,
                   help=f"angle of attack A in degrees, {_text('A')} (Theta -> -A)")
    s.add_argument("--R1", type=_ranged("--R1", "R1"), default=RUN.steady_R1,
                   help=f"membrane mass {_text('R1')} during the ramp (does not affect the steady shape; "
                        f"default {RUN.steady_R1:g})")
    s.add_argument("--tf", type=_ranged("--tf", "t_f"), default=RUN.steady_t_f,
                   help=f"end time of the ramp before the steady solve, {_text('t_f')} "
                        f"(default {RUN.steady_t_f:g})")
    s.add_argument("--bump", type=_ranged("--bump", "bump"), default=0.0,
                   help="initial symmetric bump y = bump (1 - alpha^2); needed at A = 0 to leave the flat state (default 0)")
    s.add_argument("-o", "--output", required=True, help="output HDF5 file")
    _add_numerics(s)

    t = sub.add_parser("tack", help="tacking run from a steady shape",
                       description="Tack from the steady shape in --initial (which fixes R3, T0, A): "
                                   "Theta goes from -A to A over --tack-time starting at --ti "
                                   "(appendix A), optionally with overshoot --sigma and slack chord --chord.")
    t.add_argument("--initial", required=True, help="steady result file (python -m solver steady)")
    t.add_argument("--R1", type=_ranged("--R1", "R1"), required=True, help=f"membrane mass {_text('R1')} (eq. (4), eq:membrane)")
    t.add_argument("--tack-time", type=_ranged("--tack-time", "tack_time"), required=True,
                   help=f"duration Delta t of the tack, {_text('tack_time')}")
    t.add_argument("--xi", type=_ranged("--xi", "xi"), default=0.0,
                   help=f"offset xi of the Theta(t) profile, {_text('xi')} (appendix A; default 0)")
    t.add_argument("--sigma", type=_ranged("--sigma", "sigma"), default=0.0,
                   help=f"overshoot {_text('sigma')} (appendix A; default 0)")
    t.add_argument("--chord", type=_ranged("--chord", "chord"), default=2.0,
                   help=f"final chord C, {_text('chord')}; C < 2 is the slack sail of sec. 7 (default 2)")
    t.add_argument("--ti", type=_ranged("--ti", "t_i"), default=RUN.t_i,
                   help="start t_i of the tack (or of the chord shortening when --chord < 2; "
                        f"default {RUN.t_i:g})")
    t.add_argument("--tf", type=_ranged("--tf", "t_f"), default=RUN.tack_t_f,
                   help=f"final time, {_text('t_f')} (default {RUN.tack_t_f:g})")
    t.add_argument("-o", "--output", required=True, help="output HDF5 file")
    _add_numerics(t)

    u = sub.add_parser("summary", help="print one JSON object with status, parameters and diagnostics")
    u.add_argument("file", help="result HDF5 file")

    b = sub.add_parser("batch", help="several steady/tack runs one after another in one process",
                       description="Run each CMD, one quoted 'steady ...' or 'tack ...' command "
                                   "line (the arguments of python -m solver), in this process, "
                                   "one after another: the start-up (imports, compiled kernels) "
                                   "is paid once. Every run is checked, checkpointed and written "
                                   "as on its own; a run with bad input or a crash does not stop "
                                   "the others. One status line per run on stderr; the exit "
                                   "status is the largest of the runs'.",
                       epilog="example: python -m solver batch 'tack --initial s.h5 --R1 1 "
                              "--tack-time 10 -o a.h5' 'tack --initial s.h5 --R1 10 "
                              "--tack-time 10 -o b.h5'")
    b.add_argument("commands", nargs="+", metavar="CMD",
                   help="one run: 'steady ...' or 'tack ...', quoted as one argument")
    return p


def numerics_of(args, table=SETTINGS, cls=Numerics):
    """The checked `Numerics` of parsed flags: the table's defaults where a flag is not
    given; a flag of the other kind of step (--dt without --fixed-step, --rtol with it) is
    bad input."""
    given = {s.name: getattr(args, s.name) for s in table
             if s.public and getattr(args, s.name, None) is not None}
    fixed = bool(given.get("fixed_step", False))
    for s in table:
        if s.name in given and s.mode == ("adaptive" if fixed else "fixed"):
            raise InputError(
                f"{s.flag} sets the adaptive step and cannot be combined with --fixed-step"
                if fixed else f"{s.flag} needs --fixed-step (the adaptive step is set by "
                              "--rtol, --atol, --dt-max, --dt-min)")
    if fixed and "dt" not in given:
        raise InputError("--fixed-step needs --dt (the constant time step)")
    try:
        return cls(**given).validate()
    except ValueError as exc:
        raise InputError(_flag_names(str(exc))) from None


def _check_output(path, flag="-o"):
    """The output path can be written: checked before the run, so that bad input costs
    nothing and leaves nothing behind (folders are only created when the result is)."""
    if not str(path).strip():
        raise InputError(f"{flag}: empty path")
    try:
        return _writable(Path(path), path, flag)
    except OSError as exc:      # a name too long for the file system, a loop of links, ...
        short = str(path) if len(str(path)) < 80 else f"{str(path)[:60]}..."
        raise InputError(f"{flag}: cannot use {short} ({exc.strerror})") from None


def _writable(out, path, flag):
    if out.is_dir():
        raise InputError(f"{flag}: {path} is a directory")
    if out.exists() and not os.access(out, os.W_OK):
        raise InputError(f"{flag}: {path} is not writable")
    parent = out.parent
    while not parent.exists():
        if parent == parent.parent:
            break
        parent = parent.parent
    if not parent.is_dir():
        raise InputError(f"{flag}: {path} cannot be created ({parent} is not a folder)")
    name_max = os.pathconf(parent, "PC_NAME_MAX")
    # the file is first written as .NAME.XXXXXXXX.tmp (solver.files.atomic_path)
    longest = name_max - len("..XXXXXXXX.tmp")
    if len(os.fsencode(out.name)) > longest:
        raise InputError(f"{flag}: file name {out.name[:40]}... is too long "
                         f"({len(os.fsencode(out.name))} bytes; at most {longest})")
    try:   # a real probe: os.access says yes to root, and to read-only mounts
        with tempfile.TemporaryFile(dir=parent):
            pass
    except OSError as exc:
        raise InputError(f"{flag}: cannot write in {parent} ({exc.strerror})") from None
    return out


def _flag_names(message):
    """A message naming config keys (t_f, dt, save_dt, ...) with the flags instead."""
    return RunInputError(named(message)).text(flag)


def _check_named(out, kind, num, **params):
    """A result path that names parameters (as the workflow's do) names this run's."""
    from .numerics import numerics_attrs
    from .runname import mismatch

    wrong = mismatch(out, numerics_attrs(num) | params, kind)
    if wrong is not None:
        raise InputError(f"-o: {out} is the path of another run ({wrong}; the run's from its "
                         "flags" + (" and --initial)" if kind == "tack" else ")"))


def main(argv=None):
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
        if args.command == "batch":
            return _batch(args.commands)
        return _dispatch(args)
    except RunInputError as exc:
        print(f"error: {exc.text(flag)}", file=sys.stderr)
        return 2
    except OutputError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return EXIT_OUTPUT


#: Subcommands a batch may run.
BATCH_COMMANDS = ("steady", "tack")


def _output_of(argv):
    """The -o path of a run's argument list, or None."""
    for i, tok in enumerate(argv):
        if tok in ("-o", "--output") and i + 1 < len(argv):
            return argv[i + 1]
        if tok.startswith("--output="):
            return tok.split("=", 1)[1]
    return None


def _batch(commands):
    worst = 0
    for i, command in enumerate(commands, 1):
        run = f"run {i}/{len(commands)}"
        try:
            try:
                argv = shlex.split(command)
            except ValueError as exc:
                raise InputError(f"cannot split the command line ({exc})") from None
            out = _output_of(argv)
            if out is not None:
                run += f" (-o {out})"
            if not argv or argv[0] not in BATCH_COMMANDS:
                got = repr(argv[0]) if argv else "an empty command"
                raise InputError(f"a batch command starts with {' or '.join(BATCH_COMMANDS)}, "
                                 f"got {got}")
            status = _dispatch(build_parser().parse_args(argv))
        except RunInputError as exc:
            print(f"error: {run}: {exc.text(flag)}", file=sys.stderr)
            status = 2
        except OutputError as exc:
            print(f"error: {run}: {exc}", file=sys.stderr)
            status = EXIT_OUTPUT
        except SystemExit as exc:       # --help inside a command
            status = 0 if exc.code is None else exc.code if isinstance(exc.code, int) else 1
        except Exception:               # a bug in one run: report it, run the others
            traceback.print_exc()
            status = 1
        print(f"batch {run}: exit status {status}", file=sys.stderr, flush=True)
        worst = max(worst, status)
    return worst


def _dispatch(args):
    from . import io

    if args.command == "summary":
        from .diagnostics import summarize
        try:
            res = io.load(args.file)
        except io.ResultFileError as exc:
            raise InputError(str(exc)) from None
        from .files import plain
        try:
            print(json.dumps(plain(summarize(res)), allow_nan=False), flush=True)
        except BrokenPipeError:     # `summary F | head`: the reader has had enough
            os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0

    num = numerics_of(args)
    out = _check_output(args.output)
    spec = _prepare(args, num)
    _check_named(out, args.command, num, **spec.named())
    ckpt = None if args.no_checkpoint else (args.checkpoint or f"{out}.ckpt")
    if ckpt is not None:
        _check_output(ckpt, "--checkpoint")
        others = [out] + ([Path(args.initial)] if args.command == "tack" else [])
        if any(Path(ckpt).resolve() == Path(o).resolve() for o in others):
            raise InputError(f"--checkpoint: {ckpt} is also the output or --initial file")
        if Path(ckpt).is_file():   # resumed from, then deleted: it must be a checkpoint
            with open(ckpt, "rb") as fh:
                if fh.read(4) != b"PK\x03\x04":
                    raise InputError(f"--checkpoint: {ckpt} exists and is not a checkpoint "
                                     "file (refusing to overwrite it)")
    try:
        from .api import run
        res = run(spec, progress=not args.quiet, checkpoint=ckpt,
                  checkpoint_every=args.checkpoint_every, wake_save_dt=args.wake_save_dt)
        io.write_result(out, res)
    except OSError as exc:
        if exc.errno not in DISK_ERRNOS:
            raise
        kept = f"; the checkpoint {ckpt} is kept" if ckpt and Path(ckpt).exists() else ""
        raise OutputError(f"-o: cannot write {out} ({exc.strerror}){kept}") from None
    if ckpt is not None and Path(ckpt).exists():
        Path(ckpt).unlink()
    if not args.quiet:
        a = res.attrs
        print(f"wrote {out}: status {a['status']}, t_reached {a['t_reached']:g}"
              + (f" ({a['status_reason']})" if a["status_reason"] else "")
              + f"; model {model_text(a['R2'], a['bend_latch'], a['wrinkling'], a['t_bend'])}",
              file=sys.stderr)
    return 0


def _prepare(args, num):
    """The checked run of a steady or tack command (`solver.api.prepare`)."""
    from .api import prepare
    if args.command == "steady":
        return prepare("steady", num, R3=args.R3, T0=args.T0, A=args.A, R1=args.R1,
                       tf=args.tf, bump=args.bump)
    return prepare("tack", num, initial=args.initial, R1=args.R1, tack_time=args.tack_time,
                   xi=args.xi, sigma=args.sigma, chord=args.chord, t_i=args.ti, tf=args.tf)
