"""The claims logic of the Sec. V report on synthetic logs with known windows and known answers.

Every claim of tethered_sim.paper.claims.CLAIMS is measured here on logs built by hand, once where it
must hold and once where it must not (issue 16 part 3): an inverted comparison, a wrong window or a
claim that cannot fail shows here, without any simulation.
"""
import math

import numpy as np
import pytest

from tethered_sim.config import load_config
from tethered_sim.paper import claims as C
from tethered_sim.paper.extension_runs import sign_name, sign_tags
from tethered_sim.paper.faithful import choose, rule_rows, rule_settings
from tethered_sim.paper.measures import rise, run_figures, window_edges, windowed_max, position_error
from tethered_sim.sim.log import LOG_COLUMNS, col

SETTLE = 10.0
DT = 0.01


def synth(pos=None, est=0.0, tension=0.0, yaw=0.0, f_L=1.0, conv_tau=None, status="ok", duration=60.0):
    """A run dict with a synthetic log of `duration` s at DT (t = 0 .. duration - DT, as the simulator logs):
    position error pos(t) [m] (radial: phi = pi/2, delta = 0, so |r_d - r| = |l_d - l|), a constant position
    estimation error `est`, tension error f_L,d - f_L = `tension`, yaw error `yaw` [rad], true tension f_L
    (a number or a function of t), and, with conv_tau, an l estimation error 0.05 exp(-t / conv_tau)."""
    t = np.arange(int(round(duration / DT))) * DT
    log = np.zeros((len(t), len(LOG_COLUMNS)))
    log[:, col("t")] = t
    e = np.zeros_like(t) if pos is None else np.broadcast_to(pos(t), t.shape)
    for s in ("", "_d", "_hat"):
        log[:, col("phi" + s)] = np.pi / 2
    log[:, col("l_d")] = 2.0
    log[:, col("l")] = 2.0 - e
    log[:, col("l_hat")] = log[:, col("l")] + est
    if conv_tau is not None:
        log[:, col("l_hat")] += 0.05 * np.exp(-t / conv_tau)
    f = f_L(t) if callable(f_L) else np.full_like(t, f_L)
    log[:, col("f_L")] = f
    log[:, col("f_L_hat")] = f
    log[:, col("f_L_d")] = f + tension
    log[:, col("psi_d")] = yaw
    log[:, col("f_R")] = 10.0
    cfg = load_config()
    cfg["sim"]["duration"] = duration
    return {"log": log, "status": status, "config": cfg}


def fig(**kw):
    return run_figures(synth(**kw), SETTLE)


def decay(scale=0.01, tau=10.0):
    return lambda t: scale * np.exp(-t / tau)


def bump(base, lo, hi, height):
    return lambda t: base(t) + np.where((t >= lo) & (t < hi), height, 0.0)


# ---- the measures the claims use ----------------------------------------------------------------

def test_position_error_and_estimate():
    log = synth(pos=lambda t: 0.1 * t, est=0.02)["log"]
    np.testing.assert_allclose(position_error(log)[:3], [0, 0.001, 0.002], atol=1e-12)
    np.testing.assert_allclose(position_error(log, "estimate"), 0.02, atol=1e-12)


def test_windows_tile_the_interval_to_its_end():
    np.testing.assert_allclose(window_edges(10, 60), np.arange(10, 61, 5))
    np.testing.assert_allclose(window_edges(10, 45), np.arange(10, 46, 5))
    np.testing.assert_allclose(window_edges(0, 12, 5), [0, 6, 12])        # 12 / 5 -> 2 windows of 6 s
    assert len(window_edges(5, 5)) == 1                                    # empty span: no window
    t = np.array([0.0, 1.0, 2.0])
    assert windowed_max(t, np.array([3.0, 1.0, 2.0]), [0, 1, 2]) == [3.0, 2.0]   # the last window holds t = 2
    assert windowed_max(t, np.array([3.0, 1.0, 2.0]), [0, 1, 2, 3]) == [3.0, 1.0, 2.0]
    assert windowed_max(t, np.array([3.0, 1.0, 2.0]), [5, 6]) == []        # no sample: left out
    assert rise([3.0, 2.0, 1.0]) < 1 and rise([3.0, 1.0, 2.0]) == 2.0 and rise([1.0]) is None


