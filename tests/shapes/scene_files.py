"""Scene files written for the bad-input tests of the shapes."""
import pytest

from gptrace.errors import SceneError
from gptrace.loader import load_file


def assert_file_refused(tmp_path, body: str, message: str, name: str = "scene.xml",
                        files: dict | None = None) -> None:
    """Loading a scene file of ``body`` (its elements, after the ``<scene>`` line, so
    that the first is on line 2), beside ``files`` (name -> text), raises a
    :class:`SceneError` matching ``message``."""
    for other, text in (files or {}).items():
        (tmp_path / other).write_text(text)
    path = tmp_path / name
    path.write_text('<scene version="3.0.0">\n' + body + "</scene>\n")
    with pytest.raises(SceneError, match=message):
        load_file(path)
