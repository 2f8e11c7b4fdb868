"""Seeded random arguments for every generated function, by input name, over the envelope."""

from __future__ import annotations

import numpy as np

from glider._manifest import manifest, vector
from tests.conftest import random_state

DEFAULT_GAINS = np.array([0.4, 0.5, 0.5, 0.5, 1.0, 1.0, 1.0, 0.1, 0.2])
"""The packaged backstepping gains in manifest order (c, k_z, k_psi, k_xi, k1, k2, k3, eps, l)."""


def random_reference(rng: np.random.Generator, x: np.ndarray, near: bool = False):
    """A reference pose 0.3-5 m (or, with ``near``, under eps) from ``x`` and its derivatives."""
    distance = rng.uniform(0.0, 0.08) if near else rng.uniform(0.3, 5.0)
    bearing = rng.uniform(-np.pi, np.pi)
    pd = np.array([x[0] + distance * np.cos(bearing), x[1] + distance * np.sin(bearing),
                   x[2] + rng.uniform(-1, 1), rng.uniform(-0.6, 0.6)])
    dpd = np.concatenate([rng.uniform(-0.3, 0.3, 2), rng.uniform(-0.2, 0.2, 1),
                          rng.uniform(-0.05, 0.05, 1)])
    ddpd = rng.uniform(-0.02, 0.02, 4)
    return pd, dpd, ddpd


def step_state(rng: np.random.Generator, x: np.ndarray, layout, actuator=None) -> np.ndarray:
    """A closed-loop step state block by block (layout from the manifest)."""

    y0 = np.concatenate([x[0:6], x[9:12]])
    blocks = {
        "actuator": actuator,
        "copy_actuator": actuator,
        "sensor_buffer": np.repeat(y0, 5) + rng.normal(0, 0.01, 45),
        "clock": np.array([float(rng.integers(0, 1000))]),
        "x": x,
        "x_copy": x + np.r_[rng.uniform(-3, 3, 3), rng.uniform(-0.2, 0.2, 3),
                            rng.uniform(-0.05, 0.05, 6)],
        "pid_state": np.r_[rng.uniform(-0.5, 0.5, 6), [float(rng.uniform() < 0.8)]],
        "observer_state": np.r_[x[0:3] + rng.uniform(-0.1, 0.1, 3), x[6:9] * rng.uniform(0.3, 1.7, 3)],
        "robust_state": random_robust_state(rng, x),
        "nav_state": random_nav_state(rng, x),
        "mission_state": random_mission_state(rng, x),
    }
    return np.concatenate([blocks[name] for name, _ in layout])


def random_nav_state(rng, x):
    """The navigation filter near ``x``: position, the two currents and a positive-definite
    covariance (upper triangle, row by row)."""
    mean = np.r_[x[0:2] + rng.normal(0, 5, 2), rng.uniform(-0.15, 0.15, 4)]
    a = rng.normal(0, 1, (6, 6)) * np.r_[3, 3, 0.02, 0.02, 0.02, 0.02]
    cov = a @ a.T + np.diag([1, 1, 1e-4, 1e-4, 1e-4, 1e-4])
    return np.r_[mean, [cov[i, j] for i in range(6) for j in range(i, 6)]]


def random_mission(rng):
    """A mission vector: 1-16 waypoints within 500 m, a yo band, the surfacing rules, aborts and
    guidance around the packaged values."""
    from glider._manifest import vector

    n = int(rng.integers(1, 17))
    values = {f"wp_north_{i}": rng.uniform(-500, 500) for i in range(16)}
    values.update({f"wp_east_{i}": rng.uniform(-500, 500) for i in range(16)})
    values.update(n_waypoints=n, capture_radius=rng.uniform(5, 50), min_depth=rng.uniform(0.8, 3),
                  max_depth=rng.uniform(5, 30), surface_depth=rng.uniform(0.2, 0.7),
                  inflexion_lead=rng.uniform(0, 3), every_yos=float(rng.integers(0, 5)),
                  every_seconds=rng.choice([0.0, rng.uniform(100, 3000)]),
                  check_dive=rng.choice([0.0, rng.uniform(20, 400)]),
                  at_waypoints=float(rng.uniform() < 0.5), gps_wait=rng.uniform(20, 200),
                  gps_interval=rng.uniform(1, 20), deploy_wait=rng.uniform(20, 900),
                  abort_depth=rng.uniform(10, 40),
                  max_time=rng.uniform(500, 20000), m0_yo=rng.uniform(0.02, 0.08),
                  rp1_yo=rng.uniform(0.002, 0.006), heading_gain=rng.uniform(0.3, 2),
                  rate_gain=rng.uniform(0, 1), delta_max=rng.uniform(0.2, 0.8))
    return np.array([values[k] for k in vector("mission")])


