"""Compile the tracker's numba kernel once, at set-up (``make warm`` runs this, with the
other packages' warm-ups): the line following of ``detect`` is ``cache=True``, so a new
tracker process loads the machine code instead of compiling it on its first image."""
from __future__ import annotations


def main() -> int:
    from .detect import warm
    print(f'stereo_tracker detection kernel ready ({warm():.1f} s)')
    return 0


if __name__ == '__main__':
    raise SystemExit(main())
