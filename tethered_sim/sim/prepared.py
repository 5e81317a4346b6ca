"""Closed-loop simulation of Sec. V: a thin Python loop over the generated fused step.

Per run: the exogenous inputs (platform motion, plan, sensor errors and flags) are set up to be
computed block by block as the loop goes (.inputs: nothing of the whole run is kept), the plan
is checked with the flatness map block by block, the initial state is built from the flat map
plus the configured errors, and the loop calls the generated chunk function (CHUNK RK4 steps of
controller, compensator, observer and truth per call) through the buffer fast path.
Vectors are the named layouts of tethered_sim.layout (from the manifest).
"""
from __future__ import annotations

import functools
from collections import OrderedDict
from typing import Iterator
from dataclasses import dataclass

import numpy as np

from ..errors import PlanError
from ..layout import C, CHUNK, EXO, PAR, U, X, X_BAR, YD, Z_HAT, Params, step_layouts
from ..native import FastCall, function, manifest
from ..physics.control import Gains
from ..physics.observer import hgo_gains
from ..physics.plant import truth_params as truth_params_vector, truth_state
from ..world.platform import make_platform
from ..world.trajectory import make_trajectory
from . import extensions
from . import truth as truth_models
from .compiled import library_function, library_layouts
from .inputs import RunInputs, Tables, exo_rows, truncate_platform

__all__ = ["PLAN_CHECK_PERIOD", "Prepared", "check_plan", "chunk_size", "clear_prepare_caches", "exo_rows",
           "flat_map", "gains_of", "initial_state", "log_every", "nominal_params", "prepare", "step_name",
           "truncate_platform", "truth_params"]

PLAN_CHECK_PERIOD = 0.01     # s: the desired trajectory is checked with the flat map at 100 Hz
PLAN_BLOCK = 1024            # plan-check instants per mapped flat-map call
# the passed plan checks (keys only: motion, plan, grid, parameters, limits), reused by runs of the
# same motion and plan (sweeps); a few hundred bytes each
_PLAN_CHECKED: OrderedDict = OrderedDict()
_PLAN_CHECKED_SIZE = 64


def nominal_params(cfg: dict) -> Params:
    v, w, e = cfg["vehicle"], cfg["winch"], cfg["environment"]
    return Params(m_R=v["m_R"], J_R=tuple(v["J_R"]), r_W=w["r_W"], J_W=w["J_W"], g=e["g"])


def truth_params(cfg: dict) -> Params:
    n, s = nominal_params(cfg), cfg["truth"]
    return Params(m_R=n.m_R * s["m_R_scale"], J_R=tuple(j * s["J_R_scale"] for j in n.J_R),
                  r_W=n.r_W * s["r_W_scale"], J_W=n.J_W * s["J_W_scale"], g=n.g)


def gains_of(cfg: dict) -> Gains:
    c = cfg["controller"]
    return Gains(tuple(c["poles_q"]), tuple(c["poles_fpsi"]), bool(c["integral"]), float(c["integral_pole"]))


@functools.lru_cache(maxsize=2)
def _flatness_map(n: int) -> FastCall:
    """The flat map over n instants in one call (CasADi map of the generated flatness)."""
    return FastCall(function("flatness").map(n))


def flat_map(yd: np.ndarray, plat: np.ndarray, params: Params) -> tuple[np.ndarray, np.ndarray]:
    """(x_bar (N, X_BAR.size), u (N, U.size)) of the flat map at N instants, PLAN_BLOCK per call."""
    n = len(yd)
    x_bar, u = np.empty((n, X_BAR.size)), np.empty((n, U.size))
    f = _flatness_map(PLAN_BLOCK)
    f.inp[2][:] = np.tile(params.vector(), PLAN_BLOCK)
    y_in, p_in = f.inp[0].reshape(PLAN_BLOCK, -1), f.inp[1].reshape(PLAN_BLOCK, -1)
    x_out, u_out = f.out[0].reshape(PLAN_BLOCK, -1), f.out[1].reshape(PLAN_BLOCK, -1)
    for lo in range(0, n, PLAN_BLOCK):
        m = min(PLAN_BLOCK, n - lo)
        y_in[:m], p_in[:m] = yd[lo:lo + m], plat[lo:lo + m]
        y_in[m:], p_in[m:] = y_in[0], p_in[0]          # padding: a repeat of a real instant
        f.eval()
        x_bar[lo:lo + m], u[lo:lo + m] = x_out[:m], u_out[:m]
    return x_bar, u


