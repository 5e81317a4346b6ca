"""Vector layouts of the generated functions, read from generated/manifest.json.

derivation/layout.py is their single source: `make generate` writes every layout (an ordered list of
named blocks) into the manifest, with the layout of each input and output of the step functions. Here
they become :class:`Layout` objects whose blocks are slices, so no module spells an index or a size:

    from tethered_sim.layout import EXO, YD
    yd = exo_rows[:, EXO["yd"]]          # the desired outputs of every row
    f_L_d = yd[:, YD["f_L"]][:, 0]

Matrices are row-major; quaternions scalar first, body -> world.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .native import manifest

__all__ = ["Layout", "Params", "layout", "step_layouts", "CODES", "CHUNK", "LOG_COLUMNS",
           "X_BAR", "PLATFORM", "PARAMS", "TRUTH_PARAMS", "YD", "GAINS", "BASELINE_GAINS", "U_BAR", "U",
           "X", "COMP", "Z_HAT", "MEAS", "C", "EXO", "NOISE", "PAR", "FLAGS", "LOG", "DIAG",
           "TETHER_PARAMS", "ACTUATOR_PARAMS", "AIR_PARAMS"]


class Layout:
    """An ordered list of named blocks; ``layout[block]`` is the block's slice."""

    def __init__(self, name: str, blocks, doc: str = ""):
        self.name, self.doc = name, doc
        self.blocks = tuple((str(b), int(n)) for b, n in blocks)
        self._slices, k = {}, 0
        for b, n in self.blocks:
            self._slices[b] = slice(k, k + n)
            k += n
        self.size = k

    def __getitem__(self, block: str) -> slice:
        try:
            return self._slices[block]
        except KeyError:
            raise KeyError(f"layout {self.name} has no block {block!r} (blocks: "
                           f"{', '.join(b for b, _ in self.blocks)})") from None

    def __contains__(self, block: str) -> bool:
        return block in self._slices

    def index(self, block: str) -> int:
        """The index of a one-element block."""
        s = self[block]
        if s.stop - s.start != 1:
            raise ValueError(f"layout {self.name}: block {block!r} has {s.stop - s.start} elements, not 1")
        return s.start

    def names(self) -> list[str]:
        return [b for b, _ in self.blocks]

    def pack(self, **blocks) -> np.ndarray:
        """The vector of this layout from every one of its blocks (sizes checked)."""
        missing = [b for b, _ in self.blocks if b not in blocks]
        extra = [b for b in blocks if b not in self._slices]
        if missing or extra:
            raise ValueError(f"layout {self.name}: missing blocks {missing}, unknown blocks {extra}")
        out = np.empty(self.size)
        for b, n in self.blocks:
            v = np.asarray(blocks[b], dtype=float).ravel()
            if v.size != n:
                raise ValueError(f"layout {self.name}: block {b!r} needs {n} values, got {v.size}")
            out[self._slices[b]] = v
        return out

    def split(self, v) -> dict:
        """{block: view} of a vector (or of the last axis of an array) of this layout."""
        v = np.asarray(v)
        if v.shape[-1] != self.size:
            raise ValueError(f"layout {self.name}: needs {self.size} values, got {v.shape[-1]}")
        return {b: v[..., s] for b, s in self._slices.items()}

    def __repr__(self) -> str:
        return f"Layout({self.name!r}, {self.size}: {', '.join(f'{b}[{n}]' for b, n in self.blocks)})"


def layout(name: str) -> Layout:
    """The layout `name` of the manifest."""
    entry = manifest()["layouts"].get(name)
    if entry is None:
        raise KeyError(f"no layout {name!r} in generated/manifest.json: run `make generate`")
    return Layout(name, entry["blocks"], entry.get("doc", ""))


def step_layouts(function: str) -> dict[str, Layout]:
    """{input/output name: Layout} of a generated step or chunk function."""
    return {k: layout(v) for k, v in manifest()["functions"][function]["layouts"].items()}


