"""Every error the library raises on purpose: one base, :class:`TetheredSimError`.

The messages are one line that names the key, the time or the condition, so the command line can
print them as they are (exit status 2) and a sweep can record them as a run's status. An exception
that is not a ``TetheredSimError`` is a bug, and shows as one.

Bad input (a configuration, a file, an argument) is also a ``ValueError``, so code written against
the earlier ``ValueError``-based errors keeps working.
"""
from __future__ import annotations

__all__ = [
    "TetheredSimError", "InputError", "ConfigError", "PlatformConfigError", "TrajectoryConfigError",
    "SweepError", "OutDirError", "AnimationError", "PlanError", "VerdictsError", "SingularityError", "NonFiniteError",
    "ExportError", "BuildError", "ControllerError", "ReportError", "one_line",
]


def one_line(text) -> str:
    """A message on one line (runs of whitespace, newlines included, become one space)."""
    return " ".join(str(text).split())


class TetheredSimError(Exception):
    """Base of every error tethered-sim raises on purpose; the message is one line."""

    def __init__(self, message=""):
        super().__init__(one_line(message))


class InputError(TetheredSimError, ValueError):
    """Bad input detected before any computation: exit status 2 on the command line."""


class ConfigError(InputError):
    """Invalid configuration; the message names the dotted key."""


class PlatformConfigError(ConfigError):
    """Invalid [platform] table; ``key`` is the dotted key at fault."""

    def __init__(self, key: str, message: str):
        self.key = key
        super().__init__(f"{key}: {message}")


class TrajectoryConfigError(ConfigError):
    """Invalid [trajectory] table; ``keys`` names the offending entries."""

    def __init__(self, keys, message: str):
        self.keys = (keys,) if isinstance(keys, str) else tuple(keys)
        names = ", ".join("trajectory." + k for k in self.keys) or "trajectory"
        super().__init__(f"{names}: {message}")


class SweepError(InputError):
    """Invalid sweep file or arguments; the message names the file and the key."""


class VerdictsError(InputError):
    """Invalid recorded-verdicts file of the Sec. V report; the message names the file and the entry."""


class OutDirError(InputError):
    """The output directory cannot be (re)placed: it holds files this tool did not write."""


class AnimationError(InputError):
    """An animation cannot be written: no run log, an unknown format, a missing writer (Pillow, ffmpeg),
    an existing output file (without force) or a directory in its place."""


class PlanError(InputError):
    """The desired trajectory is infeasible (flat-map check) or the initial state is invalid."""


class SingularityError(TetheredSimError, ValueError):
    """A configuration where the model, the law or the observer is undefined (names condition and values)."""


class NonFiniteError(TetheredSimError, ValueError):
    """A non-finite (NaN or inf) input or result."""


class ControllerError(TetheredSimError):
    """A user's controller returned something the step cannot apply (wrong size, not finite); names the time."""


class ExportError(TetheredSimError):
    """The C export cannot be produced."""


class ReportError(TetheredSimError):
    """The Sec. V report cannot be evaluated: a run or scan its claims read was not run."""


class BuildError(TetheredSimError):
    """The compiled library is missing and cannot be built (no compiler, or the compiler failed)."""