def check_plan(yd: np.ndarray, plat: np.ndarray, t: np.ndarray, params: Params, limits: dict) -> np.ndarray:
    """Flatness check of the desired trajectory; returns the nominal inputs (N, 5) or raises PlanError."""
    x_bar, u = flat_map(yd, plat, params)
    l, delta, f_L = yd[:, YD["l"].start], yd[:, YD["delta"].start], yd[:, YD["f_L"].start]
    f_R, tau_W_bar = u[:, U.index("f_R")], u[:, U.index("tau_W_bar")]
    R_zz = x_bar[:, X_BAR["R_R"].start + 8]              # e_z . R_R e_z: the thrust axis's vertical part
    checks = [
        (~np.isfinite(u).all(axis=1) | ~np.isfinite(x_bar).all(axis=1), "the flat map is undefined"),
        (l <= 0, "desired link length l <= 0"),
        (np.abs(delta) >= limits["delta_max"], f"|delta| >= limits.delta_max = {limits['delta_max']} rad"),
        (f_L <= 0, "desired tension f_L <= 0"),
        (f_R <= 0, "nominal thrust f_R <= 0"),
        (R_zz <= 0, "the thrust must point downwards (f_R <= 0 with the vehicle upright)"),
        (f_R > limits["thrust_max"], f"nominal thrust above limits.thrust_max = {limits['thrust_max']} N"),
        (np.abs(tau_W_bar) * params.r_W > limits["winch_torque_max"],
         f"nominal winch torque above limits.winch_torque_max = {limits['winch_torque_max']} N m"),
    ]
    violated = [(int(np.argmax(bad)), what) for bad, what in checks if bad.any()]
    if violated:
        k, what = min(violated, key=lambda kv: kv[0])           # the earliest violation
        detail = (f" (l = {l[k]:.4g} m, delta = {delta[k]:.4g} rad, f_L = {f_L[k]:.4g} N, "
                  f"f_R = {f_R[k]:.4g} N, tau_W = {tau_W_bar[k] * params.r_W:.4g} N m)")
        raise PlanError(f"planned trajectory infeasible at t = {t[k]:.3f} s: {what}{detail}")
    return u


def plan_steps(n_steps: int, dt: float, block: int) -> Iterator[np.ndarray]:
    """The steps the plan is checked at (every PLAN_CHECK_PERIOD, and the last step), `block` at a time."""
    stride = max(1, int(round(PLAN_CHECK_PERIOD / dt)))
    n_regular = n_steps // stride + 1                     # steps 0, stride, ... <= n_steps
    for lo in range(0, n_regular, block):
        steps = np.arange(lo, min(lo + block, n_regular)) * stride
        if lo + block >= n_regular and steps[-1] != n_steps:
            steps = np.r_[steps, n_steps]
        yield steps


def check_plan_blocks(inputs, n_steps: int, dt: float, params: Params, limits: dict,
                      block: int = 8 * PLAN_BLOCK) -> None:
    """check_plan over the whole run, `block` instants at a time (the earliest violation raises)."""
    for steps in plan_steps(n_steps, dt, block):
        t = steps * dt
        rows = inputs.exact(t)
        check_plan(rows[:, EXO["yd"]], rows[:, EXO["platform"]], t, params, limits)


def _gain_vector(cfg) -> np.ndarray:
    """The gains of the configured controller: the law's from poles, or a baseline preset."""
    if cfg["controller"]["kind"] == "faithful_baseline":
        return extensions.faithful_gains_of(cfg).vector()
    if cfg["controller"]["kind"] != "decoupling":      # the baseline's (a user's law reads none)
        from ..physics.baseline import HIGH_GAINS, LOW_GAINS
        return (HIGH_GAINS if cfg["controller"]["baseline_gains"] == "high" else LOW_GAINS).vector()
    return gains_of(cfg).vector()


def _par_vector(cfg, nom: Params, tru: Params) -> np.ndarray:
    obs = cfg["observer"]
    return PAR.pack(params_nom=nom.vector(), params_truth=truth_params_vector(tru.vector(), cfg["vehicle"]["link_offset"]),
                    gains=_gain_vector(cfg), hgo=hgo_gains(obs["roots"], obs["epsilon"]), h_W=cfg["environment"]["h_W"],
                    feedback_observer=1.0 if cfg["sim"]["feedback"] == "observer" else 0.0,
                    stop_on_slack=1.0 if cfg["sim"]["on_slack"] == "stop" else 0.0,
                    tau_scale=nom.r_W / tru.r_W, k_att=obs["attitude_filter_gain"],
                    **truth_models.par_blocks(cfg, tru.r_W))


