"""Closed-loop simulation: set-up, the loop over the fused generated step, results; many runs at once.

``run_simulation(cfg)`` runs one validated configuration (:func:`tethered_sim.config.load_config`)
and returns a :class:`SimResult`; :mod:`.batch` runs many on the lane-batched kernels.
"""
from __future__ import annotations

import time

from ..errors import ConfigError
from ..world import platform, sensors, trajectory
from .external import ControllerInput, load_controller, loop_external
from .loop import loop
from .prepared import Prepared, clear_prepare_caches, prepare, step_name
from .result import SimResult, finish

__all__ = ["ControllerInput", "Prepared", "SimResult", "clear_caches", "finish", "loop", "prepare", "run_simulation",
           "step_name"]


def run_simulation(cfg: dict, case: str = "a", progress=None, controller=None, platform=None,
                   trajectory=None) -> SimResult:
    """Run the closed loop for a validated config (tethered_sim.config.load_config).

    With controller.kind = "python", `controller` is the Python controller (tethered_sim.sim.external);
    None loads the one controller.python names. ``platform`` and ``trajectory`` objects replace the
    configured ones (see :func:`prepare`)."""
    wall0 = time.perf_counter()
    python = cfg["controller"]["kind"] == "python"
    if controller is not None and not python:
        raise ConfigError('controller: a Python controller object needs controller.kind = "python"')
    if python and controller is None:
        if not cfg["controller"]["python"]:
            raise ConfigError('controller.python: controller.kind = "python" needs FILE.py:NAME (or pass '
                              'controller= to tethered_sim.simulate)')
        controller = load_controller(cfg["controller"]["python"], cfg)
    p = prepare(cfg, platform, trajectory)
    t_loop = time.perf_counter()
    trace = loop_external(p, controller, progress) if python else loop(p, progress)
    return finish(p, trace, wall0, time.perf_counter() - t_loop)


def clear_caches() -> None:
    """Forget every per-process cache of set-up work (the passed plan checks, the last platform and
    plan samples of the numpy path): the next run starts cold, and their memory is released."""
    clear_prepare_caches()
    for module in (platform, trajectory, sensors):
        module.clear_caches()
