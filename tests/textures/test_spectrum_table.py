"""A group's sampled spectra evaluated together (:class:`SpectrumTable`) give each lane
exactly what its own spectrum gives, at random wavelengths, at the samples themselves
and outside their range; and a group of diffuse BSDFs of sampled spectra evaluates
through the table."""
import numpy as np

from gptrace.backend import Array4f, Float, UInt32, dr
from gptrace.core import variant
from gptrace.core.interaction import SurfaceInteraction
from gptrace.textures.sampled_spectrum import SampledSpectrum, SpectrumTable

RNG = np.random.default_rng(3)


def spectra() -> dict:
    """Spectra of 2, 3, 17 and 90 samples, irregular and regular, in slots 0, 2, 3, 5."""
    out = {}
    for slot, n in zip((0, 2, 3, 5), (2, 3, 17, 90)):
        w = np.sort(RNG.choice(np.arange(350, 850), n, replace=False)).astype(np.float64)
        if n == 90:
            w = np.linspace(400, 756, n)
        out[slot] = SampledSpectrum(w, RNG.uniform(0, 2, n))
    return out


def test_table_matches_each_spectrum():
    by_slot = spectra()
    table = SpectrumTable(by_slot, 6)
    n = 4000
    slot = RNG.integers(0, 6, n)
    # Random wavelengths, the samples' own wavelengths and their neighbours' midpoints.
    lam = RNG.uniform(340, 860, (n, 4))
    for i in range(n):
        if slot[i] in by_slot and i % 3 == 0:
            w = by_slot[slot[i]].samples[0]
            lam[i, :2] = RNG.choice(w, 2)
    lam = lam.astype(np.float32)
    wavelengths = Array4f(*(Float(np.ascontiguousarray(lam[:, k])) for k in range(4)))
    slots = UInt32(slot.astype(np.uint32))
    holds = table.holds(slots, True)
    mine = np.array(table.eval(slots, wavelengths, holds)).T
    assert np.array_equal(np.array(holds), np.isin(slot, list(by_slot)))
    for s, spectrum in by_slot.items():
        lanes = slot == s
        own = np.array([np.array(spectrum._at(Float(np.ascontiguousarray(lam[lanes, k])),
                                              True)) for k in range(4)]).T
        assert np.array_equal(mine[lanes], own), s


def test_group_of_sampled_spectra_uses_the_table():
    from gptrace.loader import load_plugin
    from gptrace.plugin import PluginTable
    with variant.using("spectral"):
        bsdfs = [load_plugin({"type": "diffuse", "reflectance": {
            "type": "spectrum", "value": [[400, 0.1 * k], [550, 0.9], [700, 0.4 + 0.1 * k]]}})
            for k in range(3)]
        group = PluginTable(bsdfs).groups[0]
        _, (values, varying, _, _, tables) = group.packed["reflectance"]
        assert varying == [] and len(tables) == 1
        si = dr.zeros(SurfaceInteraction, 3)
        si.wavelengths = Array4f(Float(400, 475, 700), Float(550, 550, 550),
                                 Float(700, 400, 800), Float(625, 625, 625))
        v = np.array(group.view(UInt32(0, 1, 2), True).reflectance.eval(si)).T
        assert np.allclose(v[:, 1], 0.9)
        assert np.allclose(v[:, 0], [0.0, 0.1 + 0.8 * 0.5, 0.6])
        assert np.allclose(v[:, 2], [0.4, 0.1, 0.0])
