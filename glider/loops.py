"""One name for each closed loop: :class:`LoopSpec`, from which labels, the generated variant, CLI
choices, table rows and plot styles are all derived (never parsed back from strings)."""

from __future__ import annotations

from dataclasses import dataclass, replace
from functools import cache

from ._manifest import manifest, vector
from .errors import ArgumentError

CONTROLLERS = ("bc", "pid")
LAWS = ("simplified", "exact", "robust", "vertical")
FEEDBACK = ("state", "observer", "dead-reckoning")
PID_GAIN_SETS = ("paper", "retuned")

_FEEDBACK_SUFFIX = {"state": "", "observer": "+obs", "dead-reckoning": "+dr"}
_FEEDBACK_TEXT = {"state": "", "observer": " + observer", "dead-reckoning": " + dead reckoning"}
_FEEDBACK_LINE = {"state": "-", "observer": "--", "dead-reckoning": ":"}
_BASE_STYLE = {
    ("bc", "simplified"): ("tab:blue", "bc (paper's law)"),
    ("bc", "exact"): ("tab:green", "bc (exact law)"),
    ("bc", "robust"): ("tab:purple", "bc (robust law)"),
    ("bc", "vertical"): ("tab:cyan", "bc (vertical-plane law)"),
    ("pid", "paper"): ("tab:red", "PID (paper gains)"),
    ("pid", "retuned"): ("tab:orange", "PID (retuned)"),
}


@dataclass(frozen=True)
class LoopSpec:
    """A closed loop: which controller, which law or gain set, what it feeds back.

    Attributes
    ----------
    controller : {"bc", "pid"}
        Backstepping or the PID baseline.
    law : {"simplified", "exact", "robust", "vertical"} or None
        The backstepping law (None for the PID): the paper's simplified law, the exact law, the
        robust law (the three for the paper's inputs m0, rp1, delta), or the vertical-plane law
        for vehicles without a steering input (m0, rp1).
    feedback : {"state", "observer", "dead-reckoning"}
        Full state; the velocity observer on noisy measurements (x, y measured); or the observer
        with x, y dead-reckoned.
    pid_gains : {"paper", "retuned"} or None
        The packaged PID gain set (None for backstepping).
    """

    controller: str = "bc"
    law: str | None = "simplified"
    feedback: str = "state"
    pid_gains: str | None = None

    def __post_init__(self) -> None:
        if self.controller not in CONTROLLERS:
            raise ArgumentError(f"controller must be one of {CONTROLLERS}, got {self.controller!r}")
        if self.feedback not in FEEDBACK:
            raise ArgumentError(f"feedback must be one of {FEEDBACK}, got {self.feedback!r}")
        if self.controller == "bc":
            if self.law not in LAWS:
                raise ArgumentError(f"law must be one of {list(LAWS)}, got {self.law!r}")
            if self.pid_gains is not None:
                raise ArgumentError(f"pid_gains {self.pid_gains!r} is for the PID; a backstepping loop "
                                    "has none")
        else:
            if self.law not in (None, "simplified"):          # None, or the default left as it is
                raise ArgumentError(f"law {self.law!r} is for backstepping; a PID loop has none")
            gains = self.pid_gains or "paper"
            if gains not in PID_GAIN_SETS:
                raise ArgumentError(f"pid_gains must be one of {PID_GAIN_SETS}, got {gains!r}")
            object.__setattr__(self, "pid_gains", gains)
            object.__setattr__(self, "law", None)

    @property
    def base(self) -> str:
        """The controller without its feedback: ``bc-exact``, ``pid-paper``..."""
        return f"{self.controller}-{self.law or self.pid_gains}"

    @property
    def label(self) -> str:
        """The loop's name in tables, files and the command line: ``bc-exact+obs``..."""
        return self.base + feedback_suffix(self.feedback)

    @property
    def variant(self) -> str:
        """The generated closed loop that runs it on the paper's vehicle (dead reckoning is the
        observer's switch)."""
        return self.variant_for("paper")

    def variant_for(self, configuration: str) -> str:
        """The generated closed loop that runs it on a vehicle of ``configuration``.

        Parameters
        ----------
        configuration : str
            ``paper``, ``glide`` or ``roll``.
        """
        law = "pid" if self.controller == "pid" else f"bc_{self.law}"
        prefix = "" if configuration == "paper" else f"{configuration}_"
        return f"{prefix}{law}_{'state' if self.feedback == 'state' else 'observer'}"

    @property
    def dead_reckoning(self) -> bool:
        """Whether x and y are dead-reckoned rather than measured."""
        return self.feedback == "dead-reckoning"

    @property
    def style(self) -> dict:
        """Matplotlib keyword arguments: colour by controller, line style by feedback."""
        color, text = _BASE_STYLE[(self.controller, self.law or self.pid_gains)]
        return {"color": color, "label": text + _FEEDBACK_TEXT[self.feedback],
                "linestyle": _FEEDBACK_LINE[self.feedback]}

    def with_feedback(self, feedback: str) -> LoopSpec:
        """The same controller with other feedback.

        Parameters
        ----------
        feedback : {"state", "observer", "dead-reckoning"}
            The new feedback.
        """
        return replace(self, feedback=feedback)

    @classmethod
    def from_label(cls, label: str) -> LoopSpec:
        """The loop named ``label`` (looked up among :func:`all_loops`, never parsed).

        Parameters
        ----------
        label : str
            E.g. ``bc-exact+obs``.
        """
        table = _by_label()
        if label not in table:
            raise ArgumentError(f"unknown loop {label!r} (known: {sorted(table)})")
        return table[label]


