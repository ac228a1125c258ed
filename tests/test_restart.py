"""Kill-and-resume: a run killed by SIGKILL and started again ends bitwise identical."""
import os
import signal
import subprocess
import sys
import time

import h5py
import numpy as np
import pytest

from solver import checkpoint as ckpt
from solver.api import simulate_steady
from solver.io import write_result
from solver.kinematics import Tack
from solver.numerics import Numerics
from solver.runner import run
from solver.simulation import Simulation
from solver.stepsize import advance

NUM = dict(m=13, dt=0.05, save_dt=0.1, fixed_step=True)


@pytest.fixture(scope="module")
def steady_file(tmp_path_factory):
    path = tmp_path_factory.mktemp("restart") / "steady.h5"
    r = simulate_steady(10.0, 1.0, 10.0, tf=8.0, numerics=Numerics(**NUM), progress=False)
    write_result(path, r)
    return path


#: The steps of each kind of run: fixed, adaptive landing on the save times, and adaptive with
#: dense output and steps up to five save intervals.
STEPS = {"fixed": ["--fixed-step", "--dt", str(NUM["dt"])],
         "adaptive": ["--rtol", "1e-5", "--atol", "1e-6", "--no-dense"],
         "dense": ["--rtol", "1e-5", "--atol", "1e-6", "--dense", "--dt-max", "0.5"]}


def tack_cmd(steady, out, tf, every, steps="fixed"):
    steps = STEPS[steps]
    return [sys.executable, "-m", "solver", "tack", "--initial", str(steady), "--R1", "1",
            "--tack-time", "10", "--xi", "0.2", "--tf", str(tf), "--m", str(NUM["m"]),
            *steps, "--save-dt", str(NUM["save_dt"]), "--checkpoint-every", str(every),
            "-o", str(out)]


def datasets(path):
    with h5py.File(path, "r") as f:
        return {k: f[k][()] for k in f if isinstance(f[k], h5py.Dataset) and k != "wall_time"}


def test_state_round_trip_continues_bitwise(steady_file, tmp_path):
    """In-process: state saved at t = 6 and loaded into a fresh object steps on bitwise."""
    from solver.io import load
    st = load(steady_file)
    Z0 = st.series["x"][-1] + 1j * st.series["y"][-1]
    num = Numerics(**NUM)

    def fresh():
        sim = Simulation(1.0, 10.0, 1.0, Tack(10.0, 10.0, xi=0.2), num, Z0)
        sim.add_starting_vortex(1.0 + 1e4)
        sim.set_grid(0.0, num.dt, 400)
        return sim

    a = fresh()
    for _ in range(120):
        advance(a, num.dt)
    path = tmp_path / "c.npz"
    ckpt.save(path, a, [a.frame() | {"wall_time": 0.0}], 120, {"x": 1})
    meta, n, state, frames, _ = ckpt.load(path)
    assert meta == {"x": 1} and n == 120 and len(frames) == 1
    b = fresh()
    b.set_state(state)
    for _ in range(80):
        advance(a, num.dt)
        advance(b, num.dt)
    assert np.array_equal(a.Z1, b.Z1)
    assert a.frame()["lift"] == b.frame()["lift"]
    assert a.nw == b.nw and np.array_equal(a.gw[:a.nw], b.gw[:b.nw])


@pytest.mark.parametrize("n_saved", [10, 30], ids=["before", "after"])
def test_a_resumed_run_bends_from_the_same_step(steady_file, tmp_path, n_saved):
    """`Numerics.bend_latch`: a run resumed before or after its first compressed step
    (t = 1.1 here) switches the bending on at the same time, and steps on bitwise."""
    from solver.io import load
    st = load(steady_file)
    Z0 = st.series["x"][-1] + 1j * st.series["y"][-1]
    num = Numerics(**NUM, R2=1e-4, bend_latch=True)

    def fresh():
        sim = Simulation(10.0, 10.0, 1.0, Tack(10.0, 2.0, xi=0.2, t_i=0.5), num, Z0)
        sim.add_starting_vortex(1.0 + 1e4)
        sim.set_grid(0.0, num.dt, 400)
        return sim

    a = fresh()
    for _ in range(n_saved):
        advance(a, num.dt)
    path = tmp_path / "c.npz"
    ckpt.save(path, a, [a.frame() | {"wall_time": 0.0}], n_saved, {"x": 1})
    b = fresh()
    b.set_state(ckpt.load(path)[2])
    for _ in range(60):
        advance(a, num.dt)
        advance(b, num.dt)
    assert a.bending and b.bending and a.t_bend == b.t_bend
    assert abs(a.t_bend - 1.1) < 1e-9
    assert np.array_equal(a.Z1, b.Z1) and a.frame()["lift"] == b.frame()["lift"]


