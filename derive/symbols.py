"""The names and orders of every vector that crosses the generated-code boundary, declared once.

The generator writes :data:`VECTORS` into ``generated/manifest.json``; the build copies the
manifest next to the compiled library, and the runtime reads the names from there (without loading
the library) to bind data-file keys and result columns by name.
"""

STATE = ("x", "y", "z", "phi", "theta", "psi", "v1", "v2", "v3", "w1", "w2", "w3")
"""Eq. 1: position (m, inertial, z down), ZYX Euler angles (rad), body velocities (m/s, rad/s)."""

INPUT = ("m0", "rp1", "delta")
"""Net negative buoyancy (kg), movable-mass position (m), tail angle (rad)."""

PHYSICAL = (
    "rho", "g", "S", "m1", "m2", "m3", "J1", "J2", "J3", "mbar", "m_w", "r_w",
    "C_D0", "C_D_a", "C_D_d", "C_L0", "C_L_a", "C_FS_b", "C_FS_d",
    "C_M0", "C_M_a", "C_MR_b", "C_MY_b", "C_MY_d", "K_q1", "K_q2", "K_q3", "m_rb",
)
"""The paper configuration's physical parameters (docs/model.md, sections 3-4); ``m_rb`` is the
rigid-body mass (kg): the part of the total masses m1..m3 that is not added mass, which matters
only in a current (section 9)."""
LIMITS = ("m0_min", "m0_max", "rp1_min", "rp1_max", "delta_min", "delta_max")
PARAMS = PHYSICAL + LIMITS
"""The runtime parameter vector: the vehicle's table followed by the actuator limits."""

POSE = ("x", "y", "z", "theta")
"""The tracked pose P = [x, y, z, theta] (m, m, m, rad)."""

GAINS = ("c", "k_z", "k_psi", "k_xi", "k1", "k2", "k3", "eps", "l")
"""Backstepping gains: hybrid-error weight c (rad), first-stage rates k_z, k_psi, k_xi (1/s),
second-stage rates k1..k3 (1/s), singularity radius eps (m) and look-behind distance l (m)."""

STEADY = ("v1", "v2", "v3", "phi", "theta", "Omega")
"""Unknowns of a steady spiral: body velocity (m/s), roll and pitch (rad), turn rate (rad/s)."""

ERRORS = ("rho_e", "psi_e", "z_e", "theta_e", "xi")
"""Tracking errors (Eq. 4-5): planar distance (m), heading error (rad), depth error (m), pitch
error (rad), hybrid error (rad). Signed position errors are robot minus reference; the heading
error is measured from the bearing robot -> target (``docs/model.md``, "Sign conventions")."""

RATES = tuple(f"{name}_dot" for name in ERRORS)
"""Their time derivatives (psi_e' and xi' with the eps-regularised Eq. 6)."""

ZETA = ("zeta1", "zeta2", "zeta3")
"""The backstepping variables (m/s, rad/s, rad/s)."""

LYAPUNOV = ("V", "V_A")
"""Lyapunov function of the first stage and its augmented form (Sec. III.A)."""

FLAGS = ("saturated_m0", "saturated_rp1", "saturated_delta", "singular_denominator",
         "singular_pitch", "no_real_root", "near_target", "non_finite")
"""Diagnostics of one control evaluation (1.0 raised, 0.0 not). ``non_finite``: an intermediate of
the law was not finite, and the safe input (neutral trim) was applied instead."""

MEASUREMENT = ("x", "y", "z", "phi", "theta", "psi", "w1", "w2", "w3")
"""What the vehicle measures: position (m; x, y only where known), Euler angles (rad), rates (rad/s)."""

OBSERVER_STATE = ("x_hat", "y_hat", "z_hat", "v1_hat", "v2_hat", "v3_hat")
"""The velocity observer's state: estimated position (m) and body velocity (m/s)."""

OBSERVER_LOCAL = ("dx_hat", "dy_hat", "dz_hat", "v1_hat", "v2_hat", "v3_hat")
"""The observer's state in the measurement-centred form (the embedded export): the estimated
position's offset from the anchor, a measured position (m), and the body velocity (m/s)."""

ANCHOR = ("x_anchor", "y_anchor", "z_anchor")
"""The measured position the measurement-centred observer state is relative to (m)."""

