#include "tents/pitch/pitcher.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "distinct_cones.hpp"
#include "indexed_heap.hpp"
#include "largest_true_double.hpp"
#include "parallel_pitcher.hpp"
#include "progress_rule.hpp"
#include "tents/mesh/dimension.hpp"
#include "tents/number/error.hpp"
#include "tents/pitch/apex_guess.hpp"
#include "tents/pitch/double_decision_pitcher.hpp"
#include "tents/predicates/acute.hpp"
#include "tents/predicates/apex_face.hpp"
#include "tents/predicates/causal_face.hpp"
#include "tents/predicates/orientation.hpp"

namespace tents {

std::optional<Heuristic> heuristic_from_name(const std::string& name) {
  if (name == "lowest-apex") return Heuristic::lowest_apex;
  if (name == "face-angle") return Heuristic::optimal_face_angle;
  if (name == "max-volume") return Heuristic::max_volume;
  if (name == "lowest-node") return Heuristic::lowest_node;
  return std::nullopt;
}

const char* heuristic_name(Heuristic heuristic) {
  switch (heuristic) {
    case Heuristic::lowest_apex:
      return "lowest-apex";
    case Heuristic::optimal_face_angle:
      return "face-angle";
    case Heuristic::max_volume:
      return "max-volume";
    case Heuristic::lowest_node:
      return "lowest-node";
  }
  return "?";
}

namespace {

constexpr int kMaxExtraCones = 2;

// The pitcher's causality decisions: exact (every pitch), or plain double for `tents bench`
// alone (make_double_decision_pitcher), to measure what exactness costs in the same code.
// Face<Dim> decides the probes of one apex search, with what depends on space alone
// prepared once: the same structure for both, so that the benchmark compares decisions.
struct ExactDecisions {
  template <int Dim>
  static bool causal(const FaceCoordinates<Dim, double>& face, std::span<const Cone> cones) {
    return face_is_causal<Dim, double, double>(face, cones);
  }
  template <int Dim>
  using Face = ApexFace<Dim>;
};
struct DoubleDecisions {
  template <int Dim>
  static bool causal(const FaceCoordinates<Dim, double>& face, std::span<const Cone> cones) {
    const FaceGradient<double, Dim> g = face_gradient<double, Dim>(face);
    if (g.det == 0.0) return false;
    for (const Cone& cone : cones) {
      if (cone_margin(g, cone) < 0.0) return false;
    }
    return true;
  }
  // The same doubles as causal() (face_gradient's formulas), det and adj(Dm) kept.
  template <int Dim>
  class Face {
   public:
    void prepare(const FaceCoordinates<Dim, double>& face, int slot, std::span<const Cone> cones) {
      face_ = face;
      slot_ = slot;
      cones_ = cones;
      Matrix<double, Dim> rows{};
      for (int i = 0; i < Dim; ++i) {
        for (int j = 0; j < Dim; ++j) rows[i][j] = face.space[i + 1][j] - face.space[0][j];
      }
      det_ = determinant<double, Dim>(rows);
      adj_ = adjugate<double, Dim>(rows);
    }
    bool causal(double t) {
      face_.time[slot_] = t;
      if (det_ == 0.0) return false;
      FaceGradient<double, Dim> g{det_, {}};
      std::array<double, Dim> rise{};
      for (int i = 0; i < Dim; ++i) rise[i] = face_.time[i + 1] - face_.time[0];
      for (int i = 0; i < Dim; ++i) {
        double sum = adj_[i][0] * rise[0];
        for (int j = 1; j < Dim; ++j) sum += adj_[i][j] * rise[j];
        g.w[i] = sum;
      }
      for (const Cone& cone : cones_) {
        if (cone_margin(g, cone) < 0.0) return false;
      }
      return true;
    }