def test_a_checkpoint_without_some_state_is_unreadable_not_a_crash(steady_file, tmp_path):
    """A checkpoint from a version that kept fewer state scalars is refused with
    ValueError, which the run loop reports and then starts afresh."""
    import json
    from solver.io import load
    st = load(steady_file)
    Z0 = st.series["x"][-1] + 1j * st.series["y"][-1]
    sim = Simulation(1.0, 10.0, 1.0, Tack(10.0, 10.0, xi=0.2), Numerics(**NUM), Z0)
    path = tmp_path / "c.npz"
    ckpt.save(path, sim, [sim.frame() | {"wall_time": 0.0}], 0, {"x": 1})
    with np.load(path) as z:
        arrays = dict(z)
    header = json.loads(str(arrays["header"]))
    del header["scalars"]["n_resid"]
    arrays["header"] = np.array(json.dumps(header))
    old = tmp_path / "old.npz"
    with open(old, "wb") as fh:
        np.savez(fh, **arrays)
    with pytest.raises(ValueError, match="n_resid"):
        ckpt.load(old)


def test_every_attribute_is_declared_state_or_rebuilt(steady_file):
    """A new attribute must be declared: checkpointed (STATE_*) or rebuilt by the constructor."""
    from solver.io import load
    st = load(steady_file)
    num = Numerics(**NUM)
    a = Simulation(1.0, 10.0, 1.0, Tack(10.0, 10.0), num, st.series["x"][-1] + 1j * st.series["y"][-1])
    a.add_starting_vortex(1.0 + 1e4)
    run(a, 1.0, num.save_dt, progress=False)
    declared = Simulation.STATE_ARRAYS + Simulation.STATE_SCALARS + Simulation.REBUILT
    assert len(set(declared)) == len(declared)
    assert set(vars(a)) == set(declared)


@pytest.mark.slow
@pytest.mark.parametrize("steps", list(STEPS))
def test_sigkill_and_resume_matches_uninterrupted(steady_file, tmp_path, steps):
    """Also for adaptive steps (the controller's state is part of the checkpoint) and with
    dense output (checkpoints between save times, with the trailing-edge grid and the steps
    the frames are interpolated from)."""
    tf = 400.0
    ref = tmp_path / "ref.h5"
    subprocess.run(tack_cmd(steady_file, ref, tf, 1000, steps) + ["--quiet"], check=True)
    out = tmp_path / "killed.h5"
    cp = tmp_path / "killed.h5.ckpt"
    p = subprocess.Popen(tack_cmd(steady_file, out, tf, 0.2, steps), stderr=subprocess.PIPE,
                         text=True)
    t0 = time.time()
    while not cp.exists() and time.time() - t0 < 120:
        time.sleep(0.05)
    assert cp.exists(), "no checkpoint written"
    time.sleep(0.3)
    assert p.poll() is None, "run finished before it could be killed"
    os.kill(p.pid, signal.SIGKILL)
    p.wait()
    assert not out.exists()            # an interrupted run leaves only its checkpoint
    done = subprocess.run(tack_cmd(steady_file, out, tf, 0.3, steps), capture_output=True,
                          text=True)
    assert done.returncode == 0, done.stderr
    assert "resuming from checkpoint" in done.stderr
    assert not cp.exists()
    a, b = datasets(ref), datasets(out)
    assert a.keys() == b.keys()
    for k in a:
        assert np.array_equal(a[k], b[k], equal_nan=True), k
