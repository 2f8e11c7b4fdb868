"""Build-time derivation: CasADi SX expressions -> casadi.Function -> C in ``generated/``.

Nothing here is imported by the runtime package ``glider``; run ``make generate`` to rebuild the C.
"""
