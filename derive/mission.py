"""Glider missions, symbolically: guidance, the mission's phases, navigation and the energy
account, composed into one generated closed-loop period (``docs/model.md``, section 10).

A mission flies yo dive cycles between waypoints. Its memory (``symbols.MISSION_STATE``) is part
of the loop state, so the whole mission runs in the generated rollout. Per period, in order:

1. the measurement (the field's sensor timing) and, at the surface, a GPS fix when one is due;
2. the mission's decisions: waypoint capture, the yo's inflexions at the depth band, the
   surfacing rule, the surface wait, the aborts;
3. the navigation filter's update with the fix; at the end of the surface wait, the
   depth-averaged current of the segment that ended at its surfacing, as gliders report it:
   ``(position at the surfacing - position at the dive - through-water displacement) / time
   underwater``, the two positions from the least-squares line (constant drift) through the
   fixes of each surface wait, the displacement the trapezoidal integral of the observer's
   velocity rotated by the measured attitude;
4. guidance: the virtual copy's input (buoyancy and movable mass of a dive or a climb, the tail
   from a heading loop toward the waypoint with the estimated current's crab angle);
5. the tracking law on the dead-reckoned estimate (the observer's through-water position, measured
   attitude and depth, estimated velocity), the actuators, the energy account;
6. the observer's and the navigation filter's prediction; the plant in the true current and the
   virtual copy.

**The surface.** The paper's model has no surface dynamics. At the surface (from the period in
which the depth sensor reads less than ``surface_depth`` on a climb that ends at the surface, to
the end of ``gps_wait``) the flight is paused: the vehicle's flight state (attitude, velocities,
depth), the copy, the observer and the laws' memories are held, the inputs too, and the vehicle's
position drifts with the water at its depth. GPS fixes arrive every ``gps_interval`` seconds,
including the first and the last period of the wait.

**The frames.** The copy flies in still water, and the law tracks it on the observer's
through-water position: the reference is feasible in any current, because both live in the water.
The navigation filter adds the estimated current to give the position over ground, which the
guidance steers toward the waypoint (with the crab angle that cancels the estimated cross current)
and which decides the captures.
"""

from __future__ import annotations

from functools import cache

import casadi as ca

from . import field, robust
from . import observer as obs
from .model import euler_rate_matrix, named, rk4_step, rotation_zyx
from .symbols import (
    ENERGY,
    MAX_WAYPOINTS,
    MISSION,
    MISSION_PHASES,
    MISSION_STATE,
    NAV_MEAN,
    NAV_SETTINGS,
    VECTORS,
)
from .tracking import wrap

ASCENT, DESCENT, SURFACING = (MISSION_PHASES[k] for k in ("ascent", "descent", "surfacing"))
N_NAV = len(NAV_MEAN)
SPEED_FLOOR = 0.05
"""m/s; the crab angle's speed is floored here (a copy at rest has no crab angle to take)."""
CAPTURE_FRACTION = 0.5
"""When the mission surfaces at waypoints, the climb to the surface starts once the estimate is
within this fraction of the capture radius (and a fix of the surface wait confirms the capture
within the whole radius), so that surfacing at the circle's edge does not leave the fix's noise to decide."""
CONFIRM_SIGMAS = 2.0
"""A capture is confirmed at a fix of the surface wait when the filter's position after it is within
the capture radius by this many standard deviations of its position error (about 95 %), or at the
end of the wait when the surfacing point (the line through the wait's fixes) is, by as many of
that point's."""
CRAB_LIMIT = 0.95
"""The crab angle's sine is clamped here: a cross current faster than the vehicle is only
partly cancelled."""


def symmetric(upper: ca.SX, n: int = N_NAV) -> ca.SX:
    """The symmetric n x n matrix whose upper triangle, row by row, is ``upper``."""
    m = ca.SX.zeros(n, n)
    k = 0
    for i in range(n):
        for j in range(i, n):
            m[i, j] = upper[k]
            m[j, i] = upper[k]
            k += 1
    return m


