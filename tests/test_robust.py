"""The robust law (docs/robust.md): what it reduces to, its closed-loop identity on the nominal
plant, what each addition does, and a small seeded campaign that ranks it."""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import casadi as ca
import numpy as np
import pytest

import glider
from glider import RobustGains
from glider._manifest import vector
from glider._native import function
from glider.control import ReferencePoint
from glider.errors import MissionError
from glider.field import Actuators
from glider.metrics import error_components
from glider.observer import SensorModel
from tests.reference_model import _rx, _ry, _rz

SCENARIOS = ("sawtooth", "spiral", "arbitrary")
NO_FILTER = {"tau_angle": 0.0, "tau_rate": 0.0, "tau_depth": 0.0, "tau_velocity": 0.0}


@pytest.mark.parametrize("scenario", SCENARIOS)
def test_with_every_addition_off_it_is_the_exact_law(params, scenario):
    """RobustGains.off(): bitwise the exact law's run, in both engines."""
    exact = glider.simulate(scenario, "bc-exact", params=params, duration=120.0)
    off = glider.simulate(scenario, "bc-robust", params=params, duration=120.0,
                          robust_gains=RobustGains.off())
    assert np.array_equal(off.x, exact.x) and np.array_equal(off.u, exact.u)
    per_step = glider.simulate(scenario, "bc-robust", params=params, duration=20.0, engine="python",
                               robust_gains=RobustGains.off())
    assert np.array_equal(per_step.x, exact.x[:per_step.x.shape[0]])


@pytest.mark.parametrize("scenario", SCENARIOS)
def test_nominal_performance_is_kept(params, scenario):
    """Nominal plant, still water, full state: the robust law's RMS errors after 150 s are within
    1.2x of the exact law's (depth: or within 0.1 mm, both being ~0). With full state on the
    nominal plant its filter's prediction is exact and its estimate stays near zero."""
    exact = glider.simulate(scenario, "bc-exact", params=params).metrics["rms_after"]
    robust = glider.simulate(scenario, "bc-robust", params=params).metrics["rms_after"]
    assert robust["rho_e"] <= 1.2 * exact["rho_e"], (robust["rho_e"], exact["rho_e"])
    assert robust["z_e"] <= max(1.2 * exact["z_e"], 1e-4), (robust["z_e"], exact["z_e"])


class _ChainRates:
    """d zeta/dt of the robust law's zeta-chain with depth first (``depth_scale`` > 0) or its
    smooth target neighbourhood (``smooth = 1``: the look-behind weight and the along-track planar
    term), by automatic differentiation of derive.tracking in the CasADi virtual machine (the
    generated glider_zeta_rates is the paper's chain)."""

    def __init__(self, params, depth_scale: float, smooth: float):
        from derive.tracking import tracking, zeta_rates
        x, u = ca.SX.sym("x", 12), ca.SX.sym("u", 3)
        pd, dpd, ddpd = ca.SX.sym("pd", 4), ca.SX.sym("dpd", 4), ca.SX.sym("ddpd", 4)
        gains, p = ca.SX.sym("gains", 9), ca.SX.sym("p", params.array().size)
        trk = tracking(x, pd, dpd, gains, p, smooth=ca.SX(smooth), depth_scale=ca.SX(depth_scale),
                       along=ca.SX(smooth))
        exact = zeta_rates(x, u, pd, dpd, ddpd, gains, p, trk).exact
        self._f = ca.Function("zeta_dot", [x, u, pd, dpd, ddpd, gains, p], [exact])
        self._gains, self._p = glider.BacksteppingGains.default().array(), params.array()

    def evaluate(self, x, u, pd, dpd, ddpd):
        return {"zeta_dot": np.asarray(self._f(x, u, pd, dpd, ddpd, self._gains, self._p)).ravel()}


def _zeta_rates(params, depth_scale: float, smooth: float = 0.0):
    if depth_scale == 0.0 and smooth == 0.0:
        return function("glider_zeta_rates", p=params, gains=glider.BacksteppingGains.default())
    return _ChainRates(params, depth_scale, smooth)


def _nominal_run(params, gains: RobustGains, steps: int, offset: np.ndarray):
    """The robust controller stepped by hand against the nominal RK4 plant (ideal actuators)."""
    u_copy = np.array([0.05, 0.005, 0.5])
    xc = glider.steady_state(params, u_copy).x
    x = xc + offset
    rk4 = function("glider_rk4", p=params, h=0.02)
    pose = function("glider_pose", p=params)
    rates = _zeta_rates(params, gains.depth_scale, gains.smooth)
    ctrl = glider.BacksteppingController(params, law="robust", robust_gains=gains)
    ctrl.reset()
    rows = []
    for _ in range(steps):
        ref = pose.evaluate(x=xc, u=u_copy)
        reference = ReferencePoint(ref["pose"], ref["pose_dot"], ref["pose_ddot"])
        d_hat = ctrl.memory[1:4].copy() if ctrl.memory[0] else np.zeros(3)
        out = ctrl.step(x, reference, 0.02)
        zeta_dot = rates.evaluate(x=x, u=out.u, pd=ref["pose"], dpd=ref["pose_dot"],
                                  ddpd=ref["pose_ddot"])["zeta_dot"]
        rows.append((out, zeta_dot, d_hat))
        ctrl.applied(out.u)
        x = rk4.evaluate(x=x, u=out.u)["x_next"]
        xc = rk4.evaluate(x=xc, u=u_copy)["x_next"]
    return rows


@pytest.mark.parametrize(("depth_scale", "smooth"), [(0.0, 0.0), (0.03, 0.0), (0.0, 1.0)])
def test_closed_loop_identity_on_the_nominal_plant(params, depth_scale, smooth):
    """The robust law solves zeta' = -k zeta - d_hat: at every sample of an unsaturated run on the
    nominal plant, the true d zeta/dt at the applied input (generated glider_zeta_rates, paper's
    look-behind and planar term: smooth = 0) equals it to 1e-9 relative; the estimate d_hat, which
    sees only the zero-order hold's discretisation, stays below 2 % of k zeta's scale. With depth
    first (depth_scale > 0, of the order of the start's depth offset so that the weight moves) or
    the packaged smooth target neighbourhood (smooth = 1; the run comes within eps of its target)
    the zeta-chain is another one, and the identity holds for it (its rates by automatic
    differentiation of derive.tracking in the CasADi virtual machine)."""
    gains = dataclasses.replace(RobustGains.default(), smooth=smooth, depth_scale=depth_scale)
    planar = (-0.06, 0.04) if smooth else (-0.4, 0.3)   # smooth: start within eps
    offset = np.array([*planar, 0.05, 0.02, 0.0, 0.1, 0, 0, 0, 0, 0, 0])
    rows = _nominal_run(params, gains, 500, offset)
    if smooth:
        assert min(out.errors[0] for out, _, _ in rows) < glider.BacksteppingGains.default().eps
    k = glider.BacksteppingGains.default()
    k2 = np.array([k.k1, k.k2, k.k3])
    worst, scale, d_max = 0.0, 0.0, 0.0
    for out, zeta_dot, d_hat in rows:
        assert not any(out.flags[n] for n in ("saturated_m0", "saturated_rp1", "saturated_delta"))
        target = -k2 * out.zeta - d_hat
        worst = max(worst, np.abs(zeta_dot - target).max() / max(np.abs(target).max(), 1e-9))
        scale = max(scale, np.abs(k2 * out.zeta).max())
        d_max = max(d_max, np.abs(d_hat).max())
    assert worst <= 1e-9, worst
    assert d_max <= 0.02 * scale, (d_max, scale)


