"""``gptrace compare``: integrators x samplers on one scene, at equal spp and equal time.

Every combination is rendered at each sample count of ``--spp`` and for each budget of
``--seconds``, and measured against one reference image (``gptrace diff``'s RMSE and
relMSE); the figures plot relMSE (``--metric rmse``: RMSE) on log-log axes with each
combination's fitted slope.

- ``specs``: the plugin lists and budgets of the command line, and their labels;
- ``bench``: one loaded scene whose integrator and sampler are swapped, and its clock;
- ``equal_time``: one render at equal spp, and the search for equal time;
- ``reference``: the reference image, rendered and cached, or read;
- ``slopes``: least-squares slopes with standard errors, against Monte Carlo's rate;
- ``study``: every combination at every budget, the numbers written;
- ``figures``: ``grid.png`` and ``convergence.png``;
- ``cli``: the ``compare`` subcommand.
"""
