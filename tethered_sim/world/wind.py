"""Wind for the truth: a mean wind plus Dryden gusts (MIL-F-8785C forms), seeded like the sensors.

The gust components (u along the horizontal mean wind, v across it, w vertical) are the outputs of the
Dryden shaping filters driven by white noise, with the frozen-turbulence speed V = |mean wind| (horizontal):

    H_u(s) = sigma_u sqrt(2 L_u / (pi V)) / (1 + (L_u / V) s)
    H_v(s) = sigma_v sqrt(L_v / (pi V)) (1 + sqrt(3) (L_v / V) s) / (1 + (L_v / V) s)^2      (w likewise)

so that the one-sided PSDs (sigma^2 = int_0^inf Phi(omega) d omega) are those of MIL-F-8785C:
    Phi_u(omega) = sigma_u^2 (2 L_u / (pi V)) / (1 + (L_u omega / V)^2)
    Phi_v(omega) = sigma_v^2 (L_v / (pi V)) (1 + 3 (L_v omega / V)^2) / (1 + (L_v omega / V)^2)^2.
(White noise of intensity pi: E[n(t) n(s)] = pi delta(t - s).)

The filters are discretized exactly on the sample grid (state transition and noise covariance in closed
form: a simple pole and a double pole), started in their stationary distribution, so the samples are
the continuous process sampled, with no hold or discretization error. The noise comes in pages of PAGE
samples, page p drawn from numpy's default_rng([seed, STREAM, p]): a GustStream produces the same values
however a run's samples are split into blocks (blocks must be asked for in order; the filter state carries
over). The step samples the wind at t_k and t_k + dt/2 (the RK4 stage times): one stream on the
half-step grid serves both.
"""
from __future__ import annotations

import math

import numpy as np

__all__ = ["GustStream", "PAGE", "STREAM", "dryden_psd", "mil_f_8785c_low_altitude", "wind_axes"]

PAGE = 4096              # noise samples per page (one rng per page)
STREAM = 101             # rng stream id of the gusts: default_rng([seed, STREAM, page]); the sensors use [seed, i]
_FT = 0.3048             # m per ft


def mil_f_8785c_low_altitude(h: float, w20: float) -> tuple[list, list]:
    """(sigma [m/s], L [m]) of the MIL-F-8785C low-altitude model (u, v, w) at height h [m] (clipped to
    10..1000 ft) for the wind speed W20 [m/s] at 20 ft: sigma_w = 0.1 W20, sigma_u = sigma_v = sigma_w /
    (0.177 + 0.000823 h)^0.4, L_w = h, L_u = L_v = h / (0.177 + 0.000823 h)^1.2 (h in ft)."""
    hf = min(max(h / _FT, 10.0), 1000.0)
    base = 0.177 + 0.000823 * hf
    s_w = 0.1 * w20
    s_u = s_w / base**0.4
    L_u = hf / base**1.2 * _FT
    return [s_u, s_u, s_w], [L_u, L_u, hf * _FT]


def dryden_psd(omega, sigma: float, L: float, V: float, axis: str) -> np.ndarray:
    """One-sided PSD [(m/s)^2 / (rad/s)] of a Dryden gust component at angular frequencies omega [rad/s]."""
    x = (L * np.asarray(omega, dtype=float) / V) ** 2
    if axis == "u":
        return sigma**2 * (2 * L / (math.pi * V)) / (1 + x)
    return sigma**2 * (L / (math.pi * V)) * (1 + 3 * x) / (1 + x) ** 2


def wind_axes(mean) -> np.ndarray:
    """(3, 3) rows e_u (horizontal mean-wind direction), e_v = e_z x e_u, e_w = e_z (world frame)."""
    m = np.asarray(mean, dtype=float)
    hor = math.hypot(m[0], m[1])
    if hor <= 0:
        raise ValueError("Dryden gusts need a horizontal mean wind (frozen turbulence carried by it)")
    e_u = np.array([m[0] / hor, m[1] / hor, 0.0])
    return np.array([e_u, [-e_u[1], e_u[0], 0.0], [0.0, 0.0, 1.0]])


def _integrals(a: float, h: float) -> tuple[float, float, float]:
    """I_k = int_0^h t^k exp(-2 a t) dt for k = 0, 1, 2 (series for small 2 a h: no cancellation)."""
    x = 2 * a * h
    if x < 0.5:
        out = []
        for k in range(3):
            term, total, j = 1.0, 0.0, 0
            while True:
                add = term / (k + j + 1)
                total += add
                if abs(add) < 1e-18 * abs(total):
                    break
                j += 1
                term *= -x / j
            out.append(h ** (k + 1) * total)
        return tuple(out)
    e = math.exp(-x)
    return ((1 - e) / (2 * a), (1 - e * (1 + x)) / (4 * a * a), (2 - e * (2 + 2 * x + x * x)) / (8 * a**3))


