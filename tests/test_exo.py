"""Exogenous inputs: the generated closed-form platform motions and plan (derivation/exo.py) against the
numpy jets (the independent reference), their lane kernels against the scalar functions, block-wise
inputs against whole-run ones, the block-wise plan check, and memory that does not grow with duration."""
import json
import hashlib
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from tethered_sim.config import load_config
from tethered_sim.errors import PlanError
from tethered_sim.layout import EXO, YD
from tethered_sim.native import function
from tethered_sim.sim import inputs, prepare, prepared, run_simulation
from tethered_sim.sim.inputs import RunInputs, block_steps, exo_rows
from tethered_sim.world.platform import make_platform
from tethered_sim.world.trajectory import make_trajectory

T = np.r_[np.linspace(0.0, 60.0, 2001), 0.0005 + np.arange(37) * 1.25]       # steps, odd times, any order
REL = 1e-12

PLATFORMS = {
    "road": {"kind": "road"},
    "road_custom": {"kind": "road", "road": {"heading": 2.5, "speed": 2.0, "turn_amplitude": 1.0,
                                             "turn_period": 15.0, "roll_amplitude": 0.1, "bump_period": 1.1}},
    "line": {"kind": "line", "line": {"speed": 1.5, "heading": -2.0}},
    "ship": {"kind": "ship"},
    "ship_custom": {"kind": "ship", "ship": {"speed": 0.0, "heading": 1.0, "roll_amplitude": 0.3,
                                             "pitch_period": 2.0, "heave_amplitude": 1.5}},
    "hover": {"kind": "hover"},
    "hover_custom": {"kind": "hover", "hover": {"radius": 2.0, "period": 7.0, "tilt_amplitude": 0.3}},
}
PLANS = {
    "task": {},
    "custom": {"t0": 1.0, "t_circ": 7.0, "t_land": 30.0, "landing_duration": 4.0, "l_min": 0.5, "altitude": 2.0,
               "radius": 1.9, "circle_period": 5.0, "f_L_low": 0.8, "f_L_high": 4.0, "yaw_offset": 0.7},
}


def block_rel(got: np.ndarray, ref: np.ndarray) -> dict:
    """max |got - ref| / max |ref| per exo block (and per plan output)."""
    out = {}
    for name in EXO.names():
        sl = EXO[name]
        parts = [(name, sl)] if name != "yd" else [
            (f"yd.{b}", slice(sl.start + YD[b].start, sl.start + YD[b].stop)) for b in YD.names()]
        for label, s in parts:
            scale = max(np.max(np.abs(ref[:, s])), 1e-300)
            out[label] = float(np.max(np.abs(got[:, s] - ref[:, s])) / scale)
    return out


@pytest.mark.parametrize("plan", sorted(PLANS))
@pytest.mark.parametrize("name", sorted(PLATFORMS))
def test_generated_inputs_match_the_jets(name, plan):
    platform, trajectory = make_platform(PLATFORMS[name]), make_trajectory(PLANS[plan])
    ri = RunInputs(load_config(), platform, trajectory, 10, 1e-3, None)
    assert ri.kernels is not None
    ref = exo_rows(T, platform, trajectory)[0]
    rel = block_rel(ri.exact(T), ref)
    assert max(rel.values()) <= REL, rel


@pytest.mark.parametrize("name", ["road_custom", "ship_custom", "hover"])
def test_position_kernel_equals_the_full_kernel(name):
    ri = RunInputs(load_config(), make_platform(PLATFORMS[name]), make_trajectory({}), 10, 1e-3, None)
    full, pos = np.zeros((len(T), EXO.size)), np.zeros((len(T), EXO.size))
    ri.kernels[0](T, full)
    ri.kernels[1](T, pos)
    world = slice(EXO["p_C"].start, EXO["p_C_ddot"].stop)
    assert np.array_equal(pos[:, world], full[:, world])
    assert not pos[:, :world.start].any() and not pos[:, world.stop:].any()     # nothing else written


@pytest.fixture(scope="module")
def sx_functions():
    """The SX functions of derivation/exo.py: the operations the generated C performs, in order."""
    from derivation import exo as exo_derivation
    return {f.name(): f for f in exo_derivation.build()}


@pytest.mark.parametrize("n", [0, 1, 7, 8, 9, 100])
def test_lane_kernels_equal_the_derivation(n, sx_functions):
    """Each lane of a map kernel is the derivation's SX function evaluated op by op (CasADi's virtual
    machine), bit for bit, tail lanes included; the compiled scalar functions agree to rounding (GCC's
    vectorizer may fuse an add-sub there: generated/exo.c is not what runs)."""
    platform, trajectory = make_platform(PLATFORMS["road_custom"]), make_trajectory(PLANS["custom"])
    t = T[:n][::-1].copy()
    for kernel in RunInputs(load_config(), platform, trajectory, 10, 1e-3, None).kernels:
        rows = np.full((n, EXO.size), np.nan)
        kernel(t, rows)
        f, c = sx_functions[kernel.name], function(kernel.name)
        width = 0
        for k in range(n):
            vm = np.concatenate([np.asarray(r).ravel() for r in f(t[k], kernel.params)])
            got = np.concatenate([rows[k, inputs_columns(f, i)] for i in range(f.n_out())])
            assert np.array_equal(got, vm), (kernel.name, k)
            compiled = np.concatenate([np.asarray(r).ravel() for r in c(t[k], kernel.params)])
            assert np.max(np.abs(compiled - vm)) <= 1e-15 * max(np.max(np.abs(vm)), 1.0)
            width = len(got)
        assert n == 0 or np.isnan(rows).sum() == n * (EXO.size - width)       # the other columns untouched


