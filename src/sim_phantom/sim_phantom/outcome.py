"""How an insertion ended: one rule for the in-process loop, the scripts and the graph.

A run's *outcome* is judged against the simulated world's truth (the true tip against
the target), never against the cell's own estimate: the controller stops when *its*
tip passes the target plane, which says nothing about how close the true tip came.
The outcomes, their exit codes (every script that runs an insertion exits with its
outcome's code) and what decides them:

==============  ====  ==================================================================
outcome         code  when
==============  ====  ==================================================================
reached         0     the controller passed the target plane and the true tip is within
                      the scene's ``target_tolerance`` (lateral and |axial|, both finite)
missed          10    the controller passed the target plane, the true tip outside the
                      tolerance (or its errors not known: never reached on no evidence)
tracking lost   11    the controller ended on a done reason ``tracking lost: ...``
unreachable     12    refused at start: the target cannot be reached from this start
world failure   13    the phantom's physics failed (the truth solver did not converge)
safety bound    14    the controller ended on ``safety bound: ...`` (no admissible motion
                      under the tissue-safety bounds)
operator stop   15    stopped from outside (the driver's ``~/stop``, the supervisor's
                      ``~/stop``)
timeout         16    the run's time ran out (``max_time`` in process, ``--duration`` in
                      the graph) before the controller ended it
depth limit     17    the controller stopped at its depth cap before the target plane
unclassified    18    the controller ended for a reason none of the above names
==============  ====  ==================================================================

scripts/start_cell.py keeps its own codes for runs that never got to an outcome: 2 (bad
configuration), 3 (the graph did not come up), 4 (a node died), 130 (interrupted); they
are in ``CELL_EXIT_CODES`` so that no outcome takes one of them.

Errors: ``lateral_mm`` is the distance from the target to the true tip's axis,
``axial_mm`` the target's position along it (> 0: still ahead). The default tolerance
(0.5 mm lateral, 0.2 mm axial) is the paper's reported accuracy; a scene may set its own
(``target_tolerance: {lateral_mm, axial_mm}``). Both edges are inclusive.

This module imports no rclpy (and nothing of the simulation): start_cell uses it too.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

__all__ = [
    'REACHED',
    'MISSED',
    'TRACKING_LOST',
    'UNREACHABLE',
    'WORLD_FAILURE',
    'SAFETY_BOUND',
    'OPERATOR_STOP',
    'TIMEOUT',
    'DEPTH_LIMIT',
    'UNCLASSIFIED',
    'EXIT_CODES',
    'CELL_EXIT_CODES',
    'DEFAULT_TOLERANCE',
    'Tolerance',
    'Outcome',
    'WorldFailure',
    'classify',
    'exit_codes_text',
]

REACHED = 'reached'
MISSED = 'missed'
TRACKING_LOST = 'tracking lost'
UNREACHABLE = 'unreachable'
WORLD_FAILURE = 'world failure'
SAFETY_BOUND = 'safety bound'
OPERATOR_STOP = 'operator stop'
TIMEOUT = 'timeout'
DEPTH_LIMIT = 'depth limit'
UNCLASSIFIED = 'unclassified'

#: one exit code per outcome, the same in every script
EXIT_CODES = {
    REACHED: 0,
    MISSED: 10,
    TRACKING_LOST: 11,
    UNREACHABLE: 12,
    WORLD_FAILURE: 13,
    SAFETY_BOUND: 14,
    OPERATOR_STOP: 15,
    TIMEOUT: 16,
    DEPTH_LIMIT: 17,
    UNCLASSIFIED: 18,
}
#: start_cell's codes for a run that never got to an outcome
CELL_EXIT_CODES = {'bad configuration': 2, 'start-up failed': 3, 'node died': 4, 'interrupted': 130}

#: done-reason prefixes of the controller core (needle_controller.control) that decide
#: the outcome by themselves
REASON_PREFIXES = (
    ('tracking lost', TRACKING_LOST),
    ('safety bound', SAFETY_BOUND),
    ('unreachable', UNREACHABLE),
)
#: done reasons that say the controller's tip passed the target plane
PLANE_PASSED = ('target plane passed', 'passed the target plane', 'target reached')
#: done reasons of the controller's depth cap
DEPTH_CAP = ('maximum depth',)

#: how the run ended, for ``classify``: the controller said done (its reason decides),
#: the run's time ran out, the world's physics failed, someone stopped it, or the start
#: was refused as unreachable
ENDED_BY = ('controller', 'timeout', 'world', 'operator', 'unreachable')


@dataclass(frozen=True)
class Tolerance:
    """How close the true tip must end to the target (mm): lateral and |axial|."""

    lateral_mm: float = 0.5
    axial_mm: float = 0.2

    def as_dict(self) -> dict:
        return {'lateral_mm': self.lateral_mm, 'axial_mm': self.axial_mm}


DEFAULT_TOLERANCE = Tolerance()


class WorldFailure(RuntimeError):
    """The simulated world's physics failed (the truth solver did not converge): the run
    cannot go on, and its outcome is ``world failure``."""


@dataclass(frozen=True)
class Outcome:
    """An outcome: its name, exit code and a sentence saying why (with the errors)."""

    name: str
    detail: str

    @property
    def exit_code(self) -> int:
        return EXIT_CODES[self.name]

    @property
    def reached(self) -> bool:
        return self.name == REACHED

    def as_dict(self) -> dict:
        return {'outcome': self.name, 'exit_code': self.exit_code, 'outcome_detail': self.detail}


def _finite(v) -> float | None:
    try:
        x = float(v)
    except (TypeError, ValueError):
        return None
    return x if math.isfinite(x) else None


def _errors_text(lat, ax) -> str:
    la = f'{lat:.2f} mm' if lat is not None else 'unknown'
    aa = f'{ax:.2f} mm' if ax is not None else 'unknown'
    return f'lateral {la}, axial {aa}'


def classify(
    reason: str | None,
    lateral_mm,
    axial_mm,
    tolerance: Tolerance | None = None,
    ended_by: str = 'controller',
) -> Outcome:
    """The outcome of a run that ended ``ended_by`` (one of ``ENDED_BY``) with
    ``reason`` (the controller's done reason, or what else ended it) and the true tip's
    final errors (mm; None or non-finite: not known)."""
    if ended_by not in ENDED_BY:
        raise ValueError(f'ended_by {ended_by!r}: allowed {", ".join(ENDED_BY)}')
    tol = tolerance or DEFAULT_TOLERANCE
    lat, ax = _finite(lateral_mm), _finite(axial_mm)
    errors = _errors_text(lat, ax)
    words = (reason or '').strip()
    if ended_by == 'unreachable':
        return Outcome(UNREACHABLE, words or 'refused at start: the target is not reachable')
    if ended_by == 'world':
        return Outcome(WORLD_FAILURE, f'{words or "the physics failed"}; {errors} when it failed')
    if ended_by == 'operator':
        return Outcome(OPERATOR_STOP, f'{words or "stopped from outside"}; {errors} when stopped')
    if ended_by == 'timeout':
        return Outcome(TIMEOUT, f'{words or "time ran out"} before the controller ended the run; {errors}')
    low = words.lower()
    for prefix, name in REASON_PREFIXES:
        if low.startswith(prefix):
            return Outcome(name, f'{words}; {errors}')
    if any(p in low for p in PLANE_PASSED):
        if lat is None or ax is None:
            return Outcome(MISSED, f'the target plane passed, the true errors not known ({errors})')
        bad = []
        if lat > tol.lateral_mm:
            bad.append(f'lateral {lat:.2f} mm > {tol.lateral_mm:g} mm')
        if abs(ax) > tol.axial_mm:
            bad.append(f'|axial| {abs(ax):.2f} mm > {tol.axial_mm:g} mm')
        if bad:
            return Outcome(MISSED, 'the target plane passed outside the tolerance: ' + ', '.join(bad))
        return Outcome(
            REACHED,
            f'the target plane passed within the tolerance ({tol.lateral_mm:g} mm lateral, '
            f'{tol.axial_mm:g} mm axial): {errors}',
        )
    if any(low.startswith(p) for p in DEPTH_CAP):
        return Outcome(DEPTH_LIMIT, f'{words} before the target plane; {errors}')
    return Outcome(UNCLASSIFIED, f'{words or "ended without a reason"}; {errors}')


def exit_codes_text(indent: str = '  ') -> str:
    """The outcome codes, one line each (the scripts' --help epilogs)."""
    return '\n'.join(f'{indent}{code:<3d} {name}' for name, code in EXIT_CODES.items())
