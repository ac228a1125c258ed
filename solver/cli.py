"""Command-line interface: `python -m solver {steady,tack,summary} ...` (see --help).

Exit status: 0 on success (also when the physics failed: the run is then stored with
status 'failed'), 2 for bad input (one line naming the parameter; nothing is written),
1 for an unexpected error (a bug).
"""
import argparse
import json
import math
import sys
from pathlib import Path

from .stepper import Numerics

DEFAULTS = Numerics()


class InputError(Exception):
    """Bad user input: reported as one line, exit status 2."""


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        raise InputError(message)


def _finite(name, lo=None, hi=None, lo_open=False, hi_open=False):
    def conv(text):
        try:
            v = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name} must be a number, got {text!r}") from None
        if not math.isfinite(v):
            raise argparse.ArgumentTypeError(f"{name} must be finite, got {text!r}")
        if lo is not None and (v < lo or (lo_open and v == lo)):
            raise argparse.ArgumentTypeError(
                f"{name} must be {'>' if lo_open else '>='} {lo:g}, got {v:g}")
        if hi is not None and (v > hi or (hi_open and v == hi)):
            raise argparse.ArgumentTypeError(
                f"{name} must be {'<' if hi_open else '<='} {hi:g}, got {v:g}")
        return v
    return conv


def _int_m(text):
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"--m must be an integer, got {text!r}") from None
    if v < 9 or v > 257:
        raise argparse.ArgumentTypeError(f"--m must be between 9 and 257, got {v}")
    return v


def _add_numerics(p):
    g = p.add_argument_group("resolution (defaults from the convergence study, docs/convergence.md)")
    g.add_argument("--m", type=_int_m, default=DEFAULTS.m,
                   help=f"number of Chebyshev-Lobatto nodes on the membrane (default {DEFAULTS.m})")
    g.add_argument("--dt", type=_finite("--dt", 0, 1, lo_open=True), default=DEFAULTS.dt,
                   help=f"time step (default {DEFAULTS.dt})")
    g.add_argument("--delta", type=_finite("--delta", 0, 5, lo_open=True), default=DEFAULTS.delta,
                   help=f"blob radius of the free vortex sheet far from the trailing edge (default {DEFAULTS.delta})")
    g.add_argument("--save-dt", type=_finite("--save-dt", 0, None, lo_open=True),
                   default=DEFAULTS.save_dt,
                   help=f"interval between saved steps, a multiple of --dt (default {DEFAULTS.save_dt})")
    g.add_argument("--quiet", action="store_true", help="no progress lines on stderr")
    c = p.add_argument_group("restart (docs/reliability.md)")
    c.add_argument("--checkpoint", default=None,
                   help="checkpoint file (default: OUTPUT.ckpt); if it exists and matches the "
                        "parameters, the run resumes from it; removed when the run ends")
    c.add_argument("--checkpoint-every", type=_finite("--checkpoint-every", 0, None, lo_open=True),
                   default=120.0, help="wall-clock seconds between checkpoints (default 120)")
    c.add_argument("--no-checkpoint", action="store_true", help="do not write checkpoints")


