"""The robust backstepping law (``law="robust"``; ``docs/robust.md``).

The exact law of :mod:`derive.tracking` (every term of the zeta-chain kept, row 2 a quadratic in
delta), with eight additions, each switchable at run time by its gain (``symbols.ROBUST_GAINS``):

1. **A disturbance estimator on the zeta-chain.** On the real plant
   ``zeta' = F5 + G u + d``, where ``d`` lumps model error, the current and anything else the
   nominal model misses. An extended-state observer (ESO) of bandwidth ``w_d``::

       zeta_hat' = F5 + G u_applied + d_hat + 2 w_d (zeta - zeta_hat)
       d_hat'    = w_d^2 (zeta - zeta_hat)

   gives ``d_hat``, and the law solves ``zeta' = -k zeta - d_hat`` instead of ``-k zeta``. On the
   nominal plant ``d = 0`` and ``d_hat`` stays at zero: the law is the exact law.
2. **A measurement filter.** The law sees the state through a constant-gain observer: the
   nominal model's RK4 prediction from the state it used last and the input the actuators
   applied, corrected toward the measurement with ``dt / (tau + dt)`` (``tau_angle`` for the
   angles, ``tau_rate`` for the rates, ``tau_depth`` for depth and ``tau_velocity`` for the
   observer's linear velocities; x, y are taken as measured), with the prediction corrected by
   an estimate of the model's error per period (``k_bias``: an alpha-beta filter per channel).
   ``tau = 0`` passes the measurement through; on the nominal plant with full state the
   prediction is exact and so is the filter.
3. **A smooth target neighbourhood** (``smooth = 1``): the paper's switch of the heading
   reference at ``rho_e = eps`` becomes a smooth weight, so that ``psi_e`` is continuous (no tail
   kicks when the robot crosses eps), and the hybrid error's planar term ``rho_e cos psi_e``
   becomes the signed along-track error ``e . h``, equal to it away from the look-behind and
   smooth through the target, where ``|e|`` has a cone (``docs/robust.md``, section 3).
4. **A buoyancy governor** (``m0_shed``, ``m0_restore``, ``m0_floor``): m0's limits scaled by
   ``1 - s``, where the memory ``s`` grows while the movable mass is held at a limit pushing the
   same way as the buoyancy and shrinks otherwise (:func:`governor_step`): a plant whose pitch
   the mass cannot hold at this speed holds it at a lower one.
5. **Depth first** (``depth_scale``): the hybrid error's planar term weighted by
   ``1 / (1 + (z_e / depth_scale)^2)`` (:func:`derive.tracking.tracking`).
6. **A buoyancy band** (``m0_band``): m0 within ``m0_band`` of the reference's own buoyancy
   ``u_ref[0]`` (the virtual copy's input: the feedforward), inside the governor's limits, so that
   the law's buoyancy turns when the reference's does, never a whole pump stroke late
   (:func:`banded_limits`); a non-finite ``u_ref[0]`` (not known) leaves it out. The band's
   centre is ``u_ref[0] (1 + r)``, where the memory ``r`` learns the plant's trim as a ratio to
   the reference's buoyancy (``tau_trim``; :func:`trim_step`): a plant that needs more buoyancy
   than the copy for the same motion (a heavier drag, a head current) gets it, and the band still
   bounds the law's catching up. The centre runs ``m0_lead`` seconds ahead along the
   reference's buoyancy ramp (:func:`band_lead`, from the memory's last reference buoyancy), so
   that a plant with a longer stroke to pump starts its reversal on time.
7. **Saturation-aware priority** (``resolve``): m0 and rp1 solve rows 1 and 3 of the zeta-chain
   jointly, which assumes both are had. When m0 is clipped (its limits, the governor, the band),
   rp1 is re-solved from row 3 (the hybrid error) with the clipped m0; when rp1 is then clipped
   and m0 was not, m0 is re-solved from row 1 (depth) with the clipped rp1; at ``resolve = 2``
   (an option) the tail then solves row 2 (the turn) with the m0 and rp1 the actuators will
   have (:func:`resolved`).
8. **The pitch reference's ratio** (``pitch_ratio``): the law tracks ``theta_d (1 +
   pitch_ratio)`` (and its rates) instead of the copy's pitch, so that a plant whose trim for the
   copy's motion is at another pitch (a fitted model's, :mod:`glider.identify`) is not asked to
   trade the difference for a lag along the track. 0 (the default) is the copy's pitch.

The law is split in two generated functions because the estimator needs the input the actuators
actually applied: :func:`robust_controller` (the command, from the memory) and
:func:`robust_update` (the memory after the period, from the applied input).
"""

