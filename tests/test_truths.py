"""The truth models of issue 14 (tethered_sim.sim.truth, derivation/tether.py, derivation/truths.py): each
against an independent numpy reference (tests/truth_reference.py), the physics they must show (rigid limit,
energy, catenary, Dryden spectra, slack), and today's runs when they are off."""
import hashlib
import math

import numpy as np
import pytest

from tethered_sim.config import load_config
from tethered_sim.errors import ConfigError, PlanError
from tethered_sim.layout import ACTUATOR_PARAMS, AIR_PARAMS, EXO, PAR, PARAMS, TETHER_PARAMS, TRUTH_PARAMS, U, layout
from tethered_sim.native import evaluate, manifest
from tethered_sim.sim import loop, prepare, run_simulation
from tethered_sim.sim.log import col
from tethered_sim.sim.truth import NO_LIMIT
from tethered_sim.world.wind import GustStream, dryden_psd, mil_f_8785c_low_altitude
from tests import truth_reference as ref

N_SEG = int(manifest()["constants"]["n_segments"])
STATIC = ["platform.kind='hover'", "platform.hover.radius=0.0", "platform.hover.tilt_amplitude=0.0"]


def _digest(a) -> str:
    return hashlib.sha256(np.ascontiguousarray(a, dtype="<f8").tobytes()).hexdigest()


# ---- off: today's runs -------------------------------------------------------------------------------------

def test_models_off_reproduce_todays_log_whatever_their_parameters():
    """Switched off, the truth models' parameters reach nothing: the default run, bit for bit."""
    base = run_simulation(load_config(sets=["sim.duration=2"]))
    off = run_simulation(load_config(sets=[
        "sim.duration=2", "truth.tether.kind='rigid'", "truth.tether.ea=10.0", "truth.tether.damping=3.0",
        "truth.actuators.enabled=false", "truth.actuators.rotor_time_constant=0.05", "truth.actuators.thrust_max=5.0",
        "truth.wind.enabled=false", "truth.wind.mean=[9.0, 1.0, 0.0]", "truth.wind.turbulence='dryden'"]))
    assert _digest(off.log) == _digest(base.log)
    assert off.extra == {} and not ({"tether", "actuators", "wind"} & set(off.metrics))


@pytest.mark.parametrize("mode", ["continuous", "sampled"])
def test_rigid_truth_with_inert_actuators_and_air_is_todays_arithmetic(mode):
    """The rigidx step (actuators, friction, drag) with every term inert gives today's log bit for bit: its
    extra terms are exact zeros and pass-throughs."""
    cfg = load_config(sets=["sim.duration=2", f"sim.mode='{mode}'"])
    base = loop(prepare(cfg)).logs
    p = prepare(cfg)
    p.function = p.function + "_rigidx"
    p.layouts = {k: layout(v) for k, v in manifest()["functions"][p.function]["layouts"].items()}
    A = ACTUATOR_PARAMS.split(PAR.split(p.par)["actuators"])
    assert A["rotor_tau"][0] == 0 and A["thrust_max"][0] == NO_LIMIT and np.all(np.isfinite(p.par))      # inert: what par_blocks gives when off
    x = p.layouts["x"]
    p.x0 = x.pack(**{**layout("x").split(p.x0), "act_f_R": 0.0, "act_tau_R": [0.0] * 3, "act_tau_W_bar": 0.0})
    logs = loop(p).logs
    assert _digest(logs[:, :base.shape[1]]) == _digest(base)


# ---- the truth rates against numpy ------------------------------------------------------------------------

def _random_state(rng, extra):
    q = rng.normal(size=4)
    q /= np.linalg.norm(q)
    return np.r_[rng.normal(size=3) + [0, 0, 2.0], rng.normal(size=3), q, rng.normal(size=3), extra]


def _sources(rng):
    exo = np.zeros(EXO.size)
    e = EXO.split(exo)
    e["p_C"][:] = rng.normal(size=3) * 0.3
    e["p_C_dot"][:] = rng.normal(size=3)
    e["p_C_ddot"][:] = rng.normal(size=3)
    e["wind"][:] = rng.normal(size=3) * 3
    return exo, e


def _par_vector(cfg):
    return prepare(cfg).par


CFG_ON = ["truth.actuators.enabled=true", "truth.actuators.drum_coulomb=0.7", "truth.actuators.drum_viscous=0.3",
          "truth.actuators.thrust_max=12.0", "truth.wind.enabled=true", "vehicle.link_offset=[0.03, -0.02, -0.05]",
          "truth.tether.ea=2000.0", "truth.tether.damping=30.0"]


def _physical(P):
    pt = TRUTH_PARAMS.split(P["params_truth"])
    pp = PARAMS.split(pt["params"])
    A = {k: (v if len(v) > 1 else float(v[0])) for k, v in ACTUATOR_PARAMS.split(P["actuators"]).items()}
    air = AIR_PARAMS.split(P["air"])
    T = TETHER_PARAMS.split(P["tether"])
    return (float(pp["m_R"][0]), pp["J_R"], float(pp["J_W_bar"][0]), float(pp["g"][0]), pt["o"], A,
            float(air["drag_linear"][0]), float(air["drag_quadratic"][0]), T)