   private:
    FaceCoordinates<Dim, double> face_{};
    int slot_ = 0;
    std::span<const Cone> cones_;
    double det_ = 0.0;
    Matrix<double, Dim> adj_{};
  };
};

template <int Dim, class Decide = ExactDecisions>
class PitcherImpl final : public RoundPitcher {
 public:
  PitcherImpl(const SpaceMesh& mesh, std::span<const double> times, std::span<const Cone> cones,
              const PitchOptions& options, TentSink& sink, std::span<const Cone> rule_cones)
      : mesh_(mesh),
        options_(options),
        sink_(sink),
        time_(times.begin(), times.end()),
        cone_(cones.begin(), cones.end()),
        guess_cone_(cone_.size()),
        vertex_id_(mesh.vertex_count(), -1),
        last_tent_(mesh.vertex_count(), -1),
        last_level_(mesh.vertex_count(), -1),
        heap_(mesh.vertex_count()),
        waiting_(mesh.vertex_count()),
        faces_(static_cast<std::size_t>(mesh.largest_star())) {
    precompute_gradients();
    check_initial_front();
    for (std::size_t v = 0; v < cone_.size(); ++v) guess_cone_[v] = guess_cone(cone_[v]);
    if (!rule_cones.empty() && rule_cones.size() != cone_.size()) {
      throw std::invalid_argument("make_pitcher: " + std::to_string(rule_cones.size()) +
                                  " rule cones for " + std::to_string(cone_.size()) +
                                  " vertices (one per vertex, or none)");
    }
    rule_ = make_progress_rule(
        mesh_, rule_cones.empty() ? std::span<const Cone>(cone_) : rule_cones, options_);
    if (rule_) tent_bound_ = rule_->tent_bound(front());
    for (int v = 0; v < mesh_.vertex_count(); ++v) {
      if (mesh_.active(v)) vertex_id_[v] = sink_.add_vertex(mesh_.point(v), time_[v], cone_[v]);
    }
    stats_.min_height = HUGE_VAL;
    for (int v = 0; v < mesh_.vertex_count(); ++v) refresh(v);
  }

  std::optional<TentProposal> propose() override {
    // Ready bases first; one that waits (ngstents' readiness) only when none is ready.
    while (!heap_.empty() || !waiting_.empty()) {
      IndexedHeap& from = heap_.empty() ? waiting_ : heap_;
      const int p = from.top();
      if (auto tent = propose_at(p)) return tent;
      from.remove(p);  // stuck for now; a neighbour's tent may free it (refresh)
    }
    return std::nullopt;
  }

  std::optional<TentProposal> propose_at(int p) override {
    if (!legal(p)) return std::nullopt;
    const std::optional<double> apex = highest_apex(p, time_[p], rule_ceiling(p), {});
    if (!apex || *apex <= time_[p]) return std::nullopt;
    TentProposal tent;
    tent.base = p;
    tent.bottom = time_[p];
    tent.apex = *apex;
    tent.capped = tent.apex == options_.end_time;
    remember(tent.base, tent.apex, nullptr);
    return tent;
  }

  bool candidate(int v) const override { return heap_.contains(v) || waiting_.contains(v); }
  const IndexedHeap& candidates() const override { return heap_; }
  std::span<const double> front_times() const override { return time_; }
  int lowest_candidate() const override {
    if (!heap_.empty()) return heap_.top();
    return waiting_.empty() ? -1 : waiting_.top();
  }

  std::unique_ptr<RoundPitcher> worker_copy() const override {
    return std::make_unique<PitcherImpl>(*this);
  }

  void follow(int base, double apex, const Cone& cone) override {
    ++front_version_;
    time_[base] = apex;
    cone_[base] = cone;
    guess_cone_[base] = guess_cone(cone);
  }

  // parallel_pitch.hpp: the serial loop takes the lowest candidate by (time, id), and a
  // candidate below all its neighbours keeps its tent whatever is pitched elsewhere, as long
  // as its tent depends on its star alone: the element-reach rules' ceilings read the star's
  // times only and make no base wait; ngstents' readiness and the other keys are global.
  bool rounds_match_serial() const override {
    if (options_.heuristic != Heuristic::lowest_node) return false;
    switch (options_.mode) {
      case ProgressMode::paper:
      case ProgressMode::box:
      case ProgressMode::hybrid:
      case ProgressMode::erickson:
        return true;
      case ProgressMode::ngstents_edge:
      case ProgressMode::ngstents_vol:
        return false;
    }
    return false;
  }

  bool satisfies(const TentProposal& tent, const Cone& apex_cone) const override {
    if (built_here(tent) && (adds_no_constraint(tent.base, apex_cone) || built_for(apex_cone))) {
      return true;
    }
    const Cone extra[1] = {apex_cone};
    return all_faces_causal(tent.base, tent.apex, extra);
  }

  std::optional<double> highest_causal_apex(int base, double low, double high,
                                            const Cone& cone) override {
    if (base < 0 || base >= mesh_.vertex_count() || !legal(base)) return std::nullopt;
    const double floor = std::max(low, time_[base]);
    const Cone extra[1] = {cone};
    const std::optional<double> apex = highest_apex(base, floor, high, extra);
    if (!apex || *apex <= time_[base]) return std::nullopt;
    remember(base, *apex, &cone);
    return apex;
  }