from __future__ import annotations

import casadi as ca

from .model import named, rk4_increment, rk4_step
from .observer import _check_translation_invariant
from .symbols import FILTER_BIAS, GAINS, ROBUST_GAINS, ROBUST_LOCAL, ROBUST_STATE, STATE
from .tracking import (
    COS_FLAG,
    all_finite,
    exact_law,
    guarded,
    limits,
    lyapunov,
    nearest_root,
    safe_divide,
    simplified_law,
    tracking,
    zeta_rates,
)

_N = len(STATE)


def _named_parts(s: dict[str, ca.SX]) -> dict[str, ca.SX]:
    """The entries both memory forms keep by name: started, the estimator's, the governor's and
    the filter's bias."""
    return {"started": s["started"],
            "d_hat": ca.vertcat(s["d_hat1"], s["d_hat2"], s["d_hat3"]),
            "zeta_hat": ca.vertcat(s["zeta_hat1"], s["zeta_hat2"], s["zeta_hat3"]),
            "m0_shed": s["m0_shed"], "m0_ratio": s["m0_ratio"], "m0_ref_last": s["m0_ref_last"],
            "bias": ca.vertcat(*(s[n] for n in FILTER_BIAS))}


def _restarted_unless(finite: ca.SX, *blocks: ca.SX) -> ca.SX:
    """The memory's blocks, in order, or zeros (a restart) where a value was not finite."""
    return ca.vertcat(*(ca.if_else(finite, b, ca.DM.zeros(b.numel())) for b in blocks))


def _block(s: dict[str, ca.SX], pattern: str) -> ca.SX:
    """The memory entries ``pattern.format(n)`` for every state name ``n``, in state order."""
    return ca.vertcat(*(s[pattern.format(n)] for n in STATE))


def _parts(state: ca.SX) -> dict[str, ca.SX]:
    s = named(state, ROBUST_STATE)
    return {**_named_parts(s), "x_pred": _block(s, "{}_pred")}


def governed_limits(p_vec: ca.SX, shed: ca.SX) -> tuple[ca.SX, ca.SX]:
    """The input limits with m0's scaled by ``1 - shed`` (the buoyancy governor's memory)."""
    lower, upper = limits(p_vec)
    keep = 1 - shed
    return (ca.vertcat(keep * lower[0], lower[1], lower[2]),
            ca.vertcat(keep * upper[0], upper[1], upper[2]))


def banded_limits(lower: ca.SX, upper: ca.SX, u_ref: ca.SX, rgains: ca.SX,
                  ratio: ca.SX | float = 0.0, lead: ca.SX | float = 0.0) -> tuple[ca.SX, ca.SX]:
    """The limits with m0's narrowed to ``c +- m0_band`` around the band's centre
    ``c = (u_ref[0] + lead) (1 + ratio)`` (the buoyancy band; ``ratio``: the learned trim,
    :func:`trim_ratio`; ``lead``: how far the centre runs ahead along the reference's ramp,
    :func:`band_lead`): while the band is on (``m0_band > 0``) and the reference's buoyancy
    ``u_ref[0]`` is finite. Where the band and the limits do not overlap, the limit nearer the
    band holds (the clip is then that limit); the other inputs' limits are unchanged."""
    g = named(rgains, ROBUST_GAINS)
    on = ca.logic_and(g["m0_band"] > 0, ca.fabs(u_ref[0]) < ca.inf)
    centre = (u_ref[0] + lead) * (1 + ratio)
    low = ca.if_else(on, ca.fmin(ca.fmax(lower[0], centre - g["m0_band"]), upper[0]), lower[0])
    high = ca.if_else(on, ca.fmax(ca.fmin(upper[0], centre + g["m0_band"]), lower[0]), upper[0])
    return ca.vertcat(low, lower[1], lower[2]), ca.vertcat(high, upper[1], upper[2])