def upper_triangle(m: ca.SX) -> ca.SX:
    """The upper triangle of a square matrix, row by row."""
    n = m.shape[0]
    return ca.vertcat(*(m[i, j] for i in range(n) for j in range(i, n)))


def nav_process(mean: ca.SX, v_body: ca.SX, attitude: ca.SX, surface: ca.SX, dt: ca.SX) -> ca.SX:
    """The navigation filter's mean over one period: underwater the position moves with the
    through-water velocity ``R(attitude) v_body`` plus the depth-averaged current ``c``; at the
    surface (``surface = 1``) with the surface current ``s`` alone; both currents are constant."""
    rot = rotation_zyx(attitude[0], attitude[1], attitude[2])
    inertial = rot @ v_body
    under = 1 - surface
    drift = under * (inertial[0:2] + mean[2:4]) + surface * mean[4:6]
    return ca.vertcat(mean[0:2] + dt * drift, mean[2:N_NAV])


def gps_measurement(mean: ca.SX) -> ca.SX:
    """What a GPS fix measures of the filter's state: the position."""
    return mean[0:2]


@cache
def _jacobians() -> ca.Function:
    """``F = df/dmean``, ``G_v = df/dv_body``, ``G_a = df/dattitude``, ``H = dh/dmean`` of the
    filter's process and measurement by automatic differentiation, on fresh symbols (so that the
    step can call it on expressions)."""
    mean, v, att = ca.SX.sym("mean", N_NAV), ca.SX.sym("v_body", 3), ca.SX.sym("attitude", 3)
    surface, dt = ca.SX.sym("surface"), ca.SX.sym("dt")
    f = nav_process(mean, v, att, surface, dt)
    h = gps_measurement(mean)
    return ca.Function("nav_jacobians", [mean, v, att, surface, dt],
                       [ca.jacobian(f, mean), ca.jacobian(f, v), ca.jacobian(f, att),
                        ca.jacobian(h, mean)])


def nav_jacobians(mean: ca.SX, v_body: ca.SX, attitude: ca.SX, surface: ca.SX,
                  dt: ca.SX) -> list[ca.SX]:
    """``[F, G_v, G_a, H]`` at the given point (see :func:`_jacobians`)."""
    return list(_jacobians()(mean, v_body, attitude, surface, dt))


def nav_predict(nav: ca.SX, v_body: ca.SX, attitude: ca.SX, surface: ca.SX, settings: ca.SX,
                dt: ca.SX) -> ca.SX:
    """The extended Kalman filter's prediction over one period: the mean by :func:`nav_process`,
    the covariance ``F P F^T + G_v S_v G_v^T + G_a S_a G_a^T + Q_c``, with the through-water
    velocity's error ``velocity_sigma`` on each body axis, the heading's ``heading_sigma``, and the
    random walks of the two currents (``current_q``, ``surface_q``, per second)."""
    s = named(settings, NAV_SETTINGS)
    mean, cov = nav[0:N_NAV], symmetric(nav[N_NAV:])
    f_mat, g_v, g_a, _ = nav_jacobians(mean, v_body, attitude, surface, dt)
    s_v = s["velocity_sigma"] ** 2 * ca.SX.eye(3)
    s_a = ca.diag(ca.vertcat(0, 0, s["heading_sigma"] ** 2))
    walk = ca.diag(ca.vertcat(0, 0, s["current_q"] * dt, s["current_q"] * dt,
                              s["surface_q"] * dt, s["surface_q"] * dt))
    cov_next = f_mat @ cov @ f_mat.T + g_v @ s_v @ g_v.T + g_a @ s_a @ g_a.T + walk
    return ca.vertcat(nav_process(mean, v_body, attitude, surface, dt), upper_triangle(cov_next))


