"""Cross-validation of gptrace against Mitsuba 3, and the statistics it rests on.

- ``harness``: render K independent passes of a scene per renderer.
- ``compare``: ``two_sample``, block-wise Welch tests with Holm's correction plus an
  image-mean test; ``one_sample``, the same against known expectations.
- ``validate``: both together for one scene; ``suite``: the validation scenes.
- ``sequential``: passes added in rounds until the comparison reaches set precision
  (the default of ``gptrace validate SCENE``).
- ``report``: JSON, EXR, PNG and HTML output; ``cli``: ``gptrace validate``.
- ``analytic``: closed-form checks (furnaces, a plane under a point light).
- ``calibrate``: measured false-rejection rates and power.
- ``stats``: distributions (``scipy.stats``) and tests.
- ``convergence``: ``gptrace compare``, estimators' error at equal spp and equal time.
"""
