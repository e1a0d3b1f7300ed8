"""Grid volumes of the volume texture's tests: one- and three-channel grids, and a
placement."""
import numpy as np

from gptrace.readers.vol import write_vol

TO_WORLD = dict(translate=[0.1, -0.2, 0.3], axis=[2 ** -0.5, 2 ** -0.5, 0.0], angle=30.0,
                scale=[0.7, 1.2, 0.9])


def _grids(folder):
    rng = np.random.default_rng(5)
    one, three = folder / "one.vol", folder / "three.vol"
    write_vol(one, rng.random((3, 4, 5)))
    write_vol(three, rng.random((4, 3, 6, 3)))
    return str(one), str(three)
