"""Each new shape renders what Mitsuba renders: the image mean of its validation scene
(``scenes/validation/``) in both renderers, over independent passes, agrees within the
passes' standard errors. (``gptrace validate`` compares them pixel block by block.)"""
import numpy as np
import pytest
from gptrace.validation.suite import SCENES

from ..sensors.helpers import image_means

#: |difference of the means| / its standard error must stay below this. The seeds are
#: fixed, so each outcome is deterministic; with 8 passes a side (Welch's t, about 14
#: degrees of freedom) a correct shape exceeds it with probability about 1e-4.
T_MAX = 5.0

CASES = ["cylinder", "instances-few"]


@pytest.mark.parametrize("name", CASES)
def test01_image_mean_matches_mitsuba(mi, name):
    """The scene at 32 x 32 pixels, 8 passes of 4 spp a side."""
    (ours, theirs), (se_ours, se_theirs) = image_means(mi, SCENES / f"{name}.xml",
                                                       spp=4, passes=8)
    t = (ours - theirs) / np.hypot(se_ours, se_theirs)
    print(f"{name}: {ours:.5g} vs {theirs:.5g}, t = {t:.2f}")
    assert abs(t) < T_MAX, f"{name}: mean {ours:.5g} vs Mitsuba's {theirs:.5g} (t = {t:.2f})"
