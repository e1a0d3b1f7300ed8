"""Command-line tools around the renderer: ``gptrace diff`` (image differences) and
``gptrace info`` (what a scene holds). Each module has ``add_parser(sub)``, which
:func:`gptrace.cli.build_parser` calls."""


def add_preview_arguments(parser) -> None:
    """``--tonemap`` and ``--exposure``, for commands that write PNG previews."""
    from gptrace.films.tonemap import OPERATORS
    parser.add_argument("--tonemap", choices=list(OPERATORS), default="clamp",
                        help="tone mapping of the PNG previews (EXR files stay linear): "
                             "clamp, reinhard (Reinhard et al. 2002), aces (Narkowicz's "
                             "fit), agx (Blender's AgX base); default clamp")
    parser.add_argument("--exposure", type=float, default=0.0, metavar="EV",
                        help="scale the previews by 2^EV before tone mapping (default 0)")
