"""Needle geometry and material (eq. 10) and the bevel tip load (eq. 3).

Units are SI throughout: m, rad, N, N/m^2 for the tissue stiffness per unit length.

Bevel geometry (paper Fig. 1b, Misra et al. 2010). For a needle of outer diameter d
and bevel angle alpha (angle between the bevel face and the needle axis):

* ``a = d / tan(alpha)``: the length of the bottom edge of the bevel, i.e. the axial
  length from the heel of the bevel (point O, the centre of the needle just before
  the bevel) to the sharp point;
* ``b = d / sin(alpha)``: the length of the bevel face.

Eq. 3 is evaluated with these lengths and an overall factor ``load_factor`` (default
1/2). The factor 1/2 is the one of the authors' own implementation (lagadic/ustk,
``updateTipForce``); it gives ``F_tip(beta=0) = -K_T d^2 / (4 sin alpha)``, about 6 mN
for the 22G needle in K_T = 2e4 N/m^2, which is the value docs/model.md
were measured with. The sign convention is the paper's: the force vector is
``F_tip * y_tip`` and the moment enters eq. 11 as ``-M_tip * y_tip``; F_tip < 0 at small
cut angles, so the tip is pushed towards ``-y_tip``, the *bevel direction* of eq. 14.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from .errors import InvalidParameter


def _check_positive(name: str, value: float, upper: float | None = None) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise InvalidParameter(name, value, 'a finite number > 0') from None
    if not math.isfinite(v) or v <= 0.0 or (upper is not None and v > upper):
        rng = f'0 < {name} <= {upper}' if upper is not None else f'{name} > 0 (finite)'
        raise InvalidParameter(name, value, rng)
    return v


@dataclass(frozen=True)
class Needle:
    """A hollow circular needle with a beveled (or symmetric) tip.

    Defaults: the paper's experiment (section IV-A): 126 mm free length, outer/inner
    diameter 0.70/0.48 mm, E = 200 GPa, and the lab's 24 deg biopsy bevel.
    """

    length: float = 0.126
    d_out: float = 0.70e-3
    d_in: float = 0.48e-3
    young: float = 200e9
    bevel_angle: float = math.radians(24.0)
    beveled: bool = True
    load_factor: float = 0.5

    def __post_init__(self):
        _check_positive('length', self.length, 10.0)
        _check_positive('d_out', self.d_out, 0.05)
        try:
            d_in = float(self.d_in)
        except (TypeError, ValueError):
            raise InvalidParameter('d_in', self.d_in, '0 <= d_in < d_out') from None
        if not math.isfinite(d_in) or d_in < 0.0 or d_in >= self.d_out:
            raise InvalidParameter('d_in', self.d_in, f'0 <= d_in < d_out = {self.d_out}')
        _check_positive('young', self.young, 1e13)
        _check_positive('bevel_angle', self.bevel_angle, math.radians(89.0))
        if not isinstance(self.beveled, bool):
            raise InvalidParameter('beveled', self.beveled, 'true or false')
        try:
            lf = float(self.load_factor)
        except (TypeError, ValueError):
            raise InvalidParameter('load_factor', self.load_factor, '0 <= load_factor <= 1') from None
        if not (0.0 <= lf <= 1.0):
            raise InvalidParameter('load_factor', self.load_factor, '0 <= load_factor <= 1')

    @property
    def second_moment(self) -> float:
        """I = pi/64 (d_out^4 - d_in^4), eq. 10."""
        return math.pi / 64.0 * (self.d_out**4 - self.d_in**4)

    @property
    def EI(self) -> float:
        return self.young * self.second_moment

    @property
    def bevel_a(self) -> float:
        """Bottom-edge (axial) length of the bevel, a = d / tan(alpha)."""
        return self.d_out / math.tan(self.bevel_angle)

    @property
    def bevel_b(self) -> float:
        """Length of the bevel face, b = d / sin(alpha)."""
        return self.d_out / math.sin(self.bevel_angle)

    def tip_load(self, k_t: float, cut_angle: float) -> tuple[float, float]:
        """(F_tip, M_tip) of eq. 3 for stiffness k_t and cut angle beta (rad).

        Zero for a symmetric tip. ``cut_angle`` is the angle between the tip axis and
        the cut path, positive when the tip axis is turned towards the bevel side
        relative to the path; the caller bounds it (see InsertionState).
        """
        if not self.beveled or k_t == 0.0:
            return 0.0, 0.0
        al = self.bevel_angle
        a, b = self.bevel_a, self.bevel_b
        tb = math.tan(cut_angle)
        tab = math.tan(al - cut_angle)
        f = 0.5 * k_t * a * a * tb - 0.5 * k_t * b * b * tab * math.cos(al)
        m = -k_t * a**3 / 6.0 * tb + 0.5 * k_t * b * b * tab * (
            a / 3.0 * math.cos(al) - b / 6.0 * math.sin(al) ** 2
        )
        return self.load_factor * f, self.load_factor * m

    def balance_angle(self) -> float:
        """Cut angle at which F_tip vanishes (about 12.5 deg for a 24 deg bevel)."""
        lo, hi = 0.0, self.bevel_angle
        for _ in range(80):
            mid = 0.5 * (lo + hi)
            if self.tip_load(1.0, mid)[0] < 0.0:
                lo = mid
            else:
                hi = mid
        return 0.5 * (lo + hi)
