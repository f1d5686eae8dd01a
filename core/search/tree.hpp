#pragma once
// States and a tree over them, structure-of-arrays and addressed by index (the graph stores
// indices, not pointers). Shared by every planner: a state is a sample until it is connected, a
// vertex while it is in the tree, and dead once pruned for good.
#include <cstdint>
#include <limits>
#include <vector>

#include "core/model/types.hpp"

namespace ritstar {

enum class StateStatus : std::uint8_t { kSample, kVertex, kDead };

class StateTree {
 public:
  static constexpr std::int32_t kNoParent = -1;

  explicit StateTree(int dim) : dim_(dim) {}

  int dim() const noexcept { return dim_; }
  std::uint32_t size() const noexcept { return static_cast<std::uint32_t>(status_.size()); }
  const double* state(std::uint32_t i) const noexcept { return states_.data() + static_cast<std::size_t>(i) * dim_; }
  const std::vector<double>& states() const noexcept { return states_; }

  // Appends a state (a sample, or a vertex without parent such as a root); returns its index.
  std::uint32_t add(const double* x, StateStatus status);

  StateStatus status(std::uint32_t i) const noexcept { return status_[i]; }
  void set_status(std::uint32_t i, StateStatus s) noexcept { status_[i] = s; }
  std::int32_t parent(std::uint32_t i) const noexcept { return parent_[i]; }
  double cost_to_come(std::uint32_t i) const noexcept { return g_[i]; }
  void set_root(std::uint32_t i) noexcept {
    status_[i] = StateStatus::kVertex;
    g_[i] = 0.0;
  }
  double edge_cost(std::uint32_t i) const noexcept { return edge_cost_[i]; }
  const std::vector<std::uint32_t>& children(std::uint32_t i) const noexcept { return children_[i]; }

  // Makes `parent` the parent of `child` with the given edge cost (rewiring when child is already
  // a vertex) and propagates the new cost-to-come to child's subtree. Returns true when child was
  // already a vertex (a rewiring).
  bool connect(std::uint32_t parent, std::uint32_t child, double edge_cost);

  // Removes v and its subtree from the tree (parent links and costs cleared); calls
  // on_removed(u) for every removed vertex, v first. Their statuses are the caller's to set.
  template <class F>
  void disconnect_subtree(std::uint32_t v, F&& on_removed);

  // Recomputes every edge cost below `root` with cost(parent, child) and the costs-to-come.
  template <class F>
  void recost(std::uint32_t root, F&& cost);

  // The states from the root to v.
  Path path_to(std::uint32_t v) const;

 private:
  void propagate(std::uint32_t root);

  int dim_;
  std::vector<double> states_;
  std::vector<StateStatus> status_;
  std::vector<std::int32_t> parent_;
  std::vector<double> g_;
  std::vector<double> edge_cost_;
  std::vector<std::vector<std::uint32_t>> children_;
  std::vector<std::uint32_t> stack_;
};

template <class F>
void StateTree::disconnect_subtree(std::uint32_t v, F&& on_removed) {
  if (parent_[v] != kNoParent) {
    auto& siblings = children_[static_cast<std::size_t>(parent_[v])];
    for (std::size_t k = 0; k < siblings.size(); ++k) {
      if (siblings[k] == v) {
        siblings.erase(siblings.begin() + static_cast<std::ptrdiff_t>(k));
        break;
      }
    }
  }
  stack_.assign(1, v);
  while (!stack_.empty()) {
    const std::uint32_t u = stack_.back();
    stack_.pop_back();
    for (const std::uint32_t c : children_[u]) stack_.push_back(c);
    children_[u].clear();
    parent_[u] = kNoParent;
    g_[u] = std::numeric_limits<double>::infinity();
    on_removed(u);
  }
}

template <class F>
void StateTree::recost(std::uint32_t root, F&& cost) {
  stack_.assign(1, root);
  while (!stack_.empty()) {
    const std::uint32_t v = stack_.back();
    stack_.pop_back();
    for (const std::uint32_t c : children_[v]) {
      edge_cost_[c] = cost(v, c);
      g_[c] = g_[v] + edge_cost_[c];
      stack_.push_back(c);
    }
  }
}

}  // namespace ritstar
