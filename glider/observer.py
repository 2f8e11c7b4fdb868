"""Output feedback: the sensor model and the sliding mode velocity observer (compiled).

The observer (``derive/observer.py``, ``docs/observer.md``) estimates the body velocity v from the
measured position (x, y known, z from depth), Euler angles and body rates, and the applied input.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields

import numpy as np

from ._checks import as_vector
from ._data import packaged_toml
from ._native import library
from .params import Params


class ObserverGainError(ValueError):
    """Invalid observer gains; the message names the gain."""


@dataclass(frozen=True)
class ObserverGains:
    """Gains of the sliding mode observer.

    Attributes
    ----------
    lambda1, lambda2 : float
        Position (m/s) and velocity (m/s^2) injection gains.
    layer : float
        Boundary-layer width of ``sat(e / layer)`` (m); 0 is the plain sign injection.
    dead_reckoning : bool
        If true, x and y are not measured: the observer integrates them from ``R v_hat`` and the
        controller uses those estimates; only depth is injected.
    """

    lambda1: float
    lambda2: float
    layer: float
    dead_reckoning: bool = False

    @classmethod
    def default(cls) -> ObserverGains:
        """The packaged gains (``glider/data/controllers.toml``), x and y measured."""
        table = packaged_toml("controllers.toml")["observer"]
        return cls(**{name: float(table[name]["value"]) for name in ("lambda1", "lambda2", "layer")})

    def validate(self) -> ObserverGains:
        """Raise :class:`ObserverGainError` unless the gains are finite and in range."""
        for f in fields(self):
            v = getattr(self, f.name)
            if not (isinstance(v, (int, float)) and math.isfinite(v)):
                raise ObserverGainError(f"observer gain {f.name} must be finite, got {v!r}")
        if self.lambda1 <= 0 or self.lambda2 <= 0:
            raise ObserverGainError("observer gains lambda1 and lambda2 must be positive")
        if self.layer < 0:
            raise ObserverGainError(f"observer gain layer must be >= 0, got {self.layer}")
        return self

    def vector(self, order: tuple[str, ...]) -> np.ndarray:
        """The gains handed to the generated code.

        Parameters
        ----------
        order : tuple of str
            The names in the generated code's order (the manifest's ``obs_gains`` list).
        """
        return np.array([float(getattr(self, name)) for name in order], dtype=np.float64)


@dataclass(frozen=True)
class SensorModel:
    """Additive Gaussian noise (standard deviations) and constant biases on the measurements.

    The measurement is ``[x, y, z, phi, theta, psi, w1, w2, w3]``; x and y are exact (known, as in
    the paper). ``bias`` is a 9-vector added as is (default zero). ``seed`` seeds the noise.
    """

    angle_noise: float
    rate_noise: float
    depth_noise: float
    bias: np.ndarray = field(default_factory=lambda: np.zeros(9))
    seed: int = 0

    @classmethod
    def default(cls, seed: int = 0) -> SensorModel:
        table = packaged_toml("controllers.toml")["sensors"]
        return cls(angle_noise=float(table["angle_noise"]["value"]),
                   rate_noise=float(table["rate_noise"]["value"]),
                   depth_noise=float(table["depth_noise"]["value"]), seed=seed)

    @classmethod
    def noise_free(cls) -> SensorModel:
        return cls(0.0, 0.0, 0.0)

    @property
    def sigma(self) -> np.ndarray:
        """Noise standard deviation per measurement component."""
        return np.array([0, 0, self.depth_noise, *[self.angle_noise] * 3, *[self.rate_noise] * 3])

    def noise(self, n: int) -> np.ndarray:
        """(n, 9) noise plus bias, from this model's seed."""
        rng = np.random.default_rng(self.seed)
        return rng.standard_normal((n, 9)) * self.sigma + as_vector(self.bias, 9, "bias")


def measure(x: np.ndarray, noise: np.ndarray) -> np.ndarray:
    """The measurement of state ``x`` with additive ``noise`` (9)."""
    return np.concatenate([x[0:6], x[9:12]]) + noise


class VelocityObserver:
    """The compiled sliding mode observer, stepped at the control rate.

    Parameters
    ----------
    params : Params
        The vehicle (the observer uses the same model).
    gains : ObserverGains, optional
        Default: the packaged gains.
    """

    def __init__(self, params: Params, gains: ObserverGains | None = None) -> None:
        lib = library()
        self.gains = (gains or ObserverGains.default()).validate()
        self.step_fn = lib.function("glider_observer_step")
        self.step_fn.inputs["p"][:] = params.vector(lib.vector_names("params"))
        self.step_fn.inputs["obs_gains"][:] = self.gains.vector(lib.vector_names("obs_gains"))
        self.z_hat = np.zeros(6)

    def reset(self, position: np.ndarray, velocity: np.ndarray) -> None:
        """Start from the estimate ``[position (m), velocity (m/s)]``."""
        self.z_hat = np.concatenate([as_vector(position, 3, "position"),
                                     as_vector(velocity, 3, "velocity")])

    def estimate(self, y: np.ndarray) -> np.ndarray:
        """The 12-state the controller sees: measured pose (x, y dead-reckoned if so set) and
        rates, estimated velocity."""
        planar = self.z_hat[0:2] if self.gains.dead_reckoning else y[0:2]
        return np.concatenate([planar, y[2:6], self.z_hat[3:6], y[6:9]])

    def step(self, y: np.ndarray, u: np.ndarray, dt: float) -> None:
        """Advance the estimate by ``dt`` (s) with measurement ``y`` and input ``u`` held."""
        if not (isinstance(dt, (int, float)) and math.isfinite(dt) and dt > 0):
            raise ValueError(f"dt must be a positive number of seconds, got {dt!r}")
        fn = self.step_fn
        fn.inputs["z_hat"][:] = self.z_hat
        fn.inputs["y"][:] = as_vector(y, 9, "y")
        fn.inputs["u"][:] = as_vector(u, 3, "u")
        fn.inputs["h"][0] = dt
        fn.call()
        self.z_hat = fn.outputs["z_hat_next"].copy()
