"""Seeded random arguments for every generated function, by input name, over the envelope."""

from __future__ import annotations

import numpy as np

from tests.conftest import random_input, random_state


def sample_inputs(signature: dict, rng: np.random.Generator, params, p_vec) -> dict:
    """A dict of input name -> value for one random evaluation of a generated function."""
    draw = {
        "x": lambda: random_state(rng),
        "u": lambda: random_input(rng, params),
        "p": lambda: p_vec * rng.uniform(0.9, 1.1, p_vec.size),
        "z": lambda: np.array([rng.uniform(0.1, 0.4), *rng.uniform(-0.05, 0.05, 2),
                               rng.uniform(-0.2, 0.2), rng.uniform(-0.6, 0.6),
                               rng.uniform(-0.3, 0.3)]),
        "h": lambda: np.array([rng.uniform(0.005, 0.05)]),
    }
    values = {}
    for arg in signature["inputs"]:
        if arg["name"] not in draw:
            raise KeyError(f"no sampler for input {arg['name']!r}: add one to tests/samplers.py")
        values[arg["name"]] = draw[arg["name"]]()
    return values