@pytest.mark.parametrize("lag", [True, False])
def test_elastic_rates_match_numpy(lag):
    rng = np.random.default_rng(1)
    sets = CFG_ON + ([] if lag else ["truth.actuators.rotor_time_constant=0.0", "truth.actuators.winch_time_constant=0.0"])
    P = PAR.split(_par_vector(load_config(sets=sets + ["sim.duration=0.1"])))
    m, J, JW, g, o, A, c1, c2, T = _physical(P)
    lay = layout("x_elastic")
    for _ in range(20):
        exo, e = _sources(rng)
        x = _random_state(rng, [0.0, 0.0, *rng.normal(size=5) * 3])
        x[0:3] += e["p_C"]
        L = np.linalg.norm(x[0:3] + ref.quat_R(x[6:10]) @ o - e["p_C"])
        x[lay["l0"]] = L * rng.uniform(0.98, 1.01)            # taut or slack
        x[lay["l0_dot"]] = rng.normal()
        u = np.r_[rng.uniform(0, 20), rng.normal(size=3) * 3, rng.normal() * 30]
        got = evaluate("rates_elastic", x, u, exo, np.concatenate(list(P.values())))
        want = ref.elastic_rates(x, u, e["p_C"], e["p_C_dot"], e["wind"], m, J, JW, g, o, float(T["ea"][0]),
                                 float(T["damping"][0]), A, c1, c2)
        for a, b in zip(got, want):
            np.testing.assert_allclose(np.ravel(a), np.ravel(b), rtol=1e-10, atol=1e-10)


def test_rigid_air_rates_match_numpy():
    rng = np.random.default_rng(2)
    P = PAR.split(_par_vector(load_config(sets=CFG_ON + ["sim.duration=0.1"])))
    m, J, JW, g, o, A, c1, c2, _ = _physical(P)
    for _ in range(20):
        exo, e = _sources(rng)
        x = _random_state(rng, rng.normal(size=5) * 3)
        u = np.r_[rng.uniform(0, 20), rng.normal(size=3) * 3, rng.normal() * 30]
        got = evaluate("rates_rigidx", x, u, exo, np.concatenate(list(P.values())))
        want = ref.rigid_air_rates(x, u, e["p_C"], e["p_C_dot"], e["p_C_ddot"], e["wind"], m, J, JW, g, o, A, c1, c2)
        for a, b in zip(got, want):
            np.testing.assert_allclose(np.ravel(a), np.ravel(b), rtol=1e-9, atol=1e-9)


def _segments_call(h, r, v, p_C, p_C_dot, A, v_A, a_A, W_A, l0, l0_dot, a_l0, inv_J, wind, tether, g):
    out = evaluate("segments_update", h, r, v, p_C, p_C_dot, A, v_A, a_A, W_A.ravel(), l0, l0_dot, a_l0, inv_J,
                   wind, tether, g)
    names = ["r_nodes", "v_nodes", "A", "v_A", "l0", "l0_dot", "F_A", "f_W", "f_L_vehicle", "sag"]
    return {k: np.ravel(o) for k, o in zip(names, out)}


@pytest.mark.parametrize("strain, spread", [(1e-4, 1e-3), (3e-5, 1e-4), (-1e-2, 0.1)])
def test_segments_update_solves_its_implicit_step(strain, spread):
    """The generated update: its output forces are the numpy forces of its new state, and that state solves
    implicit Euler, m (v' - v) / h = F(x + h v', v') + m a_slow, to 1 mN per point (a velocity error dv moves
    a point by h dv: 1 mN is EA/s h dv for dv ~ 4e-7 m/s at the default tether, so the bound checks the
    Newton iterations at the tether's own stiffness). States: taut (strain 1e-4, 3e-5) or slack (-1 %), the
    points moving together up to `spread` m/s. (A segment switching between slack and taut within the step
    is a kink that Newton need not resolve in two iterations; tests/test_truths.py's slack runs cover it.)"""
    rng = np.random.default_rng(3)
    g, ea, c_u, mu, dpl = 9.81, 153650.0, 118.25, 2.2745e-3, 0.5 * 1.225 * 0.958 * 0.002
    tether = np.array([ea, c_u, mu, dpl])
    for trial in range(20):
        h = 1e-3
        p_C = rng.normal(size=3) * 0.1
        dirn = rng.normal(size=3)
        dirn /= np.linalg.norm(dirn)
        L = rng.uniform(0.4, 3.0)
        A = p_C + L * dirn
        l0 = L / (1 + strain)
        s = np.arange(1, N_SEG) / N_SEG
        r = p_C + s[:, None] * (A - p_C)
        base = rng.normal(size=3)
        v = base + rng.normal(size=(N_SEG - 1, 3)) * spread
        p_C_dot, v_A = base + rng.normal(size=3) * spread, base + rng.normal(size=3) * spread
        a_A = rng.normal(size=3)
        m = 1.0
        W_A = np.eye(3) / m
        JW = 3.75
        wind = rng.normal(size=3) * 2
        l0_dot, a_l0 = rng.normal() * spread, rng.normal()
        out = _segments_call(h, r.ravel(), v.ravel(), p_C + h * p_C_dot, p_C_dot, A, v_A, a_A, W_A, l0, l0_dot,
                             a_l0, 1 / JW, wind, tether, g)
        pts = np.vstack([p_C + h * p_C_dot, out["r_nodes"].reshape(-1, 3), out["A"]])
        vel = np.vstack([p_C_dot, out["v_nodes"].reshape(-1, 3), out["v_A"]])
        F, T = ref.segment_forces(pts, vel, out["l0"][0], out["l0_dot"][0], wind, ea, c_u, mu, dpl, g)
        np.testing.assert_allclose(out["F_A"], F[-1], rtol=1e-9, atol=1e-9)
        np.testing.assert_allclose([out["f_W"][0], out["f_L_vehicle"][0]], [T[0], T[-1]], rtol=1e-9, atol=1e-9)
        # the implicit Euler residual, as a force on each point
        m_node = mu * l0 / N_SEG
        res_nodes = m_node * (out["v_nodes"].reshape(-1, 3) - v) / h - F[1:-1]
        res_A = m * (out["v_A"] - v_A) / h - (F[-1] + m * a_A)
        res_W = JW * (out["l0_dot"][0] - l0_dot) / h - (T[0] + JW * a_l0)
        worst = max(np.abs(res_nodes).max(), np.abs(res_A).max(), abs(res_W))
        assert worst < 1e-3, (trial, worst)
        np.testing.assert_allclose(out["r_nodes"], (r + h * out["v_nodes"].reshape(-1, 3)).ravel(), atol=1e-15)