def nav_update(nav: ca.SX, fix: ca.SX, settings: ca.SX) -> ca.SX:
    """The filter's update with a GPS fix (north, east; m): two scalar updates (the fix's errors
    are independent per axis, ``gps_sigma`` each), ``K = P H^T / (H P H^T + r)``, Joseph's form for
    the covariance."""
    s = named(settings, NAV_SETTINGS)
    mean, cov = nav[0:N_NAV], symmetric(nav[N_NAV:])
    h_full = nav_jacobians(mean, ca.SX.zeros(3), ca.SX.zeros(3), 0, 0)[3]
    r = s["gps_sigma"] ** 2
    for axis in range(2):
        h = h_full[axis, :]
        mean, cov = _scalar_update(mean, cov, h, fix[axis] - gps_measurement(mean)[axis], r)
    return ca.vertcat(mean, upper_triangle(cov))


def _scalar_update(mean: ca.SX, cov: ca.SX, h: ca.SX, innovation: ca.SX,
                   r: ca.SX) -> tuple[ca.SX, ca.SX]:
    """One scalar measurement update (row ``h``, noise variance ``r``): ``K = P h^T / (h P h^T +
    r)``, the mean by ``K`` times the innovation, the covariance in Joseph's form."""
    gain = cov @ h.T / (h @ cov @ h.T + r)
    keep = ca.SX.eye(N_NAV) - gain @ h
    return mean + gain * innovation, keep @ cov @ keep.T + r * (gain @ gain.T)


def nav_seed_current(nav: ca.SX, settings: ca.SX) -> ca.SX:
    """The first dive's depth-averaged current, from the surface drift the filter estimated
    during the deployment's wait: the pseudo-measurement ``c - s = 0`` with an error of
    ``shear_sigma`` per axis (the surface current is not the depth mean in a sheared current),
    fused like a fix (two scalar updates, ``H = [0 0 I -I]``, Joseph's form). The filter weighs it
    by what it knows: after a long wait ``s`` is sharp and ``c`` takes it; after a short one it
    takes only part of a noisy drift."""
    s = named(settings, NAV_SETTINGS)
    mean, cov = nav[0:N_NAV], symmetric(nav[N_NAV:])
    r = s["shear_sigma"] ** 2
    for axis in range(2):
        h = ca.SX.zeros(1, N_NAV)
        h[0, 2 + axis], h[0, 4 + axis] = 1, -1
        mean, cov = _scalar_update(mean, cov, h, 0 - h @ mean, r)
    return ca.vertcat(mean, upper_triangle(cov))


def surface_line(n: ca.SX, s_t: ca.SX, s_tt: ca.SX, s_north: ca.SX, s_t_north: ca.SX,
                 s_east: ca.SX, s_t_east: ca.SX, tau: ca.SX) -> ca.SX:
    """The least-squares line through a surface wait's fixes (constant drift) from its sums (count,
    times from the surfacing and their squares, positions and their products with the times):
    ``[north, east]`` at the surfacing (tau = 0) and at ``tau``. With a single fix (or fixes at one
    time) the line is flat through their mean."""
    den = n * s_tt - s_t**2
    flat = den <= 1e-9 * ca.fmax(n * s_tt, 1)
    safe_n = ca.if_else(n > 0, n, 1)
    out = []
    for s_p, s_tp in ((s_north, s_t_north), (s_east, s_t_east)):
        slope = ca.if_else(flat, 0, (n * s_tp - s_t * s_p) / ca.if_else(flat, 1, den))
        out.append(((s_p - slope * s_t) / safe_n, slope))
    return ca.vertcat(out[0][0], out[1][0], out[0][0] + out[0][1] * tau, out[1][0] + out[1][1] * tau)


def _pick(index: ca.SX, values: list[ca.SX]) -> ca.SX:
    """``values[index]`` for a whole-number ``index`` (0 beyond the list)."""
    out = 0
    for i, v in enumerate(values):
        out = out + ca.if_else(index == i, v, 0)
    return out