def build_parser():
    p = _Parser(prog="python -m solver",
                description="Membrane / vortex-sheet solver for 'Sail dynamics during tacking "
                            "maneuvers'. Lengths in half-chords, time in L/U, A in degrees.")
    sub = p.add_subparsers(dest="command", required=True, parser_class=_Parser)

    s = sub.add_parser("steady", help="steady shape: ramp of eq. (10) from the flat state, then a direct steady solve",
                       description="Ramp Theta(t) = -(1-exp(-(t/5)^3)) A from the flat membrane "
                                   "to --tf, then polish with a direct Newton solve of the steady "
                                   "wake-free equations (converged to 1e-11, docs/method.md).")
    s.add_argument("--R3", type=_finite("--R3", 0), required=True, help="stretching rigidity R3 >= 0 (eq. 4)")
    s.add_argument("--T0", type=_finite("--T0", 0), required=True, help="pretension T0 >= 0 (eq. 4)")
    s.add_argument("--A", type=_finite("--A", -90, 90, True, True), required=True,
                   help="angle of attack A in degrees, |A| < 90 (Theta -> -A)")
    s.add_argument("--R1", type=_finite("--R1", 0, None, lo_open=True), default=0.1,
                   help="membrane mass R1 > 0 during the ramp (does not affect the steady shape; default 0.1)")
    s.add_argument("--tf", type=_finite("--tf", 0, None, lo_open=True), default=40.0,
                   help="end time of the ramp before the steady solve (default 40)")
    s.add_argument("--bump", type=_finite("--bump", -1, 1), default=0.0,
                   help="initial symmetric bump y = bump (1 - alpha^2); needed at A = 0 to leave the flat state (default 0)")
    s.add_argument("-o", "--output", required=True, help="output HDF5 file")
    _add_numerics(s)

    t = sub.add_parser("tack", help="tacking run from a steady shape",
                       description="Tack from the steady shape in --initial (which fixes R3, T0, A): "
                                   "Theta goes from -A to A over --tack-time starting at --ti "
                                   "(appendix A), optionally with overshoot --sigma and slack chord --chord.")
    t.add_argument("--initial", required=True, help="steady result file (python -m solver steady)")
    t.add_argument("--R1", type=_finite("--R1", 0, None, lo_open=True), required=True, help="membrane mass R1 > 0 (eq. 4)")
    t.add_argument("--tack-time", type=_finite("--tack-time", 0, None, lo_open=True), required=True,
                   help="duration Delta t > 0 of the tack")
    t.add_argument("--xi", type=_finite("--xi", -0.43, 0.43, True, True), default=0.0,
                   help="offset xi of the Theta(t) profile, |xi| < 0.43 (appendix A; default 0)")
    t.add_argument("--sigma", type=_finite("--sigma", 0), default=0.0,
                   help="overshoot sigma >= 0 (appendix A; default 0)")
    t.add_argument("--chord", type=_finite("--chord", 0, 2, lo_open=True), default=2.0,
                   help="final chord C in (0, 2]; C < 2 is the slack sail of sec. 7 (default 2)")
    t.add_argument("--ti", type=_finite("--ti", 0), default=5.0,
                   help="start t_i of the tack (or of the chord shortening when --chord < 2; default 5)")
    t.add_argument("--tf", type=_finite("--tf", 0, None, lo_open=True), default=500.0,
                   help="final time (default 500)")
    t.add_argument("-o", "--output", required=True, help="output HDF5 file")
    _add_numerics(t)

    u = sub.add_parser("summary", help="print one JSON object with status, parameters and diagnostics")
    u.add_argument("file", help="result HDF5 file")
    return p


def _numerics(args):
    try:
        return Numerics(m=args.m, dt=args.dt, delta=args.delta, save_dt=args.save_dt).validate()
    except ValueError as exc:
        raise InputError(f"--{str(exc).replace('_', '-')}") from None


def _check_output(path):
    out = Path(path)
    if out.exists() and out.is_dir():
        raise InputError(f"-o: {path} is a directory")
    return out


def main(argv=None):
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
        return _dispatch(args)
    except InputError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2


def _dispatch(args):
    from . import io

    if args.command == "summary":
        from .diagnostics import summarize
        try:
            res = io.load(args.file)
        except io.ResultFileError as exc:
            raise InputError(str(exc)) from None
        print(json.dumps(summarize(res), allow_nan=True))
        return 0

    num = _numerics(args)
    out = _check_output(args.output)
    ckpt = None if args.no_checkpoint else (args.checkpoint or f"{out}.ckpt")
    restart = dict(checkpoint=ckpt, checkpoint_every=args.checkpoint_every)
    if args.command == "steady":
        from .api import simulate_steady
        res = simulate_steady(args.R3, args.T0, args.A, R1=args.R1, tf=args.tf, numerics=num,
                              bump=args.bump, progress=not args.quiet, **restart)
    else:
        from .api import simulate_tack
        try:
            steady = io.load(args.initial)
        except io.ResultFileError as exc:
            raise InputError(f"--initial: {exc}") from None
        if steady.attrs.get("kind") != "steady":
            raise InputError(f"--initial: {args.initial} is not a steady result (kind = {steady.attrs.get('kind')!r})")
        try:
            from .kinematics import Tack
            Tack(steady.attrs["A"], args.tack_time, xi=args.xi, sigma=args.sigma,
                 t_i=args.ti, chord=args.chord)
        except ValueError as exc:
            raise InputError(str(exc)) from None
        if args.tf <= args.ti:
            raise InputError(f"--tf ({args.tf:g}) must be larger than --ti ({args.ti:g})")
        res = simulate_tack(steady, args.R1, args.tack_time, xi=args.xi, sigma=args.sigma,
                            chord=args.chord, t_i=args.ti, tf=args.tf, numerics=num,
                            progress=not args.quiet, initial_path=args.initial, **restart)
    io.write_result(out, res)
    if ckpt is not None and Path(ckpt).exists():
        Path(ckpt).unlink()
    if not args.quiet:
        a = res.attrs
        print(f"wrote {out}: status {a['status']}, t_reached {a['t_reached']:g}"
              + (f" ({a['status_reason']})" if a["status_reason"] else ""), file=sys.stderr)
    return 0
