"""The closed loop, once: one control period composed from the model, the laws, the PID and the
observer, and the C loop (from ``templates/rollout.c``) that rolls it out over a whole run.

A :class:`Variant` fixes the law and the feedback; everything else (vehicle, plant mismatch, gains,
the observer's dead-reckoning switch, dt) is a runtime input. Per period, in this order:

1. the virtual copy's pose and its two derivatives at its state and held input (the reference);
2. with observer feedback: the measurement ``y = measure(x, noise)`` and the state the law sees
   (measured pose and rates, estimated velocity); otherwise the state itself;
3. the law (or the PID, with its explicit memory) -> the saturated input ``u``;
4. the observer's RK4 step with ``y`` and ``u`` held;
5. RK4 of the plant (its own parameters: mismatch) under ``u`` and of the copy under its input.

The record of the period is taken at its start (:data:`RECORD`).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache
from pathlib import Path
from string import Template

import casadi as ca

from . import field, robust
from . import observer as obs
from .model import pose_derivatives, rk4_step
from .pid import pid_controller
from .symbols import CONFIGURATIONS, GAINS, PAPER, PARAMS, VECTORS, Configuration
from .tracking import controller, vertical_controller

LAWS = {"paper": ("bc_simplified", "bc_exact", "bc_robust", "pid"), "glide": ("bc_vertical",)}
"""The control laws a generated loop can close, per configuration: backstepping (paper's, exact or
robust law) or the PID for the paper's inputs; the vertical-plane law for glide-only vehicles."""
MISSION_LAWS = ("bc_exact", "bc_robust")
"""The laws a mission loop can fly (on the dead-reckoned estimate, in the field)."""
FEEDBACK = ("state", "observer")
"""Full state, or the observer's estimate from the measurements (dead reckoning is a runtime
switch of the observer gains)."""

def record_layout(cfg: Configuration, field: bool = False,
                  mission: bool = False) -> tuple[tuple[str, str], ...]:
    """The per-period record: block name and the named vector it holds (``x_hat``: what the law
    saw; the inputs are the configuration's). In the field, ``u`` is the input the actuators
    applied, ``u_cmd`` what the law commanded, ``water`` the current at the vehicle, ``u_copy``
    the input the virtual copy's actuators applied. A mission adds ``nav``, the navigation
    filter after this period's fix (if any), and ``mission``, the mission's state after this
    period's decisions."""
    base = (("x", "state"), ("u", cfg.input_kind), ("u_raw", cfg.input_kind),
            ("errors", "errors"), ("zeta", "zeta"), ("lyapunov", "lyapunov"), ("flags", "flags"),
            ("pose", "pose"), ("pose_dot", "pose"), ("pose_ddot", "pose"), ("x_hat", "state"),
            ("x_copy", "state"))
    base += ((("u_cmd", cfg.input_kind), ("water", "water"), ("u_copy", cfg.input_kind))
             if field else ())
    return base + ((("nav", "nav_state"), ("mission", "mission_state")) if mission else ())


RECORD = record_layout(PAPER)
"""The paper configuration's record."""

TEMPLATE = Path(__file__).with_name("templates") / "rollout.c"


def size(layout) -> int:
    """Number of values in a layout of (name, kind) blocks."""
    return sum(len(VECTORS[kind]) for _, kind in layout)


def offset(layout, name: str) -> int:
    """Position of block ``name`` in a layout."""
    at = 0
    for key, kind in layout:
        if key == name:
            return at
        at += len(VECTORS[kind])
    raise KeyError(name)