@pytest.mark.parametrize("mismatch", [{"m3": 1.05}, {"m_w": 1.1}, {"C_M_a": 0.8}])
def test_the_estimator_removes_a_constant_disturbance(params, mismatch):
    """A plant whose pitch balance differs from the model's (Munk moment, bottom-heaviness, pitch
    stiffness): on the spiral the estimator drives zeta to zero (RMS after 150 s below 1e-3), so
    depth holds (below 5 % of the exact law's error) and the planar error at least halves (full
    state, ideal actuators)."""
    plant = params.replace(**{k: getattr(params, k) * f for k, f in mismatch.items()})
    exact = glider.simulate("spiral", "bc-exact", params=params, plant_params=plant)
    robust = glider.simulate("spiral", "bc-robust", params=params, plant_params=plant,
                             robust_gains=NO_FILTER)
    e, r = exact.metrics["rms_after"], robust.metrics["rms_after"]
    after = robust.t > 150
    assert np.sqrt(np.mean(robust.zeta[after] ** 2, axis=0)).max() < 1e-3
    assert r["z_e"] < 0.05 * e["z_e"], (r["z_e"], e["z_e"])
    assert r["rho_e"] < 0.5 * e["rho_e"], (r["rho_e"], e["rho_e"])


def test_the_filter_keeps_noise_out_of_the_inputs(params):
    """Through the observer with sensor noise: the robust law's tail moves at least 4x less
    (total variation per second) than the exact law's, and its planar error is no worse than
    1.2x."""
    exact = glider.simulate("spiral", "bc-exact+obs", params=params)
    robust = glider.simulate("spiral", "bc-robust+obs", params=params)
    tv_e = exact.metrics["total_variation_per_s"]["delta"]
    tv_r = robust.metrics["total_variation_per_s"]["delta"]
    assert tv_r * 4 <= tv_e, (tv_r, tv_e)
    assert robust.metrics["rms_after"]["rho_e"] <= 1.2 * exact.metrics["rms_after"]["rho_e"]


@pytest.mark.parametrize("scenario", SCENARIOS)
def test_the_inputs_move_at_most_5x_the_exact_law_with_full_state(params, scenario):
    """On the nominal plant through the observer with the default sensor noise, every input of
    the robust law moves (total variation per second) at most 5x as much as the exact law's with
    full state, the robust-tracking issue's bound, while its planar error stays within 1.2x plus
    5 mm (the observer's own floor: the sawtooth's 14 mm against the exact law's 9 mm with full
    state; the issue's 1.2x on nominal performance is measured with full state, another test)."""
    exact = glider.simulate(scenario, "bc-exact", params=params)
    robust = glider.simulate(scenario, "bc-robust+obs", params=params)
    for name in params.input_names:
        tv_e = exact.metrics["total_variation_per_s"][name]
        tv_r = robust.metrics["total_variation_per_s"][name]
        assert tv_r <= 5 * tv_e, (name, tv_r, tv_e)
    assert robust.metrics["rms_after"]["rho_e"] <= 1.2 * exact.metrics["rms_after"]["rho_e"] + 0.005


def test_the_filter_learns_the_model_error(params):
    """A plant with 20 % more drag and a 5 % heavier m3 than the model, gliding at its own steady
    state with the input held: the filter's prediction (the nominal model) is wrong every period.
    Without the bias estimate (k_bias = 0) the seen state (depth, angles, velocities, rates) stays
    off the true one by the model's error times the time constants, 3 cm in depth; with it the seen
    state converges onto the true one (the last 20 s of 300 s: at least 20x closer; the slowest
    mode, through the model's own dynamics, decays in about a minute)."""
    plant = params.replace(C_D0=params.C_D0 * 1.2, m3=params.m3 * 1.05)
    u = np.array([0.05, 0.005, 0.0])
    x = glider.steady_state(plant, u).x
    step = function("glider_rk4", p=plant)
    dt, periods = 0.02, 15000
    errors = {}
    for k_bias in (0.0, 0.25):
        law = glider.BacksteppingController(params, law="robust", robust_gains={"k_bias": k_bias})
        law.reset()
        xk, worst = x.copy(), 0.0
        for k in range(periods):
            ref = ReferencePoint(np.r_[xk[0:3], xk[4]], np.zeros(4), np.zeros(4))
            seen = law.step(xk, ref, dt).seen
            law.applied(u)
            if k >= periods - 1000:
                worst = max(worst, float(np.max(np.abs(seen[2:] - xk[2:]))))
            xk = np.asarray(step.evaluate(x=xk, u=u, h=dt)["x_next"]).ravel()
        errors[k_bias] = worst
    assert errors[0.0] > 0.02, errors                 # the model error is visible without it
    assert errors[0.25] * 20 < errors[0.0], errors


def test_the_bias_estimate_off_is_off_whatever_the_memory(params):
    """k_bias = 0 zeroes a bias estimate the memory holds (it is not carried into the prediction),
    k_bias above 1 (outside the filter's stable range) is refused."""
    x = glider.steady_state(params, [0.05, 0.005, 0.0]).x
    names = vector("robust_state")
    memory = np.zeros(len(names))
    memory[names.index("started")] = 1.0
    memory[[names.index(f"{n}_pred") for n in ("x", "y", "z", "phi", "theta", "psi", "v1", "v2", "v3",
                                               "w1", "w2", "w3")]] = x
    bias = [names.index(n) for n in names if n.endswith("_bias")]
    memory[bias] = 1e-3
    update = function("glider_robust_update", p=params)
    nexts = {}
    for k_bias in (0.0, 0.25):
        g = dataclasses.replace(RobustGains.default(), k_bias=k_bias)
        nexts[k_bias] = update.evaluate(robust_state=memory, x_seen=x, zeta=np.zeros(3), F=np.zeros((3, 5)),
                                        u=np.array([0.05, 0.005, 0.0]), robust_gains=g,
                                        dt=0.02)["robust_state_next"]
    assert np.all(nexts[0.0][bias] == 0)
    assert np.all(np.abs(nexts[0.25][bias] - 1e-3) < 1e-4)        # on: kept and corrected slightly
    with pytest.raises(glider.GainError, match="k_bias"):
        glider.BacksteppingController(params, law="robust", robust_gains={"k_bias": 1.5})