  void set_aside(int base) override {
    heap_.remove(base);
    waiting_.remove(base);
  }

  bool adjust(TentProposal& tent, const Cone& apex_cone) override {
    const Cone extra[1] = {apex_cone};
    const std::optional<double> apex = highest_apex(tent.base, tent.bottom, tent.apex, extra);
    if (!apex || *apex <= tent.bottom) return false;
    tent.apex = *apex;
    tent.capped = tent.apex == options_.end_time;
    ++tent.adjustments;
    remember(tent.base, tent.apex, &apex_cone);
    return true;
  }

  void commit(const TentProposal& tent, const Cone& apex_cone) override {
    check_fresh(tent);
    if (!satisfies(tent, apex_cone)) {
      throw std::logic_error("commit: the tent is stale or not causal at its apex cone");
    }
    record(tent, apex_cone);
  }

  void commit_confirmed(const TentProposal& tent, const Cone& apex_cone) override {
    check_fresh(tent);
    record(tent, apex_cone);
  }

  void check_fresh(const TentProposal& tent) const {
    const int p = tent.base;
    if (p < 0 || p >= mesh_.vertex_count() || tent.bottom != time_[p] ||
        !(tent.apex > tent.bottom) || tent.apex > options_.end_time) {
      throw std::logic_error("commit: the tent is stale or not causal at its apex cone");
    }
  }

  void record(const TentProposal& tent, const Cone& apex_cone) {
    const int p = tent.base;
    if (rule_ && tent.apex < rule_ceiling(p)) ++stats_.below_rule_ceiling;
    const auto star = mesh_.star(p);
    const long top = sink_.add_vertex(mesh_.point(p), tent.apex, apex_cone);
    const long bottom = vertex_id_[p];

    dependencies_.clear();
    long level = 0;
    for (int element : star) {
      long below = -1;
      int below_vertex = -1;
      for (int v : mesh_.simplex(element)) {
        if (last_tent_[v] > below) {
          below = last_tent_[v];
          below_vertex = v;
        }
      }
      if (below >= 0) {
        if (std::find(dependencies_.begin(), dependencies_.end(), below) == dependencies_.end()) {
          dependencies_.push_back(below);
        }
        level = std::max(level, last_level_[below_vertex] + 1);
      }
    }

    simplices_.clear();
    int groups = 1;
    if (Dim == 1 && options_.split_1d && star.size() == 2 && try_split(p, tent.apex, top)) {
      groups = 2;
      ++stats_.split_tents;
    } else {
      for (int element : star) {
        for (int v : mesh_.simplex(element)) simplices_.push_back(v == p ? bottom : vertex_id_[v]);
        simplices_.push_back(top);
      }
    }

    TentView view;
    view.id = stats_.tents;
    view.base = p;
    view.bottom = tent.bottom;
    view.top = tent.apex;
    view.level = level;
    view.elements = star;
    view.dependencies = dependencies_;
    view.bottom_vertex = bottom;
    view.top_vertex = top;
    view.simplex_size = Dim + 2;
    view.simplices = simplices_;
    view.groups = groups;
    sink_.add_tent(view);

    const double height = tent.apex - tent.bottom;
    const long count = static_cast<long>(simplices_.size()) / (Dim + 2);
    ++stats_.tents;
    stats_.simplices += count;
    stats_.largest_group =
        std::max<int>(stats_.largest_group, groups == 1 ? static_cast<int>(count) : 1);
    stats_.levels = std::max(stats_.levels, level + 1);
    stats_.adjustments += tent.adjustments;
    stats_.capped += tent.capped ? 1 : 0;
    stats_.min_height = std::min(stats_.min_height, height);
    stats_.total_height += height;

    ++front_version_;
    time_[p] = tent.apex;
    cone_[p] = apex_cone;
    guess_cone_[p] = guess_cone(apex_cone);
    vertex_id_[p] = top;
    last_tent_[p] = view.id;
    last_level_[p] = level;
    refresh(p);
    for (int q : mesh_.neighbours(p)) refresh(q);
  }

  bool finished() const override {
    for (int v = 0; v < mesh_.vertex_count(); ++v) {
      if (mesh_.active(v) && time_[v] < options_.end_time) return false;
    }
    return true;
  }
  double front_time(int vertex) const override { return time_[vertex]; }
  const PitchStats& stats() const override { return stats_; }
  double rule_ceiling(int base) const override {
    if (!rule_ || !legal(base)) return options_.end_time;
    return std::min(options_.end_time, rule_->ceiling(base, front()));
  }
  std::optional<double> tent_bound() const override { return tent_bound_; }

