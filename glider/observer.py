"""Output feedback: the sensor model and the sliding mode velocity observer (compiled).

The observer (``derive/observer.py``, ``docs/observer.md``) estimates the body velocity v from the
measured position (x, y known, z from depth), Euler angles and body rates, and the applied input.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields

import numpy as np

from ._checks import HoldsOneRun, OneRun, as_vector, number_problem, optional_instance, positive_seconds
from ._data import packaged_toml
from ._manifest import NamedVector
from ._native import function
from .control import applied_input
from .errors import ArgumentError, GainError
from .field import SensorTiming
from .model import MAX_RK4_STEP
from .params import Params, paper_params


@dataclass(frozen=True)
class ObserverGains(NamedVector):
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

    VECTOR = "obs_gains"

    @classmethod
    def default(cls) -> ObserverGains:
        """The packaged gains (``glider/data/controllers.toml``), x and y measured."""
        table = packaged_toml("controllers.toml")["observer"]
        return cls(**{name: float(table[name]["value"]) for name in ("lambda1", "lambda2", "layer")})

    def validate(self) -> ObserverGains:
        """Raise :class:`GainError` unless the gains are finite and in range."""
        for f in fields(self):
            v = getattr(self, f.name)
            if f.name == "dead_reckoning":
                if not isinstance(v, (bool, np.bool_)) and v not in (0, 1):
                    raise GainError(f"observer gain dead_reckoning must be true or false, got {v!r}")
                continue
            if isinstance(v, bool) or not (isinstance(v, (int, float)) and math.isfinite(v)):
                raise GainError(f"observer gain {f.name} must be a finite number, got {v!r}")
        if self.lambda1 <= 0 or self.lambda2 <= 0:
            raise GainError("observer gains lambda1 and lambda2 must be positive")
        if self.layer < 0:
            raise GainError(f"observer gain layer must be >= 0, got {self.layer}")
        return self


@dataclass(frozen=True)
class SensorModel:
    """Additive Gaussian noise (standard deviations) and constant biases on the measurements.

    The measurement is ``[x, y, z, phi, theta, psi, w1, w2, w3]``; x and y are exact (known, as in
    the paper).

    Attributes
    ----------
    angle_noise, rate_noise, depth_noise : float
        Standard deviations on the Euler angles (rad), the rates (rad/s) and depth (m).
    bias : ndarray (9,)
        Added as is (default zero).
    seed : int
        Seeds the noise.
    timing : SensorTiming
        When each sensor samples, its latency and quantisation (default: every period, none).
    """

    angle_noise: float
    rate_noise: float
    depth_noise: float
    bias: np.ndarray = field(default_factory=lambda: np.zeros(9))
    seed: int = 0
    timing: SensorTiming = field(default_factory=SensorTiming)

    def __post_init__(self) -> None:
        for name in ("angle_noise", "rate_noise", "depth_noise"):
            value = getattr(self, name)
            if number_problem(value, non_negative=True):
                raise ArgumentError(f"SensorModel {name} must be a finite, non-negative standard "
                                    f"deviation, got {value!r}")
        bias = as_vector(self.bias, 9, "SensorModel bias").copy()    # not the caller's array
        bias.setflags(write=False)                                    # (the model is frozen)
        object.__setattr__(self, "bias", bias)
        if isinstance(self.seed, (bool, np.bool_)) or not isinstance(self.seed, (int, np.integer)) \
                or self.seed < 0:
            raise ArgumentError(f"SensorModel seed must be a non-negative integer, got {self.seed!r}")
        if not isinstance(self.timing, SensorTiming):
            raise ArgumentError(f"SensorModel timing must be a SensorTiming, got "
                                f"{type(self.timing).__name__}")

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
        """(n, 9) noise plus bias, from this model's seed.

        Parameters
        ----------
        n : int
            Number of samples.
        """
        rng = np.random.default_rng(self.seed)
        out = rng.standard_normal((n, 9))
        out *= self.sigma
        out += as_vector(self.bias, 9, "bias")
        return out


MAX_OBSERVER_DT = MAX_RK4_STEP
"""The observer's longest period (s): one RK4 step of the vehicle's velocity dynamics
(:data:`glider.model.MAX_RK4_STEP`)."""


def check_observer_period(dt: float, name: str = "dt") -> None:
    """:class:`ArgumentError` naming ``name`` if the positive period ``dt`` (s) is longer than
    :data:`MAX_OBSERVER_DT` (the observer, the export's observer and an observer loop's period).

    Parameters
    ----------
    dt : float
        The period (s).
    name : str
        The argument's name in the message.
    """
    if dt > MAX_OBSERVER_DT:
        raise ArgumentError(f"{name} = {dt:g} s is longer than the observer's longest period, "
                            f"{MAX_OBSERVER_DT:g} s (one RK4 step of the vehicle's velocity per "
                            "period, whose fastest mode is about 14 1/s)")


class VelocityObserver(HoldsOneRun):
    """The compiled sliding mode observer, stepped at the control rate.

    It has memory (the estimate): one instance per run. A second thread that steps it while a
    first is gets :class:`~glider.errors.SharedRunError`; :meth:`estimate` only reads.

    Parameters
    ----------
    params : Params
        The vehicle (the observer uses the same model).
    gains : ObserverGains, optional
        Default: the packaged gains.
    """

    def __init__(self, params: Params, gains: ObserverGains | None = None) -> None:
        paper_params(params)
        optional_instance(gains, ObserverGains, "gains", "ObserverGains")
        self.params = params
        self.gains = (gains or ObserverGains.default()).validate()
        self.step_fn = function("glider_observer_step", p=params, obs_gains=self.gains)
        self.estimate_fn = function("glider_observer_estimate", obs_gains=self.gains)
        self.start_fn = function("glider_observer_start")
        self._lock = OneRun("VelocityObserver")
        self.z_hat = np.zeros(6)

    def start(self, x: np.ndarray, noise: np.ndarray, init_error: float) -> np.ndarray:
        """Start from the measured position and a scaled true velocity; returns the estimate.

        Parameters
        ----------
        x : ndarray (12,)
            The true state.
        noise : ndarray (9,)
            The first measurement's noise.
        init_error : float
            The estimate starts at ``1 - init_error`` times the true velocity.
        """
        if number_problem(init_error):
            raise ArgumentError(f"init_error must be a finite number, got {init_error!r}")
        out = self.start_fn.evaluate(x=as_vector(x, 12, "x"), noise=as_vector(noise, 9, "noise"),
                                     init_error=float(init_error))
        with self._lock:
            self.z_hat = out["z_hat"]
        return self.z_hat.copy()

    def reset(self, position: np.ndarray, velocity: np.ndarray) -> None:
        """Start from a given estimate.

        Parameters
        ----------
        position : array_like (3,)
            Estimated position (m).
        velocity : array_like (3,)
            Estimated body velocity (m/s).
        """
        z_hat = np.concatenate([as_vector(position, 3, "position"), as_vector(velocity, 3, "velocity")])
        with self._lock:
            self.z_hat = z_hat

    def estimate(self, y: np.ndarray) -> np.ndarray:
        """The 12-state the controller sees: measured pose (x, y dead-reckoned if so set) and
        rates, estimated velocity.

        Parameters
        ----------
        y : array_like (9,)
            The measurement [x y z (m), phi theta psi (rad), w (rad/s)].
        """
        z_hat = self.z_hat                      # one reference, replaced whole by a step
        return self.estimate_fn.evaluate(z_hat=z_hat, y=as_vector(y, 9, "y"))["x_hat"]

    def step(self, y: np.ndarray, u: np.ndarray, dt: float) -> None:
        """Advance the estimate by one period with measurement and input held.

        Parameters
        ----------
        y : array_like (9,)
            The measurement.
        u : array_like (3,)
            The applied input, within the vehicle's limits
            (:func:`glider.control.applied_input`).
        dt : float
            The period (s), at most :data:`MAX_OBSERVER_DT`.
        """
        dt = positive_seconds(dt, "dt")
        check_observer_period(dt)
        self._advance(as_vector(y, 9, "y"), applied_input(self.params, u), dt)

    def _advance(self, y: np.ndarray, u: np.ndarray, dt: float) -> None:
        """:meth:`step` unchecked: the per-step engine's, which flies what the C loop flies (any
        period, a user controller's unclipped input) and reports a run that leaves the finite
        numbers as diverged, as the C loop does."""
        with self._lock:
            self.z_hat = self.step_fn.evaluate(z_hat=self.z_hat, y=y, u=u, h=float(dt))["z_hat_next"]
