"""glider: symbolic derivation, generated C and simulation of trajectory tracking for gliders.

The public API (SI units throughout; see the README):

- :func:`load_params` - the vehicle table, validated.
- :class:`Model` - the dynamics: ``rhs(x, u)``, ``jacobians(x, u)``, ``input_affine(x)``.
- :func:`steady_state` - steady glides and spirals by Newton's method.
- :class:`Controller` - the protocol of every controller; :class:`BacksteppingController` (the
  tracking law) and :class:`PIDController` (the baseline) implement it.
- :class:`LoopSpec` - one closed loop by name (controller, law or gain set, feedback).
- :func:`simulate` - one scenario in closed loop (the whole run in generated C by default).
- :class:`GliderError` - the base of every exception raised on purpose.
"""

# ruff: noqa: E402  (the imports below come after the guard, on purpose)
from ._start import guard_command_start as _guard_command_start

_guard_command_start()   # first: Ctrl-C while the `glider` command starts says one line

from ._version import __version__  # noqa: F401  (re-exported)
from .control import (
    BacksteppingController,
    BacksteppingGains,
    Controller,
    ControlOutput,
    ReferencePoint,
    RobustGains,
)
from .errors import (
    ArgumentError,
    DataFileError,
    GainError,
    GainFileError,
    GliderError,
    GliderWarning,
    ParameterError,
    ScenarioError,
    SharedRunError,
    SingularConfigurationWarning,
    StaleLibraryError,
    SteadyStateError,
    SweepSpecError,
)
from .loops import LoopSpec
from .model import Model, SteadyState, steady_state
from .params import Limits, Params, load_params
from .pid import PIDController, PIDGains
from .reference import Reference
from .results import SimulationResult
from .simulate import simulate

__all__ = [
    "ArgumentError", "BacksteppingController", "BacksteppingGains", "ControlOutput", "Controller",
    "DataFileError", "GainError", "GainFileError", "GliderError", "GliderWarning", "Limits",
    "LoopSpec", "Model", "PIDController", "PIDGains", "ParameterError", "Params", "Reference",
    "ReferencePoint", "RobustGains", "ScenarioError", "SharedRunError", "SimulationResult",
    "SingularConfigurationWarning",
    "StaleLibraryError", "SteadyState", "SteadyStateError", "SweepSpecError", "load_params",
    "simulate", "steady_state",
]
