#pragma once
/// @file One tree of TDCSP-RRT (section VII): every node holds a configuration, its tick, its
/// parent, its variable restrictions and the arc flags at its configuration; nearest
/// neighbours come from OMPL's GNAT (exact search, a weighted Euclidean metric).

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "stratagem/core/interval_union.h"
#include "stratagem/temporal/restrictions.h"

namespace stratagem::planning {

/// A growing tree. Node ids are dense, from 0, in insertion order.
class SearchTree {
 public:
  /// No parent: a root.
  static constexpr std::int64_t kNoParent = -1;

  /// An empty tree of configurations of `weights.size()` values, each node with `arc_count`
  /// flags; distances are sqrt(sum_i (w_i (a_i - b_i))^2). Pre-condition: weights > 0.
  SearchTree(Eigen::VectorXd weights, std::size_t arc_count);
  ~SearchTree();
  SearchTree(const SearchTree&) = delete;
  SearchTree& operator=(const SearchTree&) = delete;

  /// Adds a node and returns its id.
  std::size_t add(std::int64_t parent, Tick tick, const Eigen::VectorXd& q,
                  const temporal::Restrictions& restrictions, std::span<const std::uint8_t> flags);
  /// Number of nodes.
  std::size_t size() const { return ticks_.size(); }
  /// The configuration of node i.
  Eigen::Map<const Eigen::VectorXd> q(std::size_t i) const {
    return {configurations_.data() + i * dof(), static_cast<Eigen::Index>(dof())};
  }
  /// The parent of node i (kNoParent for a root).
  std::int64_t parent(std::size_t i) const { return parents_[i]; }
  /// The tick of node i (ticks from its tree's root).
  Tick tick(std::size_t i) const { return ticks_[i]; }
  /// The restrictions of node i.
  const temporal::Restrictions& restrictions(std::size_t i) const { return restrictions_[i]; }
  /// The ArcFlag bits of every arc at node i.
  std::span<const std::uint8_t> flags(std::size_t i) const {
    return {flags_.data() + i * arc_count_, arc_count_};
  }
  /// The node nearest to q, the newest of equally near ones. Pre-condition: not empty.
  std::size_t nearest(const Eigen::VectorXd& q) const;
  /// The weighted distance between two configurations.
  double distance(const Eigen::Ref<const Eigen::VectorXd>& a,
                  const Eigen::Ref<const Eigen::VectorXd>& b) const;
  /// Node ids from the root to node i.
  std::vector<std::size_t> pathTo(std::size_t i) const;

 private:
  std::size_t dof() const { return static_cast<std::size_t>(weights_.size()); }

  struct Index;
  Eigen::VectorXd weights_;
  std::size_t arc_count_;
  std::vector<double> configurations_;
  std::vector<std::int64_t> parents_;
  std::vector<Tick> ticks_;
  std::vector<temporal::Restrictions> restrictions_;
  std::vector<std::uint8_t> flags_;
  std::unique_ptr<Index> index_;
  mutable Eigen::VectorXd query_;
};

}  // namespace stratagem::planning