def waypoint(mission: ca.SX, index: ca.SX) -> ca.SX:
    """The waypoint ``index`` (north, east; m), the last one for an index past the end."""
    m = named(mission, MISSION)
    last = ca.fmax(m["n_waypoints"] - 1, 0)
    i = ca.if_else(index > last, last, index)
    return ca.vertcat(_pick(i, [m[f"wp_north_{k}"] for k in range(MAX_WAYPOINTS)]),
                      _pick(i, [m[f"wp_east_{k}"] for k in range(MAX_WAYPOINTS)]))


def guidance(xc: ca.SX, phase: ca.SX, target: ca.SX, position: ca.SX, current: ca.SX,
             mission: ca.SX) -> tuple[ca.SX, ca.SX]:
    """The virtual copy's commanded input and the heading it steers to.

    Buoyancy and movable mass are the mission's dive setting (``m0_yo``, ``rp1_yo``), with the
    opposite signs in a climb. The tail follows a heading loop,
    ``delta = clamp(heading_gain wrap(psi - psi_d) + rate_gain dpsi/dt, +-delta_max)`` (a positive
    tail angle turns to port), toward ``psi_d = chi - asin(c_perp / V)``: ``chi`` the bearing from
    the estimated ``position`` to the ``target`` waypoint, ``c_perp`` the estimated ``current``
    across it (to starboard), ``V`` the copy's horizontal speed through the water.
    """
    m = named(mission, MISSION)
    rot = rotation_zyx(xc[3], xc[4], xc[5])
    velocity = rot @ xc[6:9]
    speed = ca.sqrt(velocity[0] ** 2 + velocity[1] ** 2)
    chi = ca.atan2(target[1] - position[1], target[0] - position[0])
    across = -current[0] * ca.sin(chi) + current[1] * ca.cos(chi)
    ratio = across / ca.if_else(speed > SPEED_FLOOR, speed, SPEED_FLOOR)
    ratio = ca.if_else(ratio > CRAB_LIMIT, CRAB_LIMIT, ca.if_else(ratio < -CRAB_LIMIT, -CRAB_LIMIT,
                                                                  ratio))
    psi_d = chi - ca.asin(ratio)
    turn_rate = (euler_rate_matrix(xc[3], xc[4]) @ xc[9:12])[2]
    raw = m["heading_gain"] * wrap(xc[5] - psi_d) + m["rate_gain"] * turn_rate
    delta = ca.if_else(raw > m["delta_max"], m["delta_max"],
                       ca.if_else(raw < -m["delta_max"], -m["delta_max"], raw))
    sign = ca.if_else(phase == ASCENT, -1, 1)
    return ca.vertcat(sign * m["m0_yo"], sign * m["rp1_yo"], delta), psi_d


def energy_increments(u: ca.SX, u_before: ca.SX, depth: ca.SX, surface: ca.SX, energy: ca.SX,
                      p: ca.SX, dt: ca.SX) -> ca.SX:
    """The energy (J) one period costs: pumping oil out (buoyancy up) against the water's pressure
    at the depth plus ``pump_pressure``, divided by the pump's efficiency (letting it back in is
    free: a valve); the movable mass's and the tail's travel times their energy per unit; the hotel
    load, and at the surface the GPS and radio as well."""
    e = named(energy, ENERGY)
    rho, g = p[0], p[1]
    pumped = ca.if_else(u[0] < u_before[0], u_before[0] - u[0], 0)          # kg of buoyancy gained
    pressure = rho * g * ca.if_else(depth > 0, depth, 0) + e["pump_pressure"]
    pump = pumped / rho * pressure / e["pump_efficiency"]
    mass = ca.fabs(u[1] - u_before[1]) * e["mass_energy"]
    tail = ca.fabs(u[2] - u_before[2]) * e["tail_energy"]
    hotel = dt * (e["hotel_power"] + surface * e["surface_power"])
    return ca.vertcat(pump, mass, tail, hotel)