OBSERVER_GAINS = ("lambda1", "lambda2", "layer", "dead_reckoning")
"""Injection gains lambda1 (m/s) and lambda2 (m/s^2), boundary-layer width (m; 0 = plain sign),
and the dead-reckoning switch (1: x, y are not measured)."""

PID_CHANNELS = ("z_e", "xi", "psi_e")
"""The error driving each input of the PID baseline, in input order [m0, rp1, delta]."""

PID_GAINS = tuple(f"{c}_{k}" for c in PID_CHANNELS for k in ("kp", "ki", "kd"))
"""kp, ki (1/s), kd (s) per channel, in the units of input per error."""

ROBUST_GAINS = ("w_d", "tau_angle", "tau_rate", "tau_depth", "tau_velocity", "k_bias", "smooth",
                "depth_scale", "m0_shed", "m0_restore", "m0_floor", "m0_band", "tau_trim", "m0_lead",
                "resolve", "pitch_ratio")
"""The robust law's own settings (``docs/robust.md``): bandwidth of the disturbance estimator on the
zeta-chain (1/s; 0: none), time constants of the measurement filter for the angles, the rates,
depth and the linear velocities (s; 0: none), the gain of the filter's estimate of the model's
error per period (a fraction of a^2, a = dt / (tau + dt); 0: none), the smooth look-behind
weight and the along-track planar term ``e . h`` of the hybrid error (1) instead of the paper's
switch at eps and ``rho_e cos psi_e`` (0), the depth error (m) beyond which the hybrid
error's planar term fades (depth before planar position; 0: none), and the buoyancy governor: the rate (1/s, a
fraction of m0's limit per second; 0: none) at which m0's authority is shed while the movable mass
is at a limit pushing the same way as m0, the rate at which it is restored otherwise, and the
fraction of the limit it never goes below; the buoyancy band (kg; 0: none): how far m0 may
leave the reference's own buoyancy (the virtual copy's input); and the time constant (s; 0: none)
with which the band's centre learns the plant's trim, as a ratio to the reference's buoyancy; and
how far ahead (s; 0: none) the band's centre runs along the reference's buoyancy ramp; and
whether (1) or not (0) the law re-solves one input from its own row of the zeta-chain when the
other is clipped (rp1 from the hybrid error's row with the clipped m0, m0 from the depth row with
the clipped rp1); and the ratio by which the law's pitch reference is scaled, ``theta_d (1 +
pitch_ratio)`` with its rates (0: the copy's pitch; from a fitted model's trim, ``glider.identify``)."""
FILTER_BIAS = tuple(f"{n}_bias" for n in STATE[2:])
"""The measurement filter's estimate of what the nominal model's one-period prediction misses, per
filtered channel (z to w3; x and y are taken as measured), in the channel's units."""

ROBUST_STATE = (("started", "d_hat1", "d_hat2", "d_hat3", "zeta_hat1", "zeta_hat2", "zeta_hat3")
                + tuple(f"{n}_pred" for n in STATE) + ("m0_shed", "m0_ratio", "m0_ref_last") + FILTER_BIAS)
"""The robust law's memory: whether it has run (0/1), the disturbance estimate on each row of the
zeta-chain (its units per s), the estimator's zeta, the model's prediction of the next state, the
fraction of m0's limit the buoyancy governor has shed (0: the full limit), the band's learned trim
ratio (its centre is ``u_ref[0] (1 + m0_ratio)``, run ahead along the reference's ramp), the
reference's buoyancy last period (the ramp's rate; NaN: not known), and the measurement
filter's estimate of the model's error per period on each filtered channel (:data:`FILTER_BIAS`)."""

ROBUST_LOCAL = (ROBUST_STATE[:7] + tuple(f"d{n}_pred" for n in STATE)
                + tuple(f"{n}_last" for n in STATE) + ("m0_shed", "m0_ratio", "m0_ref_last") + FILTER_BIAS)
"""The robust law's memory in the measurement-centred form (the embedded export): as
:data:`ROBUST_STATE`, with the model's prediction carried as its offset from the state the law was
given last period (``d<n>_pred = <n>_pred - <n>_last``, small) and that state (``<n>_last``, an
input value, never rounded). In exact arithmetic the same law; in float32 no absolute value (a
heading wound up over many turns, a depth, a position) is rounded into the filter's memory at
every period (``derive/robust.py``, ``robust_controller_local``)."""

PID_STATE = ("int_z_e", "int_xi", "int_psi_e", "prev_z_e", "prev_xi", "prev_psi_e", "started")
"""The PID's memory: integrals of each channel's error (error s), the previous errors, and whether
a previous error exists (0/1: the first derivative is zero)."""