@cache
def all_loops() -> tuple[LoopSpec, ...]:
    """Every loop the generated code can run (on some configuration of the model family)."""
    loops = [LoopSpec("bc", law, fb) for law in LAWS for fb in FEEDBACK]
    loops += [LoopSpec("pid", None, fb, gains) for gains in PID_GAIN_SETS for fb in FEEDBACK]
    generated = manifest()["rollout"]["variants"]
    configs = manifest()["configurations"]
    return tuple(loop for loop in loops if any(loop.variant_for(c) in generated for c in configs))


def variant_on(loop: LoopSpec, configuration: str, vehicle: str = "the vehicle") -> str:
    """The generated loop that runs ``loop`` on a vehicle of ``configuration``, or an
    :class:`~glider.errors.ArgumentError` naming what the vehicle lacks.

    Parameters
    ----------
    loop : LoopSpec
        The loop.
    configuration : str
        The vehicle's configuration.
    vehicle : str
        Its name, for the message.
    """
    variant = loop.variant_for(configuration)
    if variant in manifest()["rollout"]["variants"]:
        return variant
    inputs = vector(manifest()["configurations"][configuration]["inputs"])
    fits = [other.label for other in all_loops()
            if other.variant_for(configuration) in manifest()["rollout"]["variants"]]
    needs = {c: vector(manifest()["configurations"][c]["inputs"])
             for c in manifest()["configurations"]
             if loop.variant_for(c) in manifest()["rollout"]["variants"]}
    wanted = " or ".join(f"({', '.join(v)})" for v in needs.values()) or "(none)"
    raise ArgumentError(f"loop {loop.label} needs the inputs {wanted}; {vehicle} has "
                        f"({', '.join(inputs)}): it can run {fits or 'no generated loop'}")


@cache
def _by_label() -> dict[str, LoopSpec]:
    return {loop.label: loop for loop in all_loops()}


def feedback_suffix(feedback: str) -> str:
    """What a label appends for ``feedback`` (``""``, ``"+obs"``, ``"+dr"``).

    Parameters
    ----------
    feedback : str
        One of :data:`FEEDBACK`.
    """
    if feedback not in FEEDBACK:
        raise ArgumentError(f"feedback must be one of {FEEDBACK}, got {feedback!r}")
    return _FEEDBACK_SUFFIX[feedback]


def labels() -> list[str]:
    """Every loop's label (CLI choices)."""
    return [loop.label for loop in all_loops()]