def test_the_smooth_look_behind_is_continuous_through_eps(params):
    """psi_e on either side of rho_e = eps: the paper's switch jumps, the smooth weight does not."""
    x = glider.steady_state(params, [0.05, 0.005, 0.5]).x
    eps = glider.BacksteppingGains.default().eps
    law = function("glider_controller_robust", p=params, gains=glider.BacksteppingGains.default())
    jumps = {}
    for smooth in (0.0, 1.0):
        psi = []
        for rho in (eps * (1 - 1e-6), eps * (1 + 1e-6)):
            bearing = x[5] + 2.0                              # target well off the heading
            pd = np.array([x[0] + rho * math.cos(bearing), x[1] + rho * math.sin(bearing), x[2], x[4]])
            out = law.evaluate(x=x, pd=pd, dpd=np.zeros(4), ddpd=np.zeros(4), dt=0.02,
                               robust_gains=dataclasses.replace(RobustGains.off(), smooth=smooth),
                               robust_state=np.zeros(len(vector("robust_state"))))
            psi.append(out["errors"][1])
        jumps[smooth] = abs(psi[1] - psi[0])
    assert jumps[0.0] > 0.1 and jumps[1.0] < 1e-4, jumps


def test_the_along_track_planar_term_is_smooth_through_the_target(params):
    """The robot on its target (planar error exactly 0, and 1 micron ahead or behind it, the
    target moving 1 mm/s across the track): with the paper's ``rho_e cos psi_e`` (``smooth = 0``)
    the movable mass's command is -3.7 m at e = 0 and 2.2 / 2.1 mm either side (the cone of
    ``|e|``, twice differentiated); with the robust law's ``e . h`` (``smooth = 1``) it is the
    same to 1e-7 m on all three, and xi changes sign with the side."""
    x = glider.steady_state(params, [0.05, 0.005, 0.5]).x
    law = function("glider_controller_robust", p=params, gains=glider.BacksteppingGains.default())
    c, s = math.cos(x[5]), math.sin(x[5])
    v = _rz(x[5]) @ _ry(x[4]) @ _rx(x[3]) @ x[6:9]
    dpd = np.array([v[0] - 1e-3 * s, v[1] + 1e-3 * c, v[2], 0.0])
    rp1, xi = {}, {}
    for smooth in (0.0, 1.0):
        outs = [law.evaluate(x=x, pd=np.array([x[0] + d * c, x[1] + d * s, x[2], x[4]]), dpd=dpd,
                             ddpd=np.zeros(4), dt=0.02, robust_state=np.zeros(len(vector("robust_state"))),
                             robust_gains=dataclasses.replace(RobustGains.off(), smooth=smooth))
                for d in (0.0, 1e-6, -1e-6)]
        assert all(np.all(np.isfinite(o["u_raw"])) for o in outs)
        rp1[smooth] = np.array([o["u_raw"][1] for o in outs])
        xi[smooth] = np.array([o["errors"][4] for o in outs])
    assert np.ptp(rp1[1.0]) < 1e-7, rp1
    assert np.ptp(rp1[0.0]) > 1e-3 and abs(rp1[0.0][0]) > 0.1, rp1
    assert xi[1.0][1] * xi[1.0][2] < 0 and xi[0.0][1] == xi[0.0][2], xi


def _campaign_case(params, index):
    """One case of the robust campaign (docs/robust_campaign.toml), drawn here with its seed."""
    rng = np.random.default_rng(np.random.SeedSequence([11, index]))
    names = ("m1", "m2", "m3", "mbar", "m_w", "J1", "J2", "J3", "C_D0", "C_D_a", "C_D_d", "C_L0",
             "C_L_a", "C_FS_b", "C_FS_d", "C_M_a", "C_MR_b", "C_MY_b", "C_MY_d", "K_q1", "K_q2",
             "K_q3")
    factors = {n: math.exp(0.1 * rng.standard_normal()) for n in names}
    values = {n: getattr(params, n) * f for n, f in factors.items()}
    values["m_rb"] = params.m_rb * factors["m1"]
    speed, heading = rng.uniform(0, 0.05), rng.uniform(0, 2 * math.pi)
    offset = np.zeros(12)
    offset[[0, 1, 2, 5]] = rng.standard_normal(4) * [0.5, 0.5, 0.2, 0.3]
    return (params.replace(**values), (speed * math.cos(heading), speed * math.sin(heading), 0.0),
            offset, int(rng.integers(1 << 30)))


def _small_campaign(params, loops, identify=False, runs=16):
    """``runs`` spiral runs in the campaign's conditions per loop: (median planar RMS, median depth
    RMS after 150 s, median tail TV per second). With ``identify`` each case's plant flies the
    identification manoeuvre first (its own sensor noise, the campaign's actuators and the case's
    current) and the robust law tracks the fitted vehicle's pitch ratio, as the campaign's
    ``[identify]`` does."""
    from glider.identify import identified_ratio

    copy = Actuators.of(params).slower(0.5)
    scen = glider.scenario.load_scenario("spiral")
    x_copy = glider.reference.copy_start(params, tuple(scen.inputs_at(np.array([0.0]))[0]))
    cases = [_campaign_case(params, i) for i in range(runs)]
    ratios = [0.0] * runs
    if identify:
        ratios = [identified_ratio(plant, params, scen, 0.1, SensorModel.default(seed=seed + 1),
                                   Actuators.of(params), glider.field.Current(uniform=current))[0]
                  for plant, current, _, seed in cases]
    stats = {}
    for loop in loops:
        planar, depth, tv = [], [], []
        for (plant, current, offset, seed), ratio in zip(cases, ratios, strict=True):
            gains = {"pitch_ratio": ratio} if loop.startswith("bc-robust") and ratio else None
            r = glider.simulate(scen, loop, params=params, plant_params=plant, current=current,
                                actuators="vehicle", copy_actuators=copy,
                                start=x_copy + scen.start_offset + offset,
                                sensors=SensorModel.default(seed=seed), robust_gains=gains)
            assert r.status == "ok"
            comps = error_components(r)[r.t > 150]
            planar.append(np.sqrt(np.mean(comps[:, 4] ** 2)))
            depth.append(np.sqrt(np.mean(comps[:, 2] ** 2)))
            tv.append(r.metrics["total_variation_per_s"]["delta"])
        stats[loop] = (np.median(planar), np.median(depth), np.median(tv))
    return stats, ratios