BODY_PHYSICAL = (
    "rho", "g", "volume", "m_h", "r_h1", "r_h2", "r_h3", "J_h1", "J_h2", "J_h3",
    "mbar", "J_p1", "J_p2", "J_p3", "m_w", "r_w1", "r_w2", "r_w3",
    "X_udot", "Y_vdot", "Z_wdot", "K_pdot", "M_qdot", "N_rdot", "Y_rdot", "Z_qdot",
    "K_D0", "K_D", "K_L0", "K_a", "K_b", "K_MR", "K_p", "K_M0", "K_M", "K_q", "K_MY", "K_r",
    "D_w1", "D_w2", "D_w3", "D_ww1", "D_ww2", "D_ww3",
)
"""The physical parameters of a vehicle described by its bodies (Leonard & Graver / Fossen form):
water density (kg/m^3), gravity, displaced volume (m^3); hull mass (kg), its centre of gravity
(m) and inertia about it (kg m^2); movable mass (kg) and its own inertia; a fixed point mass and
its position; added masses and inertias (kg, kg m^2) with the couplings Y_rdot = N_vdot and
Z_qdot = M_wdot (kg m); dimensional hydrodynamic coefficients (force and moment per V^2); linear
(N m s/rad) and quadratic (N m s^2/rad^2) rotational damping. docs/model.md, section 8."""


def limits_of(inputs: tuple[str, ...]) -> tuple[str, ...]:
    """The limit names of an input set: ``<input>_min``, ``<input>_max`` for each."""
    return tuple(f"{name}_{bound}" for name in inputs for bound in ("min", "max"))


class Configuration:
    """A member of the model family: its inputs, mass model, hydrodynamic form and parameters.

    ``mass``: ``"totals"`` (the paper's form: diagonal total masses and inertias, point masses in
    the gravity moment only) or ``"bodies"`` (the 6x6 mass matrix from the bodies and the added
    mass). ``hydrodynamics``: ``"coefficients"`` (q S C, with the tail's terms) or
    ``"dimensional"`` (K V^2). ``movable``: ``"slide"`` (r_p = [rp1, rp2, rp3]) or ``"roll"``
    (r_p = [rp1, -R sin gamma, R cos gamma]).
    """

    def __init__(self, name: str, inputs: tuple[str, ...], mass: str, hydrodynamics: str,
                 movable: str, prefix: str, physical: tuple[str, ...]) -> None:
        self.name, self.inputs, self.mass = name, inputs, mass
        self.hydrodynamics, self.movable, self.prefix = hydrodynamics, movable, prefix
        self.physical = physical
        self.params = physical + limits_of(inputs)
        suffix = "" if name == "paper" else f"_{name}"
        self.input_kind, self.params_kind = f"input{suffix}", f"params{suffix}"

    @property
    def steering(self) -> str | None:
        """The input that turns the vehicle (delta or gamma), or None for glide-only vehicles."""
        return next((n for n in self.inputs if n in ("delta", "gamma")), None)

    def function(self, what: str) -> str:
        """The generated function's name: ``<prefix>_<what>`` (e.g. ``glider_glide_dynamics``)."""
        return f"{self.prefix}_{what}"


PAPER = Configuration("paper", INPUT, "totals", "coefficients", "slide", "glider", PHYSICAL)
"""The gliding robotic fish of the paper (the stand-in vehicle)."""
GLIDE = Configuration("glide", ("m0", "rp1"), "bodies", "dimensional", "slide", "glider_glide",
                      BODY_PHYSICAL + ("rp2", "rp3"))
"""A glide-only vehicle (buoyancy and a sliding movable mass): ROGUE, the Slocum-like glider."""
ROLL = Configuration("roll", ("m0", "rp1", "gamma"), "bodies", "dimensional", "roll",
                     "glider_roll", BODY_PHYSICAL + ("R_ecc",))
"""A roll-steered vehicle: the movable mass also turns about x by gamma (Seawing)."""
CONFIGURATIONS = {c.name: c for c in (PAPER, GLIDE, ROLL)}

