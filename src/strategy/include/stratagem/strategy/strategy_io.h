#pragma once
/// @file Strict loading and writing of strategy YAML files (FORMATS.md, "Strategy").

#include <cstddef>
#include <filesystem>
#include <string>

#include "stratagem/strategy/strategy_graph.h"

namespace stratagem::strategy {

/// The most nodes a strategy may have, its sub-strategies inlined (expandHierarchy): its
/// temporal network is then decided in about a second, where 10,000 nodes take 14 s and 2.4 GB.
inline constexpr std::size_t kMaxStrategyNodes = 2000;
/// The most arcs and conditional arcs a strategy may have, its sub-strategies inlined.
inline constexpr std::size_t kMaxStrategyArcs = 20000;
/// The deepest nesting of sub-strategies below the top strategy (a file including one that
/// includes one ...).
inline constexpr std::size_t kMaxSubStrategyDepth = 64;

/// Loads a strategy file and, recursively, the sub-strategy files its arcs name (relative to the
/// including file; a file included twice is loaded once and shared). `robot` and `scene` are
/// resolved against the file's folder but need not exist. Every problem throws InputError with
/// the file, 1-based line and column, key and value: YAML syntax errors, an empty file, unknown
/// or duplicate keys, missing required keys, wrong types, reversed intervals, negative durations
/// and radii, angles outside [0, 180], unknown quantities and region types, regions that do not
/// fit their quantity, undefined or duplicate node ids, fewer than 2 nodes, missing or
/// self-including sub-strategy files, and arcs that are not a DAG from start to target (see
/// checkStructure). Node ids may not contain '/' or '#' (kept for generated ids). Bounded work
/// on hostile files: sub-strategies nested deeper than kMaxSubStrategyDepth, more than
/// kMaxStrategyNodes nodes or kMaxStrategyArcs arcs with the sub-strategies inlined (a file
/// included many times counts each time), and files the YAML reader refuses (size, alias
/// expansion: yaml_io::parseFile) throw InputError too.
StrategyGraph loadStrategy(const std::filesystem::path& file);

/// Loads a strategy from `text` (the file format; JSON, being YAML, too) as loadStrategy loads
/// a file, as if it were the file `as_file`: messages name it, and its robot, scene and
/// sub-strategy files resolve against its folder.
StrategyGraph parseStrategy(const std::string& text, const std::filesystem::path& as_file);

/// The strategy file text of `graph` (FORMATS.md "Strategy"), such that loading it gives the
/// same graph back: same name, nodes, arcs and conditional arcs in the same order, every number
/// exact (shortest form, `.inf` for infinite bounds), angles in the `_deg` keys they were read
/// from. `robot`, `scene` and each sub-strategy's file (its graph's `source`, or the `path` as
/// written when the sub-graph has no source) are written relative to `folder`, the folder the
/// text will be saved in; with an empty `folder` they are written as they are held. Defaults
/// are left out (a `[0, .inf]` duration, a `world` region frame, an identity offset, an
/// infinite `z` range). Comments and key order of the file the graph came from are not kept.
/// Pre-condition: the graph is one loadStrategy can give (checkStructure holds, ids without
/// '/' or '#'); an empty duration or window has no file form and throws UsageError.
std::string strategyYaml(const StrategyGraph& graph, const std::filesystem::path& folder = {});

/// Writes strategyYaml(graph, file's folder) to `file` (sub-strategy files are referenced, not
/// written). Throws InputError when the file cannot be written.
void writeStrategy(const std::filesystem::path& file, const StrategyGraph& graph);

}  // namespace stratagem::strategy