def test_figures_windows_reach_the_end_and_follow_the_phase():
    f = fig(pos=decay())
    assert f["window_edges"][0] == SETTLE and f["window_edges"][-1] == 60.0   # not 55 s: the grid reaches the end
    assert len(f["windows"]) == 10
    assert f["circle_window_edges"] == pytest.approx(list(range(10, 46, 5)))  # t_circ .. t_land of the plan
    # known answers: the maxima of a decaying error are at the left edges
    assert f["windows"] == pytest.approx([0.01 * math.exp(-lo / 10) for lo in range(10, 60, 5)], rel=1e-12)
    assert f["circle_windows"] == pytest.approx(f["windows"][:7], rel=1e-12)


def by_key(claims):
    return {c.key: c for c in claims}


def measure(key, figs):
    spec = next(s for s in C.CLAIMS if (s.case, s.variant, s.claim) == key)
    return spec.measure(figs)[2]


# ---- one test per claim, both verdicts ----------------------------------------------------------

def test_a_observer_convergence():
    tol = 0.01                                           # metrics.observer_tolerance: 1 % of the initial error
    assert measure(("a", "paper", "observer_convergence"), {"a": fig(conv_tau=0.2)})      # 0.2 ln 100 = 0.92 s
    assert not measure(("a", "paper", "observer_convergence"), {"a": fig(conv_tau=0.25)})  # 1.15 s
    assert fig(conv_tau=0.2)["observer_convergence_time"] == pytest.approx(0.2 * math.log(1 / tol), abs=DT)


def test_a_tracking_fidelity():
    key = ("a", "paper", "tracking")
    f = fig(pos=decay(0.1, 5.0))                      # known answers: the maxima are at the intervals' starts
    assert (f["early_max"], f["late_max"]) == pytest.approx((0.1 * math.exp(-1 / 5), 0.1 * math.exp(-50 / 5)))
    assert measure(key, {"a": fig(pos=decay(0.1, 5.0))})            # e^-9 / e^-0.2 << 1 %
    assert not measure(key, {"a": fig(pos=decay(0.1, 15.0))})       # e^-3.33 / e^-0.07 = 3.8 % > 1 %


@pytest.mark.parametrize("case,run", [("b", "b"), ("b'", "b_mass_exact")])
def test_b_estimation_small_constant(case, run):
    key = (case, "paper", "estimation")
    assert measure(key, {run: fig(est=0.01)})
    assert not measure(key, {run: fig(est=0.06)})       # not small
    assert not measure(key, {run: fig(est=0.0)})        # no error at all: not "a small constant error"


@pytest.mark.parametrize("case,run", [("b", "b"), ("b'", "b_mass_exact")])
def test_b_monotone_over_the_whole_run(case, run):
    key = (case, "paper", "monotone")
    assert measure(key, {run: fig(pos=decay())})
    assert not measure(key, {run: fig(pos=bump(decay(), 50, 52, 0.02))})     # the landing window rises
    assert not measure(key, {run: fig(pos=bump(decay(), 57, 58, 0.02))})     # the last window [55, 60] counts


def test_b_prime_monotone_over_the_circling_phase_only():
    key = ("b'", "faithful", "monotone")
    assert measure(key, {"b_mass_exact": fig(pos=decay())})
    assert measure(key, {"b_mass_exact": fig(pos=bump(decay(), 50, 52, 0.02))})      # landing: not in this claim
    assert not measure(key, {"b_mass_exact": fig(pos=bump(decay(), 30, 32, 0.02))})  # a rise while circling


@pytest.mark.parametrize("case,run,noint", [("b", "b", "b_noint"), ("b'", "b_mass_exact", "b_mass_exact_noint")])
def test_b_offset_without_integral(case, run, noint):
    key = (case, "paper", "offset_without_integral")
    with_ = fig(pos=decay())
    assert measure(key, {run: with_, noint: fig(pos=lambda t: 0.02 + 0 * t)})
    assert not measure(key, {run: with_, noint: fig(pos=decay(0.005))})