PROFILE_KNOTS = 16
"""The most knots a depth profile of the current may have."""
CURRENT = (("north", "east", "down", "tide_north", "tide_east", "tide_frequency", "tide_phase")
           + tuple(f"depth_{i}" for i in range(PROFILE_KNOTS)) + ("north_0", "east_0")
           + tuple(f"north_kink_{i}" for i in range(PROFILE_KNOTS))
           + tuple(f"east_kink_{i}" for i in range(PROFILE_KNOTS)))
"""The water's velocity (inertial, m/s): a uniform part (north = x, east = y, down = z); a tidal
part ``(tide_north, tide_east) sin(tide_frequency t + tide_phase)`` (m/s, rad/s, rad); and a depth
profile, piecewise linear in z: its value at the shallowest knot plus ``kink_i max(z - depth_i, 0)``
summed over the knots (``kink_i``: the change of slope at knot i, 1/s; the slopes above the first
and below the last knot are zero, so the profile is constant beyond its ends). The runtime builds
this vector from the physical description (``glider.field.Current``)."""

ACTUATORS = ("step_m0", "step_rp1", "step_delta", "keep_m0", "keep_rp1", "keep_delta")
"""Actuator dynamics per input, per control period: the largest change in one period (rate limit
times the period; inf: none) and the fraction of the command error a first-order lag keeps after
one period (``exp(-dt / tau)``; 0: no lag). The runtime builds it from rates and time constants
(``glider.field.Actuators``)."""

SENSOR_GROUPS = {"position": ("x", "y"), "depth": ("z",), "attitude": ("phi", "theta", "psi"),
                 "rate": ("w1", "w2", "w3")}
"""The sensors: each samples its channels of the measurement together."""
SENSOR_TIMING = (tuple(f"every_{g}" for g in SENSOR_GROUPS) + tuple(f"latency_{g}" for g in SENSOR_GROUPS)
                 + tuple(f"quantum_{g}" for g in SENSOR_GROUPS))
"""Per sensor: sample every this many control periods (>= 1), latency in its own samples
(0..MAX_LATENCY), quantisation step (measurement units; 0: none)."""
MAX_LATENCY = 4
"""The longest latency a sensor may have, in its own samples."""

MAX_WAYPOINTS = 16
"""The most waypoints a mission may have (the generated code's fixed size)."""
MISSION = (tuple(f"wp_north_{i}" for i in range(MAX_WAYPOINTS))
           + tuple(f"wp_east_{i}" for i in range(MAX_WAYPOINTS))
           + ("n_waypoints", "capture_radius", "min_depth", "max_depth", "surface_depth",
              "inflexion_lead", "every_yos", "every_seconds", "check_dive", "at_waypoints", "gps_wait",
              "gps_interval", "deploy_wait", "abort_depth", "max_time", "m0_yo", "rp1_yo", "heading_gain",
              "rate_gain", "delta_max"))
"""A mission (``docs/model.md``, section 10): waypoints in the local frame (north = x, east = y;
m) and how many are used; the capture radius (m); the yo band (m, depth positive); the depth at
which a climb to the surface ends (m) and the lead time of the inflexions (s); the surfacing rule
(after every this many yos, 0: never; after this many seconds underwater, 0: never; after this
many seconds on the first dive, the deployment's check dive, 0: none; at each
waypoint, 0/1); the wait at the surface, the interval between GPS fixes there and the wait at
the deployment, before the first dive (s); the aborts
(depth, m; time, s); the virtual copy's buoyancy and movable-mass setting of a dive (kg, m; a
climb uses the opposite signs) and its heading loop (tail per rad of heading error, tail per
rad/s of turn rate, the largest tail angle, rad)."""

NAV_SETTINGS = ("gps_sigma", "velocity_sigma", "heading_sigma", "current_q", "surface_q",
                "surface_prior", "shear_sigma")
"""The navigation filter's noise model: a GPS fix's error (m, per axis), the through-water
velocity's error (m/s, per body axis), the heading's error (rad), and the random walks of the
depth-averaged and the surface current (m^2/s^3); whether the first dive's depth-averaged current
starts from the surface drift of the deployment's wait (0/1), and the error added to it then (the
shear between the surface and the depth mean; m/s per axis)."""
NAV_MEAN = ("x_nav", "y_nav", "c_north", "c_east", "s_north", "s_east")
"""The navigation filter's estimate: position (m, local frame), the current underwater and at
the surface (m/s, north and east)."""
NAV_STATE = NAV_MEAN + tuple(f"P_{i}_{j}" for i in range(len(NAV_MEAN))
                             for j in range(i, len(NAV_MEAN)))
