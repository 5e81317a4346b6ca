"""The extensions' claim figures (tethered_sim.paper.extension_runs): run the named runs, print a table.

    .venv/bin/python examples/extension_figures.py [--signs] [NAME_PREFIX ...]

`tethered-sim cases` measures the target runs and the sign combinations as claims (variant "extension").
"""
import sys
from concurrent.futures import ProcessPoolExecutor

import numpy as np

from tethered_sim.paper import extension_runs as X
from tethered_sim.paper.claims import POSITION_SMALL, TENSION_SMALL, YAW_SMALL


def one(item):
    name, spec = item
    return name, X.run_named({name: spec})[name]


def fmt(v, spec=".3g"):
    return "-" if v is None else format(v, spec)


def holds(f, yaw):
    """The extension target: the run finishes, position <= 0.05 m, tension <= 0.25 N (and yaw <= 2 deg, case c)."""
    ok = f["status"] == "ok" and "position_max" in f and f["position_max"] <= POSITION_SMALL and \
        f["tension_max"] <= TENSION_SMALL
    return ok and (not yaw or f["yaw_max"] <= YAW_SMALL)


args = [a for a in sys.argv[1:] if not a.startswith("--")]
specs = dict(X.SIGN_RUNS) if "--signs" in sys.argv else dict(X.RUNS)
if args:
    specs = {k: v for k, v in specs.items() if any(k.startswith(a) for a in args)}
with ProcessPoolExecutor(2) as pool:
    res = dict(pool.map(one, specs.items()))
print("| run | status | pos. max [m] | f_L max err. [N] | yaw max [deg] | min f_L [N] | m_hat end / true [kg] | holds |")
print("|---|---|---|---|---|---|---|---|")
for name in specs:
    f = res[name]
    mass = f"{f['m_hat_end']:.4f} / {f['m_true']:.4f}" if "m_hat_end" in f else "-"
    yaw = None if "yaw_max" not in f else np.degrees(f["yaw_max"])
    print(f"| {name}: {f['label']} | {f['status']} | {fmt(f.get('position_max'))} | {fmt(f.get('tension_max'))} | "
          f"{fmt(yaw)} | {fmt(f['min_f_L'])} | {mass} | {'yes' if holds(f, name.startswith('c')) else 'no'} |")