def band_lead(m0_ref_last: ca.SX, started: ca.SX, u_ref: ca.SX, rgains: ca.SX, dt: ca.SX) -> ca.SX:
    """How far ahead of the reference's buoyancy the band's centre runs: ``m0_lead`` seconds along
    the reference's present ramp, ``m0_lead (u_ref[0] - m0_ref_last) / dt``, within
    ``+-m0_band`` (a step in the reference's input moves the centre at most one band further);
    0 before the law has run, while the lead is off (``m0_lead = 0``) and where the reference's
    buoyancy is not known. Why: a plant that needs more buoyancy than the copy has a longer
    stroke to pump through a reversal at the same pump rate, and the law, which sees only the
    reference's present, starts it late; the centre run ahead starts it on time (docs/robust.md,
    section 6)."""
    g = named(rgains, ROBUST_GAINS)
    on = ca.logic_and(ca.logic_and(started > 0, g["m0_lead"] > 0),
                      ca.logic_and(ca.fabs(u_ref[0]) < ca.inf, ca.fabs(m0_ref_last) < ca.inf))
    ahead = g["m0_lead"] * (u_ref[0] - m0_ref_last) / dt
    return ca.if_else(on, ca.fmin(ca.fmax(ahead, -g["m0_band"]), g["m0_band"]), 0)


def _ref_last_next(parts: dict[str, ca.SX], u_ref: ca.SX) -> ca.SX:
    """The memory's reference buoyancy after the period: this period's, or the last one held
    where it is not known (the memory stays finite)."""
    return ca.if_else(ca.fabs(u_ref[0]) < ca.inf, u_ref[0], parts["m0_ref_last"])


TRIM_RATIO = (-0.5, 1.0)
"""The range of the band's learned trim ratio: its centre between half and twice the reference's
buoyancy."""

TRIM_GATE = 0.25
"""The band's trim is learned only while the reference's buoyancy is at least this fraction of
m0's upper limit (not through a reversal, where the ratio to a buoyancy near zero means
nothing)."""


def trim_ratio(state_ratio: ca.SX, started: ca.SX, rgains: ca.SX) -> ca.SX:
    """The trim ratio the band applies: the memory's, clamped to :data:`TRIM_RATIO`, once the
    memory has started and while the learning is on (``tau_trim > 0``); else 0, so that
    ``tau_trim = 0`` gives the band centred on the reference's buoyancy whatever the memory
    holds. A non-finite memory value stays non-finite: the law's finite check meets it with the
    safe input."""
    g = named(rgains, ROBUST_GAINS)
    return ca.if_else(ca.logic_and(started > 0, g["tau_trim"] > 0), _clamped(state_ratio, *TRIM_RATIO), 0)


def trim_step(ratio: ca.SX, u: ca.SX, u_ref: ca.SX, rgains: ca.SX, p_vec: ca.SX,
              dt: ca.SX) -> ca.SX:
    """One period of the band's trim learning from the applied input ``u``: the ratio moves
    toward ``u[0] / u_ref[0] - 1`` (what the plant was given, relative to the reference) with
    ``a = dt / (tau_trim + dt)``, while the band and the learning are on and the reference's
    buoyancy is finite and at least :data:`TRIM_GATE` of m0's upper limit; else it is held.
    Clamped to :data:`TRIM_RATIO`. Why: a plant that needs more (less) buoyancy than the copy for
    the copy's motion keeps its m0 at the band's edge; the centre follows it there, at most
    ``m0_band`` per ``tau_trim``, so that a lasting need is met and a catch-up stays bounded
    (docs/robust.md, section 6)."""
    g = named(rgains, ROBUST_GAINS)
    _, upper = limits(p_vec)
    m0_ref = u_ref[0]
    learning = ca.logic_and(ca.logic_and(g["tau_trim"] > 0, g["m0_band"] > 0),
                            ca.logic_and(ca.fabs(m0_ref) >= TRIM_GATE * upper[0],
                                         ca.fabs(m0_ref) < ca.inf))
    a = dt / (g["tau_trim"] + dt)
    return _clamped(ca.if_else(learning, ratio + a * (u[0] / m0_ref - 1 - ratio), ratio), *TRIM_RATIO)