def test_a_small_seeded_campaign_ranks_the_robust_law_first_on_the_spiral(params):
    """16 spiral runs in the campaign's conditions (10 % log-normal plant, a random 0-5 cm/s
    current, the vehicle's actuators with the copy at half their rates, the observer with sensor
    noise, random start offsets): the robust law's median planar and depth RMS after 150 s beat
    the exact law's and both PIDs', and its tail's median total variation is at least 4x lower
    than the exact law's."""
    stats, _ = _small_campaign(params, ("bc-robust+obs", "bc-exact+obs", "pid-paper+obs", "pid-retuned+obs"))
    robust = stats.pop("bc-robust+obs")
    for loop, other in stats.items():
        assert robust[0] < other[0] and robust[1] < other[1], (loop, robust, other)
    assert robust[2] * 4 <= stats["bc-exact+obs"][2], (robust, stats["bc-exact+obs"])


def test_the_campaigns_identification_keeps_the_ranking_and_shortens_the_lag(params):
    """The same 16 runs as the campaign flies them ([identify]: the manoeuvre first, the pitch
    reference's ratio from the fitted vehicle, held at 0 within two of its noise spreads): every
    case identified, most with a ratio (11 of 16 at these seeds), the robust law still ahead of
    the exact law and both PIDs, and its median planar error below the copy's pitch's (the
    spiral's lag is the pitch the mismatched plant needs; docs/robust.md, section 11)."""
    loops = ("bc-robust+obs", "bc-exact+obs", "pid-paper+obs", "pid-retuned+obs")
    stats, ratios = _small_campaign(params, loops, identify=True)
    assert all(math.isfinite(r) for r in ratios) and sum(r != 0 for r in ratios) >= 10, ratios
    copys, _ = _small_campaign(params, loops[:1])
    robust = stats.pop("bc-robust+obs")
    for loop, other in stats.items():
        assert robust[0] < other[0] and robust[1] < other[1], (loop, robust, other)
    assert robust[0] < copys["bc-robust+obs"][0], (robust, copys)


def test_depth_first_ends_the_sawtooth_limit_cycle_with_the_vehicle_pump(params):
    """The nominal plant in still water with full state, the vehicle's actuators (a 5 g/s pump)
    and the copy at half their rates, from the sawtooth's start offset: with the hybrid error's
    planar term at full weight the law flattens the glide to catch up, its buoyancy saturates and
    it settles into a limit cycle a leg out of phase (metres of depth RMS after 150 s); with depth
    first (depth_scale = 0.05 m) the same law tracks to centimetres."""
    copy = Actuators.of(params).slower(0.5)
    runs = {ds: glider.simulate("sawtooth", "bc-robust", params=params, actuators="vehicle",
                                copy_actuators=copy,
                                robust_gains={"depth_scale": ds, "m0_band": 0.0}).metrics["rms_after"]
            for ds in (0.0, 0.05)}
    assert RobustGains.default().depth_scale == 0.05                  # the packaged setting
    assert runs[0.0]["z_e"] > 1.0 and runs[0.0]["rho_e"] > 5.0, runs[0.0]
    assert runs[0.05]["z_e"] < 0.01 and runs[0.05]["rho_e"] < 0.05, runs[0.05]


def _started_memory(x: np.ndarray, shed: float, started: float = 1.0, ratio: float = 0.0,
                    ref_last: float = 0.0) -> np.ndarray:
    """The robust law's memory (package form) with the prediction at ``x``, the governor's
    shed fraction ``shed``, the band's trim ratio ``ratio`` and the reference's buoyancy last
    period ``ref_last``, the estimator at zero."""
    names = vector("robust_state")
    memory = np.zeros(len(names))
    memory[names.index("started")] = started
    start = names.index("x_pred")
    memory[start:start + 12] = x
    memory[names.index("m0_shed")] = shed
    memory[names.index("m0_ratio")] = ratio
    memory[names.index("m0_ref_last")] = ref_last
    return memory


def test_the_buoyancy_governor_sheds_and_restores(params):
    """glider_robust_update's governor, one period at a time: with the movable mass at its upper
    limit and m0 heavy (a dive that cannot pitch down further) the shed fraction grows by
    dt * m0_shed; with the mass off its limit, or pushing against m0, it shrinks by
    dt * m0_restore; it stays within [0, 1 - m0_floor]; m0_shed = m0_restore = 0 leave it at 0."""
    gains = dataclasses.replace(RobustGains.default(), m0_shed=0.1, m0_restore=0.02, m0_floor=0.3)
    update = function("glider_robust_update", robust_gains=gains, p=params)
    names = vector("robust_state")
    lo, hi = params.limits.lower, params.limits.upper
    x = glider.steady_state(params, [0.05, 0.005, 0.0]).x

    def shed_after(shed: float, u, g=gains) -> float:
        memory = _started_memory(x, shed)
        fn = update if g is gains else function("glider_robust_update", robust_gains=g, p=params)
        out = fn.evaluate(robust_state=memory, x_seen=x, zeta=np.zeros(3), F=np.zeros((3, 5)),
                          u=np.asarray(u, float), dt=0.5)["robust_state_next"]
        return float(out[names.index("m0_shed")])

    assert shed_after(0.2, [0.05, hi[1], 0.0]) == pytest.approx(0.25, abs=1e-12)    # dive, mass at limit
    assert shed_after(0.2, [-0.05, lo[1], 0.0]) == pytest.approx(0.25, abs=1e-12)   # climb, mass at limit
    assert shed_after(0.2, [0.05, 0.5 * hi[1], 0.0]) == pytest.approx(0.19, abs=1e-12)  # mass free
    assert shed_after(0.2, [-0.05, hi[1], 0.0]) == pytest.approx(0.19, abs=1e-12)  # pushing against
    assert shed_after(0.69, [0.05, hi[1], 0.0]) == pytest.approx(0.7, abs=1e-12)   # the floor
    assert shed_after(0.005, [0.05, 0.0, 0.0]) == 0.0
    off = dataclasses.replace(gains, m0_shed=0.0, m0_restore=0.0)
    assert shed_after(0.0, [0.05, hi[1], 0.0], off) == 0.0