@dataclass(frozen=True)
class Variant:
    """One generated closed loop: the configuration, the law it closes and what it feeds back."""

    law: str
    feedback: str
    config: str = "paper"
    field: bool = False
    mission: bool = False

    def __post_init__(self) -> None:
        if self.field and self.config != "paper":
            raise ValueError("field conditions are derived for the paper configuration only")
        if self.mission and (not self.field or self.feedback != "observer"
                             or self.law not in MISSION_LAWS):
            raise ValueError(f"a mission loop flies in the field with the observer and one of "
                             f"{MISSION_LAWS}, got {self}")
        if self.law not in LAWS.get(self.config, ()) or self.feedback not in FEEDBACK:
            raise ValueError(f"no closed loop for law {self.law!r} with feedback {self.feedback!r} "
                             f"on configuration {self.config!r}")

    @property
    def configuration(self) -> Configuration:
        """The member of the model family it flies."""
        return CONFIGURATIONS[self.config]

    @property
    def name(self) -> str:
        """``[<config>_]<law>_<feedback>``, e.g. ``bc_exact_observer``, ``glide_bc_vertical_state``:
        the suffix of its generated functions."""
        if self.mission:
            return f"mission_{self.law}"
        prefix = "" if self.config == "paper" else f"{self.config}_"
        return f"{prefix}{self.law}_{self.feedback}" + ("_field" if self.field else "")

    @property
    def step(self) -> str:
        """Name of the generated one-period function."""
        return f"glider_step_{self.name}"

    @property
    def rollout(self) -> str:
        """Name of the generated multi-period loop."""
        return f"glider_rollout_{self.name}"

    @property
    def record(self) -> tuple[tuple[str, str], ...]:
        """The per-period record of this loop."""
        return record_layout(self.configuration, self.field, self.mission)

    @property
    def noise_kind(self) -> str:
        """The per-period noise vector: the measurement's, and for a mission the GPS fix's too."""
        return "mission_noise" if self.mission else "measurement"

    @property
    def constants(self) -> tuple[tuple[str, str], ...]:
        """The step's constant inputs after ``s``, ``u_copy`` and ``noise`` (name, vector kind):
        parameters and gains, and in the field the current, the actuators and the sensor timing."""
        cfg = self.configuration
        base = (("p_plant", cfg.params_kind), ("p", cfg.params_kind), ("gains", "gains"),
                ("pid_gains", "pid_gains"), ("obs_gains", "obs_gains"))
        if self.law == "bc_robust":
            base += (("robust_gains", "robust_gains"),)
        if self.field:
            base += (("current", "current"), ("actuators", "actuators"),
                     ("copy_actuators", "actuators"), ("sensor_timing", "sensor_timing"))
        if self.mission:
            base += (("mission", "mission"), ("navigation", "nav_settings"), ("energy", "energy"))
        return base

    @property
    def state_layout(self) -> tuple[tuple[str, str], ...]:
        """The step state: plant, virtual copy, then the PID's and the observer's memory if used,
        and the actuators' position for the vertical-plane law's mass matrix."""
        inputs = self.configuration.input_kind
        layout = [("x", "state")]
        if self.field:
            layout.append(("actuator", inputs))
        layout.append(("x_copy", "state"))
        if self.field:
            layout.append(("copy_actuator", inputs))
        if self.law == "pid":
            layout.append(("pid_state", "pid_state"))
        if self.law == "bc_robust":
            layout.append(("robust_state", "robust_state"))
        if self.feedback == "observer":
            layout.append(("observer_state", "observer_state"))
            if self.field:
                layout.append(("sensor_buffer", "sensor_buffer"))
        if self.law == "bc_vertical":
            layout.append(("actuator", inputs))
        if self.field:
            layout.append(("clock", "clock"))
        if self.mission:
            layout += [("nav_state", "nav_state"), ("mission_state", "mission_state")]
        return tuple(layout)


VARIANTS = tuple(Variant(law, feedback, "paper", field) for field in (False, True)
                 for law in LAWS["paper"] for feedback in FEEDBACK) + (
    Variant("bc_vertical", "state", "glide"),)
"""The closed loops of scenario runs (``glider_closed_loop.c``)."""
MISSION_VARIANTS = tuple(Variant(law, "observer", "paper", True, True) for law in MISSION_LAWS)
"""The mission loops (``glider_mission.c``, ``derive/mission.py``)."""
ALL_VARIANTS = VARIANTS + MISSION_VARIANTS


@cache
def _symbolic(name: str) -> ca.Function:
    """A piece of the step as a Function of fresh symbols, so it can be called on expressions
    (its derivatives are taken with respect to its own symbolic inputs)."""
    x, u, p = ca.SX.sym("x", 12), ca.SX.sym("u", 3), ca.SX.sym("p", len(PARAMS))
    pd, dpd, ddpd = ca.SX.sym("pd", 4), ca.SX.sym("dpd", 4), ca.SX.sym("ddpd", 4)
    gains = ca.SX.sym("gains", len(GAINS))
    if name == "pose":
        return ca.Function(name, [x, u, p], list(pose_derivatives(x, u, p)))
    out = controller(x, pd, dpd, ddpd, gains, p, name)
    return ca.Function(name, [x, pd, dpd, ddpd, gains, p], list(out.values()),
                       ["x", "pd", "dpd", "ddpd", "gains", "p"], list(out))