"""The navigation filter's memory: its estimate and the upper triangle of its covariance, row by
row."""

MISSION_PHASES = {"ascent": 1, "descent": 2, "surfacing": 3}
"""The mission's phases, numbered as OceanGliders' PHASE vocabulary (OG1)."""
MISSION_STATE = (
    "phase", "waypoint", "yos", "to_surface", "arrived", "t_surface", "t_dive", "next_fix",
    "segment", "profile", "fixes", "done", "status",
    "gps_north", "gps_east", "t_fix", "fit_n", "fit_t", "fit_tt", "fit_north", "fit_t_north",
    "fit_east", "fit_t_east", "tw_north", "tw_east", "tw_rate_north", "tw_rate_east", "moved",
    "dive_north", "dive_east", "tw_dive_north", "tw_dive_east",
    "tw_surface_north", "tw_surface_east", "dac_north", "dac_east", "time_uv", "north_uv",
    "east_uv", "true_dac_north", "true_dac_east", "water_north", "water_east", "distance",
    "error_north", "error_east", "error_distance", "capture_distance", "energy_pump",
    "energy_mass", "energy_tail", "energy_hotel", "confirmed", "surface_distance")
"""The mission's memory (``docs/model.md``, section 10): phase (OG1 number), target waypoint,
yos in this segment, whether this climb ends at the surface, whether the target was captured
underwater; when the surface phase and the segment began and the next fix is due (s); segments
(reported), profiles and fixes so far; done (0/1) and status (0 running, 1 complete, 2 aborted at
the depth limit, 3 aborted at the time limit); the last fix and its time; the sums of the
least-squares line through this surface wait's fixes (count, time from the surfacing and its
square, positions and their products with time); the through-water position (the observer's
velocity rotated by the measured attitude, integrated by the trapezoidal rule over the periods
flown), its rate at the last period and whether that period was flown (0/1); the position and the
through-water position at the dive, and the through-water position at the surfacing; the last
segment's depth-averaged current (DAC, m/s) with its time and position, and the true time-mean
current at the vehicle over it; the running integral of the true current and the true distance
underwater; the true minus estimated position just before the segment's first fix and the
distance travelled underwater then (m); the true distance to the last confirmed waypoint (m); the
energy used by the pump, the movable mass, the tail and the hotel load (J); whether a fix of
this surface wait has confirmed a capture (0/1), and the true distance to the target at the
surfacing (m)."""

ENERGY = ("pump_efficiency", "pump_pressure", "mass_energy", "tail_energy", "hotel_power",
          "surface_power")
"""The energy account's coefficients (the vehicle file's ``[energy]``): the buoyancy pump's
efficiency (-) and the pressure it works against beyond the depth's (Pa), the movable mass's and
the tail's energy per unit of travel (J/m, J/rad), the hotel load (W) and the extra load at the
surface (GPS, W)."""

VECTORS = {
    "state": STATE, "input": INPUT, "params": PARAMS, "pose": POSE, "gains": GAINS,
    "steady": STEADY, "errors": ERRORS, "rates": RATES, "zeta": ZETA, "lyapunov": LYAPUNOV,
    "flags": FLAGS, "measurement": MEASUREMENT, "observer_state": OBSERVER_STATE,
    "observer_local": OBSERVER_LOCAL, "anchor": ANCHOR,
    "obs_gains": OBSERVER_GAINS, "pid_gains": PID_GAINS, "pid_state": PID_STATE,
    "robust_gains": ROBUST_GAINS, "robust_state": ROBUST_STATE, "robust_local": ROBUST_LOCAL,
    "current": CURRENT, "actuators": ACTUATORS, "sensor_timing": SENSOR_TIMING,
    "sensor_buffer": tuple(f"{n}_{k}" for n in MEASUREMENT for k in range(MAX_LATENCY + 1)),
    "water": ("water_north", "water_east", "water_down"),
    "clock": ("step",),
    "mission": MISSION, "nav_settings": NAV_SETTINGS, "nav_state": NAV_STATE,
    "mission_state": MISSION_STATE, "energy": ENERGY,
    "mission_noise": MEASUREMENT + ("gps_north", "gps_east"),
}
for _cfg in CONFIGURATIONS.values():
    VECTORS[_cfg.input_kind] = _cfg.inputs
    VECTORS[_cfg.params_kind] = _cfg.params
"""Every named vector, by kind. A generated function's argument of a kind has its length."""