X_BAR, PLATFORM, PARAMS, TRUTH_PARAMS, YD, GAINS, BASELINE_GAINS, U_BAR, U = (
    layout(n) for n in ("x_bar", "platform", "params", "truth_params", "yd", "gains", "baseline_gains", "u_bar", "u"))
X, COMP, Z_HAT, MEAS, C, EXO, NOISE, PAR, FLAGS, LOG, DIAG = (
    layout(n) for n in ("x", "comp", "z_hat", "meas", "c", "exo", "noise", "par", "flags", "log", "diag"))
TETHER_PARAMS, ACTUATOR_PARAMS, AIR_PARAMS = (layout(n) for n in ("tether_params", "actuator_params", "air_params"))
CODES: dict = dict(manifest()["codes"])           # stop codes of the step (bit sum)

# The run log as written to log.csv (tethered_sim.sim.log assembles it from the step's log and exo blocks).
LOG_COLUMNS = (
    "t",
    # true state and outputs
    "l", "phi", "delta", "l_dot", "phi_dot", "delta_dot", "f_L", "psi",
    # vehicle attitude (unit quaternion, scalar first, body to world) and body angular velocity
    "qw", "qx", "qy", "qz",
    "wx", "wy", "wz",
    # vehicle and platform positions in the world frame, platform attitude quaternion
    "px", "py", "pz",
    "pcx", "pcy", "pcz",
    "qcw", "qcx", "qcy", "qcz",
    # inputs
    "f_R", "tau_x", "tau_y", "tau_z", "tau_W_bar",
    # desired outputs
    "l_d", "phi_d", "delta_d", "f_L_d", "psi_d",
    # observer estimates
    "l_hat", "phi_hat", "delta_hat", "l_dot_hat", "phi_dot_hat", "delta_dot_hat", "f_L_hat", "psi_hat",
)

CHUNK: int = int(manifest()["constants"]["chunk"])  # steps per generated chunk call


@dataclass(frozen=True)
class Params:
    """Physical parameters (SI): vehicle mass and diagonal inertia, winch radius and inertia, gravity."""

    m_R: float = 1.0
    J_R: tuple = (0.25, 0.25, 0.25)
    r_W: float = 0.2
    J_W: float = 0.15
    g: float = 9.81

    @property
    def J_W_bar(self) -> float:
        return self.J_W / self.r_W**2

    def vector(self) -> np.ndarray:
        """The `params` vector (m_R, J_R, J_W_bar, g) of the generated functions."""
        return PARAMS.pack(m_R=self.m_R, J_R=self.J_R, J_W_bar=self.J_W_bar, g=self.g)


def pack_xbar(q, q_dot, R, w, f_R, f_R_dot, tau_W_bar, tau_W_bar_dot) -> np.ndarray:
    return X_BAR.pack(q=q, q_dot=q_dot, R_R=R, w_R=w, f_R=f_R, f_R_dot=f_R_dot, tau_W_bar=tau_W_bar,
                      tau_W_bar_dot=tau_W_bar_dot)


def pack_platform(R_C, v, w) -> np.ndarray:
    """R_C (3,3), v (4,3): v_C and derivatives, w (4,3): w_C and derivatives -> (33,)."""
    v, w = np.reshape(v, (4, 3)), np.reshape(w, (4, 3))
    return PLATFORM.pack(R_C=R_C, v_C=v[0], v_C_dot=v[1], v_C_ddot=v[2], v_C_dddot=v[3],
                         w_C=w[0], w_C_dot=w[1], w_C_ddot=w[2], w_C_dddot=w[3])


def pack_yd(q_derivs, f_L_derivs, psi_derivs) -> np.ndarray:
    """q_derivs (3,5), f_L_derivs (3,), psi_derivs (3,) -> (21,)."""
    q = np.reshape(q_derivs, (3, 5))
    return YD.pack(l=q[0], phi=q[1], delta=q[2], f_L=f_L_derivs, psi=psi_derivs)