 private:
  // The apex of the last proposal or search is known causal at e's cones (and at the cone it
  // was searched for, if any) for the front as it was then; the front changes only in
  // commit, which bumps the version.
  void remember(int base, double apex, const Cone* cone) {
    built_ = {base, apex, front_version_, cone != nullptr, cone != nullptr ? *cone : Cone{}};
  }
  bool built_here(const TentProposal& tent) const {
    return built_.base == tent.base && built_.apex == tent.apex &&
           built_.version == front_version_ && tent.bottom == time_[tent.base];
  }
  bool built_for(const Cone& cone) const { return built_.has_cone && same_cone(built_.cone, cone); }
  struct BuiltApex {
    int base = -1;
    double apex = 0.0;
    unsigned long version = 0;
    bool has_cone = false;
    Cone cone;
  };
  BuiltApex built_;
  unsigned long front_version_ = 0;

  using Gradient = std::array<double, Dim>;

  // Per simplex s: the barycentric gradients times 2^space_exponent_[s] and the measure
  // times 2^-(Dim space_exponent_[s]), computed on the edge vectors scaled by the power of
  // two that brings the longest to [1, 2). Near 1 at any scale (a double gradient ~1/h or
  // measure ~h^Dim would overflow or underflow for coordinates near 1e300 or 1e-300), and
  // the same numbers for a mesh scaled by any power of two. Constructions: guesses and keys.
  void precompute_gradients() {
    const auto count = static_cast<std::size_t>(mesh_.simplex_count());
    gradient_.resize(count * (Dim + 1));
    space_exponent_.resize(count);
    scaled_measure_.resize(count);
    constexpr double kFactorial = Dim == 1 ? 1.0 : Dim == 2 ? 2.0 : 6.0;
    for (int s = 0; s < mesh_.simplex_count(); ++s) {
      const auto ids = mesh_.simplex(s);
      Matrix<double, Dim> rows{};
      double largest = 0.0;
      for (int i = 0; i < Dim; ++i) {
        for (int j = 0; j < Dim; ++j) {
          rows[i][j] = mesh_.point(ids[i + 1])[j] - mesh_.point(ids[0])[j];
          largest = std::max(largest, std::fabs(rows[i][j]));
        }
      }
      const int exponent = largest > 0.0 && std::isfinite(largest) ? scale_exponent(largest) : 0;
      const double factor = power_of_two(-exponent);
      for (auto& row : rows) {
        for (double& x : row) x *= factor;
      }
      const auto scaled = barycentric_gradients_from_rows<double, Dim>(rows);
      const double det = determinant<double, Dim>(rows);
      for (int i = 0; i <= Dim; ++i) {
        for (int j = 0; j < Dim; ++j) gradient_[s * (Dim + 1) + i][j] = scaled[i][j] / det;
      }
      space_exponent_[s] = exponent;
      scaled_measure_[s] = std::fabs(det) / kFactorial;
    }
    // normalised_volume's unit: the mesh's largest element exponent over the slab's height,
    // both of which scale with the mesh and the times.
    int largest = 0;
    if (!space_exponent_.empty()) {
      largest = *std::max_element(space_exponent_.begin(), space_exponent_.end());
    }
    double lowest = options_.end_time;
    for (double t : time_) lowest = std::min(lowest, t);
    const double height = options_.end_time - lowest;
    volume_exponent_ =
        largest - (height > 0.0 && std::isfinite(height) ? scale_exponent(height) : 0);
  }

  void check_initial_front() {
    const int nv = mesh_.vertex_count();
    if (time_.size() != static_cast<std::size_t>(nv) ||
        cone_.size() != static_cast<std::size_t>(nv)) {
      throw std::invalid_argument("make_pitcher: " + std::to_string(time_.size()) + " times and " +
                                  std::to_string(cone_.size()) + " cones for " +
                                  std::to_string(nv) + " vertices (one of each per vertex)");
    }
    for (int v = 0; v < nv; ++v) {
      if (!std::isfinite(time_[v]) || time_[v] > options_.end_time) {
        throw InputError(mesh_.file(), mesh_.vertex_line(v),
                         "initial time of vertex " + std::to_string(v) +
                             " is not finite or lies above the slab end");
      }
    }
    for (int s = 0; s < mesh_.simplex_count(); ++s) {
      FaceCoordinates<Dim, double> face{};
      std::array<Cone, Dim + 1> cones{};
      for (int i = 0; i <= Dim; ++i) {
        const int v = mesh_.simplex(s)[i];
        for (int j = 0; j < Dim; ++j) face.space[i][j] = mesh_.point(v)[j];
        face.time[i] = time_[v];
        cones[i] = cone_[v];
      }
      if (!Decide::template causal<Dim>(face, cones)) {
        throw InputError(mesh_.file(), mesh_.simplex_line(s),
                         "the initial front is not causal on simplex " + std::to_string(s));
      }
    }
  }

