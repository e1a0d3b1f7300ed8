"""Cross-validation of gptrace against Mitsuba 3, and the statistics it rests on.

- ``harness``: render K independent passes of a scene per renderer.
- ``compare``: ``two_sample``, block-wise Welch tests with Holm's correction plus an
  image-mean test; ``one_sample``, the same against known expectations.
- ``validate``: both together for one scene; :func:`validate_renderer`, any renderer
  (``candidate``: a command template or a Python callable) against a reference: Mitsuba
  in any variant, gptrace, or a stored one (``stored_reference``); ``suite``: the
  validation scenes.
- ``sequential``: passes added in rounds until the comparison reaches set precision
  (the default of ``gptrace validate SCENE``).
- ``report``: JSON, EXR, PNG and HTML output; ``junit``: JUnit XML for CI; ``cli``:
  ``gptrace validate``.
- ``analytic``: closed-form checks (furnaces, a plane under a point light).
- ``calibrate``: measured false-rejection rates and power.
- ``stats``: distributions (``scipy.stats``) and tests.
- ``convergence``: ``gptrace compare``, estimators' error at equal spp and equal time.
"""


def __getattr__(name):
    # ``validate_renderer`` (validate.py) on first use: the ``gptrace`` command imports
    # this package for its parser, and should not pay for SciPy to render.
    if name == "validate_renderer":
        from .validate import validate_renderer
        return validate_renderer
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