def _trim(parts: dict[str, ca.SX], u: ca.SX, u_ref: ca.SX, rgains: ca.SX, p_vec: ca.SX,
          dt: ca.SX) -> tuple[ca.SX, ca.SX]:
    """The trim ratio applied this period and the next one (both memory forms)."""
    ratio = trim_ratio(parts["m0_ratio"], parts["started"], rgains)
    return ratio, trim_step(ratio, u, u_ref, rgains, p_vec, dt)


def _clamped(value: ca.SX, low, high) -> ca.SX:
    """``value`` within ``[low, high]``, by comparisons rather than fmin/fmax: a non-finite value
    stays non-finite (the finite checks then restart the memory or give the safe input) instead
    of becoming a limit."""
    return ca.if_else(value < low, low, ca.if_else(value > high, high, value))


def _shed_top(g: dict[str, ca.SX]) -> ca.SX:
    """The largest shed fraction: ``1 - m0_floor`` (0 with a floor above 1)."""
    return ca.fmax(1 - g["m0_floor"], 0)


def governor_shed(state_shed: ca.SX, started: ca.SX, rgains: ca.SX) -> ca.SX:
    """The shed fraction the law applies: the memory's, clamped to ``[0, 1 - m0_floor]``, once
    the memory has started and while the governor is on (``m0_shed > 0``); else 0, so that
    ``m0_shed = 0`` gives the vehicle's limits whatever the memory holds. A non-finite memory
    value stays non-finite here: the law's finite check meets it with the safe input."""
    g = named(rgains, ROBUST_GAINS)
    return ca.if_else(ca.logic_and(started > 0, g["m0_shed"] > 0),
                      _clamped(state_shed, 0, _shed_top(g)), 0)


def governor_step(shed: ca.SX, u: ca.SX, rgains: ca.SX, p_vec: ca.SX, dt: ca.SX) -> ca.SX:
    """One period of the buoyancy governor from the applied input ``u``: while the movable mass
    is held at a limit (within 0.1 % of its range) and pushes the same way as the buoyancy (a
    dive nose-down and heavy, a climb nose-up and light), m0's authority is shed at ``m0_shed``
    (fraction of its limit per second), else restored at ``m0_restore``; never below
    ``m0_floor`` of the limit. Why: the movable mass's moment does not grow with speed, the
    hydrodynamic and Munk moments it fights do; a plant whose pitch the mass cannot hold at this
    speed holds it at a lower one (docs/robust.md, section 4)."""
    g = named(rgains, ROBUST_GAINS)
    lower, upper = limits(p_vec)
    tol = 1e-3 * (upper[1] - lower[1])
    pushing = ca.logic_or(ca.logic_and(u[1] >= upper[1] - tol, u[0] > 0),    # dive: nose-down, heavy
                          ca.logic_and(u[1] <= lower[1] + tol, u[0] < 0))    # climb: nose-up, light
    rate = ca.if_else(pushing, g["m0_shed"], -g["m0_restore"])
    return ca.fmin(ca.fmax(shed + dt * rate, 0), _shed_top(g))


def _governor(parts: dict[str, ca.SX], u: ca.SX, rgains: ca.SX, p_vec: ca.SX,
              dt: ca.SX) -> tuple[ca.SX, ca.SX]:
    """The shed fraction applied this period and the next one (both memory forms)."""
    shed = governor_shed(parts["m0_shed"], parts["started"], rgains)
    return shed, governor_step(shed, u, rgains, p_vec, dt)


def _filter_taus(g: dict[str, ca.SX]) -> list[ca.SX]:
    """The measurement filter's time constant per channel from z on: depth, the three angles, the
    three linear velocities (the observer's estimate), the three rates (the gyros)."""
    return [g["tau_depth"], *[g["tau_angle"]] * 3, *[g["tau_velocity"]] * 3, *[g["tau_rate"]] * 3]


