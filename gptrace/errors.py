"""The one exception type for bad scene input."""
from __future__ import annotations


class SceneError(ValueError):
    """A scene file or dict that gptrace cannot load. The message names the file (and
    line, for XML), the element and the offending value."""

    def __init__(self, message: str, file: str | None = None, line: int | None = None,
                 element: str | None = None):
        self.file, self.line, self.element = file, line, element
        where = ""
        if file is not None:
            where = f"{file}:{line}: " if line is not None else f"{file}: "
        if element:
            where += f"{element}: "
        super().__init__(where + message)


class VariantError(SceneError):
    """A scene that names a plugin gptrace does not render in the scene's variant (yet):
    the plugin's ``variants`` (:class:`gptrace.plugin.Plugin`) leave it out."""
