"""Every exception the package raises on purpose, and its warnings: one hierarchy.

- :class:`GliderError` is the base of them all.
- :class:`DataFileError` is a problem in a data file (vehicle, scenario, sweep, gain file); it
  carries ``path`` and ``key`` and its message reads ``"<path>: [<key>] <problem>"``.
  :class:`ParameterError`, :class:`ScenarioError`, :class:`SweepSpecError`,
  :class:`GainFileError`, :class:`RunFileError` and :class:`MissionError` say which kind of file.
- :class:`GainError` is a gain given through the API that breaks a design condition.
- :class:`SteadyStateError`, :class:`StaleLibraryError`, :class:`OutputBusyError`,
  :class:`StoreError` as named.
- Bad arguments are :class:`ArgumentError` (also a ``ValueError``) or :class:`ArgumentTypeError`
  (also a ``TypeError``), naming the argument; unknown names :class:`UnknownNameError` (a
  ``KeyError``).
"""

from __future__ import annotations

from pathlib import Path


class GliderError(Exception):
    """Base of every exception the glider package raises on purpose."""


class ArgumentError(GliderError, ValueError):
    """An argument of the API has an invalid value; the message names it."""


class ArgumentTypeError(GliderError, TypeError):
    """An argument of the API has the wrong type; the message names it."""


class UnknownNameError(GliderError, KeyError):
    """A name (of a generated function, vector, record block or column) that does not exist."""

    def __str__(self) -> str:
        return str(self.args[0]) if self.args else ""


class GeneratedCodeError(GliderError, RuntimeError):
    """A generated function reported an error."""


class DataFileError(GliderError, ValueError):
    """A data file is invalid. ``path`` is the file, ``key`` the offending entry (dotted)."""

    def __init__(self, path: Path | str, key: str, problem: str) -> None:
        self.path, self.key, self.problem = str(path), key, problem
        super().__init__(f"{path}: [{key}] {problem}")


class ParameterError(DataFileError):
    """An invalid vehicle file."""


class ScenarioError(DataFileError):
    """An invalid scenario file (or an unknown scenario name)."""


class SweepSpecError(DataFileError):
    """An invalid sweep file."""


class GainFileError(DataFileError):
    """An invalid gain file (PID gains, controller settings)."""


class RunFileError(DataFileError):
    """A saved run (``.npz``) that is incomplete or inconsistent."""


class MissionError(DataFileError):
    """An invalid mission file (or an unknown mission name)."""


class GainError(GliderError, ValueError):
    """Controller or observer gains that violate their design conditions; names the gain."""


class SteadyStateError(GliderError, RuntimeError):
    """No physical steady glide or spiral was found for the given input."""


class IdentificationError(GliderError, RuntimeError):
    """An identification fit that did not converge, or whose residual is well above the sensors'
    noise (:func:`glider.identify.identified_ratio`): its vehicle is not trusted."""


class StandStillError(GliderError, ValueError):
    """A current as fast as the reference: the plant would have to stand still in the water
    (:func:`glider.feasibility.water_motions`)."""


class MissingLibraryError(GliderError, ImportError):
    """The compiled library is not built (the package was not installed with its build step)."""


class MissingExtraError(GliderError, ImportError):
    """An optional dependency (one of the package's extras, such as ``netcdf``) is not installed;
    the message says how to install it."""


class StaleLibraryError(GliderError, ImportError):
    """The compiled library does not match the generated code it should have been built from."""


class OutputBusyError(GliderError):
    """Another glider run holds the output folder."""


class SharedRunError(GliderError, RuntimeError):
    """An object that holds one run's memory (a PID, the robust or vertical law, the observer)
    stepped by a second thread while a first is stepping it: their runs would mix."""


class StoreError(GliderError):
    """A campaign store that is missing, unfinished, or not the campaign asked for."""


class GliderWarning(UserWarning):
    """Base of the package's warnings."""


class SingularConfigurationWarning(GliderWarning, RuntimeWarning):
    """A configuration near a singularity of the equations: the result is finite but regularised."""


class NonFiniteWarning(GliderWarning, RuntimeWarning):
    """Finite inputs gave a non-finite result (overflow: the inputs are far outside any glider's
    range)."""