class _Axis:
    """One Dryden filter x' = A x + B n, y = C x (noise intensity pi), exactly discretized for step h."""

    def __init__(self, sigma: float, L: float, V: float, h: float, first_order: bool):
        q = math.pi
        a = V / L
        if first_order:            # H = K / (1 + s / a): x' = -a x + n, y = K a x
            K = sigma * math.sqrt(2 * L / (math.pi * V))
            self.Phi = np.array([[math.exp(-a * h)]])
            self.Q = np.array([[q * (1 - math.exp(-2 * a * h)) / (2 * a)]])
            self.P = np.array([[q / (2 * a)]])
            self.C = np.array([K * a])
        else:                      # H = K (1 + sqrt3 s / a) / (1 + s / a)^2, controllable canonical form
            K = sigma * math.sqrt(L / (math.pi * V))
            e = math.exp(-a * h)
            self.Phi = e * np.array([[1 + a * h, h], [-a * a * h, 1 - a * h]])
            I0, I1, I2 = _integrals(a, h)
            self.Q = q * np.array([[I2, I1 - a * I2], [I1 - a * I2, I0 - 2 * a * I1 + a * a * I2]])
            self.P = q * np.array([[1 / (4 * a**3), 0.0], [0.0, 1 / (4 * a)]])
            self.C = np.array([K * a * a, K * math.sqrt(3) * a])
        self.n = len(self.C)
        self.Lq = _sqrt_psd(self.Q)
        self.LP = _sqrt_psd(self.P)


def _sqrt_psd(M: np.ndarray) -> np.ndarray:
    """A square root S (S S^T = M) of a symmetric positive semi-definite matrix."""
    lam, V = np.linalg.eigh(M)
    return V * np.sqrt(np.clip(lam, 0.0, None))


class GustStream:
    """Dryden gust samples (world frame, m/s) at t = k h, k = 0, 1, ..., produced block by block in order."""

    def __init__(self, sigma, length_scale, mean, h: float, seed: int):
        self.axes = wind_axes(mean)
        V = math.hypot(mean[0], mean[1])
        self.filters = [_Axis(float(sigma[0]), float(length_scale[0]), V, h, True),
                        _Axis(float(sigma[1]), float(length_scale[1]), V, h, False),
                        _Axis(float(sigma[2]), float(length_scale[2]), V, h, False)]
        self.dims = [f.n for f in self.filters]
        self.seed = int(seed)
        z0 = np.random.default_rng([self.seed, STREAM + 1, 0]).standard_normal(sum(self.dims))
        self.state, k = [], 0
        for f in self.filters:                           # stationary start
            self.state.append(f.LP @ z0[k:k + f.n])
            k += f.n
        self.k = 0
        self._page, self._page_data = -1, None

    def _noise(self, k0: int, n: int) -> np.ndarray:
        out = np.empty((n, sum(self.dims)))
        done = 0
        while done < n:
            k = k0 + done
            page, off = divmod(k, PAGE)
            if page != self._page:
                self._page = page
                self._page_data = np.random.default_rng([self.seed, STREAM, page]).standard_normal(
                    (PAGE, sum(self.dims)))
            m = min(n - done, PAGE - off)
            out[done:done + m] = self._page_data[off:off + m]
            done += m
        return out

    def _world(self, y: np.ndarray) -> np.ndarray:
        """Gust-axes samples (n, 3) in the world frame, element by element (a BLAS product could sum in an
        order that depends on n, and the blocks would then differ in the last bit)."""
        A = self.axes
        return y[:, 0:1] * A[0] + y[:, 1:2] * A[1] + y[:, 2:3] * A[2]

    def peek(self) -> np.ndarray:
        """The next sample (3,) without taking it (it needs no noise: the output of the current state), with
        the arithmetic of `next`."""
        (cu,), (vc0, vc1), (wc0, wc1) = (f.C.tolist() for f in self.filters)
        (xu,), (v0, v1), (w0, w1) = (x.tolist() for x in self.state)
        return self._world(np.array([[cu * xu, vc0 * v0 + vc1 * v1, wc0 * w0 + wc1 * w1]]))[0]

    def next(self, n: int) -> np.ndarray:
        """The next n samples, (n, 3) in the world frame (one sample after another: the same arithmetic
        whatever the blocks)."""
        z = self._noise(self.k, n).tolist()
        fu, fv, fw = self.filters
        (pu,), (lu,), (cu,) = fu.Phi[0], fu.Lq[0], fu.C
        (xu,), xv, xw = (float(v) for v in self.state[0]), [float(v) for v in self.state[1]], \
            [float(v) for v in self.state[2]]
        out = []
        second = []
        for f, x in ((fv, xv), (fw, xw)):
            (a, b), (c, d) = f.Phi.tolist()
            (la, lb), (lc, ld) = f.Lq.tolist()
            c0, c1 = f.C.tolist()
            second.append((a, b, c, d, la, lb, lc, ld, c0, c1))
        (va, vb, vc, vd, vla, vlb, vlc, vld, vc0, vc1), (wa, wb, wc, wd, wla, wlb, wlc, wld, wc0, wc1) = second
        v0, v1 = xv
        w0, w1 = xw
        for z0, z1, z2, z3, z4 in z:
            out.append((cu * xu, vc0 * v0 + vc1 * v1, wc0 * w0 + wc1 * w1))
            xu = pu * xu + lu * z0
            v0, v1 = va * v0 + vb * v1 + (vla * z1 + vlb * z2), vc * v0 + vd * v1 + (vlc * z1 + vld * z2)
            w0, w1 = wa * w0 + wb * w1 + (wla * z3 + wlb * z4), wc * w0 + wd * w1 + (wlc * z3 + wld * z4)
        self.state = [np.array([xu]), np.array([v0, v1]), np.array([w0, w1])]
        self.k += n
        return self._world(np.array(out).reshape(n, 3))