  // Def. 6: no neighbour is lower; and the vertex has not reached T.
  bool legal(int p) const {
    if (!mesh_.active(p) || time_[p] >= options_.end_time) return false;
    for (int q : mesh_.neighbours(p)) {
      if (time_[q] < time_[p]) return false;
    }
    return true;
  }

  // Every new face (e, (x_p, t)) of the tent at p is causal at the cones of e's vertices and
  // at the extra (apex) cones. Exact.
  bool all_faces_causal(int p, double t, std::span<const Cone> extra) const {
    return prepare_faces(p, extra).all_causal(t);
  }

  // The faces of p's star with everything but the apex time filled in, for the probes of one
  // apex search: the points and the distinct cones are gathered once per search, not once per
  // probe, into buffers sized for the largest star (no allocation per tent).
  struct PreparedFace {
    FaceCoordinates<Dim, double> face;  // the apex's time aside: `apex` sets it per probe
    typename Decide::template Face<Dim> apex;
    std::array<Cone, Dim + 1 + kMaxExtraCones> cones;
    int count = 0;  // distinct cones; -1 when they do not fit (add_distinct throws on use)
    int apex_slot = 0;
    std::span<const int> ids;
  };
  class PreparedStar {
   public:
    PreparedStar(const PitcherImpl& pitcher, int p, std::span<const Cone> extra,
                 std::span<PreparedFace> faces, bool reorder)
        : pitcher_(pitcher), p_(p), extra_(extra), faces_(faces), reorder_(reorder) {}
    // The answer is a conjunction, so the order of the faces changes the cost alone: the face
    // that failed last (or the one the guess says binds) goes first, and a probe just above
    // the apex is then refused by one decision instead of by half the star's. Not when a face
    // may throw (too many cones): which face is reached first then matters.
    bool all_causal(double t) const {
      if (reorder_ && !causal_at(first_, t)) return false;
      for (std::size_t k = 0; k < faces_.size(); ++k) {
        if (reorder_ && k == first_) continue;
        if (!causal_at(k, t)) {
          if (reorder_) first_ = k;
          return false;
        }
      }
      return true;
    }
    void bind_first(std::size_t k) const {
      if (k < faces_.size()) first_ = k;
    }

   private:
    bool causal_at(std::size_t k, double t) const {
      PreparedFace& f = faces_[k];
      if (f.count < 0) {
        pitcher_.gather_cones(f, p_, extra_);  // throws std::length_error
        f.apex.prepare(f.face, f.apex_slot, std::span<const Cone>(f.cones.data(), f.count));
      }
      return f.apex.causal(t);
    }

    const PitcherImpl& pitcher_;
    int p_;
    std::span<const Cone> extra_;
    std::span<PreparedFace> faces_;
    bool reorder_;
    mutable std::size_t first_ = 0;
  };

  PreparedStar prepare_faces(int p, std::span<const Cone> extra) const {
    const auto star = mesh_.star(p);
    bool reorder = !star.empty();
    for (std::size_t k = 0; k < star.size(); ++k) {
      PreparedFace& f = faces_[k];
      const auto ids = mesh_.simplex(star[k]);
      for (int i = 0; i <= Dim; ++i) {
        const int v = ids[i];
        for (int j = 0; j < Dim; ++j) f.face.space[i][j] = mesh_.point(v)[j];
        if (v == p) {
          f.apex_slot = i;
        } else {
          f.face.time[i] = time_[v];
        }
      }
      f.ids = ids;
      try {
        gather_cones(f, p, extra);
      } catch (const std::length_error&) {
        f.count = -1;  // thrown again if the search gets to this face, as it used to be
        reorder = false;
      }
      f.apex.prepare(f.face, f.apex_slot,
                     std::span<const Cone>(f.cones.data(), std::max(f.count, 0)));
    }
    return PreparedStar(*this, p, extra, std::span<PreparedFace>(faces_.data(), star.size()),
                        reorder);
  }

  // The distinct cones of the face's vertices other than p, then the extra cones.
  void gather_cones(PreparedFace& f, int p, std::span<const Cone> extra) const {
    int count = 0;
    for (int v : f.ids) {
      if (v != p) add_distinct(f.cones, count, cone_[v]);
    }
    for (const Cone& c : extra) add_distinct(f.cones, count, c);
    f.count = count;
  }