def test_the_buoyancy_governor_leaves_the_wrong_branch(params):
    """A plant with 8 % more m3 than modelled (m3 - m1, the Munk moment's factor, about 21 %
    larger) on the spiral, full state, the vehicle's actuators with the copy at half their rates:
    without the governor the robust law ends with m0 and the movable mass at their limits most of
    the time, the pitch too flat and depth lost by metres (4 m RMS after 150 s); with it (the
    packaged settings) m0 is shed until the mass regains the pitch, and depth holds to decimetres
    (0.3 m), the planar error lower too. Both without the buoyancy band: with it (0.02 kg around
    its learned trim), m0 never reaches the branch (at most 0.076 kg on this 0.05 kg spiral) and
    depth holds without the governor as well (5e-6 m)."""
    copy = Actuators.of(params).slower(0.5)
    plant = params.replace(m3=params.m3 * 1.08)
    runs = {shed: glider.simulate("spiral", "bc-robust", params=params, plant_params=plant,
                                  actuators="vehicle", copy_actuators=copy,
                                  robust_gains={"m0_shed": shed, "m0_band": 0.0})
            for shed in (0.0, RobustGains.default().m0_shed)}
    off, on = runs.values()
    banded = glider.simulate("spiral", "bc-robust", params=params, plant_params=plant,
                             actuators="vehicle", copy_actuators=copy, robust_gains={"m0_shed": 0.0})
    assert banded.metrics["rms_after"]["z_e"] < 0.01, banded.metrics["rms_after"]
    assert off.metrics["rms_after"]["z_e"] > 3.0, off.metrics["rms_after"]
    assert off.metrics["saturated_fraction"]["m0"] > 0.9, off.metrics["saturated_fraction"]
    assert off.metrics["saturated_fraction"]["rp1"] > 0.5, off.metrics["saturated_fraction"]
    assert on.metrics["rms_after"]["z_e"] < 0.1 * off.metrics["rms_after"]["z_e"], on.metrics["rms_after"]
    assert on.metrics["rms_after"]["rho_e"] < off.metrics["rms_after"]["rho_e"]


def test_the_governor_clips_m0_and_meets_a_bad_memory_with_the_safe_input(params):
    """glider_controller_robust with a started memory whose shed fraction is s: a command that
    asks for more buoyancy than (1 - s) of the limit is clipped there and flagged saturated; a
    memory that has not started, or the governor switched off (m0_shed = 0), ignores s; s out of
    [0, 1 - m0_floor] is clamped into it; a non-finite s gives the safe input, flagged non-finite."""
    x = glider.steady_state(params, [0.05, 0.005, 0.0]).x
    pd = np.array([x[0] + 1.0, x[1], x[2] + 1.0, x[4]])   # far below: the law asks for full buoyancy
    flags = vector("flags")
    upper = params.limits.upper[0]

    def command(shed: float, started: float = 1.0, **gains):
        g = dataclasses.replace(RobustGains.default(), **NO_FILTER, **gains)
        law = function("glider_controller_robust", p=params, gains=glider.BacksteppingGains.default(),
                       robust_gains=g)
        memory = _started_memory(x, shed, started)
        out = law.evaluate(x=x, pd=pd, dpd=np.zeros(4), ddpd=np.zeros(4), robust_state=memory, dt=0.02,
                           u_ref=np.full(3, math.nan))             # no reference input: no band
        return out["u"], dict(zip(flags, out["flags"], strict=True))

    u, f = command(0.0)
    assert u[0] == upper and f["saturated_m0"]                         # the full limit asked for
    u, f = command(0.4)
    assert u[0] == pytest.approx(0.6 * upper, rel=1e-12) and f["saturated_m0"]
    assert command(0.4, started=0.0)[0][0] == upper                     # a fresh memory: no shed
    assert command(0.4, m0_shed=0.0)[0][0] == upper                     # governor off: no shed
    assert command(5.0)[0][0] == pytest.approx(RobustGains.default().m0_floor * upper, rel=1e-12)
    assert command(-1.0)[0][0] == upper
    u, f = command(math.nan)
    assert f["non_finite"] and np.array_equal(u, np.clip(0.0, params.limits.lower, params.limits.upper))


def test_the_buoyancy_band_keeps_m0_near_the_reference_input(params):
    """glider_controller_robust asked for full buoyancy (target far below): with the band on, m0
    stays within m0_band of the reference's m0 and is flagged saturated; the governor's limits
    still bound it (the nearer limit holds where band and limits do not overlap); without a
    reference input (NaN) or with m0_band = 0 the limit is the vehicle's; delta is not touched,
    nor rp1 without the saturation-aware priority (with it, rp1 is re-solved for the clipped m0:
    the test of that priority)."""
    x = glider.steady_state(params, [0.05, 0.005, 0.0]).x
    pd = np.array([x[0] + 1.0, x[1], x[2] + 1.0, x[4]])
    flags = vector("flags")
    lower, upper = params.limits.lower[0], params.limits.upper[0]

    def command(u_ref0: float, shed: float = 0.0, **gains):
        g = dataclasses.replace(RobustGains.default(), **NO_FILTER, **gains)
        steady = u_ref0 if math.isfinite(u_ref0) else 0.0       # a steady reference: no lead
        law = function("glider_controller_robust", p=params, gains=glider.BacksteppingGains.default(),
                       robust_gains=g)
        out = law.evaluate(x=x, pd=pd, dpd=np.zeros(4), ddpd=np.zeros(4), dt=0.02,
                           robust_state=_started_memory(x, shed, ref_last=steady),
                           u_ref=np.array([u_ref0, 0.005, 0.0]))
        return out["u"], dict(zip(flags, out["flags"], strict=True))

    free, _ = command(math.nan)
    assert free[0] == upper
    u, f = command(0.02, m0_band=0.03)
    assert u[0] == pytest.approx(0.05, rel=1e-12) and f["saturated_m0"]
    assert u[2] == free[2] and u[1] != free[1]                 # resolve 1: the tail is the joint one
    alone, _ = command(0.02, m0_band=0.03, resolve=0.0)
    assert alone[0] == u[0] and np.array_equal(alone[1:], command(math.nan, resolve=0.0)[0][1:])
    assert command(-0.09, m0_band=0.03)[0][0] == pytest.approx(-0.06, rel=1e-12)
    assert command(0.02, m0_band=0.0)[0][0] == upper                  # band off
    assert command(0.2, m0_band=0.05)[0][0] == upper                  # band above the limits
    assert command(-0.3, m0_band=0.05)[0][0] == lower                 # band below: the lower limit
    assert command(0.09, shed=0.4, m0_band=0.05)[0][0] == pytest.approx(0.6 * upper, rel=1e-12)


