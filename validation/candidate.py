"""Any renderer as the side under test: a command template or a Python callable.

A *candidate* is a side (``harness``) that renders a scene file as it is, one pass per
call with the seed and sample count it is given:

* :class:`CommandCandidate` runs a command template once per pass. The template is split
  into arguments as a POSIX shell would (``shlex.split``) and run without a shell, so no
  value needs quoting whatever it holds (a scene path with spaces stays one argument);
  a candidate that needs a pipe or a redirection is given as ``sh -c '...'``.
  Placeholders: ``{scene}`` (the scene file), ``{seed}``, ``{spp}``, ``{out}`` (the
  OpenEXR file the command must write), ``{res}`` (pixels on the film's short side,
  where the run sets one) and ``{params}`` (the ``-D name=value`` scene parameters, one
  argument each, so it must stand alone). ``{out}`` and ``{seed}`` are required: without
  a seed every pass would be the same samples. ``{{`` and ``}}`` are literal braces.
* :class:`CallableCandidate` calls ``fn(scene_path, seed, spp, params)``, which returns
  an image (H, W, 3) or (H, W) for a monochrome render, or an (image, variance) pair.

The file a command writes holds ``R, G, B`` (or ``Y`` alone, a monochrome render) and
may hold the image's own uncertainty, as a ``stderr.R, ...`` layer (gptrace's) or a
``variance.R, ...`` layer (the variance of the pixel value, i.e. stderr squared). The
verdict never uses it: the comparison takes every pixel's uncertainty from the spread
between independent passes, which needs no assumption about the candidate's estimator.
It is reported instead (:func:`stated_variance_ratio`), as a check of the candidate's
own error estimate.

Every failure is a :class:`CandidateError` that names the command, its exit status and
the end of its standard error; so are a missing or unreadable output file, one with
NaN or infinite pixels, and one whose size differs from the first pass's.
"""
from __future__ import annotations

import os
import re
import shlex
import string
import subprocess
import tempfile
from pathlib import Path

import numpy as np

PLACEHOLDERS = ("scene", "seed", "spp", "out", "res", "params")
REQUIRED = ("out", "seed")
STDERR_TAIL = 2000      # characters of a failed command's standard error shown
UNCERTAINTY_LAYERS = {"stderr": 2, "variance": 1}   # layer -> power that gives variance


class CandidateError(RuntimeError):
    """A candidate renderer failed, or wrote what cannot be compared."""


def _fields(token: str, template: str) -> list[str]:
    try:
        parsed = list(string.Formatter().parse(token))
    except ValueError as e:
        raise CandidateError(f"candidate template {template!r}: {e} (write a literal "
                             "brace as {{ or }})") from None
    names = []
    for _, name, spec, conv in parsed:
        if name is None:
            continue
        if name not in PLACEHOLDERS:
            raise CandidateError(
                f"candidate template {template!r}: unknown placeholder {{{name}}} (known: "
                + ", ".join("{" + p + "}" for p in PLACEHOLDERS) + ")")
        if spec or conv:
            raise CandidateError(f"candidate template {template!r}: {{{name}}} takes no "
                                 "format specification or conversion")
        names.append(name)
    return names


class Template:
    """A parsed command template (module docstring); :meth:`argv` fills it in."""

    def __init__(self, template: str):
        self.text = template
        try:
            self.tokens = shlex.split(template)
        except ValueError as e:
            raise CandidateError(f"candidate template {template!r}: {e}") from None
        if not self.tokens:
            raise CandidateError("candidate template is empty")
        self.fields = set()
        for token in self.tokens:
            names = _fields(token, template)
            if "params" in names and token != "{params}":
                raise CandidateError(f"candidate template {template!r}: {{params}} expands "
                                     "to several arguments and must stand alone")
            self.fields.update(names)
        missing = [p for p in REQUIRED if p not in self.fields]
        if missing:
            raise CandidateError(
                f"candidate template {template!r} has no "
                + " or ".join("{" + p + "}" for p in missing)
                + ": the harness must tell the candidate where to write each pass ({out}) "
                  "and give each pass its own seed ({seed})")

    def argv(self, **values) -> list[str]:
        """The command line for one pass; ``params`` a dict, ``res`` None where unset."""
        if "res" in self.fields and values.get("res") is None:
            raise CandidateError(f"candidate template {self.text!r} uses {{res}}, but no "
                                 "resolution was given (--res)")
        out = []
        for token in self.tokens:
            if token == "{params}":
                for k, v in (values.get("params") or {}).items():
                    out += ["-D", f"{k}={v}"]
            else:
                out.append(token.format(**{k: "" if v is None else v
                                           for k, v in values.items()}))
        return out


