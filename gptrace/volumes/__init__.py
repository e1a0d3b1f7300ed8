"""Volumes: 3D fields that media read their coefficients from (constvolume, gridvolume)."""
