"""The 3D virtual-springs needle-tissue model (paper section II) and its insertion state.

A ``VirtualSpringsModel`` holds the needle, the tissue (stiffness per unit length K_T
and the surface plane), the springs along the inserted part and the base pose. Its
``solve`` finds the equilibrium shape: N+1 cubic segments (``banded``), spring planes
kept normal to the needle and every segment keeping its arc length, by a fixed-point
iteration with a tolerance and a cap (non-convergence raises ``ConvergenceError``).
``update`` is one step of an insertion: move the base, solve, then add springs where
the tissue was cut and remove those the needle was withdrawn past.

Speed: the iteration runs as one compiled call (``kernels.solve_fixed_point``, numba);
``_solve_reference`` is the same iteration on numpy / LAPACK. Each update starts from a
secant predictor in the base motion (``_predict``), carried over springs added at the
tip (``_pred_added``), and re-uses the last LU (chord passes) while the planes and
lengths settle.

Choices (docs/model.md, "Choices where the paper is vague"):

* Spring weights (eq. 2, K_i = K_T l_i): l_i is the length of the *dual cell* of spring
  i along the cut path: from the midpoint with its proximal neighbour (or the entry
  point) to the midpoint with its distal neighbour (or the tip). The first spring is
  created at depth h/2 and the next ones every h, so the springs sit at the midpoints of
  intervals of length h and the weights are the composite midpoint rule: second order
  (test_convergence_order). The partial interval at the tip is carried by the last
  spring, a local O(h^2) term.
* Rest points: where the tissue was cut. ``cut_rule='sharp_edge'`` (simulation): the
  trajectory of the bevel's sharp point, a = d/tan(alpha) ahead of the tip centre O and
  d/2 towards the bevel side, sampled at the spring's depth. ``cut_rule='given'`` (the
  real cell): positions supplied to ``update`` (the tracked tip), sampled the same way.
* Cut angle of eq. 3: the angle between the tip axis and the chord of the tip-centre
  path over the last ``cut_baseline`` (2 mm) of insertion, bounded to [0, alpha]; it
  never feeds back through the rest points, so it cannot lock into the limit cycle of
  docs/model.md.
* The bevel load is ramped in as (depth / bevel_ramp)^2 over the first ``bevel_ramp``
  (5 mm) and is off while the needle is withdrawn.
"""

from __future__ import annotations

import bisect
import math
from dataclasses import dataclass, field

import numpy as np

from . import banded, kernels
from .errors import ConvergenceError, InvalidInput, InvalidParameter
from .frames import exp_so3, log_so3, orthonormalize, plane_basis, rotate_frame_to, transport_frame
from .needle import Needle

# 4-point Gauss-Legendre rule on [0, 1] for the arc lengths
_GL_X, _GL_W = np.polynomial.legendre.leggauss(4)
_GL_X = 0.5 * (_GL_X + 1.0)
_GL_W = 0.5 * _GL_W


_EYE3 = np.eye(3)
_ZERO3 = np.zeros(3)
_EYE3.setflags(write=False)
_ZERO3.setflags(write=False)


def _finite_array(name, value, shape):
    a = np.asarray(value, dtype=float)
    if a.shape != shape:
        raise InvalidInput(f'{name} must have shape {shape}, got {a.shape}')
    if not np.all(np.isfinite(a)):
        raise InvalidInput(f'{name} contains NaN or infinite values: {a.tolist()}')
    return a


@dataclass
class SolveInfo:
    iterations: int
    change: float
    converged: bool


@dataclass
class Tissue:
    """Tissue: stiffness per unit length K_T and its surface plane.

    ``normal`` points into the tissue. ``layers`` (optional) is a sequence of
    (thickness, K_T) pairs stacked from the surface along the cut path; beyond the last
    one the last stiffness continues, and ``k_t`` is then the first layer's. Without
    layers the tissue is homogeneous (the cell's own model always is).
    """

    k_t: float = 1e4
    surface_point: np.ndarray = field(default_factory=lambda: np.zeros(3))
    normal: np.ndarray = field(default_factory=lambda: np.array([0.0, 0.0, 1.0]))
    layers: tuple = ()

    def stiffness_at(self, depth) -> np.ndarray:
        """K_T at depths along the cut path (array in, array out)."""
        d = np.asarray(depth, dtype=float)
        if not self.layers:
            return np.full(d.shape, self.k_t)
        return self._layer_k[
            np.searchsorted(self._layer_end, d, side='right').clip(0, len(self._layer_k) - 1)
        ]

    def __post_init__(self):
        try:
            k = float(self.k_t)
        except (TypeError, ValueError):
            raise InvalidParameter('k_t', self.k_t, '0 <= k_t <= 1e10 N/m^2') from None
        if not math.isfinite(k) or k < 0.0 or k > 1e10:
            raise InvalidParameter('k_t', self.k_t, '0 <= k_t <= 1e10 N/m^2')
        self.k_t = k
        if self.layers:
            lay = []
            for i, pair in enumerate(self.layers):
                try:
                    t, kl = (float(v) for v in pair)
                except (TypeError, ValueError):
                    raise InvalidParameter(f'layers[{i}]', pair, '(thickness, k_t) pair') from None
                if not (math.isfinite(t) and t > 0):
                    raise InvalidParameter(f'layers[{i}].thickness', t, 'thickness > 0 m')
                if not (math.isfinite(kl) and 0 <= kl <= 1e10):
                    raise InvalidParameter(f'layers[{i}].k_t', kl, '0 <= k_t <= 1e10 N/m^2')
                lay.append((t, kl))
            self.layers = tuple(lay)
            self.k_t = lay[0][1]
            self._layer_end = np.cumsum([t for t, _ in lay])
            self._layer_k = np.array([kl for _, kl in lay])
        self.surface_point = _finite_array('surface_point', self.surface_point, (3,))
        nrm = _finite_array('normal', self.normal, (3,))
        ln = np.linalg.norm(nrm)
        if ln < 1e-12:
            raise InvalidInput('tissue normal must be non-zero')
        self.normal = nrm / ln