def _filter_gain(rgains: ca.SX, dt: ca.SX) -> ca.SX:
    """``a = dt / (tau + dt)`` per filtered channel (z to w3)."""
    return ca.vertcat(*(dt / (tau + dt) for tau in _filter_taus(named(rgains, ROBUST_GAINS))))


def _wrapped(diff: ca.SX, psi: int) -> ca.SX:
    """``diff`` with its heading entry (index ``psi``) wrapped to (-pi, pi]."""
    diff = ca.SX(diff)
    diff[psi] = ca.atan2(ca.sin(diff[psi]), ca.cos(diff[psi]))
    return diff


def bias_step(bias: ca.SX, innovation: ca.SX, started: ca.SX, rgains: ca.SX, dt: ca.SX) -> ca.SX:
    """The filter's estimate of the model's error per period after this one: ``b + k_bias a
    (x_seen - x_pred)`` per channel (z to w3), where ``x_seen - x_pred = a (x - x_pred)`` is the
    correction the filter made; zero before the law has run and whenever ``k_bias = 0`` (whatever
    the memory holds). Each channel is an alpha-beta filter (``alpha = a``, ``beta = k_bias
    a^2``; ``k_bias = 1/4`` is critically damped as ``a -> 0``, stable for ``k_bias <= 1`` at any
    ``a``): a constant model error per period is learned, and the seen state is unbiased by it."""
    g = named(rgains, ROBUST_GAINS)
    on = ca.logic_and(started > 0, g["k_bias"] > 0)
    return ca.if_else(on, bias + g["k_bias"] * _filter_gain(rgains, dt) * innovation,
                      ca.DM.zeros(_N - 2))


def filtered_state(x: ca.SX, predicted: ca.SX, started: ca.SX, rgains: ca.SX, dt: ca.SX) -> ca.SX:
    """The state the robust law sees: the model's prediction of this period's state (from the
    last one and the input applied over it), corrected toward the measurement ``x`` with
    ``dt / (tau + dt)`` per channel (x, y as measured); the measurement itself on the first
    period."""
    gain = ca.vertcat(1, 1, _filter_gain(rgains, dt))
    diff = _wrapped(x - predicted, 5)
    return ca.if_else(started > 0, predicted + gain * diff, x)


def robust_controller(x: ca.SX, pd: ca.SX, dpd: ca.SX, ddpd: ca.SX, u_ref: ca.SX, gains: ca.SX,
                      rgains: ca.SX, p_vec: ca.SX, state: ca.SX, dt: ca.SX) -> dict[str, ca.SX]:
    """The robust law's command from the measurement ``x`` and its memory ``state``: the
    controller's outputs (as :func:`derive.tracking.controller`) plus ``x_seen``, the filtered
    state it used."""
    parts = _parts(state)
    seen = filtered_state(x, parts["x_pred"], parts["started"], rgains, dt)
    return _command(seen, pd, dpd, ddpd, u_ref, gains, rgains, p_vec, parts, dt)


