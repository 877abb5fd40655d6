#!/usr/bin/env python3
"""Stereo calibration from checkerboard images -> ROS camera_info YAML (both cameras).

    scripts/calibrate_stereo.py LEFT RIGHT --squares 9x6 --square 0.01 -o stereo.yaml

LEFT and RIGHT are folders (every .png/.jpg/.bmp/.tif in them) or quoted globs; the
i-th left and right images (sorted by name) must show the same board pose. The output
file has a ``left:`` and a ``right:`` camera in the ROS camera_info YAML format
(``camera_calibration_parsers``), read by the capture node (``stereo_capture``).

Projection convention (the tracker's): images are not rectified (rectification_matrix
= I) and projection_matrix = K [R | t] maps the *world* frame to the camera's
undistorted pixels. The world is the left camera frame (``--world left``, default) or
the board of pair N (``--world board:N``; origin at its first inner corner, x along
the first row, z the board normal), placed in the world by ``--board-pose X Y Z RX RY
RZ`` (position in m and rotation vector in rad of the board frame in the world, e.g.
the robot base frame). Prints the RMS reprojection errors (px) of each camera and of
the stereo pair. Distortion: k1, k2 (plumb_bob; --k3, --tangential free more).
Exit codes: 0 done, 2 bad input (message says why).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import cv2
import numpy as np

try:
    from stereo_tracker.calibration import (
        CalibrationError,
        calibrate_stereo,
        expand_image_paths,
        parse_squares,
        save_calibration,
    )
except ImportError:  # running from a source checkout without the package installed
    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / 'src' / 'stereo_tracker'))
    from stereo_tracker.calibration import (
        CalibrationError,
        calibrate_stereo,
        expand_image_paths,
        parse_squares,
        save_calibration,
    )


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(
        description=__doc__.split('\n\n')[0],
        formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog=__doc__.split('\n\n', 1)[1],
    )
    ap.add_argument('left', help='folder or glob of the left camera images')
    ap.add_argument('right', help='folder or glob of the right camera images')
    ap.add_argument('--squares', default='9x6', help='board squares NXxNY (default 9x6)')
    ap.add_argument('--square', type=float, default=0.01, help='square side (m, default 0.01)')
    ap.add_argument('-o', '--output', default='stereo_calibration.yaml', help='output YAML')
    ap.add_argument('--world', default='left', help="'left' or 'board:N' (default left)")
    ap.add_argument(
        '--board-pose',
        type=float,
        nargs=6,
        metavar=('X', 'Y', 'Z', 'RX', 'RY', 'RZ'),
        help='pose of the board of --world board:N in the world (m, rad)',
    )
    ap.add_argument('--left-name', default='left')
    ap.add_argument('--right-name', default='right')
    ap.add_argument('--k3', action='store_true', help='also estimate k3 (fixed at 0 by default)')
    ap.add_argument('--tangential', action='store_true', help='also estimate p1, p2 (fixed at 0 by default)')
    ap.add_argument('--no-distortion', action='store_true', help='fix all distortion at 0')
    args = ap.parse_args(argv)
    try:
        squares = parse_squares(args.squares)
        if not args.square > 0:
            raise CalibrationError(f'--square {args.square}: must be > 0 (m)')
        world, index = args.world, 0
        if world.startswith('board'):
            world, _, n = world.partition(':')
            index = int(n or 0)
        elif world != 'left':
            raise CalibrationError(f"--world {args.world!r}: 'left' or 'board:N'")
        pose = None
        if args.board_pose is not None:
            if world != 'board':
                raise CalibrationError('--board-pose needs --world board:N')
            pose = np.eye(4)
            pose[:3, :3] = cv2.Rodrigues(np.array(args.board_pose[3:], float))[0]
            pose[:3, 3] = args.board_pose[:3]
        lp, rp = expand_image_paths(args.left), expand_image_paths(args.right)
        for name, paths, spec in (('left', lp, args.left), ('right', rp, args.right)):
            if not paths:
                raise CalibrationError(f'no {name} images found at {spec!r}')
        cal = calibrate_stereo(
            lp,
            rp,
            squares,
            args.square,
            world=world,
            board_index=index,
            board_pose=pose,
            fix_k3=not args.k3,
            zero_tangent=not args.tangential,
            zero_distortion=args.no_distortion,
        )
    except (CalibrationError, ValueError) as e:
        print(f'calibrate_stereo: {e}', file=sys.stderr)
        return 2
    for a, b, why in cal.skipped:
        print(f'skipped {Path(a).name} / {Path(b).name}: {why}')
    save_calibration(
        args.output,
        {'left': cal.left, 'right': cal.right},
        {'left': args.left_name, 'right': args.right_name},
    )
    for side in ('left', 'right'):
        k = getattr(cal, side)['k']
        print(
            f'{side}: fx {k[0]:.2f} fy {k[4]:.2f} cx {k[2]:.2f} cy {k[5]:.2f} px, '
            f'd {np.round(getattr(cal, side)["d"], 4).tolist()}'
        )
    print(f'baseline {cal.baseline * 1e3:.2f} mm, {cal.pairs_used} pairs used')
    print(
        f'RMS reprojection error: left {cal.rms_left:.3f} px, right {cal.rms_right:.3f} px, '
        f'stereo {cal.rms_stereo:.3f} px'
    )
    print(f'wrote {args.output}')
    return 0


if __name__ == '__main__':
    raise SystemExit(main())