  // True when, on every face of the tent, the cone equals the cone of one of e's vertices:
  // then it adds no constraint to those the apex was built with.
  bool adds_no_constraint(int p, const Cone& cone) const {
    for (int element : mesh_.star(p)) {
      bool found = false;
      for (int v : mesh_.simplex(element)) found = found || (v != p && same_cone(cone_[v], cone));
      if (!found) return false;
    }
    return true;
  }

  // The lowest over the star of the per-face largest causal times (a construction).
  double guess(int p, std::span<const Cone> extra) const { return guess_window(p, extra).high; }

  // The intersection over the star and the cones of the per-face causal windows (a
  // construction): [highest low end, lowest high end]; high = -inf when a window is empty.
  // *binding, when given, is the position in the star of a face with the lowest high end.
  ApexWindow guess_window(int p, std::span<const Cone> extra,
                          std::size_t* binding = nullptr) const {
    std::array<GuessCone, kMaxExtraCones> extra_frames{};
    const std::size_t extras = std::min(extra.size(), extra_frames.size());
    for (std::size_t i = 0; i < extras; ++i) extra_frames[i] = guess_cone(extra[i]);
    ApexWindow best{-HUGE_VAL, HUGE_VAL};
    const auto star = mesh_.star(p);
    for (std::size_t k = 0; k < star.size(); ++k) {
      const int element = star[k];
      const auto ids = mesh_.simplex(element);
      // Named members, not a structured binding: clang 14 cannot capture bindings in a lambda.
      const auto gradient = scaled_front_gradient(element, p);
      const auto& a = gradient.a;
      const auto& b = gradient.b;
      auto consider = [&](const Cone& c, const GuessCone& frame) {
        const ApexWindow w = guess_apex_window<Dim>(time_[p], std::span<const double, Dim>(a),
                                                    std::span<const double, Dim>(b),
                                                    space_exponent_[element], c, frame);
        const double high = std::isnan(w.high) ? -HUGE_VAL : w.high;
        if (binding != nullptr && high < best.high) *binding = k;
        best.high = std::min(best.high, high);
        if (!std::isnan(w.low)) best.low = std::max(best.low, w.low);
      };
      // A cone met before on this face gives the same window again: each is taken once.
      std::array<const Cone*, Dim + 1 + kMaxExtraCones> seen{};
      int count = 0;
      auto once = [&](const Cone& c, const GuessCone& frame) {
        for (int i = 0; i < count; ++i) {
          if (same_cone(*seen[i], c)) return;
        }
        if (count < static_cast<int>(seen.size())) seen[count++] = &c;
        consider(c, frame);
      };
      for (int v : ids) {
        if (v != p) once(cone_[v], guess_cone_[v]);
      }
      for (std::size_t i = 0; i < extra.size(); ++i) {
        once(extra[i], i < extras ? extra_frames[i] : guess_cone(extra[i]));
      }
    }
    return best;
  }

  // The largest double t in [floor, ceiling] (ceiling at most T) at which every new face is
  // causal (exact), or nullopt when there is none. floor and ceiling are finite (front times,
  // T, or doubles between them), so no probe is ever NaN or infinite: the predicates are
  // never handed a value they refuse. The neighbours' cones alone admit t = time(p) (the
  // front is causal), but an extra cone tighter than the front may admit only an interval
  // above it; the guessed window's top says where to look first (largest_true_double.hpp:
  // a guess that is not finite is not used).
  std::optional<double> highest_apex(int p, double floor, double ceiling,
                                     std::span<const Cone> extra) const {
    const PreparedStar faces = prepare_faces(p, extra);
    std::size_t binding = 0;
    const double hint = guess_window(p, extra, &binding).high;
    faces.bind_first(binding);
    return largest_true_double([&](double t) { return faces.all_causal(t); }, floor,
                               std::min(ceiling, options_.end_time), hint);
  }

  // Re-keys vertex v after a change in its neighbourhood. Keys are heuristics, so they come
  // from the apex construction alone; the exact apex is worked out when v is chosen.
  void refresh(int v) {
    if (!legal(v)) {
      heap_.remove(v);
      waiting_.remove(v);
      return;
    }
    const double ceiling = rule_ceiling(v);
    double apex = ceiling;
    if (options_.heuristic != Heuristic::lowest_node || rule_) {
      apex = guess(v, {});
      if (!(apex > time_[v])) apex = time_[v];
      apex = std::min(apex, ceiling);
    }
    const bool ready = !rule_ || rule_->ready(v, apex, front());
    IndexedHeap& into = ready ? heap_ : waiting_;
    (ready ? waiting_ : heap_).remove(v);
    into.set(v, options_.heuristic == Heuristic::lowest_node ? time_[v] : key(v, apex));
  }