@pytest.mark.parametrize("case,variant,run", [("c", "paper", "c"), ("c", "faithful", "c_low_frequency"),
                                              ("d", "paper", "d"), ("e", "paper", "e")])
def test_bounded_errors(case, variant, run):
    under = {"position": dict(pos=lambda t: 0.049 + 0 * t), "tension": dict(tension=0.249),
             "yaw": dict(yaw=math.radians(1.99)), "estimation": dict(est=0.049)}
    over = {"position": dict(pos=lambda t: 0.051 + 0 * t), "tension": dict(tension=-0.251),
            "yaw": dict(yaw=-math.radians(2.01)), "estimation": dict(est=-0.051)}
    for q in under:
        assert measure((case, variant, q), {run: fig(**under[q])}), q
        assert not measure((case, variant, q), {run: fig(**over[q])}), q


def test_f_setup():
    key = ("f", "paper", "setup")
    a = fig()
    assert measure(key, {"f_high_clean": fig(pos=lambda t: 0.04 + 0 * t), "a": a})
    assert not measure(key, {"f_high_clean": fig(pos=lambda t: 0.06 + 0 * t), "a": a})


def test_f_instability():
    key = ("f", "paper", "instability")
    assert measure(key, {"f_high": fig(status="slack link (f_L = -0.01 N <= 0) at t = 3.000 s")})
    assert not measure(key, {"f_high": fig()})


def test_f_lowered_tracking():
    key = ("f", "paper", "lowered_tracking")
    d = fig(pos=lambda t: 0.010 + 0 * t)
    assert measure(key, {"f_low": fig(pos=lambda t: 0.013 + 0 * t), "d": d})        # 1.3 >= 1.25
    assert not measure(key, {"f_low": fig(pos=lambda t: 0.012 + 0 * t), "d": d})    # 1.2


def test_f_slack():
    key = ("f", "paper", "slack")
    assert measure(key, {"f_low": fig(f_L=lambda t: 1.0 - 1.1 * (np.abs(t - 30) < 0.05))})
    assert not measure(key, {"f_low": fig(f_L=0.3)})


# ---- the extension rows (variant "extension") -----------------------------------------------------

SLACK = "slack link (f_L = -0.01 N <= 0) at t = 0.086 s"


def test_b_extension_no_slack():
    key = ("b", "extension", "no_slack")
    assert measure(key, {"b_ext": fig(f_L=0.1)})
    assert not measure(key, {"b_ext": fig(f_L=lambda t: 1.0 - 1.1 * (np.abs(t - 0.05) < 0.02))})  # slack at take-off
    out = by_key(C.check_claims({**_all_figs(True), "b_ext": fig(status=SLACK, duration=0.09)}))
    assert not out[key].holds and "run b_ext: slack link" in out[key].measured


@pytest.mark.parametrize("case,claim,run", [("b", "position", "b_ext"), ("b", "tension", "b_ext"),
                                            ("e", "position", "e_ext"), ("e", "tension", "e_ext")])
def test_extension_bounded(case, claim, run):
    under, over = {"position": (dict(pos=lambda t: 0.049 + 0 * t), dict(pos=lambda t: 0.051 + 0 * t)),
                   "tension": (dict(tension=0.249), dict(tension=0.251))}[claim]
    assert measure((case, "extension", claim), {run: fig(**under)})
    assert not measure((case, "extension", claim), {run: fig(**over)})


def test_c_extension_bounded_and_switches_named():
    for q, under, over in (("position", dict(pos=lambda t: 0.049 + 0 * t), dict(pos=lambda t: 0.051 + 0 * t)),
                           ("yaw", dict(yaw=math.radians(1.99)), dict(yaw=math.radians(2.01))),
                           ("estimation", dict(est=0.049), dict(est=0.051)),
                           ("tension", dict(tension=0.249), dict(tension=-0.251))):
        assert measure(("c", "extension", q), {"c_ext": fig(**under)}), q
        assert not measure(("c", "extension", q), {"c_ext": fig(**over)}), q
    specs = {(s.case, s.variant, s.claim): s for s in C.CLAIMS}
    assert "controller.platform_imu=true" in specs[("c", "extension", "position")].paper
    assert "observer.tension_source='load_cell'" in specs[("b", "extension", "position")].paper
    assert "controller.torque_observer=true" in specs[("e", "extension", "tension")].paper
    assert "tension_source" not in specs[("b", "extension", "winch_source")].paper     # the winch: the default source


