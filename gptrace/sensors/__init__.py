"""Sensors: cameras and meters that turn film and aperture samples into rays
(the interface: ``sensor.py``)."""