def as_image(img, what: str) -> np.ndarray:
    """``img`` as (H, W, 3) float64; (H, W) and (H, W, 1) are monochrome and repeated."""
    a = np.asarray(img, dtype=np.float64)
    if a.ndim == 3 and a.shape[2] == 1:
        a = a[..., 0]
    if a.ndim == 2:
        a = np.repeat(a[..., None], 3, axis=2)
    if a.ndim != 3 or a.shape[2] != 3:
        raise CandidateError(f"{what}: an image must be (H, W, 3) or (H, W) (got shape "
                             f"{np.shape(img)})")
    return a


def check_finite(img: np.ndarray, what: str) -> None:
    bad = ~np.isfinite(img).all(axis=-1)
    if bad.any():
        y, x = np.argwhere(bad)[0]
        raise CandidateError(f"{what}: {int(bad.sum())} pixels are NaN or infinite, the "
                             f"first at (x, y) = ({x}, {y})")


def read_candidate_exr(path, what: str):
    """(image, variance or None) from an OpenEXR file a candidate wrote."""
    from gptrace.readers.exr import read_exr
    try:
        ch = read_exr(path)
    except ValueError as e:
        raise CandidateError(f"{what}: cannot read its output: {e}") from None
    if all(c in ch for c in "RGB"):
        names = list("RGB")
    elif all(c in ch for c in "XYZ"):
        raise CandidateError(f"{what}: its output {path} holds X, Y, Z: write linear sRGB "
                             "as R, G, B (or Y alone, a monochrome render)")
    elif "Y" in ch:
        names = ["Y"]
    else:
        raise CandidateError(f"{what}: its output {path} has no R, G, B or Y channels "
                             f"(it has {', '.join(sorted(ch)) or 'none'})")
    img = np.stack([ch[c] for c in names], axis=-1)
    var = None
    for layer, power in UNCERTAINTY_LAYERS.items():
        if all(f"{layer}.{c}" in ch for c in names):
            var = np.stack([ch[f"{layer}.{c}"] for c in names], axis=-1) ** power
            break
    return img, var


class _Candidate:
    """What both kinds of candidate share: the checks, the first pass kept for the
    film size, the stated variances."""

    fixed = False

    def __init__(self, scene, params=None, res=None, name="candidate"):
        from gptrace.scenes import resolve
        src = resolve(scene)
        if not isinstance(src, (str, os.PathLike)):
            raise CandidateError("a candidate renders a scene file: give a path or a "
                                 "built-in scene's name, not a dict")
        self.scene = str(src)
        self.source = self.scene
        self.params = dict(params or {})
        self.res = res
        self.name = name
        self.size = None            # (W, H), from the first pass
        self.mono = None            # whether the first pass was monochrome
        self.stated = []            # per pass, the mean variance the candidate states
        self._kept = None

    def probe(self, spp: int, seed: int) -> tuple[int, int]:
        """Render the pass (spp, seed) now, keep it for :meth:`render`, and return the
        film size it has."""
        self._kept = (spp, seed, self.render(spp, seed))
        return self.size

    def render(self, spp: int, seed: int) -> np.ndarray:
        if self._kept is not None and self._kept[:2] == (spp, seed):
            img, self._kept = self._kept[2], None
            return img
        what = self.describe(spp, seed)
        img, var = self._render(spp, seed, what)
        img = as_image(img, what)
        check_finite(img, what)
        H, W = img.shape[:2]
        if self.size is None:
            self.size = (W, H)
            self.mono = bool((img[..., 0] == img[..., 1]).all()
                             and (img[..., 1] == img[..., 2]).all())
        elif (W, H) != tuple(self.size):
            raise CandidateError(f"{what}: wrote a {W}x{H} image, but its first pass was "
                                 f"{self.size[0]}x{self.size[1]}")
        if var is not None:
            var = as_image(var, what + " (variance)")
            if var.shape == img.shape and np.isfinite(var).all():
                self.stated.append(float(var.mean()))
        return img

    def describe(self, spp, seed) -> str:
        return f"candidate {self.name}"