def _signs(group, bad=None, **kw):
    """The 16 sign-combination figures of `group`, all good, with the tags in `bad` given the figure kw."""
    good = fig(pos=lambda t: 0.02 + 0 * t, tension=0.05)
    return {sign_name(group, t): (fig(**kw) if bad and t in bad else good) for t in sign_tags()}


def test_b_extension_sign_combinations():
    key = ("b", "extension", "sign_combinations")
    assert measure(key, _signs("b_ext"))
    for bad in (dict(pos=lambda t: 0.051 + 0 * t), dict(tension=0.26), dict(status=SLACK, duration=0.09),
                dict(f_L=lambda t: 1.0 - 1.1 * (np.abs(t - 30) < 0.05))):
        figs = _signs("b_ext", {"-+-+"}, **bad)
        measured, _, holds = next(s for s in C.CLAIMS if (s.case, s.variant, s.claim) == key).measure(figs)
        assert not holds and "15 of 16" in measured and "-+-+:" in measured, bad
    assert measure(key, {**_signs("b_ext"), **_signs("b_ext_winch", set(sign_tags()), status=SLACK, duration=0.09)})


def test_b_extension_winch_source():
    key = ("b", "extension", "winch_source")
    assert measure(key, {"b_ext_winch": fig(pos=lambda t: 0.02 + 0 * t)})
    assert not measure(key, {"b_ext_winch": fig(status=SLACK, duration=0.09)})
    assert not measure(key, {"b_ext_winch": fig(pos=lambda t: 0.9 + 0 * t)})


# ---- claim f with the faithful baseline (variant "faithful") ---------------------------------------

THRUST = "thrust f_R = -9.4 N <= 0 at t = 0.001 s"


def _rule(rms_of: dict, ours=3e-5):
    """Figures of the rule's runs: ours with RMS `ours`, each grid w_p with rms_of[w_p] (None: left the safe set)."""
    out = {}
    for name, _, w, _, _ in rule_settings():
        rms = ours if w is None else rms_of.get(w)
        out[name] = fig(status=THRUST, duration=0.001) if rms is None else fig(pos=lambda t, r=rms: r + 0 * t)
    return out


def test_f_faithful_setup_is_the_gain_rule():
    key = ("f", "faithful", "setup")
    assert not measure(key, _rule({0.5: 0.5, 1.0: 0.2}))                    # none within 2x ours: the rule selects none
    assert measure(key, _rule({0.5: 0.5, 1.0: 0.2, 2.0: 5.9e-5}))          # 5.9e-5 <= 6e-5
    assert not measure(key, _rule({0.5: 0.5, 1.0: 0.2, 2.0: 6.1e-5}))
    assert choose(rule_rows(_rule({1.0: 0.2, 2.0: 1e-3})))["highest_safe"] == 2.0


def test_f_faithful_instability_at_the_rules_outcome():
    key = ("f", "faithful", "instability")
    unstable = fig(status=THRUST, duration=3.0)
    assert not measure(key, {**_rule({1.0: 0.2}), "f_faithful": unstable})          # no gains: nothing to test
    assert measure(key, {**_rule({1.0: 5e-5}), "f_faithful": unstable})
    assert measure(key, {**_rule({1.0: 5e-5}), "f_faithful": fig(f_L=lambda t: 1.0 - 1.1 * (np.abs(t - 30) < 0.05))})
    assert not measure(key, {**_rule({1.0: 5e-5}), "f_faithful": fig()})