def random_mission_state(rng, x):
    """A mission state: any phase, waypoint, counters and times consistent with a clock below
    1000 periods."""
    from glider._manifest import vector

    values = dict.fromkeys(vector("mission_state"), 0.0)
    values.update({k: rng.uniform(-300, 300) for k in ("gps_north", "gps_east", "dive_north",
                                                          "dive_east", "tw_dive_north", "tw_dive_east",
                                                          "tw_surface_north", "tw_surface_east",
                                                          "north_uv", "east_uv")})
    n_fit = float(rng.integers(0, 12))
    values.update(phase=float(rng.integers(1, 4)), waypoint=float(rng.integers(0, 17)),
                  yos=float(rng.integers(0, 6)), to_surface=float(rng.uniform() < 0.3),
                  arrived=float(rng.uniform() < 0.3), t_surface=rng.uniform(0, 20),
                  t_dive=rng.uniform(-100, 20), next_fix=rng.uniform(0, 30),
                  segment=float(rng.integers(0, 5)), profile=float(rng.integers(0, 50)),
                  fixes=float(rng.integers(0, 50)), status=float(rng.integers(0, 4)),
                  fit_n=n_fit, fit_t=n_fit * 5, fit_tt=n_fit * 40, fit_north=n_fit * 3,
                  fit_t_north=n_fit * 10, fit_east=n_fit * 2, fit_t_east=n_fit * 7,
                  water_north=rng.uniform(-20, 20), water_east=rng.uniform(-20, 20),
                  distance=rng.uniform(0, 500), energy_pump=rng.uniform(0, 1e4),
                  energy_mass=rng.uniform(0, 1e4), energy_tail=rng.uniform(0, 1e3),
                  energy_hotel=rng.uniform(0, 1e4), confirmed=float(rng.uniform() < 0.3),
                  surface_distance=rng.uniform(0, 50))
    return np.array([values[k] for k in vector("mission_state")])


def random_robust_state(rng, x):
    """The robust law's memory: started (mostly), a disturbance estimate, the estimator's zeta, a
    predicted state near ``x``, the buoyancy governor's shed fraction (zero or in (0, 0.7)), the band's
    trim ratio (zero, or in (-0.6, 1.1): beyond its clamp at times), the reference's buoyancy last
    period (within m0's range) and the measurement filter's small bias estimate per filtered
    channel."""
    names = vector("robust_state")
    pred = x + np.r_[rng.uniform(-0.05, 0.05, 3), rng.uniform(-0.02, 0.02, 3), rng.uniform(-0.01, 0.01, 6)]
    values = {"started": float(rng.uniform() < 0.8), "m0_shed": rng.choice([0.0, rng.uniform(0.0, 0.7)]),
              "m0_ratio": rng.choice([0.0, rng.uniform(-0.6, 1.1)]),
              "m0_ref_last": rng.uniform(-0.1, 0.1),
              **dict(zip(("d_hat1", "d_hat2", "d_hat3"), rng.uniform(-0.05, 0.05, 3), strict=True)),
              **dict(zip(("zeta_hat1", "zeta_hat2", "zeta_hat3"), rng.uniform(-0.1, 0.1, 3), strict=True)),
              **dict(zip((n for n in names if n.endswith("_pred")), pred, strict=True)),
              **dict(zip((n for n in names if n.endswith("_bias")), rng.uniform(-1e-4, 1e-4, 10),
                         strict=True))}
    return np.array([values[n] for n in names])


def random_robust_gains(rng):
    """The robust law's settings: every addition on or off at random, in the manifest's order."""
    values = dict(w_d=rng.uniform(0, 2), tau_angle=rng.uniform(0, 2), tau_rate=rng.uniform(0, 2),
                  tau_depth=rng.uniform(0, 8), tau_velocity=rng.uniform(0, 8),
                  k_bias=rng.choice([0.0, rng.uniform(0.05, 1.0)]), smooth=float(rng.uniform() < 0.7),
                  depth_scale=rng.choice([0.0, rng.uniform(0.02, 1.0)]), m0_shed=rng.uniform(0, 0.2),
                  m0_restore=rng.uniform(0, 0.05), m0_floor=rng.uniform(0, 1),
                  m0_band=rng.choice([0.0, rng.uniform(0.005, 0.1)]),
                  tau_trim=rng.choice([0.0, rng.uniform(5.0, 200.0)]),
                  m0_lead=rng.choice([0.0, rng.uniform(0.5, 10.0)]),
                  resolve=rng.choice([0.0, 1.0, 2.0]),
                  pitch_ratio=rng.choice([0.0, rng.uniform(-0.1, 0.1)]))
    return np.array([values[k] for k in vector("robust_gains")])


