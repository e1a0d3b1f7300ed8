"""Textures: the texture interface and the constant texture; checkerboard, bitmap."""
