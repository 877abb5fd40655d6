"""The controller's model, rebuilt from the model state the cell publishes (no rclpy).

The controller does not run its own insertion: the ``model_update`` node owns the
cell's model and publishes its state, and the controller rebuilds a
``VirtualSpringsModel`` from it every control period:

* ``/needle/model/springs`` (PoseArray): the rest points p_0,i in insertion order, spring
  i at depth (i + 0.5) * spacing along the cut path (the model's rule: the first at h/2,
  then every h), orientation = the spring plane's normal (z of the pose);
* ``/needle/model/stiffness`` (Float64): K_T;
* ``/viper/needle_base_pose``: the base pose;
* the tracked tip gives the inserted length D: the last spring's depth plus the distance
  from its plane to the tip along its normal, bounded to [0, spacing) (the next spring
  would exist otherwise) and below the needle length.

The tracked tip's orientation carries only its z axis (the tracker sees a line; the
roll of its frame is arbitrary). ``tip_frame`` keeps the bevel roll of the model's tip
frame (the base odometry carried along the needle without torsion, as the paper's
"orientation of the bevel with respect to the robot is known") and turns it minimally
onto the tracked axis.

``build`` = ``set_base_pose`` + ``set_springs`` + ``solve``. What is not transmitted and
so not rebuilt: the explicit bevel load (``set_springs`` leaves it off; its effect on the
Jacobian is second order: the cut offset, which is in the rest points, steers the
needle 20-40 times more, docs/model.md) and the planes (the solve finds them).
"""

from __future__ import annotations

import numpy as np

from needle_model.frames import rotate_frame_to
from needle_model.inputs import stiffness_problem
from needle_model.model import Tissue, VirtualSpringsModel
from needle_model.needle import Needle


class ModelStateError(ValueError):
    """The published model state cannot be turned into a model (message says why)."""


def inserted_length(
    rest: np.ndarray, normals: np.ndarray, tip: np.ndarray, spacing: float, needle_length: float
) -> float:
    """D from the last spring (depth (N - 0.5) h) and the tracked tip (see module doc)."""
    n = rest.shape[0]
    if n == 0:
        return 0.0
    last = (n - 0.5) * spacing
    t = normals[-1] / np.linalg.norm(normals[-1])
    ahead = float((np.asarray(tip, float) - rest[-1]) @ t)
    ahead = min(max(ahead, 0.0), spacing * (1.0 - 1e-9))
    return min(last + ahead, needle_length * (1.0 - 1e-9))


def tip_frame(model_R_tip: np.ndarray, tracked_axis: np.ndarray) -> np.ndarray:
    """The model's tip frame turned by the minimal rotation onto the tracked tip axis
    (the model's own frame if the two are opposite or the axis is degenerate)."""
    t = np.asarray(tracked_axis, float)
    n = float(np.linalg.norm(t))
    if not np.isfinite(n) or n < 1e-9:
        return np.asarray(model_R_tip, float).copy()
    t = t / n
    if float(t @ model_R_tip[:, 2]) <= -1.0 + 1e-9:
        return np.asarray(model_R_tip, float).copy()
    return rotate_frame_to(np.asarray(model_R_tip, float), t)


class ModelBuilder:
    """Rebuilds the model from arrays (the node converts the messages to these)."""

    def __init__(
        self, needle: Needle | None = None, spacing: float = 2.5e-3, tol: float = 1e-6, max_iter: int = 60
    ):
        self.needle = needle or Needle()
        if not (1e-4 <= spacing <= 0.05):
            raise ModelStateError(f'spacing = {spacing!r} is invalid: allowed 1e-4 <= spacing <= 0.05 m')
        self.spacing = float(spacing)
        self.tol = tol
        self.max_iter = max_iter

    def build(self, rest, normals, k_t: float, p_base, R_base, tip, entry_point=None) -> VirtualSpringsModel:
        """A solved model for this state. ``entry_point`` (3,): where the needle entered the
        tissue (the model update's ``entry_point``, from the rigid needle at contact; it
        sets ``model.entry_point`` only, the solve does not use it); without it, the first
        rest point less its depth along its normal. Raises ModelStateError on malformed
        data and the model's own errors (InvalidInput, ConvergenceError) if it cannot be
        solved."""
        rest = np.asarray(rest, float).reshape(-1, 3)
        normals = np.asarray(normals, float).reshape(-1, 3)
        if rest.shape != normals.shape:
            raise ModelStateError(f'{rest.shape[0]} rest points but {normals.shape[0]} normals')
        if not (np.isfinite(rest).all() and np.isfinite(normals).all()):
            raise ModelStateError('springs contain NaN or infinite values')
        if rest.shape[0] and np.min(np.linalg.norm(normals, axis=1)) < 1e-9:
            raise ModelStateError('a spring plane normal is zero')
        why = stiffness_problem(k_t)  # the node's refusal rule, the same words
        if why:
            raise ModelStateError(why)
        L = self.needle.length
        n = rest.shape[0]
        if n * self.spacing >= L:
            raise ModelStateError(
                f'{n} springs every {self.spacing * 1e3:g} mm do not fit on a '
                f'{L * 1e3:g} mm needle (wrong spacing?)'
            )
        R_base = np.asarray(R_base, float)
        z = R_base[:, 2]
        D = inserted_length(rest, normals, tip, self.spacing, L)
        entry = (
            rest[0] - 0.5 * self.spacing * normals[0] / np.linalg.norm(normals[0])
            if n
            else np.asarray(p_base, float) + L * z
        )
        model = VirtualSpringsModel(
            self.needle,
            Tissue(float(k_t), entry, normals[0] if n else z),
            spacing=self.spacing,
            tol=self.tol,
            max_iter=self.max_iter,
            straight=False,
        )
        model.set_base_pose(p_base, R_base)
        if n:
            depths = (np.arange(n) + 0.5) * self.spacing
            if entry_point is not None:
                entry_point = np.asarray(entry_point, float).reshape(3)
                if not np.isfinite(entry_point).all():
                    raise ModelStateError('entry point contains NaN or infinite values')
            model.set_springs(rest, depths, D, entry_point=entry if entry_point is None else entry_point)
        model.solve()
        return model
