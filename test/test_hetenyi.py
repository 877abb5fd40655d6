"""The model against the closed-form beam partly embedded in a Winkler foundation.

Reference (derived here, after Hetenyi 1946): a cantilever of length L clamped at the
base, whose last D metres rest on a Winkler foundation of modulus k = K_T. On the free
part the deflection is a cubic; on the embedded part, with beta = (k / 4EI)^(1/4),

    w(xi) = Re/Im of exp(beta (1 + i) (xi - D)) and exp(beta (-1 + i) xi),

four functions whose n-th derivatives are Re/Im of z^n exp(z xi). Eight coefficients
follow from the clamp (w = delta, w' = 0 at the base), continuity of w, w', w'', w'''
at the entry point and a free tip (w'' = w''' = 0). The 8x8 system is solved in 40-digit
arithmetic (mpmath), so the reference carries no discretisation and no round-off.
"""

import math

import mpmath as mp
import numpy as np
import pytest
from conftest import static_model

from needle_model.needle import Needle

mp.mp.dps = 40


def hetenyi_tip(EI, k, L, D, delta=None, tip_force=None):
    a = mp.mpf(L) - mp.mpf(D)
    D = mp.mpf(D)
    beta = (mp.mpf(k) / (4 * mp.mpf(EI))) ** mp.mpf(0.25)
    z1 = beta * mp.mpc(1, 1)
    z2 = beta * mp.mpc(-1, 1)

    def emb(xi, n):  # n-th derivative of the 4 embedded functions at xi
        e1 = z1**n * mp.exp(z1 * (xi - D))
        e2 = z2**n * mp.exp(z2 * xi)
        return [e1.real, e1.imag, e2.real, e2.imag]

    def cub(x, n):  # n-th derivative of 1, x, x^2, x^3
        c = [[1, x, x**2, x**3], [0, 1, 2 * x, 3 * x**2], [0, 0, 2, 6 * x], [0, 0, 0, 6]]
        return c[n]

    A = mp.zeros(8, 8)
    b = mp.zeros(8, 1)
    A[0, :4] = mp.matrix([cub(0, 0)])
    b[0] = delta or 0
    A[1, :4] = mp.matrix([cub(0, 1)])
    for n in range(4):
        row = cub(a, n) + [-v for v in emb(0, n)]
        for j in range(8):
            A[2 + n, j] = row[j]
    for j, v in enumerate(emb(D, 2)):
        A[6, 4 + j] = v
    for j, v in enumerate(emb(D, 3)):
        A[7, 4 + j] = v
    if tip_force is not None:  # EI w''' = -P at the free end
        b[7] = -mp.mpf(tip_force) / mp.mpf(EI)
    x = mp.lu_solve(A, b)
    return float(sum(x[4 + j] * v for j, v in enumerate(emb(D, 0))))


def model_tip(h, delta=1e-6, k_t=1e4, depth=0.08):
    m = static_model(k_t=k_t, spacing=h, depth=depth)
    m.set_base_pose(np.array([delta, 0, 0]), np.eye(3))
    m.solve()
    return m.tip_position()[0]


@pytest.mark.parametrize('k_t', [1e4, 2e4])
def test_tip_deflection_converges_at_second_order(k_t):
    EI = Needle().EI
    exact = hetenyi_tip(EI, k_t, 0.126, 0.08, delta=1e-6)
    errs = {h: abs(model_tip(h, k_t=k_t) - exact) / abs(exact) for h in (2.5e-3, 1e-3, 0.5e-3)}
    order = math.log(errs[1e-3] / errs[0.5e-3]) / math.log(2.0)
    print(f'K_T={k_t:g}: errors {errs}, observed order {order:.3f}')
    assert 1.8 <= order <= 2.2
    assert errs[2.5e-3] <= 0.003


def test_reference_matches_semi_infinite_limit():
    """Sanity of the reference itself: a long embedded beam loaded at its free end by P
    deflects P 2 beta / k there (Hetenyi's semi-infinite beam), D beta >> 1."""
    EI, k = Needle().EI, 1e6
    beta = (k / (4 * EI)) ** 0.25
    D = 40.0 / beta
    # the whole beam embedded, loaded at the 'tip' end, far end is the clamp
    w = hetenyi_tip(EI, k, D + 1e-9, D, delta=0.0, tip_force=-1e-3)
    assert w == pytest.approx(-1e-3 * 2 * beta / k, rel=1e-6)
