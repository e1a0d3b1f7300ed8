"""Shapes: triangle meshes (one merged, accelerated set) and analytic shapes."""