def backstepping_law(variant: Variant, seen: ca.SX, pose: ca.SX, pose_dot: ca.SX, pose_ddot: ca.SX,
                     u_ref: ca.SX, gains: ca.SX, c: dict, p: ca.SX, blocks: dict,
                     dt: ca.SX) -> tuple[dict, ca.SX]:
    """The variant's backstepping law (simplified, exact or robust) on the state it is given:
    ``(outputs by name, the state the law saw)``; the robust law filters the state it is given
    and keeps its memory in ``blocks["robust_state"]`` with its settings ``c["robust_gains"]``;
    ``u_ref`` is the copy's input, from which its buoyancy band is centred."""
    if variant.law == "bc_robust":
        out = robust.robust_controller(seen, pose, pose_dot, pose_ddot, u_ref, gains,
                                       c["robust_gains"], p, blocks["robust_state"], dt)
        return out, out["x_seen"]
    ctrl = _symbolic(variant.law.split("_")[1])
    return dict(zip(ctrl.name_out(), ctrl(seen, pose, pose_dot, pose_ddot, gains, p), strict=True)), seen


def closed_loop_step(variant: Variant, s: ca.SX, u_copy: ca.SX, noise: ca.SX, *args: ca.SX):
    """One control period (see the module docstring): ``(s_next, record)``. ``args`` are the
    variant's constants (:attr:`Variant.constants`) followed by ``dt``. A mission loop's period is
    :func:`derive.mission.mission_step`."""
    if variant.mission:
        from .mission import mission_step

        return mission_step(variant, s, u_copy, noise, *args)
    cfg = variant.configuration
    c = dict(zip([name for name, _ in variant.constants], args[:-1], strict=True))
    dt = args[-1]
    p_plant, p, gains = c["p_plant"], c["p"], c["gains"]
    blocks = {}
    for name, kind in variant.state_layout:
        at = offset(variant.state_layout, name)
        blocks[name] = s[at:at + len(VECTORS[kind])]
    x, xc = blocks["x"], blocks["x_copy"]
    nxt = {}
    extra = {}
    if variant.field:
        u_copy = nxt["copy_actuator"] = field.actuate(blocks["copy_actuator"], u_copy,
                                                      c["copy_actuators"], p)
        extra["u_copy"] = u_copy
    if cfg is PAPER:
        pose, pose_dot, pose_ddot = _symbolic("pose")(xc, u_copy, p)
    else:
        pose, pose_dot, pose_ddot = pose_derivatives(xc, u_copy, p, cfg)
    if variant.feedback == "observer":
        z_hat = blocks["observer_state"]
        if variant.field:
            y, nxt["sensor_buffer"] = field.sense(x, noise, blocks["sensor_buffer"],
                                                  c["sensor_timing"], blocks["clock"])
        else:
            y = obs.measure(x, noise)
        seen = obs.estimated_state(z_hat, y, c["obs_gains"][3])
    else:
        seen = x
    if variant.law == "pid":
        out = pid_controller(seen, pose, pose_dot, blocks["pid_state"], gains, c["pid_gains"], p, dt)
    elif variant.law == "bc_vertical":
        out = _vertical(cfg.name)(seen, blocks["actuator"], pose, pose_dot, pose_ddot, gains, p)
        out = dict(zip(_vertical(cfg.name).name_out(), out, strict=True))
    else:
        out, seen = backstepping_law(variant, seen, pose, pose_dot, pose_ddot, u_copy, gains, c, p,
                                     blocks, dt)
    if variant.field:
        extra["u_cmd"] = out["u"]
        u = nxt["actuator"] = field.actuate(blocks["actuator"], out["u"], c["actuators"], p_plant)
        t = blocks["clock"] * dt
        extra["water"] = field.water(c["current"], x[2], t)[0]
        nxt["x"] = field.rk4_in_current(x, u, p_plant, c["current"], t, dt)
        nxt["clock"] = blocks["clock"] + 1
    else:
        u = out["u"]
        nxt["x"] = rk4_step(x, u, p_plant, dt, cfg)
    nxt["x_copy"] = rk4_step(xc, u_copy, p, dt, cfg)
    if variant.law == "pid":
        nxt["pid_state"] = out["pid_state"]
    if variant.law == "bc_robust":
        nxt["robust_state"] = robust.robust_update(blocks["robust_state"], out["x_seen"], out["zeta"],
                                                   out["F"], u, u_copy, c["robust_gains"], p, dt)
    if variant.feedback == "observer":
        nxt["observer_state"] = obs.observer_step(z_hat, y, u, p, c["obs_gains"], dt)
    if variant.law == "bc_vertical":
        nxt["actuator"] = u
    s_next = ca.vertcat(*(nxt[name] for name, _ in variant.state_layout))
    values = {**out, **extra, "u": u, "x": x, "pose": pose, "pose_dot": pose_dot,
              "pose_ddot": pose_ddot, "x_hat": seen, "x_copy": xc}
    return s_next, ca.vertcat(*(values[name] for name, _ in variant.record))