class CommandCandidate(_Candidate):
    """A renderer run as a command per pass (module docstring); ``timeout`` in seconds
    per pass (None: none)."""

    def __init__(self, template: str, scene, params=None, res=None, name="candidate",
                 timeout: float | None = None):
        self.template = Template(template)
        super().__init__(scene, params, res, name)
        self.timeout = timeout

    def argv(self, spp: int, seed: int, out) -> list[str]:
        return self.template.argv(scene=self.scene, seed=seed, spp=spp, out=os.fspath(out),
                                  res=self.res, params=self.params)

    def describe(self, spp, seed) -> str:
        return f"candidate command `{shlex.join(self.argv(spp, seed, '{out}'))}`"

    def _render(self, spp, seed, what):
        with tempfile.TemporaryDirectory(prefix="gptrace-candidate-") as tmp:
            out = Path(tmp) / f"pass-{seed}.exr"
            argv = self.argv(spp, seed, out)
            what = f"candidate command `{shlex.join(argv)}`"
            try:
                r = subprocess.run(argv, capture_output=True, text=True,
                                   timeout=self.timeout, stdin=subprocess.DEVNULL)
            except FileNotFoundError:
                raise CandidateError(f"{what}: program {argv[0]!r} not found") from None
            except PermissionError:
                raise CandidateError(f"{what}: program {argv[0]!r} is not executable") \
                    from None
            except subprocess.TimeoutExpired:
                raise CandidateError(f"{what}: no result after {self.timeout:g} s") from None
            if r.returncode != 0:
                raise CandidateError(f"{what} failed with exit status {r.returncode}"
                                     + _tail(r.stderr))
            if not out.is_file():
                raise CandidateError(f"{what} exited with status 0 but wrote no file at "
                                     f"{out}" + _tail(r.stderr))
            return read_candidate_exr(out, what)


class CallableCandidate(_Candidate):
    """A renderer given as ``fn(scene_path, seed, spp, params)`` (module docstring)."""

    def __init__(self, fn, scene, params=None, res=None, name=None):
        super().__init__(scene, params, res,
                         name or getattr(fn, "__name__", None) or "candidate")
        self.fn = fn

    def describe(self, spp, seed) -> str:
        return f"candidate {self.name}(seed={seed}, spp={spp})"

    def _render(self, spp, seed, what):
        params = dict(self.params)
        if self.res is not None:
            params.setdefault("res", str(self.res))
        out = self.fn(self.scene, seed, spp, params)
        if isinstance(out, tuple):
            if len(out) != 2:
                raise CandidateError(f"{what}: returned a tuple of {len(out)}, expected an "
                                     "image or (image, variance)")
            return out
        return out, None


def _tail(text: str) -> str:
    text = (text or "").strip()
    if not text:
        return " (nothing on its standard error)"
    if len(text) > STDERR_TAIL:
        text = "..." + text[-STDERR_TAIL:]
    return ";\nits standard error ends:\n" + text


def declares(scene_path, name: str) -> bool:
    """Whether the scene file declares the parameter ``$name`` (``<default name=...>``)."""
    try:
        text = Path(scene_path).read_text(errors="replace")
    except OSError:
        return False
    return re.search(rf'<default\s+name\s*=\s*["\']{re.escape(name)}["\']', text) is not None


def with_res(scene_path, params: dict | None, res: int | None) -> dict:
    """``params`` with ``res`` as ``$res`` where the scene file declares it, so that a
    candidate whose template has no ``{res}`` renders that film size too."""
    params = dict(params or {})
    if res is None or not declares(scene_path, "res"):
        return params
    if "res" in params and str(params["res"]) != str(res):
        raise ValueError(f"res is given twice: -D res={params['res']} and --res {res}")
    params["res"] = str(res)
    return params


def make_candidate(candidate, scene, params=None, res=None, name=None,
                   timeout: float | None = None):
    """A :class:`CommandCandidate` for a template string, a :class:`CallableCandidate`
    for a callable."""
    if isinstance(candidate, str):
        return CommandCandidate(candidate, scene, params, res, name or "candidate", timeout)
    if callable(candidate):
        return CallableCandidate(candidate, scene, params, res, name)
    raise TypeError("a candidate is a command template (str) or a callable "
                    "(scene_path, seed, spp, params) -> image")


def stated_variance_ratio(side, passes) -> float | None:
    """The candidate's stated per-pixel variance of a pass, averaged over its passes and
    pixels, over the variance measured between its passes: near 1 where its own error
    estimate is right (None where it states none, or none can be measured)."""
    stated = getattr(side, "stated", None)
    if not stated or passes.count < 2:
        return None
    measured = float(passes.images.var(axis=0, ddof=1).mean())
    return float(np.mean(stated) / measured) if measured > 0 else None
