"""What every stratified and low-discrepancy sampler owes the renderer
(``gptrace/samplers/sequence.py``), for each sampler and randomisation, with and without
a film size where the sampler uses it: numbers addressed by (seed, pixel, sample index,
dimension) and independent of the lane's position; independent randomisations per
seed; unbiased estimates of integrals over six dimensions (cross-dimension products and
positions inside strata included); and renders inside the path integrator's loop that
do not depend on the pass plan."""
import pytest

from .sequences import (check_addressing, check_render_pass_plan, check_seeds_independent,
                        check_unbiased)

FILM = (16, 8)  # 128 pixels, for the samplers that spread over the image
CASES = [
    ({"type": "stratified", "sample_count": 16}, None),
    ({"type": "multijitter", "sample_count": 16}, None),
    ({"type": "orthogonal", "sample_count": 25}, None),
    ({"type": "orthogonal", "sample_count": 9, "strength": 3}, None),
    ({"type": "ldsampler", "sample_count": 16}, None),
    *[({"type": "sobol", "sample_count": 16, "randomization": r}, None)
      for r in ("fastowen", "owen", "permutedigits")],
    ({"type": "sobol", "sample_count": 16, "dimensions": 4}, None),
    ({"type": "sobol", "sample_count": 16, "dimensions": 7, "randomization": "permutedigits"},
     None),
    *[({"type": "zsobol", "sample_count": 16, "randomization": r}, film)
      for r in ("fastowen", "owen", "permutedigits") for film in (None, FILM)],
    *[({"type": "halton", "sample_count": 16, "randomization": r}, film)
      for r in ("permutedigits", "owen") for film in (None, FILM)],
]


def case_id(case):
    spec, film = case
    return "-".join(str(v) for k, v in spec.items() if k != "sample_count") + \
        ("-film" if film else "")


#: jitter=false is deterministic given the permutations (biased, as in Mitsuba): only
#: its addressing is checked.
NO_JITTER = ({"type": "stratified", "sample_count": 16, "jitter": False}, None)


@pytest.mark.parametrize("case", CASES + [NO_JITTER], ids=case_id)
def test01_addressing(case):
    check_addressing(*case)


@pytest.mark.parametrize("case", CASES, ids=case_id)
def test02_seeds_independent(case):
    spec, film = case
    check_seeds_independent(spec, film, pixels=128 if film else 256)


@pytest.mark.parametrize("case", CASES, ids=case_id)
def test03_unbiased(case):
    spec, film = case
    # Whole runs of the stratified samplers (Bush's strength 3 with p = 3 has 27 rows).
    check_unbiased(spec, film, spp=27 if spec.get("strength") == 3 else spec["sample_count"])


@pytest.mark.parametrize("name", ["stratified", "multijitter", "orthogonal", "ldsampler",
                                  "sobol", "zsobol", "halton"])
def test04_render(name):
    check_render_pass_plan({"type": name})


def test05_render_joint_dimensions():
    """``sobol`` with a joint set over the first bounce (seven dimensions)."""
    check_render_pass_plan({"type": "sobol", "dimensions": 7})
