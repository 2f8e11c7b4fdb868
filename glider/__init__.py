"""glider: symbolic derivation, generated C and simulation of trajectory tracking for gliders.

The public API (SI units throughout; see the README):

- :func:`load_params` - the vehicle table, validated.
- :class:`Model` - the dynamics: ``rhs(x, u)``, ``jacobians(x, u)``, ``input_affine(x)``.
- :func:`steady_state` - steady glides and spirals by Newton's method.
"""

from ._native import StaleLibraryError
from .model import Model, SingularConfigurationWarning, SteadyState, SteadyStateError, steady_state
from .params import Limits, ParameterError, Params, load_params

__all__ = [
    "Limits", "Model", "ParameterError", "Params", "SingularConfigurationWarning",
    "StaleLibraryError", "SteadyState", "SteadyStateError", "load_params", "steady_state",
]
__version__ = "0.1.0"