def resolved(u_raw: ca.SX, lower: ca.SX, upper: ca.SX, table: ca.SX, gamma: ca.SX,
             on: ca.SX) -> ca.SX:
    """The input before its final clip, with saturation-aware priority when ``on`` (> 0).

    Row i of the zeta-chain is ``F[i, 0] m0 + F[i, 1] rp1 + F[i, 2] delta + F[i, 3] delta^2 =
    gamma[i]``; the joint solution of rows 1 and 3 in (m0, rp1) holds only if both inputs are had.
    If m0's clip binds, rp1 solves row 3 (the hybrid error) with the clipped m0; if rp1's clip then
    binds while m0's did not, m0 solves row 1 (depth) with the clipped rp1. With ``on`` 2 and
    either clip binding, delta then solves row 2 (the turn, a quadratic in delta) with the clipped
    m0 and rp1: the root nearest the joint solution's delta. A floored denominator (``F[2, 1]``,
    ``F[0, 0]``, row 2's) or no real root keeps the joint solution's value. Where no clip binds,
    or ``on`` is 0, this is ``u_raw``; at ``on`` 1 delta is the joint solution's.
    """
    def clip(i, value):
        return ca.fmin(ca.fmax(value, lower[i]), upper[i])

    f = table
    m0, delta = clip(0, u_raw[0]), clip(2, u_raw[2])
    m0_clipped = ca.logic_and(on > 0, ca.fabs(m0 - u_raw[0]) > 0)
    rp1_row3, floored3 = safe_divide(gamma[2] - f[2, 0] * m0 - f[2, 2] * delta - f[2, 3] * delta**2,
                                     f[2, 1])
    rp1 = ca.if_else(ca.logic_and(m0_clipped, ca.logic_not(floored3)), rp1_row3, u_raw[1])
    rp1_had = clip(1, rp1)
    rp1_clipped = ca.logic_and(on > 0, ca.fabs(rp1_had - rp1) > 0)
    m0_row1, floored1 = safe_divide(gamma[0] - f[0, 1] * rp1_had - f[0, 2] * delta
                                    - f[0, 3] * delta**2, f[0, 0])
    m0_new = ca.if_else(ca.logic_and(ca.logic_and(rp1_clipped, ca.logic_not(m0_clipped)),
                                     ca.logic_not(floored1)), m0_row1, u_raw[0])
    # the tail: row 2 (the turn) with the m0 and rp1 the actuators will have
    m0_had = clip(0, m0_new)
    tail, floored2, no_root = nearest_root(f[1, 3], f[1, 2],
                                           f[1, 0] * m0_had + f[1, 1] * rp1_had - gamma[1], u_raw[2])
    tail_on = ca.logic_and(ca.logic_and(on > 1, ca.logic_or(m0_clipped, rp1_clipped)),
                           ca.logic_not(ca.logic_or(floored2, no_root)))
    delta_new = ca.if_else(tail_on, tail, u_raw[2])
    return ca.vertcat(m0_new, rp1, delta_new)


def _command(seen: ca.SX, pd: ca.SX, dpd: ca.SX, ddpd: ca.SX, u_ref: ca.SX, gains: ca.SX,
             rgains: ca.SX, p_vec: ca.SX, parts: dict[str, ca.SX], dt: ca.SX) -> dict[str, ca.SX]:
    """The exact law at the seen state, solving ``zeta' = -k zeta - d_hat``."""
    k = named(gains, GAINS)
    g = named(rgains, ROBUST_GAINS)
    # the tracking quantities and their rates on fresh symbols, then evaluated at the seen state
    xs = ca.SX.sym("x", _N)
    pds, dpds, ddpds = ca.SX.sym("pd", 4), ca.SX.sym("dpd", 4), ca.SX.sym("ddpd", 4)
    trk = tracking(xs, pds, dpds, gains, p_vec, smooth=g["smooth"], depth_scale=g["depth_scale"],
                   along=g["smooth"])
    u = ca.SX.sym("u", 3)
    rates = zeta_rates(xs, u, pds, dpds, ddpds, gains, p_vec, trk)
    inner = ca.Function("robust_inner", [xs, pds, dpds, ddpds, gains, rgains, p_vec],
                        [trk.errors, trk.rates, trk.zeta, trk.near_target, rates.table_exact,
                         rates.table_simplified])
    scale = ca.vertcat(1, 1, 1, 1 + g["pitch_ratio"])      # the pitch reference's ratio (8.)
    errors, err_rates, zeta, near, table, table_s = inner(seen, scale * pd, scale * dpd, scale * ddpd,
                                                          gains, rgains, p_vec)
    d_hat = ca.if_else(parts["started"] > 0, parts["d_hat"], ca.DM.zeros(3))
    k_second = ca.vertcat(k["k1"], k["k2"], k["k3"])
    gamma_s = -table_s[:, 4] - k_second * zeta - d_hat
    u_simple, _ = simplified_law(table_s, gamma_s)
    gamma = -table[:, 4] - k_second * zeta - d_hat
    u_raw, singular, no_root = exact_law(table, gamma, u_simple[2])
    shed = governor_shed(parts["m0_shed"], parts["started"], rgains)
    ratio = trim_ratio(parts["m0_ratio"], parts["started"], rgains)
    lead = band_lead(parts["m0_ref_last"], parts["started"], u_ref, rgains, dt)
    lower, upper = banded_limits(*governed_limits(p_vec, shed), u_ref, rgains, ratio, lead)
    finite = all_finite(u_raw, table, zeta, errors, d_hat, seen, shed, ratio, lead)
    u_two = resolved(u_raw, lower, upper, table, gamma, g["resolve"])
    u_sat = guarded(ca.fmin(ca.fmax(u_two, lower), upper), finite, p_vec)
    flags = ca.vertcat(ca.fabs(u_sat - u_two) > 0, singular, ca.fabs(ca.cos(seen[4])) < COS_FLAG,
                       no_root, near, ca.logic_not(finite))
    return {"u": u_sat, "u_raw": u_raw, "errors": errors, "rates": err_rates, "zeta": zeta,
            "lyapunov": lyapunov(errors, zeta), "F": table, "flags": flags, "x_seen": seen}


