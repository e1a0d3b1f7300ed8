"""Reconstruction filters, as Mitsuba defines them (``src/rfilters``).

Each filter is a separable 1D weight ``w(x)`` of support ``[-radius, radius]``; a pixel's
2D weight for a sample at offset ``(dx, dy)`` from its centre is ``w(dx) w(dy)``.
"""
