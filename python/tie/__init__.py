"""tie: time-informed exploration for time-optimal kinodynamic planning, from Python.

The same C++ engine as the ``tie`` command-line tool (docs/python.md):

* ``load_problem(path)`` / ``Problem(**fields)``: a problem, checked like a problem file;
* ``ReachLibrary.build(problem, ...)``: its reachability library, with ``sample`` (Algorithm 1)
  and ``inside`` (Algorithm 2) on numpy arrays, bit-identical to ``tie sample`` / ``tie inside``;
* ``plan(problem, strategy, ...)``: the batch-aware SST; a ``Plan`` (cost, states, controls,
  steps, progress, stats as attributes; ``to_dict()`` is the document of ``tie plan``);
* ``strategies()``: the exploration strategies and their options;
* ``__version__`` and ``version()`` (the line of ``tie --version``, with the kernels' vector ISA).

Bad input raises ValueError (FileNotFoundError for a missing problem file) with the engine's
message. The GIL is released while libraries are built, kernels run and plans are made.
"""

from ._plan import Plan, PlanStats, plan
from ._tie import Problem, ReachLibrary, __version__, load_problem, strategies, version

__all__ = ["Plan", "PlanStats", "Problem", "ReachLibrary", "__version__", "load_problem", "plan",
           "strategies", "version"]
