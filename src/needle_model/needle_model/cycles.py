"""The cycles of a simulated device that runs on its own clock (no rclpy).

A real robot controller steps every period of its clock and a hardware-triggered camera
exposes a frame every period, whatever the host computer does. The process simulating
such a device wakes on a timer, which a loaded machine can deliver late by more than a
period (a virtual machine here stalls for 50-130 ms a few times a minute, idle or not):
rcl then skips the missed calls, and the device would lose cycles a real one keeps.
:class:`CycleGrid` gives, for each wake-up, the cycle times it stands for, so the
simulation steps and publishes each of them at its grid time, like the buffered states
of a real controller or the queued frames of a real camera.
"""

from __future__ import annotations

import math


class CycleGrid:
    """The device cycles each wake-up of its simulating process stands for.

    ``due(now)`` returns the times of the cycles to step and publish: one per timer call
    (at ``now``) normally; after a wake-up later than a period, first each grid cycle it
    missed (at most ``max_cycles`` in all), at its grid time, then ``now``. The grid
    re-syncs to ``now`` when the clock jumps (a reset of simulated time) or after a gap
    longer than ``max_cycles`` periods (the device is then one long step behind)."""

    def __init__(self, period: float, start: float, max_cycles: int):
        if not period > 0:
            raise ValueError(f'period {period!r}: allowed > 0')
        if not int(max_cycles) >= 1:
            raise ValueError(f'max_cycles {max_cycles!r}: allowed >= 1')
        self.period = float(period)
        self.max_cycles = int(max_cycles)
        self.next = float(start) + self.period

    @classmethod
    def covering(cls, period: float, start: float, max_gap: float) -> CycleGrid:
        """A grid catching up gaps of up to ``max_gap`` seconds."""
        return cls(period, start, max(1, math.ceil(max_gap / period - 1e-9)))

    def due(self, now: float) -> list[float]:
        P = self.period
        if not math.isfinite(now):
            return []
        lag = now - self.next
        n = int(min(max(1, math.floor(lag / P) + 1), self.max_cycles))
        times = [self.next + k * P for k in range(n - 1)] + [now]  # missed ones on the grid
        self.next += n * P
        if not (now - P < self.next <= now + P):  # clock jump, or a gap past the cap
            self.next = now + P
        return times