def test_f_faithful_rows_at_the_highest_safe_grid_point():
    slack_mid = fig(f_L=lambda t: 1.0 - 1.1 * (np.abs(t - 30) < 0.05))
    assert measure(("f", "faithful", "instability_highest_safe"), {"f_faithful": fig(status=THRUST, duration=3.0)})
    assert measure(("f", "faithful", "instability_highest_safe"), {"f_faithful": slack_mid})
    assert not measure(("f", "faithful", "instability_highest_safe"), {"f_faithful": fig(f_L=0.2)})
    d = fig(pos=lambda t: 0.010 + 0 * t)
    assert measure(("f", "faithful", "lowered_tracking"), {"f_faithful": fig(pos=lambda t: 0.2 + 0 * t), "d": d})
    assert not measure(("f", "faithful", "lowered_tracking"), {"f_faithful": fig(pos=lambda t: 0.012 + 0 * t), "d": d})
    assert measure(("f", "faithful", "slack"), {"f_faithful": slack_mid})
    assert not measure(("f", "faithful", "slack"), {"f_faithful": fig(f_L=0.2)})


# ---- the whole table: every claim can hold and every claim can fail ------------------------------

def _all_figs(good: bool) -> dict:
    """Synthetic figures of every run the claims read, all good or all bad."""
    small, big = dict(pos=lambda t: 0.001 + 0 * t, est=0.001), dict(pos=lambda t: 0.1 + 0 * t, est=0.1)
    ok = dict(small, tension=0.01)
    figs = {n: fig(**(ok if good else dict(big, tension=1.0, yaw=0.1))) for n in
            ("c", "c_low_frequency", "d", "e", "f_high_clean")}
    figs["a"] = fig(conv_tau=0.2, pos=decay(0.1, 5.0)) if good else fig(conv_tau=0.5, pos=decay(0.1, 30.0))
    for run, noint in (("b", "b_noint"), ("b_mass_exact", "b_mass_exact_noint")):
        figs[run] = fig(pos=decay(), est=0.01) if good else fig(pos=bump(decay(), 30, 32, 0.02), est=0.0)
        figs[noint] = fig(pos=lambda t: 0.02 + 0 * t) if good else fig(pos=decay(0.001))
    figs["f_high"] = fig(status="slack link (f_L = -0.01 N <= 0) at t = 3.000 s") if good else fig()
    figs["d"] = fig(pos=lambda t: 0.01 + 0 * t, est=0.001, tension=0.01) if good else figs["d"]
    figs["f_low"] = (fig(pos=lambda t: 0.02 + 0 * t, f_L=lambda t: 1.0 - 1.1 * (np.abs(t - 30) < 0.05)) if good
                     else fig(pos=lambda t: 0.1 + 0 * t, f_L=0.3))
    ext = fig(**ok) if good else fig(status=SLACK, duration=0.09)
    figs.update({n: ext for n in ("b_ext", "b_ext_winch", "e_ext")})
    figs["c_ext"] = figs["c"]
    figs.update(_signs("b_ext", None if good else {"---+"}, pos=lambda t: 0.06 + 0 * t))
    figs.update(_rule({0.5: 0.5, 1.0: 5e-5} if good else {0.5: 0.5, 1.0: 0.2}))
    figs["f_faithful"] = figs["f_low"] if good else fig(pos=lambda t: 0.011 + 0 * t, f_L=0.3)
    return figs


def test_every_claim_holds_on_good_runs_and_fails_on_bad_ones():
    good, bad = C.check_claims(_all_figs(True)), C.check_claims(_all_figs(False))
    assert [c.key for c in good] == [(s.case, s.variant, s.claim) for s in C.CLAIMS]
    assert len(set(c.key for c in good)) == len(C.CLAIMS)               # one row per (case, variant, claim)
    assert [c.key for c in good if not c.holds] == []
    assert [c.key for c in bad if c.holds] == []
    assert all(c.variant in C.VARIANTS for c in good)


def test_a_run_that_stopped_fails_its_claims_and_says_why():
    figs = _all_figs(True)
    figs["b"] = fig(status="slack link (f_L = -0.005 N <= 0) at t = 0.084 s", duration=0.09)
    out = by_key(C.check_claims(figs))
    for claim in ("estimation", "monotone", "offset_without_integral"):
        c = out[("b", "paper", claim)]
        assert not c.holds and "run b: slack link" in c.measured and c.threshold == "run finishes"
    assert out[("b'", "paper", "monotone")].holds                    # the other b runs are unaffected
