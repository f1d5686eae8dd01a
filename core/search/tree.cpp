#include "core/search/tree.hpp"

#include <algorithm>

namespace ritstar {

std::uint32_t StateTree::add(const double* x, StateStatus status) {
  const auto id = size();
  states_.insert(states_.end(), x, x + dim_);
  status_.push_back(status);
  parent_.push_back(kNoParent);
  g_.push_back(std::numeric_limits<double>::infinity());
  edge_cost_.push_back(0.0);
  children_.emplace_back();
  return id;
}

bool StateTree::connect(std::uint32_t parent, std::uint32_t child, double edge_cost) {
  const bool rewiring = status_[child] == StateStatus::kVertex && parent_[child] != kNoParent;
  if (rewiring) {
    auto& siblings = children_[static_cast<std::size_t>(parent_[child])];
    siblings.erase(std::find(siblings.begin(), siblings.end(), child));
  }
  status_[child] = StateStatus::kVertex;
  parent_[child] = static_cast<std::int32_t>(parent);
  children_[parent].push_back(child);
  edge_cost_[child] = edge_cost;
  g_[child] = g_[parent] + edge_cost;
  propagate(child);
  return rewiring;
}

void StateTree::propagate(std::uint32_t root) {
  stack_.assign(children_[root].begin(), children_[root].end());
  while (!stack_.empty()) {
    const std::uint32_t v = stack_.back();
    stack_.pop_back();
    g_[v] = g_[static_cast<std::size_t>(parent_[v])] + edge_cost_[v];
    for (const std::uint32_t c : children_[v]) stack_.push_back(c);
  }
}

Path StateTree::path_to(std::uint32_t v) const {
  std::vector<std::uint32_t> chain;
  for (std::int32_t u = static_cast<std::int32_t>(v); u != kNoParent; u = parent_[static_cast<std::size_t>(u)])
    chain.push_back(static_cast<std::uint32_t>(u));
  std::reverse(chain.begin(), chain.end());
  Path path;
  path.dim = dim_;
  for (const std::uint32_t u : chain) path.waypoints.insert(path.waypoints.end(), state(u), state(u) + dim_);
  return path;
}

}  // namespace ritstar
