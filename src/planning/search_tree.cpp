#include "stratagem/planning/search_tree.h"

#include <algorithm>
#include <iostream>  // before OMPL's GNAT header, which uses std::cout without including it
#include <limits>

#include <ompl/datastructures/NearestNeighborsGNATNoThreadSafety.h>

namespace stratagem::planning {

/// The GNAT over node ids; the id kQuery stands for the query configuration.
struct SearchTree::Index {
  static constexpr std::size_t kQuery = std::numeric_limits<std::size_t>::max();
  ompl::NearestNeighborsGNATNoThreadSafety<std::size_t> gnat;
  std::vector<std::size_t> ties;  ///< nodes at the nearest distance (reused storage)
};

SearchTree::SearchTree(Eigen::VectorXd weights, std::size_t arc_count)
    : weights_(std::move(weights)),
      arc_count_(arc_count),
      index_(std::make_unique<Index>()),
      query_(weights_.size()) {
  index_->gnat.setDistanceFunction([this](const std::size_t& a, const std::size_t& b) {
    const auto qa =
        a == Index::kQuery ? Eigen::Map<const Eigen::VectorXd>(query_.data(), query_.size()) : q(a);
    const auto qb =
        b == Index::kQuery ? Eigen::Map<const Eigen::VectorXd>(query_.data(), query_.size()) : q(b);
    return distance(qa, qb);
  });
}

SearchTree::~SearchTree() = default;

std::size_t SearchTree::add(std::int64_t parent, Tick tick, const Eigen::VectorXd& q,
                            const temporal::Restrictions& restrictions,
                            std::span<const std::uint8_t> flags) {
  const std::size_t id = ticks_.size();
  configurations_.insert(configurations_.end(), q.data(), q.data() + q.size());
  parents_.push_back(parent);
  ticks_.push_back(tick);
  restrictions_.push_back(restrictions);
  flags_.insert(flags_.end(), flags.begin(), flags.end());
  index_->gnat.add(id);
  return id;
}

std::size_t SearchTree::nearest(const Eigen::VectorXd& q) const {
  query_ = q;
  const std::size_t any = index_->gnat.nearest(Index::kQuery);
  // Equally near nodes are common (a wait repeats its parent's configuration), and which one
  // GNAT returns depends on its own unseeded sampling: take the newest, for the same plan from
  // the same seed.
  index_->gnat.nearestR(Index::kQuery, distance(this->q(any), q), index_->ties);
  return *std::max_element(index_->ties.begin(), index_->ties.end());
}

double SearchTree::distance(const Eigen::Ref<const Eigen::VectorXd>& a,
                            const Eigen::Ref<const Eigen::VectorXd>& b) const {
  return (weights_.array() * (a - b).array()).matrix().norm();
}

std::vector<std::size_t> SearchTree::pathTo(std::size_t i) const {
  std::vector<std::size_t> path;
  for (auto n = static_cast<std::int64_t>(i); n != kNoParent;
       n = parents_[static_cast<std::size_t>(n)]) {
    path.push_back(static_cast<std::size_t>(n));
  }
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace stratagem::planning