class VirtualSpringsModel:
    """Virtual-springs model of a beveled needle in tissue (eqs. 1-11)."""

    # chord passes judged on the planes' and lengths' own change (kernels.CHORD_SMALL);
    # False: the rule of ``_solve_reference`` (the tests compare the two pass by pass)
    _chord_on_geometry = True

    def __init__(
        self,
        needle: Needle | None = None,
        tissue: Tissue | None = None,
        *,
        spacing: float = 2.5e-3,
        tol: float = 1e-6,
        max_iter: int = 60,
        cut_rule: str = 'sharp_edge',
        cut_baseline: float = 2e-3,
        bevel_ramp: float = 5e-3,
        plane_update: str = 'converged',
        straight: bool = True,
    ):
        """``straight``: solve the straight needle at once (the model is consistent from
        its construction). False for a caller that places its springs and calls ``solve``
        before reading anything (the controller's per-period rebuild, which saves the
        solve it would throw away: the iteration starts from the springs, not from it)."""
        self.needle = needle or Needle()
        self.tissue = tissue or Tissue()
        if not (isinstance(spacing, (int, float)) and 1e-5 <= spacing <= 0.05):
            raise InvalidParameter('spacing', spacing, '1e-5 <= spacing <= 0.05 m')
        if not (isinstance(tol, (int, float)) and 1e-15 <= tol <= 1e-2):
            raise InvalidParameter('tol', tol, '1e-15 <= tol <= 1e-2')
        if not (isinstance(max_iter, int) and 1 <= max_iter <= 10000):
            raise InvalidParameter('max_iter', max_iter, 'integer 1..10000')
        if cut_rule not in ('sharp_edge', 'given', 'axis'):
            raise InvalidParameter('cut_rule', cut_rule, "'sharp_edge', 'given' or 'axis'")
        if not (0.0 <= cut_baseline <= 0.05):
            raise InvalidParameter('cut_baseline', cut_baseline, '0 <= cut_baseline <= 0.05 m')
        if not (0.0 <= bevel_ramp <= 0.05):
            raise InvalidParameter('bevel_ramp', bevel_ramp, '0 <= bevel_ramp <= 0.05 m')
        if plane_update not in ('converged', 'one_pass', 'frozen'):
            raise InvalidParameter('plane_update', plane_update, "'converged', 'one_pass' or 'frozen'")
        self.spacing = float(spacing)
        self.tol = float(tol)
        self.max_iter = max_iter
        self.cut_rule = cut_rule
        self.cut_baseline = float(cut_baseline)
        self.bevel_ramp = float(bevel_ramp)
        self.plane_update = plane_update
        self.H = self.spacing  # global length scale of the unknowns
        self.EI = self.needle.EI
        # base pose
        self.p_base = np.zeros(3)
        self.R_base = np.eye(3)
        # springs (tissue points) and segments
        self.rest = np.zeros((0, 3))
        self.depth = np.zeros(0)  # depth of each spring along the cut path
        self.offset = np.zeros(0)  # distance rest point - needle axis at creation
        self.normals = np.zeros((0, 3))
        self.seglen = np.array([self.needle.length])
        self.coef = np.zeros((1, 4, 3))
        # insertion bookkeeping
        self.in_tissue = False
        self.entry_point = None
        self.inserted = 0.0  # inserted length D (depth of the tip)
        self.max_depth = 0.0
        self.inserting = True
        self.path_depth: list[float] = []
        self.path_tip: list[np.ndarray] = []
        self.path_cut: list[np.ndarray] = []
        self._tip_depths: list[float] = []
        self.cut_angle = 0.0
        self.bevel_scale = 0.0
        self.R_tip = np.eye(3)
        self.R_tip_base = np.eye(3)  # the base frame R_tip was carried from
        self.last_info = SolveInfo(0, 0.0, True)
        self.overrun = False
        self._pred = None  # secant predictor state, see _predict
        if straight:
            self._solve_straight()

    # ------------------------------------------------------------------ set-up
    def copy(self) -> VirtualSpringsModel:
        new = object.__new__(type(self))
        new.__dict__.update(self.__dict__)
        for k in ('p_base', 'R_base', 'rest', 'depth', 'offset', 'normals', 'seglen', 'coef', 'R_tip'):
            setattr(new, k, getattr(self, k).copy())
        new.path_depth = list(self.path_depth)
        new.path_tip = list(self.path_tip)
        new.path_cut = list(self.path_cut)
        new._tip_depths = list(self._tip_depths)
        return new

    @property
    def n_springs(self) -> int:
        return self.rest.shape[0]

    @property
    def k_t(self) -> float:
        return self.tissue.k_t

    def set_k_t(self, k_t: float):
        """Set a homogeneous stiffness (drops any layers)."""
        self.tissue = Tissue(k_t, self.tissue.surface_point, self.tissue.normal)

    def spring_stiffness(self) -> np.ndarray:
        """K_T at each spring (N,): the tissue's value at the spring's depth."""
        if not self.tissue.layers:
            return np.full(self.depth.shape, self.tissue.k_t)
        return self.tissue.stiffness_at(self.depth)

    def tip_stiffness(self) -> float:
        if not self.tissue.layers:
            return self.tissue.k_t
        return float(self.tissue.stiffness_at(max(self.inserted, 0.0)))

    def set_base_pose(self, p, R):
        p = np.asarray(p, dtype=float)
        R = np.asarray(R, dtype=float)
        if p.shape != (3,) or R.shape != (3, 3):
            p = _finite_array('base position', p, (3,))
            R = _finite_array('base rotation', R, (3, 3))
        finite, ortho, det, ax = kernels.pose_check(p, R, self.p_base, self.R_base[:, 2])
        if not finite:
            _finite_array('base position', p, (3,))
            _finite_array('base rotation', R, (3, 3))
        if ortho > 1e-6 or det < 0.0:
            raise InvalidInput('base rotation is not a rotation matrix')
        # warm start of the segment lengths: the needle slides through the tissue
        if self.n_springs:
            self.seglen = kernels.slide_lengths(self.seglen, ax, self.needle.length, self.H)
        self.p_base = p.copy()
        self.R_base = orthonormalize(R) if ortho > 1e-12 else R.copy()

    def set_springs(self, rest_points, depths, inserted_length, entry_point=None):
        """Place springs directly (static scenes, tests): rest points, their depths along
        the cut path and the inserted length D. Planes start normal to the base axis."""
        rest = np.asarray(rest_points, dtype=float).reshape(-1, 3)
        dep = np.asarray(depths, dtype=float).reshape(-1)
        if rest.shape[0] != dep.shape[0]:
            raise InvalidInput('rest_points and depths differ in length')
        if not (np.isfinite(rest).all() and np.isfinite(dep).all()):
            raise InvalidInput('rest points or depths are not finite')
        if dep.size and ((np.diff(dep) <= 0).any() or dep[0] < 0 or dep[-1] > inserted_length):
            raise InvalidInput('depths must increase within [0, inserted_length]')
        L = self.needle.length
        if not (0 <= inserted_length < L):
            raise InvalidInput(f'inserted_length must lie in [0, {L})')
        self.rest = rest.copy()
        self.depth = dep.copy()
        self.offset = np.zeros(dep.size)
        self.normals = np.tile(self.R_base[:, 2], (dep.size, 1))
        sigma = L - inserted_length + dep
        self.seglen = np.diff(np.concatenate([[0.0], sigma, [L]]))
        self.inserted = float(inserted_length)
        self.max_depth = self.inserted
        self.in_tissue = inserted_length > 0
        self.entry_point = (
            self.p_base + (L - inserted_length) * self.R_base[:, 2]
            if entry_point is None
            else np.asarray(entry_point, float)
        )
        self.bevel_scale = 0.0
        self._pred = None

    # ------------------------------------------------------------------ weights and loads
    def weights(self) -> np.ndarray:
        """Supported length l_i of each spring (dual cells along the cut path)."""
        s = self.depth
        N = s.size
        if N == 0:
            return np.zeros(0)
        D = s[-1] + self.seglen[-1]
        b = np.empty(N + 1)
        b[0] = 0.0
        b[1:N] = 0.5 * (s[:-1] + s[1:])
        b[N] = max(D, s[-1])
        return np.diff(b)

    def tip_load_vectors(self):
        """(force vector F_tip y_tip, moment vector M_tip y_tip, F_tip, M_tip)."""
        if self.bevel_scale == 0.0:
            z = np.zeros(3)
            return z, z, 0.0, 0.0
        f, m = self.needle.tip_load(self.tip_stiffness(), self.cut_angle)
        f *= self.bevel_scale
        m *= self.bevel_scale
        y = self.R_tip[:, 1]
        return f * y, m * y, f, m

    # ------------------------------------------------------------------ solve
    def _system(self):
        N = self.n_springs
        lam = self.seglen / self.H
        kappa = self.spring_stiffness() * self.weights() * self.H**3 / (6.0 * self.EI)
        fv, mv, _, _ = self.tip_load_vectors()
        vals, rhs, e1, e2 = banded.assemble_values(
            lam, kappa, self.normals, self.p_base, self.R_base[:, 2], self.H, self.EI, fv, mv
        )
        banded.spring_rhs(rhs, kappa, e1, e2, self.normals, self.rest)
        return N, vals, rhs

    def linear_system(self):
        """(N, non-zero values, rhs) of the current linear system, for references."""
        return self._system()

    def _solve_linear(self, chord=None):
        """Assemble straight into band storage and solve (the hot path of ``solve``).

        Without ``chord`` the matrix is factored (dgbtrf) and solved. With ``chord`` =
        (LU, x) from an earlier pass, one step of the chord method: x + LU^-1 (b - A x),
        the residual taken with the current matrix (BLAS dgbmv). Returns (LU, x, step),
        step the largest change of x in the chord case (0 otherwise).
        """
        N = self.n_springs
        lam = self.seglen / self.H
        kappa = self.spring_stiffness() * self.weights() * (self.H**3 / (6.0 * self.EI))
        fv, mv, _, _ = self.tip_load_vectors()
        if N:
            e1, e2 = plane_basis(self.normals)
        else:
            e1 = e2 = self.normals
        ab = banded.assemble_band(lam, kappa, e1, e2, self.normals)
        rhs = banded.band_rhs(
            N, self.p_base, self.R_base[:, 2], self.H, self.EI, fv, mv, kappa, e1, e2, self.normals, self.rest
        )
        if chord is None:
            x, lu = banded.factor_solve(ab, rhs)
            step = 0.0
        else:
            lu, x0 = chord
            dx = banded.lu_solve(lu, rhs - banded.band_matvec(ab, x0))
            x = x0 + dx
            step = float(np.abs(dx).max())
        self.coef = x.reshape(N + 1, 4, 3)
        return lu, x, step

    def _solve_straight(self):
        self._solve_linear()
        self._update_tip_frame()

    def junction_tangents(self) -> np.ndarray:
        """Unit tangents at the N junctions (from c1 of the distal segments)."""
        t = self.coef[1:, 1, :]
        return t / np.linalg.norm(t, axis=1)[:, None]

    def arc_lengths(self) -> np.ndarray:
        """Arc length of every segment (4-point Gauss-Legendre on |S'|)."""
        lam = self.seglen / self.H
        u = lam[:, None] * _GL_X[None, :]  # (S, 4)
        B = np.empty((lam.size, 4, 3))
        B[:, :, 0] = 1.0
        B[:, :, 1] = 2.0 * u
        B[:, :, 2] = 3.0 * u * u
        d = B @ self.coef[:, 1:, :]  # H * S'(l), (S, 4, 3)
        speed = np.sqrt(np.einsum('sgj,sgj->sg', d, d))
        return (speed @ _GL_W) * lam

    def tip_frame_for(self, coef, R_base, lam_last) -> np.ndarray:
        """Tip frame of shape ``coef`` (last segment of length lam_last * H), carried from
        base frame R_base along the junction tangents without torsion."""
        c = coef[-1]
        t_tip = c[1] + 2 * c[2] * lam_last + 3 * c[3] * lam_last**2
        tangents = np.empty((coef.shape[0] + 1, 3))
        tangents[0] = R_base[:, 2]
        tangents[1:-1] = coef[1:, 1, :]
        tangents[-1] = t_tip
        tangents[1:] /= np.linalg.norm(tangents[1:], axis=1)[:, None]
        return transport_frame(R_base, tangents)

    def _tip_tangent(self) -> np.ndarray:
        c = self.coef[-1]
        u = self.seglen[-1] / self.H
        t = c[1] + 2.0 * c[2] * u + 3.0 * c[3] * (u * u)
        return t / math.sqrt(float(t @ t))

    def _update_tip_frame(self):
        self.R_tip = self.tip_frame_for(self.coef, self.R_base, self.seglen[-1] / self.H)
        self.R_tip_base = self.R_base.copy()  # the base frame R_tip was carried from

    def solve(self) -> SolveInfo:
        """Equilibrium for the current springs and base pose (fixed-point iteration).

        Each pass: solve the linear system, turn every spring plane normal to the needle
        at its junction, set each segment's parameter length to its arc length (the last
        one so that the needle keeps its total length), carry the tip frame. Stops when
        the largest change (plane angle in rad, length relative to the spacing) is below
        ``tol``; raises ``ConvergenceError`` after ``max_iter`` passes.

        The iteration runs compiled (``kernels.solve_fixed_point``); ``_solve_reference``
        is the same iteration on numpy / LAPACK, kept as the tests' reference.
        """
        mode = self.plane_update
        cap = 1 if mode in ('one_pass', 'frozen') else self.max_iter
        loaded = self.bevel_scale != 0.0
        if loaded:
            f, m = self.needle.tip_load(self.tip_stiffness(), self.cut_angle)
            f *= self.bevel_scale
            m *= self.bevel_scale
            init = not np.array_equal(self.R_base, self.R_tip_base)
        else:
            f = m = 0.0
            init = False
        seglen = self.seglen.copy()
        normals = np.ascontiguousarray(self.normals, dtype=float).copy()
        R_tip = np.array(self.R_tip, dtype=float)
        coef = np.array(self.coef, dtype=float)
        if coef.shape != (seglen.size, 4, 3):
            coef = np.zeros((seglen.size, 4, 3))
        status, it, change, overrun, transported, info = kernels.solve_fixed_point(
            seglen,
            normals,
            np.ascontiguousarray(self.rest, dtype=float),
            self.depth,
            self.spring_stiffness(),
            self.p_base,
            self.R_base,
            R_tip,
            coef,
            self.H,
            self.EI,
            self.needle.length,
            self.tol,
            f,
            m,
            cap,
            mode == 'frozen',
            loaded,
            init,
            mode != 'converged',
            self.overrun,
            self._chord_on_geometry,
            *kernels.workspace(coef.size * kernels.LDAB, coef.size),
        )
        self.seglen = seglen
        self.normals = normals
        self.R_tip = R_tip
        self.coef = coef
        self.overrun = overrun
        if transported:
            self.R_tip_base = self.R_base.copy()
        if status == kernels.ST_OK:
            self.last_info = SolveInfo(it, change, True)
            return self.last_info
        if status == kernels.ST_SINGULAR:
            raise np.linalg.LinAlgError(f'singular virtual-springs matrix (zero pivot {info})')
        if status == kernels.ST_OPPOSITE:
            raise ValueError('minimal rotation undefined for opposite vectors')
        if status == kernels.ST_NONFINITE:
            raise ConvergenceError(it, float('nan'), self.tol)
        self.last_info = SolveInfo(cap, change, mode != 'converged')
        if mode == 'converged':
            raise ConvergenceError(cap, change, self.tol)
        return self.last_info

    def _solve_reference(self) -> SolveInfo:
        """``solve`` on numpy and LAPACK (dgbtrf / dgbtrs, BLAS dgbmv): the reference the
        compiled iteration is tested against."""
        L = self.needle.length
        mode = self.plane_update
        cap = 1 if mode in ('one_pass', 'frozen') else self.max_iter
        change = 0.0
        loaded = self.bevel_scale != 0.0
        if loaded and not np.array_equal(self.R_base, self.R_tip_base):
            self._update_tip_frame()  # the base has turned since the last solve
        chord = None
        prev_change = math.inf
        for it in range(1, cap + 1):
            lu, x, step = self._solve_linear(chord)
            if loaded:
                # the bevel force follows the tip frame: within the iteration it is turned
                # by the minimal rotation of the tip tangent (O(1)); the full torsion-free
                # transport along the needle is done once, on convergence
                self.R_tip = rotate_frame_to(self.R_tip, self._tip_tangent())
            if not np.all(np.isfinite(self.coef)):
                raise ConvergenceError(it, float('nan'), self.tol)
            N = self.n_springs
            arc = self.arc_lengths()
            change = 0.0
            if N:
                new_n = self.junction_tangents()
                if mode != 'frozen':
                    change = float(np.abs(new_n - self.normals).max())
                    self.normals = new_n
                new_len = np.empty_like(self.seglen)
                new_len[:N] = arc[:N]
                target = L - arc[:N].sum()
                # a tip withdrawn behind its last plane: keep a tiny last segment, the
                # insertion logic then removes that spring
                self.overrun = target < 1e-9 * self.H
                target = max(target, 1e-9 * self.H)
                new_len[N] = self.seglen[N] * target / arc[N] if arc[N] > 1e-300 else target
            else:
                new_len = np.array([self.seglen[0] * L / arc[0]])
            change = max(change, float(np.abs(new_len - self.seglen).max()) / self.H, step / self.H)
            self.seglen = new_len
            # chord passes (old LU) while they contract well, else factor again
            chord = (lu, x) if N and change < 0.5 * prev_change else None
            prev_change = change
            if change < self.tol:
                if loaded:
                    # the frame the iteration used must be the torsion-free transport of
                    # the final shape; if not (a far start), iterate on with it
                    R_inc = self.R_tip
                    self._update_tip_frame()
                    dy = float(np.abs(self.R_tip[:, 1] - R_inc[:, 1]).max())
                    if dy >= self.tol:
                        change = prev_change = dy
                        chord = None
                        continue
                else:
                    self._update_tip_frame()
                self.last_info = SolveInfo(it, change, True)
                return self.last_info
        self.last_info = SolveInfo(cap, change, mode != 'converged')
        if mode == 'converged':
            raise ConvergenceError(cap, change, self.tol)
        self._solve_linear()
        self._update_tip_frame()
        return self.last_info

    # ------------------------------------------------------------------ insertion
    def _depth_of_tip(self) -> float:
        if self.n_springs:
            return float(self.depth[-1] + self.seglen[-1])
        n = self.tissue.normal
        tip = self.tip_position()
        t = self.R_tip[:, 2]
        cosang = float(t @ n)
        h = float((tip - self.tissue.surface_point) @ n)
        if cosang <= 1e-6:
            return h
        return h / cosang

    def _interp_path(self, path: list, s: float) -> np.ndarray:
        d = self.path_depth
        if not d:
            raise InvalidInput('no cut path recorded yet')
        k = bisect.bisect_left(d, s)
        if k <= 0:
            return path[0].copy()
        if k >= len(d):
            return path[-1].copy()
        w = (s - d[k - 1]) / max(d[k] - d[k - 1], 1e-300)
        return (1 - w) * path[k - 1] + w * path[k]

    def _record_path(self, D, measured_tip):
        """Record where the tissue was cut with the tip (heel centre) at depth D.

        The tip position is the model's own (``sharp_edge``) or the measured one
        (``given``: the tracked tip). A beveled tip cuts with its sharp edge: the point
        ``bevel_a`` ahead along the tip axis and half a diameter towards the bevel side,
        which passes depth ``D + bevel_a`` (docs/model.md); ``given`` applies the
        same geometry to the measured tip (rest points on the tracked tip path itself were
        measured to bias the K_T fit by +20 % against the phantom). A symmetric tip, and
        ``axis``, cut on the axis at D.
        """
        tip = self.tip_position()
        if self.cut_rule == 'given':
            if measured_tip is None:
                raise InvalidInput("cut_rule 'given' needs the measured tip position")
            base = np.asarray(measured_tip, dtype=float)
        else:
            base = tip
        if self.cut_rule != 'axis' and self.needle.beveled:
            cut = base + self.needle.bevel_a * self.R_tip[:, 2] - 0.5 * self.needle.d_out * self.R_tip[:, 1]
            dcut = D + self.needle.bevel_a
        else:
            cut = base.copy()
            dcut = D
        if not self.path_depth or dcut > self.path_depth[-1] + 1e-12:
            self.path_depth.append(dcut)
            self.path_cut.append(cut)
        if not self.path_tip or D > self._tip_depths[-1] + 1e-12:
            self._tip_depths.append(D)
            self.path_tip.append(tip)

    def _update_cut_angle(self, D):
        self.cut_angle = 0.0
        if not self.needle.beveled or D < self.cut_baseline or len(self.path_tip) < 2:
            return
        d = self._tip_depths
        s = D - self.cut_baseline
        k = bisect.bisect_left(d, s)
        k = min(max(k, 1), len(d) - 1)
        w = (s - d[k - 1]) / max(d[k] - d[k - 1], 1e-300)
        w = min(max(w, 0.0), 1.0)
        old = (1 - w) * self.path_tip[k - 1] + w * self.path_tip[k]
        chord = self.tip_position() - old
        ang = math.atan2(float(chord @ self.R_tip[:, 1]), float(chord @ self.R_tip[:, 2]))
        self.cut_angle = min(max(ang, 0.0), self.needle.bevel_angle)

    def _update_bevel_scale(self, D):
        if not (self.needle.beveled and self.in_tissue and self.inserting and D > 0):
            self.bevel_scale = 0.0
        elif self.bevel_ramp <= 0:
            self.bevel_scale = 1.0
        else:
            self.bevel_scale = min(1.0, D / self.bevel_ramp) ** 2

    def _add_spring(self, s_new, D):
        """Split the last segment at depth s_new (tip at depth D) and put a spring there."""
        self._pred = None
        L_last = self.seglen[-1]
        l_split = L_last - (D - s_new)
        l_split = min(max(l_split, 0.0), L_last)
        c = self.coef[-1]
        u = l_split / self.H
        pt = c[0] + c[1] * u + c[2] * u * u + c[3] * u**3
        tg = c[1] + 2 * c[2] * u + 3 * c[3] * u * u
        tg = tg / np.linalg.norm(tg)
        if self.cut_rule == 'axis':
            rest = pt.copy()
        else:
            rest = self._interp_path(self.path_cut, s_new)
            # keep the rest point on the new spring's plane
            rest = rest - ((rest - pt) @ tg) * tg
        self.rest = np.vstack([self.rest, rest])
        self.depth = np.append(self.depth, s_new)
        self.offset = np.append(self.offset, float(np.linalg.norm(rest - pt)))
        self.normals = np.vstack([self.normals, tg])
        self.seglen = np.concatenate([self.seglen[:-1], [l_split, L_last - l_split]])
        self.coef = np.concatenate([self.coef, self.coef[-1:]], axis=0)

    def _remove_last_spring(self):
        self._pred = None
        self.seglen = np.concatenate([self.seglen[:-2], [self.seglen[-2] + self.seglen[-1]]])
        self.rest = self.rest[:-1]
        self.depth = self.depth[:-1]
        self.offset = self.offset[:-1]
        self.normals = self.normals[:-1]
        self.coef = self.coef[:-1]

    def next_spring_depth(self) -> float:
        return self.depth[-1] + self.spacing if self.n_springs else 0.5 * self.spacing

    def update(self, p_base=None, R_base=None, measured_tip=None) -> SolveInfo:
        """One insertion step: move the base (if given), solve, cut, add/remove springs.

        On any error the previous state is kept and the error is raised.
        """
        saved = dict(self.__dict__)
        lens = (len(self.path_depth), len(self.path_cut), len(self.path_tip), len(self._tip_depths))
        try:
            return self._update(p_base, R_base, measured_tip)
        except Exception:
            self.__dict__.clear()
            self.__dict__.update(saved)
            for lst, n in zip((self.path_depth, self.path_cut, self.path_tip, self._tip_depths), lens):
                del lst[n:]
            raise

    def _predict(self, p0, R0):
        """Secant predictor of the planes and lengths (continuation in the base motion).

        The last update's change of the normals and segment lengths, scaled by the
        projection of this base step on the last one, starts the fixed point closer to
        its solution (fewer passes at a steady insertion; the iteration still decides).
        Returns the state to difference against at the end of this update.
        """
        rot = _ZERO3 if np.array_equal(R0, self.R_base) else log_so3(R0.T @ self.R_base) * self.needle.length
        motion = np.concatenate([self.p_base - p0, rot])
        # the state's arrays are replaced, never written in place: no copies needed
        start = (motion, self.normals, self.seglen)
        pred = self._pred
        if pred is not None and pred[0] == self.n_springs and self.n_springs:
            _, dn, dseg, prev = pred
            _, self.normals, self.seglen = kernels.predict(
                np.ascontiguousarray(self.normals, dtype=float),
                self.seglen,
                dn,
                dseg,
                motion,
                prev,
                self.needle.length,
                self.H,
            )
        return start

    def _pred_added(self, pred, n_before):
        """The secant predictor carried over springs just added at the tip.

        The change of the first solve of this step is the response to the base motion
        alone; the springs added after it change the count, not that response. The
        predictor keeps it for the old springs and segments; a new spring gets the last
        old spring's change of plane, a new (split) segment the change of the last
        inter-spring segment. None if springs were removed or there was none to extend.
        """
        if pred is None or pred[0] != n_before or self.n_springs <= n_before:
            return None
        _, dn, dseg, motion = pred
        k = self.n_springs - n_before
        dn = np.concatenate([dn, np.repeat(dn[-1:], k, axis=0)])
        split = dseg[n_before - 1] if n_before >= 2 else 0.0
        dseg = np.concatenate([dseg[:n_before], np.full(k, split), dseg[-1:]])
        return (self.n_springs, dn, dseg, motion)

    def _update(self, p_base, R_base, measured_tip):
        p0, R0 = self.p_base, self.R_base
        if p_base is not None or R_base is not None:
            self.set_base_pose(
                self.p_base if p_base is None else p_base, self.R_base if R_base is None else R_base
            )
        if measured_tip is not None:
            measured_tip = _finite_array('measured tip', measured_tip, (3,))
        motion, n_start, seg_start = self._predict(p0, R0)
        n_before = self.n_springs
        info = self.solve()
        if self.n_springs == n_before and n_before:
            self._pred = (n_before, self.normals - n_start, self.seglen - seg_start, motion)
        else:
            self._pred = None
        pred = self._pred
        total_it = info.iterations
        D = self._depth_of_tip()
        self.inserting = D >= self.inserted - 1e-9
        if not self.in_tissue and D > 0:
            self.in_tissue = True
            self.entry_point = self.tip_position() - D * self.R_tip[:, 2]
            self.path_depth, self.path_cut, self.path_tip, self._tip_depths = [], [], [], []
        changed = False
        if self.in_tissue:
            self._record_path(D, measured_tip)
            while self.n_springs and (D < self.depth[-1] or self.overrun):
                # withdrawn past the last spring (or pulled out of its plane)
                self._remove_last_spring()
                self.overrun = False
                info = self.solve()
                total_it += info.iterations
                D = self._depth_of_tip()
            while D >= self.next_spring_depth():
                self._add_spring(self.next_spring_depth(), D)
                changed = True
            if D <= 0 and self.n_springs == 0:
                self.in_tissue = False
        self.inserted = max(D, 0.0) if self.in_tissue else 0.0
        self.max_depth = max(self.max_depth, self.inserted)
        if changed:
            pred = self._pred_added(pred, n_before)
            self._pred = None
            info = self.solve()
            total_it += info.iterations
            self._pred = pred
        # The bevel load is explicit in the insertion step: computed from the state just
        # solved, it acts from the next step on (no second solve per step).
        self._update_cut_angle(D)
        self._update_bevel_scale(D)
        self.last_info = SolveInfo(total_it, info.change, info.converged)
        return self.last_info

    def move_base(self, twist, dt: float = 1.0) -> SolveInfo:
        """Apply a base twist [v, w] (needle-base frame) for dt, then ``update``."""
        tw = _finite_array('base twist', twist, (6,))
        p = self.p_base + self.R_base @ tw[:3] * dt
        R = self.R_base @ exp_so3(tw[3:] * dt)
        return self.update(p, R)

    # ------------------------------------------------------------------ outputs
    def tip_position(self) -> np.ndarray:
        return kernels.tip_point(self.coef, self.seglen[-1] / self.H)

    def tip_pose(self) -> tuple[np.ndarray, np.ndarray]:
        return self.tip_position(), self.R_tip.copy()

    def bevel_direction(self) -> np.ndarray:
        """Unit vector towards which the bevel steers the tip: -y of the tip frame."""
        return -self.R_tip[:, 1]

    def junction_points(self) -> np.ndarray:
        return self.coef[1:, 0, :].copy()

    def shape(self, per_segment: int = 4) -> np.ndarray:
        """Points along the needle from base to tip, (per_segment*(N+1)+1, 3)."""
        c = self.coef
        frac = np.arange(per_segment) / per_segment
        u = (self.seglen / self.H)[:, None] * frac[None, :]
        pts = (
            c[:, None, 0]
            + c[:, None, 1] * u[..., None]
            + c[:, None, 2] * (u**2)[..., None]
            + c[:, None, 3] * (u**3)[..., None]
        ).reshape(-1, 3)
        return np.vstack([pts, self.tip_position()])

    def point_at(self, s: np.ndarray) -> np.ndarray:
        """Needle points at arc lengths s from the base (array)."""
        s = np.atleast_1d(np.asarray(s, dtype=float))
        edges = np.concatenate([[0.0], np.cumsum(self.seglen)])
        k = np.clip(np.searchsorted(edges, s, side='right') - 1, 0, self.seglen.size - 1)
        u = ((s - edges[k]) / self.H)[:, None]
        c = self.coef[k]
        return c[:, 0] + c[:, 1] * u + c[:, 2] * u**2 + c[:, 3] * u**3

    def elongations(self) -> np.ndarray:
        """Spring elongation vectors p_n,i - p_0,i (N, 3)."""
        return self.coef[1:, 0, :] - self.rest

    def spring_forces(self) -> np.ndarray:
        """Forces of the springs on the needle, -K_i (p_n,i - p_0,i) (eq. 1)."""
        return -(self.spring_stiffness() * self.weights())[:, None] * self.elongations()

    def mean_displacement(self) -> float:
        """d_m of eq. 16: sum l_i |p_n,i - p_0,i| / L_ins."""
        if self.n_springs == 0 or self.inserted <= 0:
            return 0.0
        w = self.weights()
        return float(w @ np.linalg.norm(self.elongations(), axis=1) / w.sum())

    def base_reaction(self) -> tuple[np.ndarray, np.ndarray]:
        """Force and moment (about the base point) the holder applies to the needle.

        Static equilibrium of the whole needle: minus the sum of the spring forces and
        the tip load, and minus their moments plus the bevel moment (M_tip x_tip).
        """
        fv, _, _, m = self.tip_load_vectors()
        Fs = self.spring_forces()
        r = self.coef[1:, 0, :] - self.p_base
        rt = self.tip_position() - self.p_base
        force = -(Fs.sum(axis=0) + fv)
        moment = -(np.cross(r, Fs).sum(axis=0) + np.cross(rt, fv) + m * self.R_tip[:, 0])
        return force, moment

    def internal_base_load(self) -> tuple[np.ndarray, np.ndarray]:
        """The holder's load on the needle read from the beam itself at the base: the
        lateral shear EI S''' and the bending moment -EI t x S''.

        Independent of ``base_reaction``: used to check equilibrium.
        """
        c = self.coef[0]
        s3 = 6.0 * c[3] / self.H**3
        s2 = 2.0 * c[2] / self.H**2
        t = self.R_base[:, 2]
        shear = self.EI * s3
        shear = shear - (shear @ t) * t
        moment = -self.EI * np.cross(t, s2)
        return shear, moment

    def length(self) -> float:
        return float(self.arc_lengths().sum())

    def curvature_at_tip(self) -> np.ndarray:
        c = self.coef[-1]
        u = self.seglen[-1] / self.H
        return (2 * c[2] + 6 * c[3] * u) / self.H**2

    def state_dict(self) -> dict:
        tip, R = self.tip_pose()
        return {
            'n_springs': self.n_springs,
            'inserted': self.inserted,
            'tip': tip.tolist(),
            'bevel_dir': self.bevel_direction().tolist(),
            'k_t': self.k_t,
            'd_m': self.mean_displacement(),
            'cut_angle': self.cut_angle,
            'iterations': self.last_info.iterations,
        }


def tip_twist_from_poses(p0, R0, p1, R1, dt) -> np.ndarray:
    """Tip screw [v, w] in the frame R0 that moves (p0, R0) to (p1, R1) in dt."""
    v = R0.T @ (p1 - p0) / dt
    w = log_so3(R0.T @ R1) / dt
    return np.concatenate([v, w])