def inputs_columns(f, i: int) -> list[int]:
    """The exo columns output i of an exo function goes to (its name is an exo block or yd_<block>)."""
    name = f.name_out(i)
    if name.startswith("yd_"):
        s = YD[name[3:]]
        return list(range(EXO["yd"].start + s.start, EXO["yd"].start + s.stop))
    return list(range(EXO[name].start, EXO[name].stop))


def test_numpy_path_for_platforms_without_a_generated_function():
    cfg = load_config(sets=["platform.kind='expr'", "platform.expr.x='t'", "platform.expr.y='0.1*sin(t)'",
                            "platform.expr.z='0'", "sim.duration=0.5"])
    p = prepare(cfg)
    assert p.inputs.kernels is None
    assert run_simulation(cfg).status == "ok"


NOISY = ["sim.duration=0.73", "sim.dt=0.001", "sensors.platform.velocity_noise_std=0.05",
         "sensors.platform.attitude_noise_std=0.01", "sensors.platform.rate=77", "sensors.gyroscope.noise_std=0.01",
         "sensors.gyroscope.rate=333", "sensors.accelerometer.noise_std=0.1", "sensors.accelerometer.rate=90",
         "sensors.encoder_l.bias=0.01", "controller.platform_derivatives=2"]


@pytest.mark.parametrize("mode", ["continuous", "sampled"])
@pytest.mark.parametrize("kind", ["road", "expr", "extended"])
def test_blocks_give_the_whole_run_values(mode, kind):
    """Inputs computed block by block (any block size) equal one block over the whole run: the noise
    streams, the held samples across block edges, the platform errors' sample indexing (and the extended
    law's own sensors, appended to each block's errors and flags)."""
    sets = NOISY + [f"sim.mode='{mode}'", "sim.control_rate=250"]
    if kind == "expr":
        sets += ["platform.kind='expr'", "platform.expr.x='t'", "platform.expr.y='0.2*sin(t)'", "platform.expr.z='0'"]
    if kind == "extended":
        sets += ["controller.platform_imu=true", "sensors.platform_imu.gyro_noise_std=0.001",
                 "sensors.platform_imu.rate=125", "sensors.load_cell.noise_std=0.01", "sensors.load_cell.rate=80"]
    p = prepare(load_config(sets=sets))
    whole = p.inputs.tables()
    for size in (50, 150, 1000):
        blocks = list(_copies(p.inputs.blocks(size)))
        assert [b.k0 for b in blocks] == list(range(0, p.n_pad, size))
        for name in ("E_half", "errors") + (("flags",) if mode == "sampled" else ()):
            assert np.array_equal(np.concatenate([getattr(b, name) for b in blocks]), getattr(whole, name)), name
        E_int = np.concatenate([b.E_int[:-1] for b in blocks] + [blocks[-1].E_int[-1:]])
        assert np.array_equal(E_int, whole.E_int)
    assert np.any(whole.errors != 0) and np.any(whole.E_int[:, EXO["platform"]] != p.inputs.exact(p.t)[:, EXO["platform"]])
    if kind == "extended":
        from tethered_sim.world import sensors
        extra, extra_fresh = sensors.extra_perturbations(p.cfg["sensors"], p.n_pad, p.dt, p.cfg["sim"]["seed"])
        assert np.array_equal(whole.errors[:, -extra.shape[1]:], extra) and np.any(extra != 0)
        if mode == "sampled":
            assert np.array_equal(whole.flags[:, -extra.shape[1]:], extra_fresh)


def _copies(blocks):
    """Copies of the blocks (a block's arrays are reused by the next)."""
    for b in blocks:
        yield inputs.Block(b.k0, b.n, b.E_int.copy(), b.E_half.copy(), b.errors.copy(),
                           None if b.flags is None else b.flags.copy())


def test_sampled_mid_steps_hold_only_what_the_step_reads():
    p = prepare(load_config(sets=["sim.mode='sampled'", "sim.duration=0.2"]))
    assert p.inputs.half_position_only
    half = p.E_half
    world = slice(EXO["p_C"].start, EXO["p_C_ddot"].stop)
    assert not half[:, :world.start].any() and not half[:, world.stop:].any()
    t = (np.arange(p.n_pad) + 0.5) * p.dt
    assert np.array_equal(half[:, world], p.inputs.exact(t)[:, world])