# ---- physics -------------------------------------------------------------------------------------------------

RIGID_LIMIT_EA = (1e3, 1e4, 1e5)


@pytest.fixture(scope="module")
def rigid_limit():
    # dt = 0.5 ms: the stiffest tether's axial mode at omega dt <= 0.33. The step's RK4 error of the tension
    # grows with omega dt (4e-5 N at ea = 1e5 with 1 ms, 2e-5 N at ea = 1e6 with 0.25 ms): a floor under the
    # 1/ea convergence that this choice keeps below the smallest modelling error (8e-6 N at ea = 1e5)
    base = ["sim.duration=5", "sim.dt=0.0005", "sim.log_every=20", "sim.on_slack='continue'"]
    rigid = run_simulation(load_config(sets=base))
    runs = {ea: run_simulation(load_config(sets=base + ["truth.tether.kind='elastic'", f"truth.tether.ea={ea}"]))
            for ea in RIGID_LIMIT_EA}
    return rigid, runs


def test_elastic_tether_converges_to_the_rigid_link_at_rate_one(rigid_limit):
    """With ea -> inf the elastic run tends to the rigid one as 1/ea: the stretch e = f_L l0 / ea is what
    separates them (the winch encoder reads l0, the vehicle sits e further out; the axial mode is damped and
    started at the static stretch), so the errors of l and f_L after the start scale as ea^-1. Checked: every
    error shrinks with ea and the fitted log-log slope is -1 within 0.15 (ea = 1e3 .. 1e5, sim.dt = 0.5 ms)."""
    rigid, runs = rigid_limit
    t = rigid.log[:, col("t")]
    late = t >= 1.0
    errs = {}
    for name in ("l", "f_L"):
        e = [np.max(np.abs(runs[ea].log[late, col(name)] - rigid.log[late, col(name)])) for ea in RIGID_LIMIT_EA]
        assert all(r.status == "ok" for r in runs.values())
        assert e[0] > e[1] > e[2], (name, e)
        slope = np.polyfit(np.log(RIGID_LIMIT_EA), np.log(e), 1)[0]
        errs[name] = (e, slope)
        assert abs(slope + 1) < 0.15, (name, e, slope)
    print("rigid limit (max error over t in [1, 5] s, slope):", errs)


def _energy_run(ea):
    cfg = load_config(sets=STATIC + ["sim.duration=10", "sim.feedback='state'", "truth.tether.kind='elastic'",
                                     f"truth.tether.ea={ea}", "truth.tether.damping=0.0", "initial.q_error=[0.0, 0.0, 0.0]",
                                     "sim.log_every=1"])
    p = prepare(cfg)
    trace = loop(p)
    assert trace.stop_code == 0 and len(trace.logs) == p.n_steps
    return p, trace.logs