def test_the_buoyancy_band_halves_the_sawtooth_pump_loss(params):
    """The nominal plant in still water with full state, the vehicle's actuators and the copy at
    half their rates (the depth-first test's run, depth first off): without the band the law holds
    its buoyancy at the limit after the start, turns a whole pump stroke late at every reversal and stalls
    (nose one way, buoyancy the other); with the band (m0 within 0.02 kg of the copy's) its
    buoyancy turns with the copy's, and the errors after 150 s fall to less than half (measured:
    planar 14.6 -> 5.9 m, depth 2.04 -> 0.66 m centred on the copy's buoyancy); the learned trim
    lowers both further (0.91 m, 0.47 m), and the centre run ahead along the copy's ramp (the
    packaged band) further still (0.095 m, 1.7 cm)."""
    copy = Actuators.of(params).slower(0.5)
    g0 = RobustGains.default()
    assert (g0.m0_band, g0.tau_trim, g0.m0_lead) == (0.02, 50.0, 3.5)
    variants = {"off": {"m0_band": 0.0}, "centred": {"tau_trim": 0.0, "m0_lead": 0.0},
                "learned": {"m0_lead": 0.0}, "packaged": {}}
    runs = {k: glider.simulate("sawtooth", "bc-robust", params=params, actuators="vehicle",
                               copy_actuators=copy,
                               robust_gains={**g, "depth_scale": 0.0}).metrics["rms_after"]
            for k, g in variants.items()}
    for k in ("centred", "learned", "packaged"):
        assert runs[k]["rho_e"] < 0.5 * runs["off"]["rho_e"], runs
        assert runs[k]["z_e"] < 0.5 * runs["off"]["z_e"], runs
    for better, worse in (("learned", "centred"), ("packaged", "learned")):
        assert runs[better]["rho_e"] < runs[worse]["rho_e"], runs
        assert runs[better]["z_e"] < runs[worse]["z_e"], runs


def test_the_band_centre_learns_the_plants_trim(params):
    """glider_robust_update's trim ratio r, one period at a time: it moves toward the applied m0
    over the reference's, minus 1, with a = dt / (tau_trim + dt); it is held while the reference's
    buoyancy is below a quarter of m0's limit (a reversal), not known (NaN), or the learning or the
    band is off; it stays within [-0.5, 1]."""
    gains = dataclasses.replace(RobustGains.default(), tau_trim=10.0)
    names = vector("robust_state")
    x = glider.steady_state(params, [0.05, 0.005, 0.0]).x
    quarter = 0.25 * params.limits.upper[0]

    def ratio_after(r: float, m0: float, m0_ref: float, g=gains, dt: float = 0.5) -> float:
        update = function("glider_robust_update", robust_gains=g, p=params)
        out = update.evaluate(robust_state=_started_memory(x, 0.0, ratio=r), x_seen=x, zeta=np.zeros(3),
                              F=np.zeros((3, 5)), u=np.array([m0, 0.005, 0.0]),
                              u_ref=np.array([m0_ref, 0.005, 0.0]), dt=dt)["robust_state_next"]
        return float(out[names.index("m0_ratio")])

    a = 0.5 / 10.5
    assert ratio_after(0.1, 0.075, 0.05) == pytest.approx(0.1 + a * (0.5 - 0.1), abs=1e-12)
    assert ratio_after(0.1, -0.06, -0.04) == pytest.approx(0.1 + a * (0.5 - 0.1), abs=1e-12)  # a climb
    assert ratio_after(0.3, 0.03, 0.05) == pytest.approx(0.3 + a * (-0.4 - 0.3), abs=1e-12)  # lighter
    assert ratio_after(0.3, 0.09, 0.99 * quarter) == 0.3                       # a reversal: held
    assert ratio_after(0.3, 0.09, math.nan) == 0.3                             # not known: held
    assert ratio_after(0.3, 0.09, 0.05, dataclasses.replace(gains, tau_trim=0.0)) == 0.0  # off: 0
    assert ratio_after(0.3, 0.09, 0.05, dataclasses.replace(gains, m0_band=0.0)) == 0.3   # no band
    assert ratio_after(0.95, 0.1, quarter, dt=50.0) == 1.0                     # at most 1
    assert ratio_after(-0.45, 0.0, 0.05, dt=50.0) == -0.5                      # at least -0.5
    assert ratio_after(1.4, 0.05, 0.05, dt=1e-9) == pytest.approx(1.0, abs=1e-9)  # memory clamped
    # a non-finite applied m0 is not clamped into a finite ratio: the whole memory restarts
    assert ratio_after(0.3, 0.09, 0.05) != 0.0 and ratio_after(0.3, math.nan, 0.05) == 0.0
    memory = function("glider_robust_update", robust_gains=gains, p=params).evaluate(
        robust_state=_started_memory(x, 0.0, ratio=0.3), x_seen=x, zeta=np.zeros(3), F=np.zeros((3, 5)),
        u=np.array([math.nan, 0.005, 0.0]), u_ref=np.array([0.05, 0.005, 0.0]), dt=0.5)["robust_state_next"]
    assert not np.any(memory)


def test_the_band_is_centred_on_the_learned_trim(params):
    """glider_controller_robust asked for full buoyancy: with a learned ratio r the band's centre
    is the reference's m0 times 1 + r (r clamped to [-0.5, 1]); a memory that has not started, or
    tau_trim = 0, centres it on the reference's m0."""
    x = glider.steady_state(params, [0.05, 0.005, 0.0]).x
    pd = np.array([x[0] + 1.0, x[1], x[2] + 1.0, x[4]])

    def m0(ratio: float, started: float = 1.0, **gains) -> float:
        g = dataclasses.replace(RobustGains.default(), **NO_FILTER, m0_band=0.015, **gains)
        law = function("glider_controller_robust", p=params, gains=glider.BacksteppingGains.default(),
                       robust_gains=g)
        out = law.evaluate(x=x, pd=pd, dpd=np.zeros(4), ddpd=np.zeros(4), dt=0.02,
                           robust_state=_started_memory(x, 0.0, started, ratio, ref_last=0.04),
                           u_ref=np.array([0.04, 0.005, 0.0]))
        return float(out["u"][0])

    assert m0(0.5) == pytest.approx(0.04 * 1.5 + 0.015, rel=1e-12)
    assert m0(0.0) == pytest.approx(0.055, rel=1e-12)
    assert m0(3.0) == pytest.approx(0.04 * 2 + 0.015, rel=1e-12)                  # r at most 1
    assert m0(-0.9) == pytest.approx(0.04 * 0.5 + 0.015, rel=1e-12)                # r at least -0.5
    assert m0(0.5, started=0.0) == pytest.approx(0.055, rel=1e-12)
    assert m0(0.5, tau_trim=0.0) == pytest.approx(0.055, rel=1e-12)


