#pragma once
// Open-addressing containers for the asymmetric searches' edge bookkeeping (AIT*, EIT*, APT*):
// a map keyed by a 64-bit edge key and an indexed binary heap. The searches touch these on every
// edge they queue, re-key or look up (tens of millions of times a run, since EIT* restarts its
// reverse search every batch, IJRR 2022 Sec. 5), where std::set and std::unordered_map spend most
// of their time allocating nodes and chasing pointers. Neither container's iteration order is
// ever observable by a planner, so results do not depend on them.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace ritstar {

// A map from 64-bit keys to V with linear probing and backward-shift deletion. The key ~0 is
// reserved (edge keys pack two 32-bit state ids, and no state id is 2^32 - 1).
template <class V>
class FlatU64Map {
 public:
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};

  std::size_t size() const noexcept { return size_; }
  bool contains(std::uint64_t key) const noexcept { return find(key) != nullptr; }
  const V* find(std::uint64_t key) const noexcept {
    if (size_ == 0) return nullptr;
    for (std::size_t i = slot(key);; i = (i + 1) & mask_) {
      if (keys_[i] == key) return &values_[i];
      if (keys_[i] == kEmpty) return nullptr;
    }
  }
  V* find(std::uint64_t key) noexcept { return const_cast<V*>(static_cast<const FlatU64Map*>(this)->find(key)); }
  // Inserts (key, value) unless key is present; returns the stored value (valid until the next
  // insertion) and whether it was inserted.
  std::pair<V*, bool> try_emplace(std::uint64_t key, const V& value) {
    if ((size_ + 1) * 4 > keys_.size() * 3) {
      if (V* present = find(key)) return {present, false};
      grow();
    }
    std::size_t i = slot(key);
    for (; keys_[i] != kEmpty; i = (i + 1) & mask_)
      if (keys_[i] == key) return {&values_[i], false};
    keys_[i] = key;
    values_[i] = value;
    ++size_;
    return {&values_[i], true};
  }
  V& operator[](std::uint64_t key) { return *try_emplace(key, V{}).first; }
  bool erase(std::uint64_t key) noexcept {
    if (size_ == 0) return false;
    std::size_t i = slot(key);
    for (; keys_[i] != key; i = (i + 1) & mask_)
      if (keys_[i] == kEmpty) return false;
    // Backward shift: later members of the probe run move into the hole when their home slot
    // does not lie cyclically in (hole, their slot].
    for (std::size_t j = (i + 1) & mask_; keys_[j] != kEmpty; j = (j + 1) & mask_) {
      const std::size_t home = slot(keys_[j]);
      if (((j - home) & mask_) >= ((j - i) & mask_)) {
        keys_[i] = keys_[j];
        values_[i] = std::move(values_[j]);
        i = j;
      }
    }
    keys_[i] = kEmpty;
    --size_;
    return true;
  }
  void clear() noexcept {
    if (size_ == 0) return;
    std::fill(keys_.begin(), keys_.end(), kEmpty);
    size_ = 0;
  }

 private:
  std::size_t slot(std::uint64_t key) const noexcept {
    // A 64-bit finaliser (MurmurHash3 fmix64): edge keys are highly structured.
    key ^= key >> 33;
    key *= 0xff51afd7ed558ccdULL;
    key ^= key >> 33;
    key *= 0xc4ceb9fe1a85ec53ULL;
    key ^= key >> 33;
    return static_cast<std::size_t>(key) & mask_;
  }
  void grow() {
    std::vector<std::uint64_t> keys = std::move(keys_);
    std::vector<V> values = std::move(values_);
    const std::size_t capacity = keys.empty() ? 16 : 2 * keys.size();
    keys_.assign(capacity, kEmpty);
    values_.assign(capacity, V{});
    mask_ = capacity - 1;
    size_ = 0;
    for (std::size_t i = 0; i < keys.size(); ++i)
      if (keys[i] != kEmpty) try_emplace(keys[i], values[i]);
  }

  std::vector<std::uint64_t> keys_;
  std::vector<V> values_;
  std::size_t size_ = 0;
  std::size_t mask_ = 0;
};

// A d-ary min-heap of Entry (ordered by Entry::operator<, which must be a strict total order so
// that the pop sequence does not depend on the heap's layout) whose entries can be found, re-keyed
// and removed: Handles records each entry's position (set(entry, index), remove(entry)). Four
// children a node: half the levels of a binary heap, and the children side by side in memory,
// so a pop's sift-down touches fewer cache lines (AIT*'s queues, issue 13).
template <class Entry, class Handles, std::size_t kArity = 4>
class IndexedHeap {
 public:
  bool empty() const noexcept { return items_.empty(); }
  std::size_t size() const noexcept { return items_.size(); }
  const Entry& top() const noexcept { return items_.front(); }
  const Entry& at(std::size_t i) const noexcept { return items_[i]; }
  const std::vector<Entry>& items() const noexcept { return items_; }
  Handles& handles() noexcept { return handles_; }
  const Handles& handles() const noexcept { return handles_; }

  void push(const Entry& e) {
    items_.push_back(e);
    sift_up(items_.size() - 1);
  }
  // Replaces the entry at i (same identity, new key).
  void replace(std::size_t i, const Entry& e) {
    const bool smaller = e < items_[i];
    items_[i] = e;
    if (smaller) sift_up(i);
    else sift_down(i);
  }
  void erase_at(std::size_t i) {
    handles_.remove(items_[i]);
    const std::size_t last = items_.size() - 1;
    if (i != last) {
      items_[i] = items_[last];
      items_.pop_back();
      if (i > 0 && items_[i] < items_[(i - 1) / kArity])
        sift_up(i);
      else sift_down(i);
    } else {
      items_.pop_back();
    }
  }
  void clear() {
    for (const Entry& e : items_) handles_.remove(e);
    items_.clear();
  }

 private:
  void place(std::size_t i, const Entry& e) {
    items_[i] = e;
    handles_.set(e, i);
  }
  void sift_up(std::size_t i) {
    const Entry e = items_[i];
    while (i > 0) {
      const std::size_t parent = (i - 1) / kArity;
      if (!(e < items_[parent])) break;
      place(i, items_[parent]);
      i = parent;
    }
    place(i, e);
  }
  void sift_down(std::size_t i) {
    const Entry e = items_[i];
    const std::size_t n = items_.size();
    for (;;) {
      const std::size_t first = kArity * i + 1;
      if (first >= n) break;
      std::size_t child = first;
      const std::size_t end = std::min(first + kArity, n);
      for (std::size_t c = first + 1; c < end; ++c)
        if (items_[c] < items_[child]) child = c;
      if (!(items_[child] < e)) break;
      place(i, items_[child]);
      i = child;
    }
    place(i, e);
  }

  std::vector<Entry> items_;
  Handles handles_;
};

}  // namespace ritstar