  FrontView front() const { return FrontView{mesh_, time_, cone_, options_.end_time}; }

  double key(int p, double apex) const {
    switch (options_.heuristic) {
      case Heuristic::lowest_apex:
        return apex;
      case Heuristic::optimal_face_angle:
        return face_angle_deficit(p, apex);
      case Heuristic::max_volume:
        return -normalised_volume(p, apex);
      case Heuristic::lowest_node:
        return time_[p];
    }
    return apex;
  }

  // V(p) = sum over the star of (alpha_p(e) - beta_p(e)): the steepest angle the cones of e
  // allow minus the angle of the face built (doubles: a heuristic, not a decision). |g| is
  // taken in the elements' scaled frames, so that it is the same number at any scale.
  double face_angle_deficit(int p, double apex) const {
    double deficit = 0.0;
    const double rise = apex - time_[p];
    for (int element : mesh_.star(p)) {
      const auto ids = mesh_.simplex(element);
      double steepest = HUGE_VAL;
      for (int v : ids) {
        if (v != p) steepest = std::min(steepest, cone_[v].slope / cone_[v].speed);
      }
      const auto [a, b] = scaled_front_gradient(element, p);
      Gradient g{};
      double largest = 0.0;
      for (int j = 0; j < Dim; ++j) {
        g[j] = a[j] + rise * b[j];
        largest = std::max(largest, std::fabs(g[j]));
      }
      double norm = 0.0;
      if (largest > 0.0 && std::isfinite(largest)) {
        const int e = scale_exponent(largest);
        double norm2 = 0.0;
        for (double gj : g) norm2 += (gj * power_of_two(-e)) * (gj * power_of_two(-e));
        norm = std::ldexp(std::sqrt(norm2), e - space_exponent_[element]);
      } else if (largest > 0.0) {
        norm = HUGE_VAL;
      }
      deficit += std::atan(steepest) - std::atan(norm);
    }
    return deficit;
  }

  // On element e of p's star, with p raised by tau: the front gradient is
  // 2^-space_exponent_[e] (a + tau b), a = sum over e's other vertices of (t_v - t_p) times
  // their scaled gradients, b = p's (the gradients sum to zero, so only time differences
  // enter: the same numbers at any scale and any start time).
  struct ScaledFrontGradient {
    Gradient a;
    Gradient b;
  };
  ScaledFrontGradient scaled_front_gradient(int element, int p) const {
    const auto ids = mesh_.simplex(element);
    Gradient a{};
    Gradient b{};
    for (int i = 0; i <= Dim; ++i) {
      const Gradient& g = gradient_[element * (Dim + 1) + i];
      const int v = ids[i];
      if (v == p) {
        b = g;
      } else {
        const double rise = time_[v] - time_[p];
        for (int j = 0; j < Dim; ++j) a[j] += rise * g[j];
      }
    }
    return {a, b};
  }

  // Tent volume over (mean star element measure)^((n+1)/n): favours tall tents without
  // favouring large elements. With the measures m_e = m'_e 2^(n k_e) (precompute_gradients)
  // and K the largest k_e of the star, S = sum of m'_e 2^(n (k_e - K)) and c elements:
  // volume / mean^((n+1)/n) = S (apex - t_p) / (n+1) / (S / c)^((n+1)/n) * 2^-K, in which
  // every factor is near 1 or a power of two: it neither overflows nor underflows at any
  // scale. Taken in the unit 2^volume_exponent_ (one power of two for every key, so the
  // order is the same) it is the same number for a mesh scaled by any power of two, with or
  // without the times: no key falls into the subnormal range at one scale and not another.
  double normalised_volume(int p, double apex) const {
    const auto star = mesh_.star(p);
    int largest = std::numeric_limits<int>::min();
    for (int element : star) largest = std::max(largest, space_exponent_[element]);
    double measure = 0.0;
    for (int element : star) {
      measure += std::ldexp(scaled_measure_[element], Dim * (space_exponent_[element] - largest));
    }
    const double mean = measure / static_cast<double>(star.size());
    const double shape = measure / (Dim + 1) / std::pow(mean, (Dim + 1.0) / Dim);
    return shape * std::ldexp(apex - time_[p], volume_exponent_ - largest);
  }

