"""The backstepping trajectory-tracking controller (Coleman & Tan, Sections II.B-III), compiled.

The control law is derived symbolically in ``derive/tracking.py`` (see ``docs/derivation.md``) and
called here through the generated C. Gains and vehicle parameters are runtime inputs.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import asdict, dataclass, fields, replace

import numpy as np

from ._checks import as_vector
from ._data import packaged_toml
from ._native import library
from .params import Params

LAWS = {"simplified": "glider_controller", "exact": "glider_controller_exact"}
SATURATION_FLAGS = ("saturated_m0", "saturated_rp1", "saturated_delta")


class GainError(ValueError):
    """Controller gains that violate the design conditions; the message names the gain."""


@dataclass(frozen=True)
class BacksteppingGains:
    """Gains of the backstepping law.

    Attributes
    ----------
    c : float
        Weight of the planar error in the hybrid error xi (rad).
    k_z, k_psi, k_xi : float
        First-stage rates (1/s): ``zeta = [z_e', psi_e', xi'] + k [z_e, psi_e, xi]``.
    k1, k2, k3 : float
        Second-stage rates (1/s): ``zeta_i' = -k_i zeta_i``.
    eps : float
        Singularity radius (m): within it psi_e looks from ``l`` behind the robot; also added to
        rho_e in the denominator of Eq. 6.
    l : float
        Look-behind distance (m).
    """

    c: float
    k_z: float
    k_psi: float
    k_xi: float
    k1: float
    k2: float
    k3: float
    eps: float
    l: float  # noqa: E741  (the paper's name)

    @classmethod
    def default(cls) -> BacksteppingGains:
        """The packaged gains (``glider/data/controllers.toml``)."""
        table = packaged_toml("controllers.toml")["backstepping"]
        return cls(**{f.name: float(table[f.name]["value"]) for f in fields(cls)})

    def validate(self) -> BacksteppingGains:
        """Raise :class:`GainError` unless the gains satisfy the paper's conditions."""
        for f in fields(self):
            value = getattr(self, f.name)
            if not isinstance(value, (int, float)) or not math.isfinite(value):
                raise GainError(f"gain {f.name} must be a finite number, got {value!r}")
            if value <= 0:
                raise GainError(f"gain {f.name} must be positive, got {value!r}")
        for second, first in (("k1", "k_z"), ("k2", "k_psi"), ("k3", "k_xi")):
            product = getattr(self, second) * getattr(self, first)
            if not product > 0.25:
                raise GainError(f"gains {second} * {first} = {product:g} must exceed 1/4 "
                                f"for dV_A/dt < 0 (Sec. III.A)")
        return self

    def vector(self, order: tuple[str, ...]) -> np.ndarray:
        """The gains handed to the generated code.

        Parameters
        ----------
        order : tuple of str
            The names in the generated code's order (the manifest's ``gains`` list).
        """
        return np.array([getattr(self, name) for name in order], dtype=np.float64)


def resolve_gains(gains: BacksteppingGains | Mapping[str, float] | None) -> BacksteppingGains:
    """Gains from ``None`` (the defaults), a full set, or a mapping of overrides of the defaults."""
    if gains is None:
        gains = BacksteppingGains.default()
    elif isinstance(gains, Mapping):
        names = {f.name for f in fields(BacksteppingGains)}
        unknown = sorted(set(gains) - names)
        if unknown:
            raise GainError(f"unknown gain {unknown[0]!r}; expected some of {sorted(names)}")
        values = {}
        for key, value in gains.items():
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                raise GainError(f"gain {key} must be a finite number, got {value!r}")
            values[key] = float(value)
        gains = replace(BacksteppingGains.default(), **values)
    elif not isinstance(gains, BacksteppingGains):
        raise TypeError(f"gains must be BacksteppingGains, a mapping or None, got {type(gains)}")
    return gains.validate()


@dataclass(frozen=True)
class ControlOutput:
    """One evaluation of the controller (SI units).

    Attributes
    ----------
    u : ndarray (3,)
        Saturated input [m0 (kg), rp1 (m), delta (rad)].
    u_raw : ndarray (3,)
        The law's unsaturated input.
    errors : ndarray (5,)
        [rho_e (m), psi_e (rad), z_e (m), theta_e (rad), xi (rad)].
    rates : ndarray (5,)
        Their time derivatives (psi_e' and xi' use the eps of Eq. 6).
    zeta : ndarray (3,)
        The backstepping variables [zeta1 (m/s), zeta2 (rad/s), zeta3 (rad/s)].
    V, V_A : float
        Lyapunov function and its augmented form.
    F : ndarray (3, 5)
        Coefficient table [f_i1 .. f_i4, f_i5] of the law that was used.
    flags : dict[str, bool]
        ``saturated_m0/rp1/delta``, ``singular_denominator`` (f11, f23, f32 or a determinant
        floored), ``singular_pitch`` (|cos theta| < 1e-3), ``no_real_root`` (exact law),
        ``near_target`` (rho_e < eps: the look-behind heading is in use).
    """

    u: np.ndarray
    u_raw: np.ndarray
    errors: np.ndarray
    rates: np.ndarray
    zeta: np.ndarray
    V: float
    V_A: float
    F: np.ndarray
    flags: dict[str, bool]

    @property
    def saturated(self) -> np.ndarray:
        """Per input, whether saturation was active."""
        return np.array([self.flags[n] for n in SATURATION_FLAGS])


class BacksteppingController:
    """The backstepping tracking controller, compiled from the symbolic derivation.

    Parameters
    ----------
    params : Params
        The vehicle (its limits saturate the input).
    gains : BacksteppingGains or mapping, optional
        Gains: c (rad), rates (1/s), eps and l (m); or overrides of the packaged defaults;
        validated (:class:`GainError`).
    law : {"simplified", "exact"}
        ``"simplified"``: the paper's Eq. 7 (phi = 0, d2eta/dt2 = 0). ``"exact"``: every term kept,
        row 2 solved as a quadratic in delta (root nearest the simplified one).

    Examples
    --------
    >>> ctrl = BacksteppingController(load_params())          # doctest: +SKIP
    >>> out = ctrl(x, p_d, dp_d, ddp_d)                        # doctest: +SKIP
    >>> out.u, out.errors, out.zeta, out.flags                 # doctest: +SKIP
    """

    def __init__(self, params: Params, gains: BacksteppingGains | Mapping[str, float] | None = None,
                 law: str = "simplified") -> None:
        if law not in LAWS:
            raise ValueError(f"law must be one of {sorted(LAWS)}, got {law!r}")
        if not isinstance(params, Params):
            raise TypeError(f"params must be glider.Params, got {type(params).__name__}")
        lib = library()
        self.params, self.law = params, law
        self.gains = resolve_gains(gains)
        self.function = lib.function(LAWS[law])
        self.function.inputs["p"][:] = params.vector(lib.vector_names("params"))
        self.function.inputs["gains"][:] = self.gains.vector(lib.vector_names("gains"))
        self.flag_names = lib.vector_names("flags")

    def __call__(self, x: np.ndarray, p_d: np.ndarray, dp_d: np.ndarray,
                 ddp_d: np.ndarray) -> ControlOutput:
        """Evaluate the law.

        Parameters
        ----------
        x : array_like (12,)
            Plant state (SI units, Eq. 1).
        p_d, dp_d, ddp_d : array_like (4,)
            Reference pose [x_d, y_d, z_d (m), theta_d (rad)] and its first and second time
            derivatives (per s, per s^2).

        Returns
        -------
        ControlOutput
        """
        fn = self.function
        fn.inputs["x"][:] = as_vector(x, 12, "x")
        fn.inputs["pd"][:] = as_vector(p_d, 4, "p_d")
        fn.inputs["dpd"][:] = as_vector(dp_d, 4, "dp_d")
        fn.inputs["ddpd"][:] = as_vector(ddp_d, 4, "ddp_d")
        fn.call()
        out = fn.outputs
        return ControlOutput(
            u=out["u"].copy(), u_raw=out["u_raw"].copy(), errors=out["errors"].copy(),
            rates=out["rates"].copy(), zeta=out["zeta"].copy(),
            V=float(out["lyapunov"][0]), V_A=float(out["lyapunov"][1]), F=np.array(out["F"]),
            flags={name: bool(v) for name, v in zip(self.flag_names, out["flags"], strict=True)},
        )

    def gains_dict(self) -> dict[str, float]:
        """The gains in use, by name."""
        return asdict(self.gains)
