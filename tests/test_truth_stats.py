"""The truth statistics of a run (tethered_sim.sim.truth.TruthStats, summary.json's tether / actuators / wind)
against whole-run references written here from their definitions, on synthetic step logs with known answers:

* a slack interval runs from its first slack step (f_L <= 0) to the first taut step after it (t = k dt);
* its snap load is the peak tension within SNAP_WINDOW after re-tensioning (the re-tensioning step and the
  next steps of the window, cut short by the next slack step);
* a saturation event is an entry of a command into saturation (outside [lo, hi]); the time saturated counts
  every saturated step;
* the wind's mean and std over the steps, the largest airspeed |v_R - wind|.

The logs are fed block by block at awkward edges (1 step, across a slack run, a snap window and a saturated
stretch): the statistics must be the whole run's, whatever the blocks."""
import math

import numpy as np
import pytest

from tethered_sim.config import load_config
from tethered_sim.layout import X, layout
from tethered_sim.sim.truth import SNAP_WINDOW, TruthStats

DT = 1e-3
N = 3000
R_W = 0.05
CFG = load_config(sets=["truth.tether.kind='elastic'", "truth.actuators.enabled=true", "truth.actuators.thrust_min=1.0",
                        "truth.actuators.thrust_max=12.0", "truth.actuators.torque_max=[0.5, 0.6, 0.2]",
                        "truth.actuators.winch_torque_max=0.4", "truth.wind.enabled=true"])
LAY = layout("log_elastic")
# slack runs [a, b) of steps: at the start, one step long, snap windows cut short by the next slack run, at the end
SLACK = [(0, 10), (500, 520), (600, 601), (800, 805), (900, 950), (2950, N)]


def _tension(rng):
    f = 3.0 + 0.5 * np.sin(np.arange(N) * 0.01) + 0.01 * rng.standard_normal(N)
    for a, b in SLACK:
        f[a:b] = 0.0
    f[503] = -1e-12                          # <= 0 is slack
    f[620] = 9.0                             # inside the window after 601 (re-tension at 601 .. 850)
    f[601 + int(round(SNAP_WINDOW / DT)) + 3] = 20.0   # just after that window: not its snap load
    f[530] = 7.5                             # inside the window after 520 (cut short at 600)
    return f


def _log(rng):
    rows = np.zeros((N, LAY.size))
    rows[:, LAY["f_L"]] = _tension(rng)[:, None]
    u = np.column_stack([rng.uniform(2.0, 11.0, N), rng.uniform(-0.15, 0.15, (N, 3)), rng.uniform(-7.0, 7.0, N)])
    u[240:260, 0] = 12.5                     # thrust saturated across the block edge 249 | 250
    u[258, 0] = 12.0                         # (at the limit: not saturated) ... a second entry at 259
    u[1000:1003, 0] = 0.5                    # below thrust_min
    u[1500, 3] = -0.25                       # yaw torque beyond -0.2
    u[1700:1800, 4] = 8.5                    # |tau_W_bar| r_W = 0.425 N m > 0.4 N m
    u[2999, 1] = 0.7                         # the last step
    rows[:, LAY["u"]] = u
    rows[:, LAY["wind"]] = rng.normal([3.0, -1.0, 0.2], [0.7, 0.4, 0.2], (N, 3))
    x = np.zeros((N, X.size))
    x[:, X["v_R"]] = rng.normal(0.0, 1.0, (N, 3))
    rows[:, LAY["x"]] = x
    return rows