def initial_state(cfg, exo0: np.ndarray, nom: Params, tru: Params):
    """Truth x and controller c at t0: the flat state of the plan plus the configured errors."""
    init = cfg["initial"]
    e = EXO.split(exo0)
    x_bar, u, _ = (np.asarray(a).ravel() for a in function("flatness")(e["yd"], e["platform"], nom.vector()))
    b = X_BAR.split(x_bar)
    b["q"] += init["q_error"]
    b["q_dot"] += init["q_dot_error"]
    if not b["q"][0] > 0:
        raise PlanError(f"initial.q_error makes the initial link length l = {b['q'][0]:.4g} m <= 0")
    R_C = e["R_C"].reshape(3, 3)
    v_C = R_C.T @ e["p_C_dot"]
    x = truth_state(x_bar, e["p_C"], R_C, v_C, e["w_C"], cfg["vehicle"]["link_offset"])
    (l, phi, delta), (l_dot, phi_dot, delta_dot) = b["q"], b["q_dot"]
    z_hat = Z_HAT.pack(l=l, l_dot=l_dot, phi=phi, phi_dot=phi_dot, delta=delta, delta_dot=delta_dot)
    z_hat += np.asarray(init["estimate_error"], dtype=float)
    c = C.pack(comp=np.concatenate([b["f_R"], b["f_R_dot"], b["tau_W_bar"], b["tau_W_bar_dot"]]), z_hat=z_hat,
               s_int=np.zeros(C["s_int"].stop - C["s_int"].start), u_hold=u,
               meas=np.zeros(C["meas"].stop - C["meas"].start),
               q_att=X.split(x)["q_R"])              # the attitude filter starts at the true attitude
    return x, c


def _whole_run(name: str, doc: str) -> property:
    """A whole-run input array of a Prepared (from Prepared.tables()), settable (a test's edit changes the run)."""
    def get(self):
        return getattr(self.tables(), name) if name != "flags" or self.sampled else None

    def set_(self, value) -> None:
        setattr(self.tables(), name, value)

    return property(get, set_, doc=doc + " (the whole run's: memory grows with the duration)")


