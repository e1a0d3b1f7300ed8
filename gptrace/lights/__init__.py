"""Emitters: area lights on shapes, delta lights and the environment."""
