"""Assembly planning (method.md §9): graphs of connections, AND/OR graphs, states, best plans.

Parts are bits of Python integers (masks), so subassemblies are ints and any
product size works. The disassembly view decides feasibility: a subassembly S
splits into S1 and S2 (both connected in the graph of connections) when some
direction d lets S1 translate away from S2: for every connection (a, b) between
them, d is one of the connection's free directions (``a`` moving away from
``b``; -d when ``a`` is in S2), no declared blocking pair forbids d, and no
precedence constraint is broken (a connection that must be made *before* one of
the connections of S cannot be made by the last task that completes S).

Costs (documented in docs/assembly.md):
* a task costs the sum of the costs of the connections it makes (defaults by
  kind: plane 1, cylindrical 2, prismatic 2, snap 3, press_fit 4, screw 5, weld 6);
* stability: an intermediate subassembly costs ``stability_weight`` (0.5) per
  residual degree of freedom of the connections inside it, in every intermediate
  state it stands in (sequences) or once (trees);
* optional gripper-change and robot-change costs between consecutive tasks.
"""

from __future__ import annotations

from ..errors import Infeasible, TooLarge  # noqa: F401 - the package's public API
from .andor import AndOr, Tree, best_tree, build_and_or, iter_trees, tree_cost  # noqa: F401
from .counts import bell, closed_form_counts  # noqa: F401
from .exact import DenseResult, chain_exact, dense_exact  # noqa: F401
from .plan import Plan, plan  # noqa: F401
from ..model.schema import RESIDUAL_DOF  # noqa: F401 - one home, in the model
from .problem import DEFAULT_COSTS, SECONDS_PER_COST, STABILITY_WEIGHT, Conn, Problem, problem_from_product  # noqa: F401
from .schedule import Schedule, best_schedule, schedule_tree  # noqa: F401
from .search import anytime_tree, direction_text, explain_infeasible  # noqa: F401
from .states import StateGraph, best_sequences, build_states, sequence_cost, state_penalty  # noqa: F401
