"""The names and orders of every vector that crosses the generated-code boundary.

One source of truth: the generator writes these orders into ``generated/manifest.json`` and the
runtime maps data-file keys onto them by name.
"""

STATE = ("x", "y", "z", "phi", "theta", "psi", "v1", "v2", "v3", "w1", "w2", "w3")
"""Eq. 1: position (m, inertial, z down), ZYX Euler angles (rad), body velocities (m/s, rad/s)."""

INPUT = ("m0", "rp1", "delta")
"""Net negative buoyancy (kg), movable-mass position (m), tail angle (rad)."""

PHYSICAL = (
    "rho", "g", "S", "m1", "m2", "m3", "J1", "J2", "J3", "mbar", "m_w", "r_w",
    "C_D0", "C_D_a", "C_D_d", "C_L0", "C_L_a", "C_FS_b", "C_FS_d",
    "C_M0", "C_M_a", "C_MR_b", "C_MY_b", "C_MY_d", "K_q1", "K_q2", "K_q3",
)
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
