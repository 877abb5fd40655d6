"""Compile the phantom's numba kernel once, at set-up (``make warm`` runs this, after
``needle_model.warmup``): the needle coverage of ``render`` is ``cache=True``, so a new
phantom process loads the machine code instead of compiling it on its first frame."""

from __future__ import annotations


def main() -> int:
    from .render import warm

    print(f'sim_phantom render kernel ready ({warm():.1f} s)')
    return 0


if __name__ == '__main__':
    raise SystemExit(main())