@cache
def _vertical(config: str) -> ca.Function:
    """The vertical-plane law as a Function of fresh symbols (called on expressions)."""
    cfg = CONFIGURATIONS[config]
    x, u_now = ca.SX.sym("x", 12), ca.SX.sym("u_now", len(cfg.inputs))
    pd, dpd, ddpd = ca.SX.sym("pd", 4), ca.SX.sym("dpd", 4), ca.SX.sym("ddpd", 4)
    gains, p = ca.SX.sym("gains", len(GAINS)), ca.SX.sym("p", len(cfg.params))
    out = vertical_controller(x, u_now, pd, dpd, ddpd, gains, p, cfg)
    names = ["u", "u_raw", "errors", "zeta", "lyapunov", "flags"]
    return ca.Function(f"vertical_{config}", [x, u_now, pd, dpd, ddpd, gains, p],
                       [out[n] for n in names], ["x", "u_now", "pd", "dpd", "ddpd", "gains", "p"],
                       names)


def _layout_text(layout) -> str:
    return ", ".join(f"{name} ({len(VECTORS[kind])})" for name, kind in layout)


MISSION_EXIT = ("\n    if (s[{done}] > 0.5) {{ *reason = 5; return k + 1; }}",
                " 5 the mission ended in step k - 1 (whose record is the last).")
"""What a mission's rollout adds to the template: it stops when the mission is over."""


def rollout_source(variant: Variant, function: ca.Function) -> str:
    """C source of the variant's rollout loop, from the template file."""
    record = variant.record
    names = [name for name, _ in variant.constants]
    params = ", ".join(f"const casadi_real* {n}" for n in names)
    assign = " ".join(f"arg[{3 + i}] = {n};" for i, n in enumerate(names))
    return Template(TEMPLATE.read_text(encoding="ascii")).substitute(
        constants_doc=", ".join(names), constants_params=params, constants_assign=assign,
        dt_at=3 + len(names),
        rollout=variant.rollout, step=variant.step, variant=variant.name,
        n_state=size(variant.state_layout), n_out=size(record),
        n_u=len(variant.configuration.inputs),
        state_layout=_layout_text(variant.state_layout), record_layout=_layout_text(record),
        sz_arg=int(function.sz_arg()), sz_res=int(function.sz_res()),
        sz_w=int(function.sz_w()), sz_iw=int(function.sz_iw()),
        pose_at=offset(record, "pose"), u_raw_at=offset(record, "u_raw"),
        n_noise=len(VECTORS[variant.noise_kind]),
        u_stride=0 if variant.mission else len(variant.configuration.inputs),
        u_copy_doc=("(ignored: guidance computes the copy's input)" if variant.mission
                    else "per step, column k for step k"),
        u_copy_size=f"{len(variant.configuration.inputs)}{'' if variant.mission else ' n'}",
        noise_doc=("the measurement noise and the GPS fix's error (north, east; m) per step"
                   if variant.mission else
                   "the measurement noise per step (observer variants; ignored otherwise)"),
        mission_exit=MISSION_EXIT[0].format(done=_mission_done_at(variant)) if variant.mission else "",
        mission_reason=MISSION_EXIT[1] if variant.mission else "")


def _mission_done_at(variant: Variant) -> int:
    from .symbols import MISSION_STATE

    return offset(variant.state_layout, "mission_state") + MISSION_STATE.index("done")