def test_energy_is_conserved_without_damping():
    """Vehicle + drum + tether spring + gravity, driven by the closed loop (state feedback, static platform):
    E(t) - E(0) = work of the inputs (f_R along R e_z, tau_R, tau_W_bar on the drum) - the strain energy the
    paid-out tether takes from the spring (f_L eps / 2 per metre paid out: the winch pays out stretched tether,
    its strain energy was stored on the drum). Tolerance 1e-6 of the energy scale: RK4 at omega dt <= 1 and
    Simpson's rule on the input power are both orders below it, while leaving out the spring energy or the
    strain flux (7e-3 J and 1e-3 J with ea = 2e3) fails it."""
    p, logs = _energy_run(2e3)
    lay = p.layouts["log"]
    b = lay.split(logs)
    xb = layout("x").split(b["x"])
    m, J, JW, g, o, A, *_ = _physical(PAR.split(p.par))
    ea = float(TETHER_PARAMS.split(PAR.split(p.par)["tether"])["ea"][0])
    v, w, z = xb["v_R"], xb["w_R"], xb["p_R"][:, 2]
    l0, l0d = b["l0"][:, 0], b["l0_dot"][:, 0]
    L = b["q"][:, 0]
    e = np.maximum(L - l0, 0.0)
    E = (0.5 * m * np.sum(v * v, axis=1) + 0.5 * np.sum(J * w * w, axis=1) + 0.5 * JW * l0d**2 + m * g * z
         + 0.5 * ea * e**2 / l0)
    R = np.array([ref.quat_R(q) for q in xb["q_R"]])
    u = b["u_applied"]
    power = u[:, 0] * np.einsum("ki,ki->k", R[:, :, 2], v) + np.sum(u[:, 1:4] * w, axis=1) + u[:, 4] * l0d
    flux = b["f_L"][:, 0] * (e / l0) / 2 * l0d
    dt = p.dt
    n = (len(E) - 1) // 2 * 2
    k = np.arange(0, n + 1, 2)
    simpson = lambda f: np.concatenate([[0.0], np.cumsum(dt / 3 * (f[k[:-1]] + 4 * f[k[:-1] + 1] + f[k[1:]]))])
    drift = (E[k] - E[0]) - simpson(power) + simpson(flux)
    scale = np.max(np.abs(E[k] - E[0])) + np.max(np.abs(simpson(power)))
    spring = 0.5 * ea * e**2 / l0
    assert spring.max() > 10 * 1e-6 * scale and np.abs(simpson(flux)).max() > 10 * 1e-6 * scale   # both matter
    print(f"energy drift over 10 s: {np.max(np.abs(drift)):.3g} J of scale {scale:.3g} J")
    assert np.max(np.abs(drift)) < 1e-6 * scale


def _solve2(res, y0):
    """A root of res (2 -> 2) by Newton with central differences and backtracking on max |res|."""
    y = np.array(y0, dtype=float)
    for _ in range(200):
        r = res(y)
        if np.abs(r).max() < 1e-14:
            break
        Jm = np.column_stack([(res(y + d) - res(y - d)) / 2e-7 for d in np.eye(2) * 1e-7])
        step = np.linalg.solve(Jm, r)
        t = 1.0
        while np.abs(res(y - t * step)).max() >= np.abs(r).max() and t > 1e-6:
            t /= 2
        y = y - t * step
    return y


def _discrete_chain(D, dz, l0, ea, mu, g, n):
    """Static equilibrium of n elastic segments with the masses mu l0 / n lumped at the interior nodes, in the
    vertical plane (numpy, by shooting): segment i carries the tension vector (H, V + (i - 1) m g) (each node's
    weight balanced by the change of the tension vector across it), its length
    s (1 + T_i / ea) along it (tension (ea e) / s); (H, V) such that the last node is at (D, dz)."""
    s, m = l0 / n, mu * l0 / n

    def nodes(H, V):
        t = np.c_[np.full(n, H), V + np.arange(n) * m * g]
        T = np.linalg.norm(t, axis=1)
        steps = (s * (1 + T / ea))[:, None] * t / T[:, None]
        return np.cumsum(steps, axis=0)

    def res(y):
        end = nodes(math.exp(y[0]), y[1])[-1]
        return np.array([end[0] - D, end[1] - dz])

    y = _solve2(res, [math.log(mu * g * l0), -mu * g * l0 / 2])
    assert np.abs(res(y)).max() < 1e-12
    xz = nodes(math.exp(y[0]), y[1])[:-1]
    return np.c_[xz[:, 0], np.zeros(n - 1), xz[:, 1]]


def _elastic_catenary(D, dz, l0, ea, w):
    """Irvine's elastic catenary through (0, 0) and (D, dz) (unstretched length l0, weight w per unstretched
    length, H the horizontal tension, V the support's vertical force at s = 0; Irvine's z points down, here
    z is up): (x(s), z(s)) at unstretched arc lengths s. H, V by damped Newton on (log H, V)."""
    def shape(H, V, s):
        x = H * s / ea + H / w * (np.arcsinh(V / H) - np.arcsinh((V - w * s) / H))
        z = w * s / ea * (V / w - s / 2) + H / w * (np.sqrt(1 + (V / H) ** 2) - np.sqrt(1 + ((V - w * s) / H) ** 2))
        return x, -z

    def res(y):
        x, z = shape(math.exp(y[0]), y[1], l0)
        return np.array([x - D, z - dz])

    y = _solve2(res, [math.log(w * l0), w * l0 / 2])
    H, V = math.exp(y[0]), y[1]
    return lambda s: shape(H, V, s)


