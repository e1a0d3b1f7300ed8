"""Participating media: homogeneous and heterogeneous (grid) volumes of scattering and
absorbing matter, attached to shapes and to the sensor."""
