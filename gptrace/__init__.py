"""gptrace: a physically based path tracer on Dr.Jit, cross-validated against Mitsuba 3."""
from . import backend  # noqa: F401  (finds a working libLLVM before any kernel runs)

__version__ = "0.1.0"