def random_robust_local(rng, x):
    """The robust law's measurement-centred memory: as :func:`random_robust_state`, the prediction
    as its offset from a last state near ``x``."""
    absolute = random_robust_state(rng, x)
    last = x + np.r_[rng.uniform(-0.02, 0.02, 3), rng.uniform(-0.01, 0.01, 3),
                     rng.uniform(-0.005, 0.005, 6)]
    pred = vector("robust_state").index("x_pred")
    return np.r_[absolute[:pred], absolute[pred:pred + 12] - last, last, absolute[pred + 12:]]


def random_current(rng):
    """A current with every part: uniform, tide and a profile of a random number of knots."""
    from glider.field import Current

    knots = int(rng.integers(1, 17))
    depths = np.sort(rng.uniform(0, 50, knots)) + np.arange(knots) * 1e-3
    profile = tuple((float(d), *rng.uniform(-0.1, 0.1, 2)) for d in depths)
    return Current(tuple(rng.uniform(-0.1, 0.1, 3)), (rng.uniform(0, 0.1), rng.uniform(100, 1e5),
                                                      rng.uniform(-3, 3), rng.uniform(-3, 3)),
                   profile)


def random_actuators(rng):
    """Actuators with random rates (some unlimited) and lags (some none)."""
    from glider.field import Actuators

    rate = tuple(float(r) if rng.uniform() < 0.7 else np.inf for r in rng.uniform(0.001, 3, 3))
    tau = tuple(float(t) if rng.uniform() < 0.5 else 0.0 for t in rng.uniform(0.05, 2, 3))
    return Actuators(rate, tau)


def random_timing(rng):
    """A sensor_timing vector: sample divisors 1-5, latencies 0-4, quanta (some none)."""
    every = rng.integers(1, 6, 4).astype(float)
    latency = rng.integers(0, 5, 4).astype(float)
    quantum = np.where(rng.uniform(size=4) < 0.5, rng.uniform(1e-3, 0.05, 4), 0.0)
    return np.concatenate([every, latency, quantum])


def vehicle_for(kind: str):
    """The packaged vehicle whose configuration a params/input vector kind belongs to."""
    import glider

    name = {"": "default", "_glide": "rogue", "_roll": "seawing"}[kind.split("params")[-1]
                                                                if kind.startswith("params")
                                                                else kind.split("input")[-1]]
    return glider.load_params(name)