def robust_update(state: ca.SX, x_seen: ca.SX, zeta: ca.SX, table: ca.SX, u: ca.SX, u_ref: ca.SX,
                  rgains: ca.SX, p_vec: ca.SX, dt: ca.SX) -> ca.SX:
    """The robust law's memory after the period: the model's prediction of the next state (one
    RK4 step of the nominal model from the state it used, under the input ``u`` the actuators
    applied, plus the filter's bias estimate :func:`bias_step`), and one Euler step of the
    disturbance estimator with that input, the buoyancy governor's and the band's trim
    (:func:`trim_step`, against the reference's input ``u_ref``). A non-finite
    value (which the law's ``non_finite`` flag has already met with the safe input) restarts
    it."""
    parts = _parts(state)
    zeta_hat_next, d_hat_next = _estimator_step(parts, zeta, table, u, rgains, dt)
    innovation = _wrapped(x_seen - parts["x_pred"], 5)[2:]
    bias_next = bias_step(parts["bias"], innovation, parts["started"], rgains, dt)
    predicted = rk4_step(x_seen, u, p_vec, dt) + ca.vertcat(0, 0, bias_next)
    shed, shed_next = _governor(parts, u, rgains, p_vec, dt)
    ratio, ratio_next = _trim(parts, u, u_ref, rgains, p_vec, dt)
    finite = all_finite(zeta_hat_next, d_hat_next, predicted, shed, shed_next, ratio, ratio_next,
                        bias_next)
    return _restarted_unless(finite, ca.SX(1), d_hat_next, zeta_hat_next, predicted, shed_next,
                             ratio_next, _ref_last_next(parts, u_ref), bias_next)


def _estimator_step(parts: dict[str, ca.SX], zeta: ca.SX, table: ca.SX, u: ca.SX, rgains: ca.SX,
                    dt: ca.SX) -> tuple[ca.SX, ca.SX]:
    """One Euler step of the disturbance estimator with the applied input ``u``."""
    g = named(rgains, ROBUST_GAINS)
    started = parts["started"] > 0
    zeta_hat = ca.if_else(started, parts["zeta_hat"], zeta)
    d_hat = ca.if_else(started, parts["d_hat"], ca.DM.zeros(3))
    w = g["w_d"]
    zeta_rate = table[:, 4] + table[:, 0:3] @ u + table[:, 3] * u[2] ** 2
    innovation = zeta - zeta_hat
    zeta_hat_next = zeta_hat + dt * (zeta_rate + d_hat + 2 * w * innovation)
    d_hat_next = d_hat + dt * (w**2 * innovation)
    return zeta_hat_next, d_hat_next


# ---- the measurement-centred form (the embedded export) ------------------------------------------
#
# In float32 the memory above loses: the prediction is an absolute state, rounded at every period
# to the float spacing of its largest entries (a heading wound up over many turns of a spiral, a
# depth), and the filter, which keeps 1 - a of it (a = dt / (tau + dt), 0.003-0.02 for the
# packaged 1-6 s at 50 Hz), amplifies that rounding about 1 / a times (README, "On the robot",
# has the float32 drift it caused). The export carries the prediction instead as its offset from
# the state the law was given last period, and that state itself (an input, never rounded):
# symbols.ROBUST_LOCAL. Every period then works on differences of nearby inputs (exact in floating
# point) and on small offsets; in exact arithmetic it is the law above (tests/test_export.py,
# 1e-12 in double).

