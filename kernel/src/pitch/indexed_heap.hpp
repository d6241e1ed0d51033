#pragma once
// A binary min-heap over vertex ids with one entry per vertex and changeable keys: memory
// is O(vertices), whatever the number of tents (no stale entries pile up).

#include <utility>
#include <vector>

namespace tents {

class IndexedHeap {
 public:
  explicit IndexedHeap(int size) : position_(size, -1), key_(size, 0.0) {}
  bool empty() const { return heap_.empty(); }
  int top() const { return heap_.front(); }
  bool contains(int v) const { return position_[v] >= 0; }
  void set(int v, double key) {
    if (position_[v] < 0) {
      position_[v] = static_cast<int>(heap_.size());
      heap_.push_back(v);
    }
    key_[v] = key;
    sift_up(position_[v]);
    sift_down(position_[v]);
  }
  void remove(int v) {
    const int at = position_[v];
    if (at < 0) return;
    swap_at(at, static_cast<int>(heap_.size()) - 1);
    heap_.pop_back();
    position_[v] = -1;
    if (at < static_cast<int>(heap_.size())) {
      sift_up(at);
      sift_down(at);
    }
  }

 private:
  bool less(int a, int b) const {  // ties by vertex id, for reproducible meshes
    return key_[a] < key_[b] || (key_[a] == key_[b] && a < b);
  }
  void swap_at(int i, int j) {
    std::swap(heap_[i], heap_[j]);
    position_[heap_[i]] = i;
    position_[heap_[j]] = j;
  }
  void sift_up(int i) {
    while (i > 0 && less(heap_[i], heap_[(i - 1) / 2])) {
      swap_at(i, (i - 1) / 2);
      i = (i - 1) / 2;
    }
  }
  void sift_down(int i) {
    const int n = static_cast<int>(heap_.size());
    for (;;) {
      int best = i;
      for (int c = 2 * i + 1; c <= 2 * i + 2 && c < n; ++c) {
        if (less(heap_[c], heap_[best])) best = c;
      }
      if (best == i) return;
      swap_at(i, best);
      i = best;
    }
  }
  std::vector<int> heap_;
  std::vector<int> position_;
  std::vector<double> key_;
};

}  // namespace tents