def sample_inputs(name: str, signature: dict, rng: np.random.Generator, params, p_vec) -> dict:
    """A dict of input name -> value for one random evaluation of the generated function ``name``."""
    x = random_state(rng)
    pd, dpd, ddpd = random_reference(rng, x, near=rng.uniform() < 0.2)
    variants = {v["step"]: v for v in manifest()["rollout"]["variants"].values()}
    mission_steps = {v["step"] for v in variants.values() if v.get("mission")}
    kinds = {a["name"]: a["kind"] or "" for a in signature["inputs"]}

    def vehicle_vector():
        vehicle = vehicle_for(kinds["p"] if "p" in kinds else kinds["p_plant"])
        return vehicle.array() * rng.uniform(0.9, 1.1, vehicle.array().size)

    def vehicle_input(arg):
        vehicle = vehicle_for(kinds[arg])
        return rng.uniform(vehicle.limits.lower, vehicle.limits.upper)

    draw = {
        "x": lambda: x,
        "pd": lambda: pd,
        "dpd": lambda: dpd,
        "ddpd": lambda: ddpd,
        "gains": lambda: DEFAULT_GAINS * rng.uniform(0.8, 1.25, DEFAULT_GAINS.size),
        "u": lambda: vehicle_input("u"),
        "u_now": lambda: vehicle_input("u_now"),
        "u_ref": lambda: vehicle_input("u_ref") if rng.uniform() < 0.9 else np.full(3, np.nan),
        "p": vehicle_vector,
        "z": lambda: np.array([rng.uniform(0.1, 0.4), *rng.uniform(-0.05, 0.05, 2),
                               rng.uniform(-0.2, 0.2), rng.uniform(-0.6, 0.6),
                               rng.uniform(-0.3, 0.3)]),
        "h": lambda: np.array([rng.uniform(0.005, 0.05)]),
        "z_hat": lambda: np.concatenate([x[0:3] + rng.uniform(-0.1, 0.1, 3),
                                         x[6:9] * rng.uniform(0.3, 1.7, 3)]),
        "y": lambda: np.concatenate([x[0:6], x[9:12]]) + rng.normal(0, 0.01, 9),
        "r_hat": lambda: np.concatenate([rng.uniform(-0.1, 0.1, 3), x[6:9] * rng.uniform(0.3, 1.7, 3)]),
        "anchor": lambda: x[0:3] + rng.uniform(-0.02, 0.02, 3),
        "s": lambda: step_state(rng, x, variants[name]["state_layout"],
                                vehicle_input("u_copy") if "u_copy" in kinds else None),
        "pid_state": lambda: np.r_[rng.uniform(-0.5, 0.5, 6), [float(rng.uniform() < 0.8)]],
        "u_copy": lambda: vehicle_input("u_copy"),
        "noise": lambda: rng.normal(0, 0.01, 9) if name not in mission_steps else np.r_[
            rng.normal(0, 0.01, 9), rng.normal(0, 3, 2)],
        "init_error": lambda: np.array([rng.uniform(0.0, 0.8)]),
        "p_plant": vehicle_vector,
        "pid_gains": lambda: np.array([10, 0.01, 0.0, 0.083, 0.036, 0.042, 1.0, 0.001, 0.1])
        * rng.uniform(0.5, 2.0, 9),
        "dt": lambda: np.array([rng.uniform(0.01, 0.05)]),
        "obs_gains": lambda: np.r_[np.array([0.3, 0.3, 0.03 if rng.uniform() < 0.7 else 0.0])
                                   * rng.uniform(0.5, 2.0, 3), float(rng.uniform() < 0.3)],
        "current": lambda: random_current(rng).array(),
        "actuators": lambda: random_actuators(rng).array(0.02),
        "copy_actuators": lambda: random_actuators(rng).array(0.02),
        "sensor_timing": lambda: random_timing(rng),
        "command": lambda: vehicle_input("command"),
        "buffer": lambda: np.repeat(np.concatenate([x[0:6], x[9:12]]), 5) + rng.normal(0, 0.01, 45),
        "step": lambda: np.array([float(rng.integers(0, 1000))]),
        "depth": lambda: np.array([rng.uniform(-2, 40)]),
        "t": lambda: np.array([rng.uniform(0, 5000)]),
        "water": lambda: rng.uniform(-0.1, 0.1, 3),
        "gradient": lambda: rng.uniform(-0.02, 0.02, 3) * np.r_[1, 1, 0],
        "rate": lambda: rng.uniform(-1e-4, 1e-4, 3) * np.r_[1, 1, 0],
        "robust_gains": lambda: random_robust_gains(rng),
        "robust_state": lambda: (random_robust_local(rng, x) if kinds["robust_state"] == "robust_local"
                                 else random_robust_state(rng, x)),
        "x_seen": lambda: x + rng.normal(0, 0.005, 12),
        "zeta": lambda: rng.uniform(-0.2, 0.2, 3),
        "F": lambda: rng.uniform(-1, 1, (3, 5)),
        "nav": lambda: random_nav_state(rng, x),
        "mean": lambda: random_nav_state(rng, x)[:6],
        "v_body": lambda: x[6:9] * rng.uniform(0.5, 1.5, 3),
        "attitude": lambda: x[3:6],
        "surface": lambda: np.array([float(rng.uniform() < 0.3)]),
        "navigation": lambda: np.r_[np.array([3.0, 0.005, 0.0087, 1e-8, 1e-7]) * rng.uniform(0.5, 2, 5),
                                     float(rng.integers(0, 2)), rng.uniform(0, 0.1)],
        "fix": lambda: x[0:2] + rng.normal(0, 5, 2),
        "mission": lambda: random_mission(rng),
        "energy": lambda: np.array([0.3, 2e4, 500, 0.5, 0.5, 1.0]) * rng.uniform(0.5, 2, 6),
        "x_copy": lambda: x,
        "phase": lambda: np.array([float(rng.integers(1, 3))]),
        "target": lambda: x[0:2] + rng.uniform(-300, 300, 2),
        "position": lambda: x[0:2] + rng.normal(0, 5, 2) if "target" in kinds else vehicle_input("position"),
        "current_estimate": lambda: rng.uniform(-0.15, 0.15, 2),
    }
    values = {}
    for arg in signature["inputs"]:
        if arg["name"] not in draw:
            raise KeyError(f"no sampler for input {arg['name']!r}: add one to tests/samplers.py")
        values[arg["name"]] = draw[arg["name"]]()
    return values