def _local_parts(state: ca.SX) -> dict[str, ca.SX]:
    s = named(state, ROBUST_LOCAL)
    return {**_named_parts(s), "offset": _block(s, "d{}_pred"), "last": _block(s, "{}_last")}


def filtered_state_local(x: ca.SX, offset: ca.SX, last: ca.SX, started: ca.SX, rgains: ca.SX,
                         dt: ca.SX) -> tuple[ca.SX, ca.SX, ca.SX]:
    """:func:`filtered_state` centred on the measurement: with the prediction
    ``x_pred = last + offset``, ``D = x - x_pred = (x - last) - offset`` (two nearby inputs first,
    then the small offset; psi wrapped) and ``x_seen = x - (1 - A) D``, ``1 - a = tau / (tau +
    dt)`` (x and y as measured, exactly). Returns ``x_seen``, its correction ``x_seen - x`` and
    the filter's correction of the prediction ``x_seen - x_pred = a D`` (z to w3)."""
    g = named(rgains, ROBUST_GAINS)
    keep = ca.vertcat(*(tau / (tau + dt) for tau in _filter_taus(g)))
    diff = _wrapped((x[2:] - last[2:]) - offset[2:], 3)
    correction = ca.if_else(started > 0, -keep * diff, ca.DM.zeros(_N - 2))
    return (ca.vertcat(x[0:2], x[2:] + correction), ca.vertcat(0, 0, correction),
            _filter_gain(rgains, dt) * diff)


def robust_controller_local(x: ca.SX, pd: ca.SX, dpd: ca.SX, ddpd: ca.SX, u_ref: ca.SX,
                            gains: ca.SX, rgains: ca.SX, p_vec: ca.SX, state: ca.SX,
                            dt: ca.SX) -> dict[str, ca.SX]:
    """:func:`robust_controller` with the measurement-centred memory ``state``
    (``symbols.ROBUST_LOCAL``)."""
    parts = _local_parts(state)
    seen, _, _ = filtered_state_local(x, parts["offset"], parts["last"], parts["started"], rgains,
                                      dt)
    return _command(seen, pd, dpd, ddpd, u_ref, gains, rgains, p_vec, parts, dt)


def robust_update_local(state: ca.SX, x: ca.SX, zeta: ca.SX, table: ca.SX, u: ca.SX, u_ref: ca.SX,
                        rgains: ca.SX, p_vec: ca.SX, dt: ca.SX) -> ca.SX:
    """:func:`robust_update` with the measurement-centred memory: from the state ``x`` the law
    was given (it recomputes the seen state from it and the memory), its ``zeta`` and ``F`` and
    the applied input ``u``. The next prediction is carried as ``x_seen - x`` plus the RK4
    increment from ``x_seen`` plus the bias estimate (the model does not depend on the position:
    no absolute value is formed), relative to ``x``, which becomes ``last``."""
    _check_translation_invariant()
    parts = _local_parts(state)
    seen, correction, innovation = filtered_state_local(x, parts["offset"], parts["last"],
                                                        parts["started"], rgains, dt)
    zeta_hat_next, d_hat_next = _estimator_step(parts, zeta, table, u, rgains, dt)
    bias_next = bias_step(parts["bias"], innovation, parts["started"], rgains, dt)
    offset_next = correction + rk4_increment(seen, u, p_vec, dt) + ca.vertcat(0, 0, bias_next)
    shed, shed_next = _governor(parts, u, rgains, p_vec, dt)
    ratio, ratio_next = _trim(parts, u, u_ref, rgains, p_vec, dt)
    finite = all_finite(zeta_hat_next, d_hat_next, offset_next, x, shed, shed_next, ratio,
                        ratio_next, bias_next)
    return _restarted_unless(finite, ca.SX(1), d_hat_next, zeta_hat_next, offset_next, x,
                             shed_next, ratio_next, _ref_last_next(parts, u_ref), bias_next)
