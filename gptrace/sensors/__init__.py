"""Sensors: cameras that turn film positions into rays."""
