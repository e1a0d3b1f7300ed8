"""Readers of scene, mesh and image files."""
