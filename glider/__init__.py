"""glider: symbolic derivation, generated C and simulation of trajectory tracking for gliders.

The public API (SI units throughout; see the README):

- :func:`load_params` - the vehicle table, validated.
- :class:`Model` - the dynamics: ``rhs(x, u)``, ``jacobians(x, u)``, ``input_affine(x)``.
- :func:`steady_state` - steady glides and spirals by Newton's method.
- :class:`BacksteppingController` - the tracking law, ``ctrl(x, p_d, dp_d, ddp_d)``.
- :func:`simulate` - one scenario in closed loop (the whole run in generated C by default).
"""

from ._native import StaleLibraryError
from .control import BacksteppingController, BacksteppingGains, ControlOutput, GainError
from .model import Model, SingularConfigurationWarning, SteadyState, SteadyStateError, steady_state
from .params import Limits, ParameterError, Params, load_params
from .simulate import SimulationResult, simulate

__all__ = [
    "BacksteppingController", "BacksteppingGains", "ControlOutput", "GainError",
    "Limits", "Model", "ParameterError", "Params", "SingularConfigurationWarning",
    "SimulationResult", "StaleLibraryError", "SteadyState", "SteadyStateError", "load_params",
    "simulate", "steady_state",
]
__version__ = "0.1.0"