def test_segments_hanging_between_two_points_match_the_catenary():
    """Fixed ends (vehicle inverse mass 0, drum locked), the generated update (h = 0.02 s: its numerical
    damping settles the swing) iterated to rest: the nodes sit at the numpy equilibrium of the lumped chain
    (1e-7 m), for the 2 mm Dyneema and for a cord soft enough to stretch (ea = 30 N, ~0.1 %). The lumped chain
    approaches Irvine's elastic catenary at second order in 1/N (numpy at N, 2N, 4N: each doubling cuts the
    largest node distance by 4 within 25 %)."""
    D, dz, l0, g, mu = 2.0, 0.5, 2.4, 9.81, 2.2745e-3
    for ea in (153650.0, 30.0):
        tether = np.array([ea, 5.0, mu, 0.0])
        s = np.arange(1, N_SEG) / N_SEG
        r = np.c_[s * D, np.zeros(N_SEG - 1), s * dz - 0.2 * np.sin(np.pi * s)]
        v = np.zeros_like(r)
        A = np.array([D, 0.0, dz])
        for it in range(10000):
            out = _segments_call(0.02, r.ravel(), v.ravel(), np.zeros(3), np.zeros(3), A, np.zeros(3), np.zeros(3),
                                 np.zeros((3, 3)), l0, 0.0, 0.0, 0.0, np.zeros(3), tether, g)
            r, v = out["r_nodes"].reshape(-1, 3), out["v_nodes"].reshape(-1, 3)
            if np.abs(v).max() < 1e-12:
                break
        disc = _discrete_chain(D, dz, l0, ea, mu, g, N_SEG)
        assert np.abs(r - disc).max() < 1e-7, (ea, it, np.abs(r - disc).max())
        cat = _elastic_catenary(D, dz, l0, ea, mu * g)
        errs = []
        for n in (N_SEG, 2 * N_SEG, 4 * N_SEG):
            nodes = _discrete_chain(D, dz, l0, ea, mu, g, n)
            cx, cz = cat(np.arange(1, n) / n * l0)
            errs.append(np.max(np.hypot(nodes[:, 0] - cx, nodes[:, 2] - cz)))
        ratios = [errs[0] / errs[1], errs[1] / errs[2]]
        assert all(3.0 < q < 5.0 for q in ratios), (ea, errs)
        cx, cz = cat(s * l0)
        sag = np.max(s * dz - cz)
        print(f"catenary ea={ea:g}: generated N={N_SEG} at rest after {it} steps, {np.abs(r - disc).max():.2g} m from "
              f"the numpy chain; chain - catenary at N, 2N, 4N: {[f'{e:.3g}' for e in errs]} m (sag {sag:.3g} m)")


def test_dryden_gusts_have_the_model_spectra():
    """The gust samples' Welch PSD (64 Hann segments of 2^13 samples, h = 0.1 s) matches MIL-F-8785C's in
    octave bands from 24 frequency bins up to a tenth of the Nyquist frequency (aliasing there < 1 %): each
    band averages >= 24 bins x 64 segments, a relative standard error <= 3.6 % (adjacent Hann bins are
    correlated: ~12 independent bins), so the tolerance +-15 % is 4 standard errors; a wrong intensity
    (sigma^2) or scale length (corner frequency V / L, inside the bands) moves the bands by more. The variance
    of each component within 5 % (~4 standard errors of a 52,000 s record)."""
    sigma, L = mil_f_8785c_low_altitude(3.0, 7.7)
    V, h, nseg, seg = 5.0, 0.1, 64, 2 ** 13
    g = GustStream(sigma, L, [V, 0.0, 0.0], h, seed=7).next(seg * nseg)
    win = np.hanning(seg)
    freqs = np.fft.rfftfreq(seg, h) * 2 * np.pi                  # rad/s
    top = 0.1 * np.pi / h
    for i, axis in enumerate("uvw"):
        x = g[:, i].reshape(nseg, seg)
        X = np.fft.rfft((x - x.mean(axis=1, keepdims=True)) * win, axis=1)
        psd = 2 * h / (np.sum(win**2) * 2 * np.pi) * np.mean(np.abs(X) ** 2, axis=0)   # one-sided, per rad/s
        model = dryden_psd(freqs, sigma[i], L[i], V, axis)
        lo = 24 * freqs[1]
        edges = lo * 2.0 ** np.arange(int(np.log2(top / lo)) + 1)
        assert len(edges) >= 5 and edges[0] < V / L[i] < edges[-1], (axis, edges)   # the corner is inside
        for a, b in zip(edges[:-1], edges[1:]):
            sel = (freqs >= a) & (freqs < b)
            ratio = psd[sel].mean() / model[sel].mean()
            assert 0.85 < ratio < 1.15, (axis, a, b, ratio)
        assert abs(g[:, i].std() / sigma[i] - 1) < 0.05, (axis, g[:, i].std(), sigma[i])


def test_gusts_are_the_same_whatever_the_blocks():
    args = ([1.5, 1.5, 0.77], [23.0, 23.0, 3.0], [4.0, 3.0, 0.0], 5e-4, 11)
    whole = GustStream(*args).next(20000)
    s = GustStream(*args)
    parts = np.vstack([s.next(n) for n in (1, 4095, 1, 7000, 8903)])
    assert np.array_equal(whole, parts)
    other = GustStream(*args[:-1], 12).next(20000)
    assert not np.allclose(whole, other)


def test_elastic_task_never_pushes_and_matches_the_rigid_run():
    """Acceptance: the elastic tether runs the task with --on-slack continue; tension never negative; with
    the (stiff) default tether the tracking is the rigid run's within 1 mm / 1 mN after settling."""
    sets = ["sim.duration=20", "sim.on_slack='continue'"]
    rigid = run_simulation(load_config(sets=sets))
    el = run_simulation(load_config(sets=sets + ["truth.tether.kind='elastic'"]))
    assert el.status == "ok" and el.log[:, col("f_L")].min() >= 0
    late = el.log[:, col("t")] >= 10
    assert np.max(np.abs(el.log[late, col("l")] - rigid.log[late, col("l")])) < 1e-3
    assert np.max(np.abs(el.log[late, col("f_L")] - rigid.log[late, col("f_L")])) < 1e-3
    assert set(el.extra) == {"l0", "l0_dot"} and el.metrics["tether"]["slack_count"] == 0