  // 1D: triangles (q1, q2, p) below and (q1, q2, p') above, when both are positive and the
  // diagonal q1 q2 is causal at both its vertices (exact). Fills simplices_.
  bool try_split(int p, double apex, long top) {
    if constexpr (Dim != 1) {
      (void)p, (void)apex, (void)top;
      return false;
    } else {
      const auto nb = mesh_.neighbours(p);
      if (nb.size() != 2) return false;
      const int q1 = nb[0], q2 = nb[1];
      FaceCoordinates<1, double> diagonal{};
      diagonal.space = {{{mesh_.point(q1)[0]}, {mesh_.point(q2)[0]}}};
      diagonal.time = {time_[q1], time_[q2]};
      const Cone cones[2] = {cone_[q1], cone_[q2]};
      if (!Decide::template causal<1>(diagonal, cones)) return false;
      auto triangle = [&](double t) {
        SimplexPoints<2, double> tri{};
        tri[0] = {mesh_.point(q1)[0], time_[q1]};
        tri[1] = {mesh_.point(q2)[0], time_[q2]};
        tri[2] = {mesh_.point(p)[0], t};
        return orientation_sign<2>(tri);
      };
      const int below = triangle(time_[p]);
      const int above = triangle(apex);
      if (below == 0 || above == 0 || below == above) return false;
      auto emit = [&](long third, int sign) {
        const long a = vertex_id_[q1], b = vertex_id_[q2];
        simplices_.push_back(sign > 0 ? a : b);
        simplices_.push_back(sign > 0 ? b : a);
        simplices_.push_back(third);
      };
      emit(vertex_id_[p], below);
      emit(top, above);
      return true;
    }
  }

  const SpaceMesh& mesh_;
  PitchOptions options_;
  TentSink& sink_;
  std::vector<double> time_;
  std::vector<Cone> cone_;
  std::vector<GuessCone> guess_cone_;  // guess_cone(cone_[v]), kept with cone_
  std::vector<long> vertex_id_;
  std::vector<long> last_tent_;
  std::vector<long> last_level_;
  std::vector<Gradient> gradient_;   // scaled barycentric gradients (precompute_gradients)
  std::vector<int> space_exponent_;  // per simplex: the power of two they are scaled by
  std::vector<double> scaled_measure_;
  int volume_exponent_ = 0;
  IndexedHeap heap_;
  IndexedHeap waiting_;  // legal bases the rule says are not ready yet
  // Shared by worker copies (worker_copy): a rule is read-only once made.
  std::shared_ptr<const ProgressRule> rule_;
  std::optional<double> tent_bound_;
  PitchStats stats_;
  std::vector<long> dependencies_;
  std::vector<long> simplices_;
  mutable std::vector<PreparedFace> faces_;  // prepare_faces' buffers, one per star element
};

}  // namespace

std::unique_ptr<Pitcher> make_pitcher(const SpaceMesh& mesh, std::span<const double> initial_times,
                                      std::span<const Cone> initial_cones,
                                      const PitchOptions& options, TentSink& sink,
                                      std::span<const Cone> rule_cones) {
  return make_round_pitcher(mesh, initial_times, initial_cones, options, sink, rule_cones);
}

std::unique_ptr<RoundPitcher> make_round_pitcher(const SpaceMesh& mesh,
                                                 std::span<const double> initial_times,
                                                 std::span<const Cone> initial_cones,
                                                 const PitchOptions& options, TentSink& sink,
                                                 std::span<const Cone> rule_cones) {
  if (!std::isfinite(options.end_time)) {
    throw InputError(mesh.file(), 0, "the slab end time must be finite");
  }
  return with_dimension(mesh.dimension(), [&](auto d) -> std::unique_ptr<RoundPitcher> {
    constexpr int Dim = decltype(d)::value;
    return std::make_unique<PitcherImpl<Dim>>(mesh, initial_times, initial_cones, options, sink,
                                              rule_cones);
  });
}

std::unique_ptr<Pitcher> make_double_decision_pitcher(const SpaceMesh& mesh,
                                                      std::span<const double> initial_times,
                                                      std::span<const Cone> initial_cones,
                                                      const PitchOptions& options, TentSink& sink) {
  if (!std::isfinite(options.end_time)) {
    throw InputError(mesh.file(), 0, "the slab end time must be finite");
  }
  return with_dimension(mesh.dimension(), [&](auto d) -> std::unique_ptr<Pitcher> {
    constexpr int Dim = decltype(d)::value;
    return std::make_unique<PitcherImpl<Dim, DoubleDecisions>>(
        mesh, initial_times, initial_cones, options, sink, std::span<const Cone>());
  });
}

}  // namespace tents
