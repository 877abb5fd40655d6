"""Pairing left and right frames by their stamps (no rclpy).

A left frame and a right frame pair when their stamps differ by at most ``tolerance``
(s; 0 = exact). Each side keeps a short buffer (``buffer`` frames). On every new frame
the nearest-stamp partner in the other buffer is taken if within the tolerance; frames
that can no longer pair are dropped and reported (with the reason), never silently:

* older than the last pair (a stamp out of order, or a partner that never came);
* pushed out of a full buffer;
* on the other side and older than the new frame minus the tolerance (stamps of a side
  are assumed to increase, so nothing newer can match them).
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

import numpy as np

__all__ = ['Frame', 'StereoPairer', 'SIDES']

SIDES = ('left', 'right')


@dataclass
class Frame:
    """One camera image: array (HxW or HxWxC), ROS encoding, stamp (s). ``error``
    non-empty: the message could not be turned into an array (the reason).
    ``detection``: ((view geometry, search mode, search window), Detection2D) when the
    tracker detected the needle in it before its pair was complete
    (``StereoTracker.predetect``)."""

    image: np.ndarray | None
    encoding: str
    stamp: float
    error: str = ''
    detection: tuple | None = None


class StereoPairer:
    def __init__(self, tolerance: float = 0.0, buffer: int = 4):
        if not tolerance >= 0.0:
            raise ValueError(f'pairing tolerance must be >= 0 s, got {tolerance!r}')
        self.tolerance = float(tolerance)
        self.size = max(1, int(buffer))
        self.buffers = {s: deque() for s in SIDES}
        self.last_pair_stamp = -math.inf

    def push(self, side: str, frame: Frame):
        """Add a frame; returns (pairs [(left, right)], dropped [(side, stamp, reason)])."""
        if side not in SIDES:
            raise ValueError(f'side must be left or right, got {side!r}')
        other = 'right' if side == 'left' else 'left'
        dropped = []
        if frame.stamp <= self.last_pair_stamp:
            dropped.append(
                (
                    side,
                    frame.stamp,
                    f'{side} frame stamp {frame.stamp:.6f} is not after '
                    f'the last pair ({self.last_pair_stamp:.6f}): out of order',
                )
            )
            return [], dropped
        buf = self.buffers[other]
        best, best_dt = None, math.inf
        for i, g in enumerate(buf):
            dt = abs(g.stamp - frame.stamp)
            if dt < best_dt:
                best, best_dt = i, dt
        if best is not None and best_dt <= self.tolerance + 1e-12:
            partner = buf[best]
            pair = (frame, partner) if side == 'left' else (partner, frame)
            stamp = max(frame.stamp, partner.stamp)
            self.last_pair_stamp = stamp
            for s in SIDES:
                keep = deque()
                for g in self.buffers[s]:
                    if g is partner:
                        continue
                    if g.stamp <= stamp:
                        dropped.append(
                            (
                                s,
                                g.stamp,
                                f'{s} frame {g.stamp:.6f} never paired '
                                f'(no partner within {self.tolerance:g} s)',
                            )
                        )
                    else:
                        keep.append(g)
                self.buffers[s] = keep
            return [pair], dropped
        # no partner: old frames of the other side can never pair any more
        keep = deque()
        for g in buf:
            if g.stamp < frame.stamp - self.tolerance:
                dropped.append(
                    (
                        other,
                        g.stamp,
                        f'{other} frame {g.stamp:.6f} never paired (no partner within {self.tolerance:g} s)',
                    )
                )
            else:
                keep.append(g)
        self.buffers[other] = keep
        own = self.buffers[side]
        own.append(frame)
        if len(own) > 1 and own[-1].stamp < own[-2].stamp:
            self.buffers[side] = own = deque(sorted(own, key=lambda g: g.stamp))
        while len(own) > self.size:
            g = own.popleft()
            dropped.append(
                (
                    side,
                    g.stamp,
                    f'{side} frame {g.stamp:.6f} pushed out of the '
                    f'{self.size}-frame buffer without a partner',
                )
            )
        return [], dropped

    def clear(self) -> None:
        for s in SIDES:
            self.buffers[s].clear()