@dataclass
class Prepared:
    """Everything the loop needs: the exogenous inputs (computed block by block as the loop goes),
    the initial state, the parameter vector."""

    cfg: dict
    dt: float
    n_steps: int
    chunk: int
    function: str                   # chunk_<step_name>
    inputs: RunInputs | Tables      # platform, plan, sensor errors and flags, block by block
    T_c: float
    par: np.ndarray                 # (PAR.size,)
    x0: np.ndarray                  # (X.size,)
    c0: np.ndarray                  # (C.size,)
    truth: Params
    nominal: Params
    layouts: dict                   # {input/output of the step: Layout} (tethered_sim.layout.step_layouts)
    log_every: int                  # steps between logged rows
    library: str | None = None      # controller.library of a compiled user controller (else the project's)

    @property
    def n_chunks(self) -> int:
        return -(-self.n_steps // self.chunk)

    @property
    def n_pad(self) -> int:
        """Steps the chunks take (n_steps rounded up to whole chunks)."""
        return self.n_chunks * self.chunk

    @property
    def sampled(self) -> bool:
        return self.inputs.sampled

    @property
    def t(self) -> np.ndarray:
        """(n_pad + 1,) the step times t_k = k dt (built on each access: it grows with the duration)."""
        return np.arange(self.n_pad + 1) * self.dt

    # The whole run's inputs as arrays: built on first access (memory grows with the duration; the
    # C export and tests), after which the loop reads them (an edited array changes the run).
    def tables(self) -> Tables:
        """The whole run's inputs (materialized once; the loop then reads these)."""
        if not isinstance(self.inputs, Tables):
            self.inputs = self.inputs.tables()
        return self.inputs

    E_int = _whole_run("E_int", "(n_pad + 1, EXO.size) at t_k")
    E_half = _whole_run("E_half", "(n_pad, EXO.size) at t_k + dt/2")
    errors = _whole_run("errors", "(n_pad, NOISE.size) sensor errors")
    flags = _whole_run("flags", "(n_pad, FLAGS.size) step flags in sampled mode, None in continuous mode")


def clear_prepare_caches() -> None:
    """Forget the plan checks of earlier runs."""
    _PLAN_CHECKED.clear()


def chunk_size() -> int:
    """Steps per generated chunk call (CHUNK of derivation/step.py, from the manifest)."""
    return CHUNK


# controller.kind -> suffix of its generated step functions (derivation/step.py CONTROLLERS)
_CONTROLLER_STEPS = {"decoupling": "", "baseline": "_baseline", "faithful_baseline": "_faithful", "python": "_external",
                     "compiled": "_user"}


def step_name(cfg: dict) -> str:
    """The generated step a config runs: continuous | sampled, the controller's suffix (_baseline, _faithful,
    _external for a Python controller, _user for a compiled one), _ext when an extension beyond the paper is on
    (tethered_sim.sim.extensions: the extended law's step) and the truth model's ([truth.*]: sim.truth.truth_suffix;
    the schema allows truth models with the law, its extensions and the baselines, not with a Python or compiled
    controller)."""
    return (("sampled" if cfg["sim"]["mode"] == "sampled" else "continuous")
            + _CONTROLLER_STEPS[cfg["controller"]["kind"]] + ("_ext" if extensions.enabled(cfg) else "")
            + truth_models.truth_suffix(cfg))


def log_every(cfg: dict) -> int:
    """Steps between logged rows: sim.log_every, or about 100 Hz when it is 0."""
    return int(cfg["sim"]["log_every"]) or max(1, int(round(0.01 / float(cfg["sim"]["dt"]))))


@np.errstate(all="ignore")     # non-finite samples are caught by the plan check and the step's flags
def prepare(cfg: dict, platform=None, trajectory=None) -> Prepared:
    """Set up the run: its inputs (computed block by block as the loop goes), the plan checked with the flat
    map, the initial state.

    ``platform`` / ``trajectory``: objects used instead of the configured ones (``sample(t)`` and
    ``sample(t, platform_sample)``, see tethered_sim.world.desired); their plan checks are not memoized.
    """
    sim = cfg["sim"]
    dt = float(sim["dt"])
    n_steps = int(round(float(sim["duration"]) / dt))
    if n_steps < 1:
        raise PlanError(f"sim.duration = {sim['duration']} s is shorter than one step sim.dt = {dt} s")
    chunk = chunk_size()
    n_pad = -(-n_steps // chunk) * chunk
    nom, tru = nominal_params(cfg), truth_params(cfg)
    given = platform is not None or trajectory is not None
    platform = make_platform(cfg["platform"]) if platform is None else platform
    trajectory = make_trajectory(cfg["trajectory"]) if trajectory is None else trajectory
    n_c, T_c = None, dt
    if sim["mode"] == "sampled":
        n_c = int(round(1.0 / (float(sim["control_rate"]) * dt)))
        T_c = n_c * dt
    function = "chunk_" + step_name(cfg)
    library = cfg["controller"]["library"] if cfg["controller"]["kind"] == "compiled" else None
    if library:
        library_function(library, function)      # compiled on first use, here rather than in the loop
    layouts = library_layouts(library, function) if library else step_layouts(function)
    # what the step reads at mid-steps (recorded by make generate; a user's library: everything)
    half_reads = manifest()["functions"].get(function, {}).get("reads", {}).get("exo_b", EXO.names())
    inputs = RunInputs(cfg, platform, trajectory, n_pad, dt, n_c, tuple(half_reads),
                       extra_sensors=extensions.enabled(cfg))

    plan_key = None
    if not given and platform.memo_key() is not None and trajectory.memo_key() is not None:
        plan_key = (platform.memo_key(), trajectory.memo_key(), n_steps, dt, tuple(nom.vector()),
                    repr(sorted(cfg["limits"].items())))
    if plan_key is None or plan_key not in _PLAN_CHECKED:
        check_plan_blocks(inputs, n_steps, dt, nom, cfg["limits"])
        if plan_key is not None:
            _PLAN_CHECKED[plan_key] = True
            while len(_PLAN_CHECKED) > _PLAN_CHECKED_SIZE:
                _PLAN_CHECKED.popitem(last=False)
    else:
        _PLAN_CHECKED.move_to_end(plan_key)

    exact0 = inputs.exact(np.zeros(1))[0]
    x0, c0 = initial_state(cfg, exact0, nom, tru)
    par = _par_vector(cfg, nom, tru)
    if extensions.enabled(cfg):                    # the extended law's vectors: the paper's, blocks appended
        par, c0 = extensions.append_blocks(cfg, par, c0, x0, exact0, nom)
    if layouts["x"].size != x0.size:                 # a truth model with states of its own (sim.truth)
        plan_t = np.arange(0, n_steps + 1, max(1, int(round(PLAN_CHECK_PERIOD / dt)))) * dt
        l_min = float(np.min(inputs.exact(plan_t)[:, EXO["yd"]][:, YD["l"].start]))
        P = layouts["par"].split(par)                # par, or par_ext: par's blocks first (by name)
        truth_models.check_step(cfg, l_min, P["params_truth"])
        u0 = truth_models.initial_input(layouts["c"].split(c0)["u_hold"], nom.r_W / tru.r_W)
        x0 = truth_models.extend_state(cfg, layouts["x"], x0, u0, exact0, P)
    return Prepared(cfg, dt, n_steps, chunk, function, inputs, T_c, par, x0, c0, tru, nom, layouts,
                    log_every(cfg), library)
