#pragma once
// A binary min-heap over vertex ids with one entry per vertex and changeable keys: memory
// is O(vertices), whatever the number of tents (no stale entries pile up). Each entry holds
// its key, so that a sift compares neighbouring memory instead of reading a key per vertex
// from all over the mesh.

#include <utility>
#include <vector>

namespace tents {

class IndexedHeap {
 public:
  explicit IndexedHeap(int size) : position_(size, -1) {}
  bool empty() const { return heap_.empty(); }
  int top() const { return heap_.front().vertex; }
  bool contains(int v) const { return position_[v] >= 0; }
  void set(int v, double key) {
    if (position_[v] < 0) {
      position_[v] = static_cast<int>(heap_.size());
      heap_.push_back({key, v});
    }
    heap_[position_[v]].key = key;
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
  struct Entry {
    double key;
    int vertex;
  };
  static bool less(const Entry& a, const Entry& b) {  // ties by vertex id, for reproducible meshes
    return a.key < b.key || (a.key == b.key && a.vertex < b.vertex);
  }
  void swap_at(int i, int j) {
    std::swap(heap_[i], heap_[j]);
    position_[heap_[i].vertex] = i;
    position_[heap_[j].vertex] = j;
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
  std::vector<Entry> heap_;
  std::vector<int> position_;
};

}  // namespace tents
