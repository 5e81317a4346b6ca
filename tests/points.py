"""Random evaluation points in the regular domain, shared by the tests."""
from __future__ import annotations


from tethered_sim import layout
from tests.reference import random_rotation


def x_bar(rng):
    return layout.pack_xbar([rng.uniform(0.5, 5.0), rng.uniform(0.3, 2.8), rng.uniform(-1.0, 1.0)],
                            rng.normal(0, 0.5, 3), random_rotation(rng), rng.normal(0, 0.5, 3),
                            rng.uniform(5.0, 20.0), rng.normal(0, 1), rng.uniform(-6, -1), rng.normal(0, 1))


def platform(rng):
    """A moving platform: every derivative of v_C and omega_C non-zero."""
    return layout.pack_platform(random_rotation(rng, 0.4), rng.normal(0, 0.5, (4, 3)), rng.normal(0, 0.3, (4, 3)))


def params(rng):
    return layout.Params(m_R=rng.uniform(0.5, 2.0), J_R=tuple(rng.uniform(0.1, 0.4, 3)),
                         r_W=rng.uniform(0.1, 0.3), J_W=rng.uniform(0.05, 0.3),
                         g=9.81).vector()


def yd(rng):
    q = rng.normal(0, 0.3, (3, 5))
    q[:, 0] = [rng.uniform(1.0, 4.0), rng.uniform(0.8, 2.3), rng.uniform(-0.6, 0.6)]
    return layout.pack_yd(q, [rng.uniform(1, 4), *rng.normal(0, 0.3, 2)],
                          [rng.uniform(-3, 3), *rng.normal(0, 0.3, 2)])