@pytest.mark.parametrize("kind", ["elastic", "segments"])
def test_slack_is_physical_and_recorded(kind):
    """Gusts (3 m/s mean wind, Dryden) at a low planned tension make the tether go slack: the tension is zero
    (not negative) meanwhile, the run continues, and the slack intervals and the snap loads on re-tensioning
    are in the metrics (state feedback: the observer does not survive this wind, see tethered-sim robustness)."""
    cfg = load_config(sets=["sim.duration=20", "sim.on_slack='continue'", f"truth.tether.kind='{kind}'",
                            "trajectory.f_L_low=0.1", "sim.feedback='state'", "truth.wind.enabled=true",
                            "truth.wind.mean=[3.0, 0.0, 0.0]", "truth.wind.turbulence='dryden'"])
    r = run_simulation(cfg)
    st = r.metrics["tether"]
    assert r.status == "ok" and r.log[:, col("f_L")].min() >= 0
    assert st["slack_count"] >= 1 and st["slack_time"] > 0
    assert all(b > a for a, b in st["slack_intervals"])
    assert st["snap_loads"] and all(s["peak_f_L"] > 0 and s["t_peak"] >= s["t"] for s in st["snap_loads"])
    assert st["max_snap_load"] == max(s["peak_f_L"] for s in st["snap_loads"]) or st["slack_count"] > len(st["snap_loads"])


def test_saturation_is_counted_and_applied():
    cfg = load_config(sets=["sim.duration=12", "truth.actuators.enabled=true", "truth.actuators.thrust_max=12.0",
                            "truth.actuators.rotor_time_constant=0.0", "sim.on_slack='continue'"])
    r = run_simulation(cfg)
    a = r.metrics["actuators"]
    cmd, app = r.log[:, col("f_R")], r.extra["f_R_applied"]
    assert app.max() <= 12.0 and cmd.max() > 12.0
    assert a["f_R"]["events"] >= 1 and a["f_R"]["time"] > 0 and a["events"] >= a["f_R"]["events"]
    np.testing.assert_array_equal(app, np.clip(cmd, 0.0, 12.0))        # no lag: applied = saturated command


def test_lag_delays_the_applied_thrust():
    tau = 0.05
    r = run_simulation(load_config(sets=["sim.duration=3", "sim.log_every=1", "truth.actuators.enabled=true",
                                         f"truth.actuators.rotor_time_constant={tau}"]))
    t, cmd, app = r.log[:, col("t")], r.log[:, col("f_R")], r.extra["f_R_applied"]
    # first-order lag: app(t) = app(0) e^(-t/tau) + int cmd e^(-(t-s)/tau) ds / tau (trapezoid on the log)
    pred = np.empty_like(app)
    pred[0] = app[0]
    a = math.exp(-(t[1] - t[0]) / tau)
    for k in range(1, len(t)):
        pred[k] = a * pred[k - 1] + (1 - a) * 0.5 * (cmd[k] + cmd[k - 1])
    assert np.max(np.abs(pred - app)) < 1e-3 * np.max(np.abs(cmd - cmd.mean()))


def test_wind_runs_with_its_statistics():
    """Acceptance: a wind run completes with its statistics (state feedback: the observer's W_R reads the drag in
    the accelerometer as attitude; tethered-sim robustness shows where that breaks the observer)."""
    cfg = load_config(sets=["sim.duration=20", "sim.on_slack='continue'", "truth.tether.kind='elastic'",
                            "sim.feedback='state'", "truth.wind.enabled=true", "truth.wind.mean=[1.0, 0.0, 0.0]",
                            "truth.wind.turbulence='dryden'", "truth.wind.sigma=[0.2, 0.2, 0.1]"])
    r = run_simulation(cfg)
    assert r.status == "ok"
    w = r.metrics["wind"]
    assert abs(w["mean"][0] - 1.0) < 0.5 and w["std"][2] > 0
    assert {"wind_x", "wind_y", "wind_z"} <= set(r.extra)


def test_segments_run_the_task():
    r = run_simulation(load_config(sets=["sim.duration=15", "sim.on_slack='continue'",
                                         "truth.tether.kind='segments'"]))
    assert r.status == "ok" and r.log[:, col("f_L")].min() >= 0
    assert r.extra["sag"].max() > 0 and r.extra["f_L_vehicle"].min() >= 0
    late = r.log[:, col("t")] >= 10
    assert r.metrics["errors"]["l"]["max_abs"] < 0.05


# ---- configuration -------------------------------------------------------------------------------------------

@pytest.mark.parametrize("sets, key", [
    (["truth.tether.kind='chain'"], "truth.tether.kind"),
    (["truth.tether.ea=0.0"], "truth.tether.ea"),
    (["truth.actuators.rotor_time_constant=0.0001"], "truth.actuators.rotor_time_constant"),
    (["truth.actuators.thrust_min=50.0"], "truth.actuators.thrust_max"),
    (["truth.wind.enabled=true", "truth.wind.turbulence='dryden'"], "truth.wind.mean"),
    (["truth.wind.sigma=[-1.0, 0.0, 0.0]"], "truth.wind.sigma"),
    (["truth.wind.turbulence='kaimal'"], "truth.wind.turbulence"),
])
def test_bad_truth_config_names_the_key(sets, key):
    with pytest.raises(ConfigError, match=key.replace(".", r"\.")):
        load_config(sets=sets)