def _reference(rows) -> dict:
    f = rows[:, LAY["f_L"]][:, 0]
    slack = f <= 0
    window = int(round(SNAP_WINDOW / DT))
    intervals, snaps = [], []
    k = 0
    while k < N:
        if not slack[k]:
            k += 1
            continue
        a = k
        while k < N and slack[k]:
            k += 1
        intervals.append([a * DT, k * DT])
        if k < N:                                              # re-tensioned at k
            end = min(k + window, N)
            nxt = np.flatnonzero(slack[k:end])
            end = k + int(nxt[0]) if nxt.size else end
            w = f[k:end]
            snaps.append({"t": k * DT, "t_peak": (k + int(np.argmax(w))) * DT, "peak_f_L": float(w.max())})
    a = CFG["truth"]["actuators"]
    lo = np.r_[a["thrust_min"], -np.asarray(a["torque_max"]), -a["winch_torque_max"] / R_W]
    hi = np.r_[a["thrust_max"], a["torque_max"], a["winch_torque_max"] / R_W]
    u = rows[:, LAY["u"]]
    sat = (u < lo) | (u > hi)
    entries = sat & ~np.vstack([np.zeros((1, 5), bool), sat[:-1]])
    w = rows[:, LAY["wind"]]
    v = X.split(rows[:, LAY["x"]])["v_R"]
    return {"intervals": intervals, "snaps": snaps, "slack_time": slack.sum() * DT, "slack_count": len(intervals),
            "events": entries.sum(axis=0), "sat_time": sat.sum(axis=0) * DT, "max_f_L": f.max(),
            "wind_mean": w.mean(axis=0), "wind_std": w.std(axis=0),
            "airspeed": np.linalg.norm(v - w, axis=1).max()}


@pytest.mark.parametrize("edges", [[0, N], [0, 1, 249, 250, 510, 601, 777, 2000, 2001, 2999, N],
                                   list(range(0, N, 50)) + [N]])
def test_truth_statistics_are_the_whole_runs_definitions(edges):
    rng = np.random.default_rng(5)
    rows = _log(rng)
    ref = _reference(rows)
    st = TruthStats(CFG, LAY, DT, R_W)
    for k0, k1 in zip(edges[:-1], edges[1:]):
        st.add(k0, rows[k0:k1])
    got = st.result()
    t = got["tether"]
    assert t["slack_intervals"] == [pytest.approx(i) for i in ref["intervals"]]
    assert t["slack_count"] == ref["slack_count"] == len(SLACK)
    assert t["slack_time"] == pytest.approx(ref["slack_time"])
    assert len(t["snap_loads"]) == len(ref["snaps"]) == len(SLACK) - 1
    for g, r in zip(t["snap_loads"], ref["snaps"]):
        assert g == pytest.approx(r)
    assert t["snap_loads"][1]["peak_f_L"] == 7.5 and t["snap_loads"][2]["peak_f_L"] == 9.0   # the known spikes
    assert t["max_snap_load"] == pytest.approx(max(s["peak_f_L"] for s in ref["snaps"]))
    assert t["max_f_L"] == pytest.approx(ref["max_f_L"]) and t["max_f_L"] == 20.0
    act = got["actuators"]
    names = ("f_R", "tau_x", "tau_y", "tau_z", "tau_W_bar")
    assert [act[n]["events"] for n in names] == ref["events"].tolist()
    assert [act[n]["time"] for n in names] == pytest.approx(ref["sat_time"].tolist())
    assert act["events"] == int(ref["events"].sum())
    wind = got["wind"]
    np.testing.assert_allclose(wind["mean"], ref["wind_mean"], rtol=1e-12)
    np.testing.assert_allclose(wind["std"], ref["wind_std"], rtol=1e-9)
    assert wind["max_airspeed"] == pytest.approx(ref["airspeed"])


def test_known_saturation_counts():
    """The saturated stretches _log plants, counted by hand: the thrust enters saturation three times (240, 259;
    258 is at the limit, not beyond; 1000), the yaw torque once, the winch once, the roll torque at the last step."""
    rows = _log(np.random.default_rng(5))
    st = TruthStats(CFG, LAY, DT, R_W)
    for k0 in range(0, N, 250):
        st.add(k0, rows[k0:k0 + 250])
    act = st.result()["actuators"]
    assert act["f_R"]["events"] == 3 and act["f_R"]["time"] == pytest.approx((18 + 1 + 3) * DT)
    assert act["tau_z"]["events"] == 1 and act["tau_W_bar"]["events"] == 1
    assert act["tau_W_bar"]["time"] == pytest.approx(100 * DT)
    assert act["tau_x"]["events"] == 1 and act["tau_y"]["events"] == 0
    assert math.isclose(st.result()["tether"]["slack_intervals"][0][1], 10 * DT)