def test_the_band_runs_ahead_along_the_reference_ramp(params):
    """glider_controller_robust asked for full buoyancy while the reference's buoyancy ramps
    (0.04 kg now, ``last`` a period before): the band's centre is ``(m0_ref + m0_lead (m0_ref -
    last) / dt) (1 + r)``, the lead within +-m0_band; no lead on a steady reference, before the
    memory has started, with ``m0_lead = 0``; glider_robust_update keeps the reference's buoyancy
    for the next period, and holds the last one where it is not known (NaN)."""
    x = glider.steady_state(params, [0.05, 0.005, 0.0]).x
    pd = np.array([x[0] + 1.0, x[1], x[2] + 1.0, x[4]])
    dt, band = 0.02, 0.015

    def m0(last: float, ratio: float = 0.0, started: float = 1.0, ask: float = 1.0, **gains) -> float:
        g = dataclasses.replace(RobustGains.default(), **NO_FILTER,
                                **{"m0_band": band, "m0_lead": 3.5, **gains})
        law = function("glider_controller_robust", p=params, gains=glider.BacksteppingGains.default(),
                       robust_gains=g)
        target = pd if ask > 0 else np.array([x[0] + 1.0, x[1], x[2] - 1.0, x[4]])
        out = law.evaluate(x=x, pd=target, dpd=np.zeros(4), ddpd=np.zeros(4), dt=dt,
                           robust_state=_started_memory(x, 0.0, started, ratio, ref_last=last),
                           u_ref=np.array([0.04, 0.005, 0.0]))
        return float(out["u"][0])

    rate = 0.0025                                   # kg/s: the copy's pump at half the vehicle's
    lead = 3.5 * rate
    assert m0(0.04) == pytest.approx(0.04 + band, rel=1e-12)                       # steady: none
    assert m0(0.04 - rate * dt) == pytest.approx(0.04 + lead + band, rel=1e-9)     # filling: ahead
    assert m0(0.04 + rate * dt) == pytest.approx(0.04 - lead + band, rel=1e-9)     # emptying
    assert m0(0.04 - rate * dt, ratio=0.5) == pytest.approx(1.5 * (0.04 + lead) + band, rel=1e-9)
    assert m0(0.0) == pytest.approx(0.04 + 2 * band, rel=1e-12)                     # a step: one band
    assert m0(0.08) == pytest.approx(0.04, rel=1e-12)
    assert m0(0.0, started=0.0) == pytest.approx(0.04 + band, rel=1e-12)           # not started
    assert m0(0.0, m0_lead=0.0) == pytest.approx(0.04 + band, rel=1e-12)           # off
    assert m0(0.04 - rate * dt, ask=-1.0) == pytest.approx(0.04 + lead - band, rel=1e-9)  # the low edge

    names = vector("robust_state")
    update = function("glider_robust_update", robust_gains=RobustGains.default(), p=params)

    def kept(m0_ref: float) -> float:
        out = update.evaluate(robust_state=_started_memory(x, 0.0, ref_last=0.03), x_seen=x,
                              zeta=np.zeros(3), F=np.zeros((3, 5)), u=np.array([0.05, 0.005, 0.0]),
                              u_ref=np.array([m0_ref, 0.005, 0.0]), dt=dt)["robust_state_next"]
        return float(out[names.index("m0_ref_last")])

    assert kept(0.045) == 0.045 and kept(-0.02) == -0.02
    assert kept(math.nan) == 0.03                                                   # held


def test_saturation_aware_priority_re_solves_the_other_input(params):
    """glider_controller_robust with ``resolve = 1``: where the band clips m0, rp1 solves the
    hybrid error's row of the zeta-chain with the clipped m0 (the joint solution, clipped alone as
    with ``resolve = 0``, does not); where rp1 and delta are clipped and m0 is free, m0 solves the
    depth row with the clipped rp1 and delta (this model's depth row has no rp1 term, so it is the
    clipped delta that moves it). With ``resolve = 2`` delta then solves the turn row with the
    clipped m0 and rp1 (with 1 it does not); where nothing clips, the three settings agree bitwise.
    The saturation flags name the inputs that were clipped."""
    from glider.params import Limits

    x = glider.steady_state(params, [0.05, 0.005, 0.4]).x            # a steady spiral
    k = glider.BacksteppingGains.default()
    k_second = np.array([k.k1, k.k2, k.k3])
    lower, upper = params.limits.lower, params.limits.upper

    def step(target, resolve: float, vehicle=params, state=x, **gains):
        g = dataclasses.replace(RobustGains.default(), **NO_FILTER, resolve=resolve, **gains)
        law = function("glider_controller_robust", p=vehicle, gains=k, robust_gains=g)
        return law.evaluate(x=state, pd=target, dpd=np.zeros(4), ddpd=np.zeros(4), dt=0.02,
                            robust_state=_started_memory(state, 0.0, ref_last=0.04),
                            u_ref=np.array([0.04, 0.005, 0.0]))

    def residual(out, row: int) -> float:
        f, u = out["F"], out["u"]
        gamma = -f[row, 4] - k_second[row] * out["zeta"][row]
        return float(f[row, :4] @ np.r_[u[0], u[1], u[2], u[2] ** 2] - gamma) / abs(gamma)

    # asked to sink deeper: the joint solution wants more buoyancy than the band allows
    deeper = np.array([x[0] + 1.0, x[1], x[2] + 0.5, x[4]])
    on, off = step(deeper, 1.0), step(deeper, 0.0)
    edge = on["u"][0]
    assert on["u_raw"][0] > edge and off["u"][0] == edge and on["flags"][0] == off["flags"][0] == 1
    assert off["u"][1] == off["u_raw"][1] and on["u"][1] != on["u_raw"][1]
    assert lower[1] < on["u"][1] < upper[1] and on["flags"][1] == 0
    assert abs(residual(on, 2)) < 1e-9 and abs(residual(off, 2)) > 1e-4

    # the same from beside the track and turned away from it, where the turn row has an m0 term
    # (the line of sight turns with the speed m0 gives): the tail re-solved at 2 holds that row
    # exactly with the clipped m0, at 1 it does not
    aside = x + np.r_[0.0, 0.5, 0.0, 0.0, 0.0, 0.2, np.zeros(6)]
    one, two = step(deeper, 1.0, state=aside), step(deeper, 2.0, state=aside)
    assert one["flags"][0] == two["flags"][0] == 1 and abs(two["F"][1, 0]) > 1e-3
    assert two["u"][0] == one["u"][0] and lower[2] < two["u"][2] < upper[2] and not two["flags"][2]
    assert abs(residual(two, 1)) < 1e-9 and abs(residual(one, 1)) > 1e-4
    assert abs(residual(one, 2)) < 1e-9
    # the coupling left with m0 clipped (docs/robust.md, section 7): rp1 solved row 3 with the
    # joint tail, which the re-solve then moved
    assert two["u"][1] == one["u"][1]
    d1, d2, f3 = one["u"][2], two["u"][2], two["F"][2]
    gamma3 = -f3[4] - k_second[2] * two["zeta"][2]
    moved = (f3[2] * (d2 - d1) + f3[3] * (d2**2 - d1**2)) / abs(gamma3)
    assert abs(moved) > 1e-6 and residual(two, 2) == pytest.approx(moved, rel=1e-6, abs=1e-12)

    # a tail limited to +-0.3 rad, asked to turn hard and pitch down: rp1 and delta clipped
    tight = dataclasses.replace(params, limits=Limits(params.limits.names,
                                                      (*params.limits.bounds[:2], (-0.3, 0.3))))
    turn = np.array([x[0] + 0.5, x[1] - 3.0, x[2] + 0.1, x[4] - 1.0])
    on, off = step(turn, 1.0, tight, m0_band=0.0), step(turn, 0.0, tight, m0_band=0.0)
    assert on["u"][1] == pytest.approx(upper[1]) and on["u"][2] == pytest.approx(0.3)
    assert list(on["flags"][:3]) == [0, 1, 1] and on["F"][0, 1] == 0
    assert lower[0] < on["u"][0] < upper[0] and off["u"][0] == off["u_raw"][0] != on["u"][0]
    assert abs(residual(on, 0)) < 1e-9 and abs(residual(off, 0)) > 1e-2

    # nothing clipped: the same command
    near = np.array([x[0] + 0.5, x[1] + 3.0, x[2] + 0.15, x[4] + 1.0])
    on, off = step(near, 1.0, m0_band=0.0), step(near, 0.0, m0_band=0.0)
    assert not on["flags"][:3].any()
    np.testing.assert_array_equal(on["u"], off["u"])
    np.testing.assert_array_equal(step(near, 2.0, m0_band=0.0)["u"], off["u"])