def test_a_tether_too_stiff_for_the_step_is_refused():
    with pytest.raises(PlanError, match=r"truth\.tether\.ea.*sim\.dt <="):
        prepare(load_config(sets=["truth.tether.kind='elastic'", "truth.tether.ea=1e7"]))
    prepare(load_config(sets=["truth.tether.kind='elastic'", "truth.tether.ea=1e7", "sim.dt=0.0001",
                              "sim.duration=0.1"]))


@pytest.mark.parametrize("kind", ["elastic", "segments"])
def test_sampled_mode_runs_the_truth_models(kind):
    """Sampled mode at 1 kHz (controller output held over each step) stays within 1 mm and 1 mN of the
    continuous run on the same truth (as on the rigid one, tests/test_sim.py)."""
    sets = ["sim.duration=5", "sim.on_slack='continue'", f"truth.tether.kind='{kind}'"]
    c = run_simulation(load_config(sets=sets))
    s = run_simulation(load_config(sets=sets + ["sim.mode='sampled'"]))
    assert c.status == s.status == "ok"
    assert np.max(np.abs(c.log[:, col("l")] - s.log[:, col("l")])) < 1e-3
    assert np.max(np.abs(c.log[:, col("f_L")] - s.log[:, col("f_L")])) < 1e-3


def test_log_csv_has_the_truth_columns_only_when_on(tmp_path):
    import tethered_sim as ts

    on = ts.simulate(load_config(sets=["sim.duration=0.5", "truth.tether.kind='elastic'",
                                       "truth.actuators.enabled=true", "sim.on_slack='continue'"]))
    on.save(tmp_path / "on", plots=False)
    head = (tmp_path / "on" / "log.csv").read_text().splitlines()[0].split(",")
    assert head[-7:] == ["f_R_applied", "tau_x_applied", "tau_y_applied", "tau_z_applied", "tau_W_bar_applied",
                         "l0", "l0_dot"]
    off = ts.simulate(load_config(sets=["sim.duration=0.5"]))
    off.save(tmp_path / "off", plots=False)
    from tethered_sim.layout import LOG_COLUMNS

    assert (tmp_path / "off" / "log.csv").read_text().splitlines()[0].split(",") == list(LOG_COLUMNS)


def test_wind_inputs_block_by_block_equal_one_block():
    """The run's inputs come in blocks; the wind (mean + gusts) of the blocks is that of one block over the run,
    the last row of a block (t_{k0+n}) included."""
    cfg = load_config(sets=["sim.duration=1.2", "truth.tether.kind='elastic'", "truth.wind.enabled=true",
                            "truth.wind.mean=[3.0, 1.0, 0.0]", "truth.wind.turbulence='dryden'"])
    p = prepare(cfg)
    whole = p.inputs.tables()
    w = EXO["wind"]
    blocks = [(b.k0, b.n, b.E_int[:, w].copy(), b.E_half[:, w].copy()) for b in p.inputs.blocks(100)]
    for k0, n, e_int, e_half in blocks:
        assert np.array_equal(e_int, whole.E_int[k0:k0 + n + 1, w]) and np.array_equal(e_half, whole.E_half[k0:k0 + n, w])
    assert len(blocks) > 2 and whole.E_int[:, w].std(axis=0)[0] > 0


# ---- the extended law and the faithful baseline on the truth models (derivation/step_ext.py build_truths) -----

EXT_ON = ["controller.integral=true", "controller.mass_estimate=true", "observer.tension_source='load_cell'",
          "controller.cartesian_integral=true", "controller.torque_observer=true"]     # robustness.EXTENSION
FAITHFUL = ["controller.kind='faithful_baseline'"]


def test_variants_on_the_rigid_truth_keep_their_rigid_steps():
    """With every truth model off the extended law and the faithful baseline run their rigid-truth steps (the
    new compositions are not used: those runs are the ones before, tests/test_extensions.py, test_golden.py)."""
    from tethered_sim.sim import step_name

    assert step_name(load_config(sets=EXT_ON)) == "continuous_ext"
    assert step_name(load_config(sets=FAITHFUL + ["sim.mode='sampled'"])) == "sampled_faithful"
    assert step_name(load_config(sets=EXT_ON + ["truth.tether.kind='elastic'"])) == "continuous_ext_elastic"
    assert step_name(load_config(sets=FAITHFUL + ["truth.wind.enabled=true"])) == "continuous_faithful_rigidx"
    assert step_name(load_config(sets=EXT_ON + ["truth.tether.kind='segments'", "sim.mode='sampled'"])) \
        == "sampled_ext_segments"


def test_truth_models_still_refuse_a_controller_outside_the_step():
    with pytest.raises(ConfigError, match="controller.kind: the truth models"):
        load_config(sets=["truth.tether.kind='elastic'", "controller.kind='python'", "sim.mode='sampled'"])


