"""Your own controller in the loop: a Python callable, called at every controller update of the sampled mode.

The run is the simulator's own (same sensors, observer, truth, stop conditions and results); only the
law is yours. At each update (every 1/sim.control_rate s) the generated `sense_external` reads the
sensors, reconstructs the attitude (W_R, Sec. IV) and gives the state the paper's law would get (the
observer's estimate, or the truth with sim.feedback = "state"); your controller returns the inputs,
which the generated step `step_sampled_external` holds until the next update (zero-order hold) while
it integrates the truth and advances the observer, exactly as the sampled mode does for the baseline.

The interface (see README, *Your own controller*)::

    def controller(inp: ControllerInput) -> array of 5:   # f_R [N], tau_R (3, body) [N m], tau_W_bar [N]
        ...

``inp`` has the time ``t`` [s], the state estimate ``x_bar`` (layout x_bar: ``inp.q``, ``inp.q_dot``,
``inp.R_R`` (3x3), ``inp.w_R``), the tension estimate ``f_L_hat`` (w_8), the platform as the controller
knows it (w_1, layout platform), the desired outputs ``yd`` (layout yd) and the nominal ``params``. A
controller may have a ``reset(cfg)`` method, called once before the run. tau_W_bar = tau_W / r_W is the
winch torque in the model's units (nominal radius), as the baseline's output.
"""
from __future__ import annotations

import importlib.util
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import ConfigError, ControllerError
from ..layout import EXO, FLAGS, PAR, PLATFORM, U, X_BAR, YD
from ..native import FastCall
from .inputs import block_steps
from .loop import Trace, TraceBuffer
from .prepared import Prepared

__all__ = ["ControllerInput", "load_controller", "loop_external"]


@dataclass(frozen=True)
class ControllerInput:
    """What a controller reads at an update (arrays in the layouts of tethered_sim.layout)."""

    t: float
    x_bar: np.ndarray          # the state fed back (layout x_bar; its compensator entries are not meaningful)
    f_L_hat: float             # tension estimate w_8 [N]
    platform: np.ndarray       # w_1 as the controller knows it (layout platform)
    yd: np.ndarray             # desired outputs and derivatives (layout yd)
    params: np.ndarray         # nominal parameters (layout params)

    @property
    def q(self) -> np.ndarray:
        """(l, phi, delta) [m, rad]."""
        return self.x_bar[X_BAR["q"]]

    @property
    def q_dot(self) -> np.ndarray:
        return self.x_bar[X_BAR["q_dot"]]

    @property
    def R_R(self) -> np.ndarray:
        """Vehicle attitude (body -> world), 3x3."""
        return self.x_bar[X_BAR["R_R"]].reshape(3, 3)

    @property
    def w_R(self) -> np.ndarray:
        """Body rates [rad/s]."""
        return self.x_bar[X_BAR["w_R"]]

    def desired(self, name: str) -> np.ndarray:
        """y_d of one output with its derivatives: "l", "phi", "delta" (0..4), "f_L", "psi" (0..2)."""
        return self.yd[YD[name]]

    def plat(self, name: str) -> np.ndarray:
        """One block of w_1: "R_C" (9, row-major), "v_C", "v_C_dot", ..., "w_C", ... (platform frame)."""
        return self.platform[PLATFORM[name]]


def load_controller(spec: str, cfg: dict):
    """The controller of `controller.python = "FILE.py:NAME"`: NAME(cfg) from FILE (a class or a factory)."""
    file, sep, name = spec.rpartition(":")
    if not sep or not file or not name.isidentifier():
        raise ConfigError(f"controller.python: {spec!r}: expected FILE.py:NAME, e.g. examples/controllers/pd.py:make")
    path = Path(file)
    if not path.is_file():
        raise ConfigError(f"controller.python: {file!r}: no such file")
    mod_name = f"tethered_sim_user_controller_{abs(hash(str(path.resolve())))}"
    spec_ = importlib.util.spec_from_file_location(mod_name, path)
    module = importlib.util.module_from_spec(spec_)
    sys.modules[mod_name] = module
    spec_.loader.exec_module(module)            # the user's own code: its errors show as they are
    factory = getattr(module, name, None)
    if not callable(factory):
        raise ConfigError(f"controller.python: {file!r} has no callable {name!r}")
    return factory(cfg)


def _check_output(u, t: float) -> np.ndarray:
    try:
        arr = np.asarray(u, dtype=float).ravel()
    except (TypeError, ValueError):
        arr = np.full(0, np.nan)
    if arr.size != U.size or not np.isfinite(arr).all():
        text = repr(u) if len(repr(u)) <= 80 else repr(u)[:77] + "..."
        raise ControllerError(f"the controller returned {text} at t = {t:.4f} s: expected {U.size} finite numbers "
                              "(f_R [N], tau_R (3) [N m], tau_W_bar [N])")
    return arr


def loop_external(p: Prepared, controller, progress=None) -> Trace:
    """The sampled-mode loop with `controller` deciding the inputs at every update, one generated step per
    call, over the inputs' blocks; returns the run's Trace as tethered_sim.sim.loop.loop does."""
    if not p.sampled:
        raise ConfigError('controller.kind = "python" runs in the sampled mode: set sim.mode = "sampled"')
    if hasattr(controller, "reset"):
        controller.reset(p.cfg)
    step, sense = FastCall("step_sampled_external"), FastCall("sense_external")
    L = p.layouts
    n_steps = p.n_steps
    size = block_steps(p.chunk)
    logs = np.zeros((size, L["log"].size))
    # the step's own input buffers; x and c are shared with sense_external (bound once, copied into)
    x, c, exo_a, exo_b, exo_c, noise, par, dt, flag, T_c, u_ext = step.inp
    par[:], dt[:], T_c[:] = p.par, p.dt, p.T_c
    for i, a in ((0, x), (1, c), (2, exo_a), (3, noise), (4, par), (5, flag)):
        sense.bind_input(i, a)
    x[:], c[:] = p.x0, p.c0
    x_next, c_next, log_k, code_k, diag_k = step.out
    x_bar, w8 = sense.out
    params = PAR.split(p.par)["params_nom"].copy()
    upd = FLAGS.index("update")
    buf = TraceBuffer(p)
    report_every = max(1, n_steps // 100)
    stop_code, stop_step, stop_diag = 0, n_steps, None
    for block in p.inputs.blocks(size):
        E_int, E_half, errors, flags = block.E_int, block.E_half, block.errors, block.flags
        platform, yd = E_int[:, EXO["platform"]], E_int[:, EXO["yd"]]
        end = min(block.n, n_steps - block.k0)
        for i in range(end):
            k = block.k0 + i
            exo_a[:], exo_b[:], exo_c[:], noise[:], flag[:] = E_int[i], E_half[i], E_int[i + 1], errors[i], flags[i]
            if flag[upd] > 0.5:
                sense.eval()
                t = k * p.dt
                u_ext[:] = _check_output(controller(ControllerInput(t, x_bar.copy(), float(w8[0]), platform[i].copy(),
                                                                     yd[i].copy(), params)), t)
            step.eval()
            logs[i] = log_k
            if code_k[0]:
                stop_code, stop_step, stop_diag = int(code_k[0]), k, diag_k.copy()
                end = i + 1
                break
            x[:], c[:] = x_next, c_next
            if progress is not None and k % report_every == 0:
                progress(k / n_steps)
        buf.add(block, logs, block.k0 + end)
        if stop_code:
            break
    if progress is not None:
        progress(1.0)
    return buf.trace(stop_code, stop_step, stop_diag)