def test_plan_steps_cover_the_checked_instants():
    for n_steps, dt, block in ((1, 1e-3, 4), (120000, 1e-3, 1024), (12345, 1e-3, 7), (999, 0.004, 10), (50, 0.02, 3)):
        stride = max(1, int(round(prepared.PLAN_CHECK_PERIOD / dt)))
        want = np.unique(np.r_[np.arange(0, n_steps + 1, stride), n_steps])
        got = np.concatenate(list(prepared.plan_steps(n_steps, dt, block)))
        assert np.array_equal(got, want)


def test_block_wise_plan_check_reports_the_earliest_violation():
    """A plan whose thrust limit is first exceeded late (after many blocks of instants) is refused with the
    message a check of every instant at once gives."""
    cfg = load_config(sets=["sim.duration=60", "limits.thrust_max=12.76"])
    ri = RunInputs(cfg, make_platform(cfg["platform"]), make_trajectory(cfg["trajectory"]), 1, 1e-3, None)
    steps = np.concatenate(list(prepared.plan_steps(60000, 1e-3, 10 ** 6)))
    rows = ri.exact(steps * 1e-3)
    nom = prepared.nominal_params(cfg)
    with pytest.raises(PlanError, match="thrust") as whole:
        prepared.check_plan(rows[:, EXO["yd"]], rows[:, EXO["platform"]], steps * 1e-3, nom, cfg["limits"])
    t = float(str(whole.value).split("t = ")[1].split(" s")[0])
    assert t > 5.0                                   # beyond 500 instants: many blocks of 100 below
    with pytest.raises(PlanError) as blocks:
        prepared.check_plan_blocks(ri, 60000, 1e-3, nom, cfg["limits"], block=100)
    assert str(blocks.value) == str(whole.value)
    prepared.clear_prepare_caches()
    with pytest.raises(PlanError) as run:
        prepare(cfg)
    assert str(run.value) == str(whole.value)


GOLDEN = Path(__file__).resolve().parent / "golden"


def test_golden_logs_with_the_jets_inputs(monkeypatch):
    """With the numpy jets as the inputs (the reference the generated functions replace), the block-wise loop
    gives the logs recorded before the generated inputs replaced the jets byte for byte (golden/jets_digests.json,
    on the recording machine kind), and the golden logs to 1e-9."""
    import json

    from tests.test_golden import GOLDEN as G, _machine
    jets = json.loads((GOLDEN / "jets_digests.json").read_text())
    monkeypatch.setattr(inputs, "kernels", lambda *a: None)
    same_machine = _machine() == jets["machine"]
    ref_logs = np.load(GOLDEN / "golden_logs.npz")
    for name, entry in sorted(G["runs"].items()):
        res = run_simulation(load_config(case=entry["case"], sets=entry["sets"]))
        assert res.status == entry["status"] and res.log.shape == (entry["rows"], entry["columns"])
        if same_machine:
            assert hashlib.sha256(np.ascontiguousarray(res.log, dtype="<f8").tobytes()).hexdigest() == jets["runs"][name], name
        ref = ref_logs[name]
        got = res.log[:: G["stride"]]
        finite = np.isfinite(ref).all(axis=1)
        np.testing.assert_allclose(got[finite], ref[finite], rtol=1e-9, atol=1e-9)


RSS = """
import resource, sys
from tethered_sim.config import load_config
from tethered_sim.sim import run_simulation
r = run_simulation(load_config(sets=["sim.mode='sampled'", "sim.duration=" + sys.argv[1], "sim.log_every=1000"]))
assert r.status == "ok", r.status
print(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss)
"""


@pytest.mark.slow
def test_memory_does_not_grow_with_the_duration():
    """Peak RSS of a 300 s run within 16 MB of a 30 s run's (the whole-run tables took 2.8 MB per second)."""
    def peak(duration: float) -> float:
        out = subprocess.run([sys.executable, "-c", RSS, str(duration)], capture_output=True, text=True, check=True)
        return int(out.stdout.split()[-1]) / 1024.0
    short, long = peak(30.0), peak(300.0)
    assert long - short < 16.0, (short, long)


def test_lanes_cross_block_edges_as_the_scalar_loop():
    """Lane-batched runs longer than a block of inputs (each lane moves to its run's next block on its own, a
    lane refilled after an early stop starts at its new run's first block) give the scalar loop's logs bit
    for bit."""
    from tethered_sim.sim import batch
    seconds = block_steps(prepared.chunk_size()) * 1e-3
    cfgs = [load_config(None, [f"sim.duration={seconds * f}", "metrics.settle_time=0.5", f"sim.seed={i}",
                               "sensors.gyroscope.noise_std=0.001", "sim.log_every=7"], "a")
            for i, f in enumerate((1.3, 2.05, 1.0, 2.6))]
    cfgs.append(load_config(None, [f"sim.duration={seconds * 1.5}", "truth.m_R_scale=0.95", "metrics.settle_time=0.5"], "b"))
    got = dict(batch.run_batch(cfgs))
    for i, cfg in enumerate(cfgs):
        ref = run_simulation(cfg)
        assert got[i].status == ref.status and np.array_equal(got[i].log, ref.log), i