def test_extended_log_layouts_are_the_truths_then_the_extensions():
    """log_ext_<truth>: the truth's log row, then ext_state (derivation/layout.py LOG_EXT_TRUTHS), the layout of the
    extended law's steps on that truth; the faithful baseline's log is the truth's."""
    fns = manifest()["functions"]
    for truth in ("rigidx", "elastic", "segments"):
        lay, t, ext = layout(f"log_ext_{truth}"), layout(f"log_{truth}"), layout("ext_state")
        assert lay.blocks == t.blocks + ext.blocks
        for mode in ("continuous", "sampled"):
            assert fns[f"step_{mode}_ext_{truth}"]["layouts"]["log"] == lay.name
            assert fns[f"chunk_{mode}_ext_{truth}"]["layouts"]["par"] == "par_ext"
            assert fns[f"step_{mode}_faithful_{truth}"]["layouts"]["log"] == t.name


@pytest.mark.parametrize("truth, mode", [(["truth.tether.kind='elastic'"], "continuous"),
                                         (["truth.tether.kind='segments'"], "sampled"),
                                         (["truth.actuators.enabled=true", "truth.wind.enabled=true",
                                           "truth.wind.mean=[1.0, 0.0, 0.0]", "sim.feedback='state'"], "continuous")])
def test_extended_step_with_every_switch_off_on_a_truth_model_is_the_laws_bit_for_bit(truth, mode, monkeypatch):
    """The composition of Extended with a truth model: every switch off, it computes the law's step on that truth
    exactly (log, truth columns and statistics), and it logs the extensions' state as well as the truth's."""
    from tethered_sim.sim import extensions as sim_ext, step_name

    cfg = load_config(sets=["sim.duration=2", "sim.on_slack='continue'", f"sim.mode='{mode}'"] + truth)
    law = run_simulation(cfg)
    monkeypatch.setattr(sim_ext, "enabled", lambda c: True)
    assert "_ext_" in step_name(cfg)
    ext = run_simulation(cfg)
    assert law.status == ext.status == "ok"
    assert np.array_equal(law.log, ext.log)
    assert law.extra.keys() == ext.extra.keys() and law.extra and all(
        np.array_equal(law.extra[k], ext.extra[k]) for k in law.extra)
    assert law.extension is None and set(ext.extension) == set(layout("ext_state").names())
    assert {k: law.metrics[k] for k in ("tether", "actuators", "wind") if k in law.metrics} == \
        {k: ext.metrics[k] for k in ("tether", "actuators", "wind") if k in ext.metrics}


def _variant_rigid_limit(ctl, mode, dt=0.0005, eas=RIGID_LIMIT_EA):
    base = ["sim.duration=5", f"sim.dt={dt}", f"sim.log_every={int(round(0.01 / dt))}", "sim.on_slack='continue'",
            f"sim.mode='{mode}'"] + ctl
    rigid = run_simulation(load_config(sets=base))
    runs = {ea: run_simulation(load_config(sets=base + ["truth.tether.kind='elastic'", f"truth.tether.ea={ea}"]))
            for ea in eas}
    assert rigid.status == "ok" and all(r.status == "ok" for r in runs.values())
    late = rigid.log[:, col("t")] >= 1.0

    def err(name):
        return [np.max(np.abs(runs[ea].log[late, col(name)] - rigid.log[late, col(name)])) for ea in eas]
    return rigid, runs, err


@pytest.mark.parametrize("mode", ["continuous", "sampled"])
def test_extended_law_on_a_stiff_elastic_tether_converges_to_the_rigid_run(mode):
    """The extended law (robustness.EXTENSION's switches) on the elastic tether tends to its rigid-truth run as
    1/ea, like the paper's law (test_elastic_tether_converges_to_the_rigid_link_at_rate_one): l, f_L and the
    extensions' state (the winch observer, the Cartesian integral) shrink with ea, l and f_L at slope -1 within
    0.15 (measured: -0.99, -1.00)."""
    rigid, runs, err = _variant_rigid_limit(EXT_ON, mode)
    for name in ("l", "f_L"):
        e = err(name)
        assert e[0] > e[1] > e[2], (name, e)
        slope = np.polyfit(np.log(RIGID_LIMIT_EA), np.log(e), 1)[0]
        assert abs(slope + 1) < 0.15, (name, e, slope)
    for block in ("z_winch", "s_cart"):
        e = [np.max(np.abs(runs[ea].extension[block] - rigid.extension[block])) for ea in RIGID_LIMIT_EA]
        assert e[0] > e[1] > e[2], (block, e)


def test_faithful_baseline_on_a_stiff_elastic_tether_converges_to_the_rigid_run():
    """The faithful baseline on the elastic tether tends to its rigid run: l as 1/ea (slope -1 within 0.15;
    measured -0.96), f_L shrinking with ea but with a floor at the stiffest tether (1.0e-4 N at ea = 1e5,
    sim.dt = 0.5 ms) that is a step-size effect (the baselines' attitude uses the thrust of the previous step, a
    one-step delay against the axial mode): it shrinks when sim.dt halves (measured 5.5e-5 N at 0.25 ms)."""
    _, _, err = _variant_rigid_limit(FAITHFUL, "continuous")
    e = err("l")
    assert e[0] > e[1] > e[2] and abs(np.polyfit(np.log(RIGID_LIMIT_EA), np.log(e), 1)[0] + 1) < 0.15, e
    f = err("f_L")
    assert f[0] > f[1] > f[2], f
    _, _, err_fine = _variant_rigid_limit(FAITHFUL, "continuous", dt=0.00025, eas=(RIGID_LIMIT_EA[-1],))
    assert err_fine("f_L")[0] < 0.75 * f[2], (f, err_fine("f_L"))
