"""The message for a file that ends early or holds bytes its format does not allow, which
every reader raises in the same words instead of the text of the exception its parser hit."""
from __future__ import annotations

import os


def damaged(path, fmt: str, detail: str) -> ValueError:
    """``ValueError('<path>: truncated or corrupt <fmt> file (<detail>)')``, for a file whose
    bytes do not hold what its format needs where a reader cannot tell a file cut off
    from one with bytes changed; ``detail`` says what was expected."""
    return ValueError(f"{os.fspath(path)}: truncated or corrupt {fmt} file ({detail})")


def cut_in_signature(data: bytes, signature: bytes) -> bool:
    """Whether ``data`` is a proper beginning of ``signature`` (the empty file included):
    a file cut off before its format's first bytes are whole."""
    return len(data) < len(signature) and signature.startswith(data)


def read_signed(path, signature: bytes, kind: str, fmt: str) -> tuple[str, bytes]:
    """(``path`` as a string, the file's bytes); ValueError if there is no such file
    (``<kind> file '<path>' not found``) or if it does not begin with ``signature``
    (``not a <fmt> file``). A file cut off inside the signature is returned, for its
    reader to call damaged."""
    path = os.fspath(path)
    if not os.path.isfile(path):
        raise ValueError(f"{kind} file {path!r} not found")
    with open(path, "rb") as f:
        raw = f.read()
    if not raw.startswith(signature) and not cut_in_signature(raw, signature):
        raise ValueError(f"{path}: not a {fmt} file (header {raw[:len(signature)]!r}, "
                         f"expected {signature!r})")
    return path, raw
