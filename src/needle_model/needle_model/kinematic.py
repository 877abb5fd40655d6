"""Kinematic (unicycle) needle model, paper ref. [2]: the cheap fidelity level.

The tip moves along its own axis as the base is inserted and turns towards the bevel
direction (-y_tip) with the natural curvature K_nat; the roll of the base reaches the
tip at once (no torsion). Lateral base motion is ignored, so tissue displacement is
zero. Same interface as VirtualSpringsModel for what the controller needs:
``set_base_pose``/``update``, ``tip_pose``, ``jacobian``, ``mean_displacement``.
"""

from __future__ import annotations

import math

import numpy as np

from .frames import exp_so3, log_so3
from .needle import Needle


def natural_curvature(needle: Needle, k_t: float, offset: float | None = None) -> float:
    """Steady-state curvature of a beveled needle pushed straight (docs/model.md).

    kappa = M0/EI + F0/(EI beta_w) + sqrt(K_T/EI) l, beta_w = (K_T / 4EI)^(1/4), with
    (F0, M0) the tip load at zero cut angle and l the rest-point offset (default d/2).
    """
    if not needle.beveled or k_t <= 0:
        return 0.0
    EI = needle.EI
    f0, m0 = needle.tip_load(k_t, 0.0)
    bw = (k_t / (4 * EI)) ** 0.25
    l = 0.5 * needle.d_out if offset is None else offset
    return abs(m0) / EI + abs(f0) / (EI * bw) + math.sqrt(k_t / EI) * l


class KinematicModel:
    """Unicycle model of the tip, driven by the base pose."""

    n_springs = 0

    def __init__(self, needle: Needle | None = None, curvature: float = 1.0):
        self.needle = needle or Needle()
        self.curvature = float(curvature)
        self.p_base = np.zeros(3)
        self.R_base = np.eye(3)
        self.p_tip = np.array([0.0, 0.0, self.needle.length])
        self.R_tip = np.eye(3)
        self.inserted = 0.0

    def set_base_pose(self, p, R):
        p = np.asarray(p, float)
        R = np.asarray(R, float)
        if not (np.all(np.isfinite(p)) and np.all(np.isfinite(R))):
            from .errors import InvalidInput

            raise InvalidInput('base pose contains NaN or infinite values')
        dR = self.R_base.T @ R
        dp = self.R_base.T @ (p - self.p_base)
        ds = float(dp[2])
        roll = float(log_so3(dR)[2])
        if self.inserted + ds < 0 and ds < 0:
            ds = -self.inserted
        self.R_tip = self.R_tip @ exp_so3(np.array([0.5 * self.curvature * ds, 0.0, 0.0]))
        self.p_tip = self.p_tip + self.R_tip[:, 2] * ds
        self.R_tip = self.R_tip @ exp_so3(np.array([0.5 * self.curvature * ds, 0.0, roll]))
        self.inserted += ds
        self.p_base, self.R_base = p.copy(), R.copy()

    def update(self, p_base=None, R_base=None, measured_tip=None):
        if p_base is not None:
            self.set_base_pose(p_base, self.R_base if R_base is None else R_base)

    def tip_pose(self):
        return self.p_tip.copy(), self.R_tip.copy()

    def tip_position(self):
        return self.p_tip.copy()

    def bevel_direction(self):
        return -self.R_tip[:, 1]

    def mean_displacement(self) -> float:
        return 0.0

    def jacobian(self, method: str = 'analytic'):
        J = np.zeros((6, 6))
        J[2, 2] = 1.0
        J[3, 2] = self.curvature
        J[5, 5] = 1.0
        return J, np.zeros(6)