def mission_step(variant, s: ca.SX, u_copy_input: ca.SX, noise: ca.SX, *args: ca.SX):
    """One period of a mission loop (module docstring): ``(s_next, record)``. ``u_copy_input``
    is unused (guidance computes the copy's input); ``noise`` is the measurement noise followed by
    the GPS fix's error (north, east; m); ``args`` the variant's constants, then ``dt``."""
    from .closed_loop import _symbolic, backstepping_law, offset

    c = dict(zip([name for name, _ in variant.constants], args[:-1], strict=True))
    dt = args[-1]
    p_plant, p, gains = c["p_plant"], c["p"], c["gains"]
    mission = named(c["mission"], MISSION)
    blocks = {}
    for name, kind in variant.state_layout:
        at = offset(variant.state_layout, name)
        blocks[name] = s[at:at + len(VECTORS[kind])]
    x, xc, z_hat = blocks["x"], blocks["x_copy"], blocks["observer_state"]
    nav = blocks["nav_state"]
    ms = named(blocks["mission_state"], MISSION_STATE)
    t = blocks["clock"] * dt
    new = dict(ms)

    # 1. the measurement and the fix
    y, buffer_next = field.sense(x, noise[0:9], blocks["sensor_buffer"], c["sensor_timing"],
                                 blocks["clock"])
    gps = x[0:2] + noise[9:11]
    depth = y[2]

    # 2. the mission's decisions
    phase = ms["phase"]
    surf, desc, asc = phase == SURFACING, phase == DESCENT, phase == ASCENT
    under = ca.logic_not(surf)
    n_wp = mission["n_waypoints"]
    at_wp = mission["at_waypoints"] > 0.5
    target = waypoint(c["mission"], ms["waypoint"])
    estimate = nav[0:2]
    radius = mission["capture_radius"] * ca.if_else(at_wp, CAPTURE_FRACTION, 1)
    captured = ca.logic_and(ca.logic_and(under, ms["waypoint"] < n_wp),
                            ca.norm_2(estimate - target) <= radius)
    advance = ca.logic_and(captured, ca.logic_not(at_wp))
    arrived = ca.logic_or(ms["arrived"] > 0.5, ca.logic_and(captured, at_wp))
    wp_index = ms["waypoint"] + ca.if_else(advance, 1, 0)
    true_to_target = ca.norm_2(x[0:2] - target)
    new["capture_distance"] = ca.if_else(advance, true_to_target, ms["capture_distance"])
    finished = wp_index >= n_wp
    time_rule = ca.logic_and(mission["every_seconds"] > 0,
                             t - ms["t_dive"] >= mission["every_seconds"])
    #    the deployment's check dive: the first segment ends after check_dive seconds, so that
    #    its surfacing measures the current before the first long leg
    check = ca.logic_and(ca.logic_and(mission["check_dive"] > 0, ms["segment"] < 0.5),
                         t - ms["t_dive"] >= mission["check_dive"])
    time_rule = ca.logic_or(time_rule, check)
    running = ms["status"] == 0
    too_deep = ca.logic_and(ca.logic_and(under, running), depth > mission["abort_depth"])
    deployed = ms["profile"] > 0                          # past the deployment's wait
    wait = ca.if_else(deployed, mission["gps_wait"], mission["deploy_wait"])
    wait_over = ca.logic_and(surf, t - ms["t_surface"] >= wait)
    too_late = ca.logic_and(ca.logic_and(under, running), t >= mission["max_time"])
    status = ca.if_else(too_deep, 2, ca.if_else(too_late, 3, ms["status"]))
    want = ca.logic_and(under, ca.logic_or(ca.logic_or(ca.logic_and(arrived, at_wp), time_rule),
                                           ca.logic_or(finished, status >= 2)))
    copy_rate = (rotation_zyx(xc[3], xc[4], xc[5]) @ xc[6:9])[2]
    ahead = xc[2] + mission["inflexion_lead"] * copy_rate
    bottom = ca.logic_and(desc, ahead >= mission["max_depth"])
    last_yo = ca.logic_and(mission["every_yos"] > 0, ms["yos"] + 1 >= mission["every_yos"])
    to_surface = ca.logic_or(ca.logic_or(ms["to_surface"] > 0.5, want),
                             ca.logic_and(bottom, last_yo))
    go_up = ca.logic_and(desc, ca.logic_or(bottom, want))
    top = ca.logic_and(ca.logic_and(asc, ca.logic_not(to_surface)), ahead <= mission["min_depth"])
    surfaced = ca.logic_and(ca.logic_and(asc, to_surface), depth <= mission["surface_depth"])
    fix = ca.logic_or(surfaced, ca.logic_and(surf, t >= ms["next_fix"]))
    new["yos"] = ca.if_else(wait_over, 0, ms["yos"] + ca.if_else(top, 1, 0))
    new["to_surface"] = ca.if_else(wait_over, 0, ca.if_else(to_surface, 1, 0))
    new["t_surface"] = ca.if_else(surfaced, t, ms["t_surface"])

    # 3. the fix: the filter's update; the line through the wait's fixes; at the end of the wait
    #    the depth-averaged current of the segment that ended at its surfacing
    prior = nav
    nav = ca.if_else(fix, nav_update(nav, gps, c["navigation"]), nav)
    nav_settings = named(c["navigation"], NAV_SETTINGS)
    seed = ca.logic_and(ca.logic_and(wait_over, ca.logic_not(deployed)),
                        nav_settings["surface_prior"] > 0.5)
    nav = ca.if_else(seed, nav_seed_current(nav, c["navigation"]), nav)
    new["fixes"] = ms["fixes"] + ca.if_else(fix, 1, 0)
    new["gps_north"] = ca.if_else(fix, gps[0], ms["gps_north"])
    new["gps_east"] = ca.if_else(fix, gps[1], ms["gps_east"])
    new["t_fix"] = ca.if_else(fix, t, ms["t_fix"])
    new["next_fix"] = ca.if_else(fix, t + mission["gps_interval"], ms["next_fix"])
    tau = t - new["t_surface"]
    sums = {"fit_n": 1, "fit_t": tau, "fit_tt": tau**2, "fit_north": gps[0],
            "fit_t_north": tau * gps[0], "fit_east": gps[1], "fit_t_east": tau * gps[1]}
    for key, value in sums.items():
        new[key] = ca.if_else(surfaced, 0, ms[key]) + ca.if_else(fix, value, 0)
    line = surface_line(*(new[k] for k in sums), tau)
    surfaced_at, dived_at = line[0:2], line[2:4]
    rate = (rotation_zyx(y[3], y[4], y[5]) @ z_hat[3:6])[0:2]
    flown_before = ms["moved"] > 0.5
    through_water = ca.vertcat(ms["tw_north"], ms["tw_east"]) + ca.if_else(
        flown_before, 0.5 * dt * (ca.vertcat(ms["tw_rate_north"], ms["tw_rate_east"]) + rate), 0)
    for i, key in enumerate(("north", "east")):
        new[f"tw_{key}"] = through_water[i]
        new[f"tw_rate_{key}"] = rate[i]
    for i, key in enumerate(("north", "east")):
        new[f"tw_surface_{key}"] = ca.if_else(surfaced, through_water[i], ms[f"tw_surface_{key}"])
        new[f"error_{key}"] = ca.if_else(surfaced, x[i] - prior[i], ms[f"error_{key}"])
    new["error_distance"] = ca.if_else(surfaced, ms["distance"], ms["error_distance"])
    report = ca.logic_and(wait_over, deployed)             # not at the deployment's wait
    underwater = ms["t_surface"] - ms["t_dive"]
    span = ca.if_else(underwater > 0, underwater, 1)
    dive_at = ca.vertcat(ms["dive_north"], ms["dive_east"])
    tw_moved = (ca.vertcat(new["tw_surface_north"], new["tw_surface_east"])
                - ca.vertcat(ms["tw_dive_north"], ms["tw_dive_east"]))
    dac = (surfaced_at - dive_at - tw_moved) / span
    water_sum = ca.vertcat(ms["water_north"], ms["water_east"])
    for i, key in enumerate(("north", "east")):
        new[f"dac_{key}"] = ca.if_else(report, dac[i], ms[f"dac_{key}"])
        new[f"{key}_uv"] = ca.if_else(report, 0.5 * (surfaced_at[i] + dive_at[i]), ms[f"{key}_uv"])
        new[f"true_dac_{key}"] = ca.if_else(report, water_sum[i] / span, ms[f"true_dac_{key}"])
        new[f"dive_{key}"] = ca.if_else(wait_over, dived_at[i], ms[f"dive_{key}"])
        new[f"tw_dive_{key}"] = ca.if_else(wait_over, through_water[i], ms[f"tw_dive_{key}"])
    new["time_uv"] = ca.if_else(report, 0.5 * (ms["t_surface"] + ms["t_dive"]), ms["time_uv"])
    new["segment"] = ms["segment"] + ca.if_else(report, 1, 0)
    #    at each fix of the wait, the capture's confirmation (once per wait), then the mission's end
    spread = ca.sqrt(symmetric(nav[N_NAV:])[0, 0] + symmetric(nav[N_NAV:])[1, 1])
    open_wait = ca.logic_or(surfaced, ms["confirmed"] < 0.5)
    by_filter = ca.logic_and(fix, ca.norm_2(nav[0:2] - target) + CONFIRM_SIGMAS * spread
                             <= mission["capture_radius"])
    #    or, at the end of the wait, where it surfaced: the line through all the wait's fixes at
    #    the surfacing (its error per axis gps_sigma sqrt((4n - 2) / (n (n + 1))) for n fixes)
    n_fit = ca.if_else(new["fit_n"] > 0, new["fit_n"], 1)
    line_sigma = nav_settings["gps_sigma"] * ca.sqrt((4 * n_fit - 2) / (n_fit * (n_fit + 1)))
    by_line = ca.logic_and(wait_over, ca.norm_2(surfaced_at - target)
                           + CONFIRM_SIGMAS * ca.sqrt(2) * line_sigma <= mission["capture_radius"])
    #    (not in a period whose underwater capture already moved the target on)
    confirmed = ca.logic_and(ca.logic_and(ca.logic_and(open_wait, ca.logic_not(advance)), wp_index < n_wp),
                             ca.logic_or(by_filter, by_line))
    new["surface_distance"] = ca.if_else(surfaced, true_to_target, ms["surface_distance"])
    new["confirmed"] = ca.if_else(confirmed, 1, ca.if_else(surfaced, 0, ms["confirmed"]))
    new["waypoint"] = wp_index + ca.if_else(confirmed, 1, 0)
    new["capture_distance"] = ca.if_else(
        confirmed, ca.if_else(by_filter, true_to_target, new["surface_distance"]),
        new["capture_distance"])
    #    (no dive is started that the time limit would cut shorter than a surface wait: the
    #    mission ends at this wait instead of in a segment too short for its DAC)
    late = ca.logic_and(ca.logic_and(wait_over, status == 0),
                        ca.logic_and(t + mission["gps_wait"] >= mission["max_time"],
                                     new["waypoint"] < n_wp))
    status = ca.if_else(late, 3, status)
    done = ca.logic_and(wait_over, ca.logic_or(new["waypoint"] >= n_wp, status >= 2))
    new_phase = ca.if_else(go_up, ASCENT, ca.if_else(top, DESCENT, ca.if_else(
        surfaced, SURFACING, ca.if_else(ca.logic_and(wait_over, ca.logic_not(done)), DESCENT,
                                        phase))))
    frozen = new_phase == SURFACING
    new["phase"] = new_phase
    new["profile"] = ms["profile"] + ca.if_else(ca.logic_or(ca.logic_or(go_up, top),
                                                            ca.logic_and(wait_over,
                                                                         ca.logic_not(done))), 1, 0)
    new["done"] = ca.if_else(done, 1, ms["done"])
    new["status"] = ca.if_else(ca.logic_and(done, status == 0), 1, status)
    new["arrived"] = ca.if_else(ca.logic_or(surfaced, advance), 0, ca.if_else(arrived, 1, 0))
    new["t_dive"] = ca.if_else(wait_over, t, ms["t_dive"])

    # 4. guidance
    u_copy_cmd, _ = guidance(xc, new_phase, waypoint(c["mission"], new["waypoint"]), nav[0:2],
                             nav[2:4], c["mission"])
    u_copy_cmd = ca.if_else(frozen, blocks["copy_actuator"], u_copy_cmd)
    u_copy = field.actuate(blocks["copy_actuator"], u_copy_cmd, c["copy_actuators"], p)
    u_copy = ca.if_else(frozen, blocks["copy_actuator"], u_copy)
    pose, pose_dot, pose_ddot = _symbolic("pose")(xc, u_copy, p)

    # 5. the law on the dead-reckoned estimate, the actuators, the energy
    out, seen = backstepping_law(variant, obs.estimated_state(z_hat, y, 1), pose, pose_dot,
                                 pose_ddot, u_copy, gains, c, p, blocks, dt)
    u = field.actuate(blocks["actuator"], out["u"], c["actuators"], p_plant)
    u = ca.if_else(frozen, blocks["actuator"], u)
    surface_flag = ca.if_else(frozen, 1, 0)
    spent = energy_increments(u, blocks["actuator"], x[2], surface_flag, c["energy"], p_plant, dt)
    for i, key in enumerate(("pump", "mass", "tail", "hotel")):
        new[f"energy_{key}"] = ms[f"energy_{key}"] + spent[i]

    # 6. predictions, the plant and the copy
    water = field.water(c["current"], x[2], t)[0]
    ground = rotation_zyx(x[3], x[4], x[5]) @ x[6:9]
    moving = ca.logic_not(frozen)
    new["moved"] = ca.if_else(moving, 1, 0)
    for i, key in enumerate(("north", "east")):
        new[f"water_{key}"] = ca.if_else(wait_over, 0, ms[f"water_{key}"]) + ca.if_else(
            moving, dt * water[i], 0)
    new["distance"] = ca.if_else(wait_over, 0, ms["distance"]) + ca.if_else(
        moving, dt * ca.sqrt(ground[0] ** 2 + ground[1] ** 2), 0)
    nxt = {"sensor_buffer": buffer_next, "clock": blocks["clock"] + 1}
    nxt["observer_state"] = ca.if_else(frozen, z_hat,
                                       obs.observer_step(z_hat, y, u, p, c["obs_gains"], dt))
    nxt["nav_state"] = nav_predict(nav, z_hat[3:6], y[3:6], surface_flag, c["navigation"], dt)
    flown = field.rk4_in_current(x, u, p_plant, c["current"], t, dt)
    drifted = ca.vertcat(x[0:2] + dt * water[0:2], x[2:12])
    nxt["x"] = ca.if_else(frozen, drifted, flown)
    nxt["actuator"] = u
    nxt["x_copy"] = ca.if_else(frozen, xc, rk4_step(xc, u_copy, p, dt))
    nxt["copy_actuator"] = u_copy
    if variant.law == "bc_robust":
        updated = robust.robust_update(blocks["robust_state"], out["x_seen"], out["zeta"], out["F"],
                                       u, u_copy, c["robust_gains"], p, dt)
        nxt["robust_state"] = ca.if_else(frozen, blocks["robust_state"], updated)
    mission_next = ca.vertcat(*(new[name] for name in MISSION_STATE))
    nxt["mission_state"] = mission_next
    s_next = ca.vertcat(*(nxt[name] for name, _ in variant.state_layout))
    values = {**out, "u": u, "u_cmd": out["u"], "water": water, "u_copy": u_copy, "x": x,
              "pose": pose, "pose_dot": pose_dot, "pose_ddot": pose_ddot, "x_hat": seen,
              "x_copy": xc, "nav": nav, "mission": mission_next}
    return s_next, ca.vertcat(*(values[name] for name, _ in variant.record))