def test_the_robust_law_refuses_a_period_it_cannot_predict_over(params, tmp_path):
    """The robust law's period is at most MAX_ROBUST_DT (its filter's one RK4 step of the vehicle;
    at 1 s the state it sees left the finite numbers within a few periods, while its commands,
    clipped, looked sane) and short enough for the estimator's Euler step (w_d dt < 2): a longer one
    is an ArgumentError naming dt from the controller, simulate, the export and a mission file; the
    static laws check a dt given to them; an applied input outside the limits is refused."""
    from glider.control import MAX_ROBUST_DT
    from glider.export import export_c
    from glider.mission import load_mission

    s = glider.steady_state(params, [0.05, 0.005, 0.0])
    xd = glider.Model(params).rhs(s.x, s.u)
    ref = ReferencePoint.of(np.r_[s.x[:3], s.x[4]], np.r_[xd[:3], xd[4]], np.zeros(4), u=s.u)
    x = s.x.copy()
    x[0] += 2.0
    x[2] += 0.5
    ok = glider.BacksteppingController(params, law="robust")
    for _ in range(50):
        assert np.all(np.abs(ok.step(x, ref, MAX_ROBUST_DT).seen) < 10)
    for dt, match in ((1.0, "dt = 1 s is longer than the robust law's longest control period"),
                      (True, "dt must be a positive"), ("x", "dt must be a positive"),
                      (None, "dt: the robust law needs the control period")):
        with pytest.raises(glider.ArgumentError, match=match):
            glider.BacksteppingController(params, law="robust").step(x, ref, dt)
    fast = glider.BacksteppingController(params, law="robust", robust_gains={"w_d": 25.0})
    with pytest.raises(glider.ArgumentError, match=r"w_d dt = 2.5 must be below 2"):
        fast.step(x, ref, 0.1)
    assert np.all(np.isfinite(fast.step(x, ref, 0.05).u))
    # the boundary: w_d dt exactly 2 (20 * 0.1 == 2.0 in floating point) is refused, just below is not
    assert 20.0 * 0.1 == 2.0 and 0.1 <= MAX_ROBUST_DT
    with pytest.raises(glider.ArgumentError, match=r"w_d dt = 2 must be below 2"):
        glider.BacksteppingController(params, law="robust", robust_gains={"w_d": 20.0}).step(x, ref, 0.1)
    below = glider.BacksteppingController(params, law="robust", robust_gains={"w_d": 19.9})
    assert np.all(np.isfinite(below.step(x, ref, 0.1).u))
    for bad in (math.nan, -1.0, "x"):
        with pytest.raises(glider.ArgumentError, match="dt must be a positive"):
            glider.BacksteppingController(params, law="exact").step(x, ref, bad)
    with pytest.raises(glider.ArgumentError, match="dt = 0.25 s is longer than the robust law's"):
        glider.simulate("spiral", "bc-robust", params=params, dt=0.25, substeps=2, duration=10.0)
    assert glider.simulate("spiral", "bc-exact", params=params, dt=0.25, substeps=2,
                           duration=10.0).status == "ok"             # the plant in two RK4 steps
    with pytest.raises(glider.ArgumentError, match="dt = 0.5 s is longer"):
        export_c(tmp_path / "x", law="robust", dt=0.5)
    text = (Path(glider.__file__).parent / "data" / "missions" / "lake-survey.toml").read_text()
    assert "dt = 0.05 " in text
    path = tmp_path / "m.toml"
    text = text.replace("dt = 0.05 ", "dt = 0.125 ").replace("[run]\n", "[run.robust]\nw_d = 20.0\n\n[run]\n")
    path.write_text(text)
    with pytest.raises(MissionError, match=r"\[run.dt\] 0.125 s is too long .* w_d dt = 2.5"):
        load_mission(path)
    ok.step(x, ref, 0.02)
    for u in ([1e10, 0.0, 0.0], [0.05, 1.0, 0.0], [0.0, 0.0, math.nan]):
        with pytest.raises(glider.ArgumentError, match="u"):
            ok.applied(u)


def test_the_command_line_flies_the_robust_law_by_law(tmp_path, capsys):
    """`glider simulate --controller bc --law robust` is the bc-robust loop (the README's
    law="robust"; --law took only simplified and exact), and refuses a period it cannot run."""
    from glider.cli import main

    out = tmp_path / "o"
    assert main(["simulate", "--scenario", "spiral", "--controller", "bc", "--law", "robust",
                 "--duration", "20", "--out", str(out), "--no-progress"]) == 0
    assert "| spiral | bc-robust |" in (out / "metrics.md").read_text()
    capsys.readouterr()
    assert main(["simulate", "--scenario", "spiral", "--controller", "bc", "--law", "robust",
                 "--dt", "0.5", "--duration", "20", "--out", str(tmp_path / "p"), "--no-progress"]) == 2
    assert "dt = 0.5 s is longer than the robust law's longest control period" in capsys.readouterr().err
