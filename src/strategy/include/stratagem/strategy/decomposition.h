#pragma once
/// @file Decomposition of a strategy at its cut nodes, to plan the parts in sequence (sections
/// VII and VIII of the paper: experiments A, B and C are planned "linearised").

#include <vector>

#include "stratagem/strategy/strategy_graph.h"

namespace stratagem::strategy {

/// The strategy split at its cut nodes: the nodes other than start and target that lie on
/// every start -> target path (dominators of the target) and carry node constraints, grasp or
/// release an object, or begin or end an arc that allows contacts. With cut nodes
/// c_1 ... c_k (in path order) the result is k + 1 segments; segment i runs from c_i to c_{i+1}
/// (c_0 = start, c_{k+1} = target), holds the nodes reachable from c_i that reach c_{i+1}, in the
/// original order between its start and target, and every arc between them; a cut node is the
/// target of one segment and the start of the next and keeps its constraints in both. A
/// conditional arc goes into the first segment holding both its ends; one that crosses segments
/// is left out (planning ignores conditional arcs; execution uses the whole graph). Segments are
/// named "NAME#1", "NAME#2", ...; a graph without cut nodes yields itself, unchanged.
///
/// Windows stay ABSOLUTE, as written (t = 0 at the start of the whole strategy). The planner of
/// segment i, having reached c_i at time t_i (ticks or seconds), must shift every window of the
/// segment by -t_i (TimeUnion::shift(-t_i)) so that the segment's start is at 0; durations need
/// no change. Pre-condition: the graph passes checkStructure.
std::vector<StrategyGraph> decomposeAtCutNodes(const StrategyGraph& graph);

}  // namespace stratagem::strategy
