"""In-process demo insertion (``make cell`` until the ROS cell exists).

Pushes the default 22G beveled needle straight 80 mm into a K_T = 2e4 N/m^2 phantom
in 0.1 mm steps and prints the tip deflection towards the bevel side.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from .model import Tissue, VirtualSpringsModel
from .needle import Needle


def insert_straight(k_t=2e4, depth=0.08, step=1e-4, spacing=2.5e-3, needle=None):
    """Yield (depth, tip, model) while pushing the needle straight down +z."""
    needle = needle or Needle()
    L = needle.length
    model = VirtualSpringsModel(
        needle, Tissue(k_t, np.array([0.0, 0.0, L]), np.array([0.0, 0.0, 1.0])), spacing=spacing
    )
    for k in range(int(round(depth / step))):
        model.update(np.array([0.0, 0.0, (k + 1) * step]), np.eye(3))
        yield model.inserted, model.tip_position(), model


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument('--k-t', type=float, default=2e4)
    ap.add_argument('--depth', type=float, default=0.08)
    ap.add_argument('--spacing', type=float, default=2.5e-3)
    args = ap.parse_args(argv)
    t0 = time.perf_counter()
    print(f'{"depth mm":>9} {"deflection mm":>14} {"springs":>8} {"d_m mm":>8}')
    next_print = 0.01
    for D, tip, model in insert_straight(args.k_t, args.depth, spacing=args.spacing):
        if D >= next_print - 1e-9:
            lateral = float(np.hypot(tip[0], tip[1]))
            d_m = model.mean_displacement()
            print(f'{D * 1e3:9.1f} {lateral * 1e3:14.3f} {model.n_springs:8d} {d_m * 1e3:8.3f}')
            next_print += 0.01
    dt = time.perf_counter() - t0
    lateral = float(np.hypot(tip[0], tip[1]))
    print(
        f'tip deflection after {D * 1e3:.1f} mm: {lateral * 1e3:.2f} mm towards the bevel side '
        f'({model.n_springs} springs, {dt:.2f} s)'
    )
    return 0


if __name__ == '__main__':
    raise SystemExit(main())
