"""tie.Plan: what tie.plan returns, the document of `tie plan` as typed attributes.

The engine's binding (_tie.plan) gives the document as a dict with numpy arrays; Plan names its
parts (docs/python.md has the table against the CLI's JSON keys) and keeps the dict for
to_dict(). A Plan is a value: its arrays are read-only views, so a write cannot be mistaken for a
change of the plan.
"""

import copy
import numbers
import os

from . import _tie


class PlanStats:
    """The planner's counters (``tie plan``'s "stats"), one attribute per counter."""

    def __init__(self, stats):
        self._stats = dict(stats)

    def __getattr__(self, name):
        try:
            return self.__dict__["_stats"][name]
        except KeyError:
            raise AttributeError(
                f"PlanStats has no counter '{name}' (it has: {', '.join(self._stats)})") from None

    def __dir__(self):
        return list(self._stats)

    def to_dict(self):
        return dict(self._stats)

    def __repr__(self):
        return "PlanStats(" + ", ".join(f"{k}={v!r}" for k, v in self._stats.items()) + ")"


def _read_only(array):
    view = array.view()
    view.flags.writeable = False
    return view


class Plan:
    """A plan of tie.plan: the best path found and how it was found.

    Attributes: problem, strategy, seed (as given), solved, interrupted, cost (seconds, with the
    step's decimals; None when unsolved), step (seconds), states ((K + 1, n): the start, then the
    state after every step; (0, n) when unsolved), controls ((C, m): one row per held control),
    steps ((C,): how many steps each control is held), progress ((P, 2): seconds and best cost at
    every improvement), setup_seconds (the library build), stats (PlanStats), stopped (why the
    planner ended before its budget, or None). to_dict() gives the document itself.
    """

    def __init__(self, document):
        self._doc = document

    problem = property(lambda self: self._doc["problem"], doc="The problem's name.")
    strategy = property(lambda self: self._doc["strategy"], doc="The strategy planned with.")
    seed = property(lambda self: self._doc["seed"], doc="The seed of the run.")
    solved = property(lambda self: self._doc["solved"], doc="Whether a path reaches the goal.")
    interrupted = property(lambda self: self._doc["interrupted"],
                           doc="Whether the run was interrupted (a signal) before its budget.")
    cost = property(lambda self: self._doc["cost"],
                    doc="The best path's duration in seconds; None when unsolved.")
    step = property(lambda self: self._doc["step"], doc="The planner's step in seconds.")
    states = property(lambda self: _read_only(self._doc["states"]),
                      doc="(K + 1, n): the start, then the state after every step.")
    controls = property(lambda self: _read_only(self._doc["controls"]["u"]),
                        doc="(C, m): the controls, each held for steps[i] steps.")
    steps = property(lambda self: _read_only(self._doc["controls"]["steps"]),
                     doc="(C,): the steps each control is held.")
    progress = property(lambda self: _read_only(self._doc["progress"]),
                        doc="(P, 2): (seconds, best cost) at every improvement.")
    setup_seconds = property(lambda self: self._doc["setup_seconds"],
                             doc="The wall-clock seconds of the setup (the library build).")
    stats = property(lambda self: PlanStats(self._doc["stats"]), doc="The planner's counters.")
    stopped = property(lambda self: self._doc.get("stopped"),
                       doc="Why the planner ended before its budget (the vertex cap), or None.")

    def to_dict(self):
        """The document of `tie plan` (controls as {"u", "steps"} arrays), a copy."""
        return copy.deepcopy(self._doc)

    def __repr__(self):
        stats = self._doc["stats"]
        if self.solved:
            what = (f"cost {self.cost} s in {int(self.steps.sum())} steps of {self.step} s")
        else:
            what = "unsolved"
        return (f"<tie.Plan {self.problem} by {self.strategy} (seed {self.seed}): {what}; "
                f"{stats['iterations']} iterations, {stats['vertices']} vertices>")


def plan(problem, strategy, *budget, progress=None, **keywords):
    # The arguments' types, with messages that name them (the binding's own checks give the
    # values' messages: ranges, option values, the CLI's texts).
    if budget:
        raise TypeError(
            f"plan() takes the problem and the strategy as positional arguments, got "
            f"{2 + len(budget)}: give the budget and the rest by keyword (iterations=, time=, "
            "seed=, threads=, batch=, ...)")
    if isinstance(problem, (str, os.PathLike)):
        problem = _tie.load_problem(problem)  # a problem file's path, or a shipped name
    elif not isinstance(problem, _tie.Problem):
        raise TypeError(f"problem: expected a tie.Problem or a problem file's path, got "
                        f"{type(problem).__name__}")
    if not isinstance(strategy, str):
        raise TypeError(f"strategy: expected a strategy's name ({', '.join(_tie.strategies())}), "
                        f"got {type(strategy).__name__}")
    if progress is not None and not callable(progress):
        raise TypeError(f"progress: expected a callable progress(seconds, cost), got "
                        f"{type(progress).__name__}")
    time = keywords.get("time")
    if time is not None and (isinstance(time, bool) or not isinstance(time, numbers.Real)):
        raise TypeError(f"time: expected a number of seconds, got {type(time).__name__}")
    if progress is not None:
        keywords["progress"] = progress
    return Plan(_tie.plan(problem, strategy, **keywords))


plan.__doc__ = (_tie.plan.__doc__ or "") + "\n\nReturns a tie.Plan (Plan.to_dict(): the document)."
