#pragma once
// The tent pitcher of Üngör and Sheffer (Def. 5, 6; Fig. 5, 8) with exact decisions.
//
// The advancing-front API (Fig. 5): `propose()` picks a legal base by the heuristic and
// builds the apex from the cones of the base's neighbours only; the caller solves on the
// proposed tent and works out the cone at the new apex; `adjust()` lowers the apex until
// every new face is causal at that cone too; `commit()` makes the tent part of the mesh and
// gives the apex that cone. No field has to be known ahead.
//
// Guarantees, all decided by exact predicates: every new face (e, p') is causal at every
// one of its vertices' cones (including the apex cone given to adjust/commit); the apex is
// the largest double with that property, unless capped at the slab end T; every simplex
// is positively oriented with non-zero volume.

#include <array>
#include <memory>
#include <optional>
#include <span>
#include <string>

#include "tents/mesh/space_mesh.hpp"
#include "tents/pitch/progress_mode.hpp"
#include "tents/predicates/cone.hpp"

namespace tents {

enum class Heuristic {
  lowest_apex,         // the paper's choice in 2D
  optimal_face_angle,  // smallest V(p) = sum over e of (alpha_p(e) - beta_p(e))
  max_volume,          // largest tent volume, normalised by the local mesh size
  lowest_node,         // lowest front vertex (the paper's choice in 1D); cheapest
};

std::optional<Heuristic> heuristic_from_name(const std::string& name);
const char* heuristic_name(Heuristic heuristic);
// The measured best base choice for space dimension n (fewest tents to T): face-angle in 1D
// and 2D, lowest-apex in 3D (kernel/src/pitch/default_heuristic.cpp gives the numbers).
// PitchOptions keeps lowest_apex as its member default; `tents pitch` without --heuristic
// uses this.
Heuristic default_heuristic(int dimension);

struct PitchOptions {
  double end_time = 1.0;  // T: apexes are capped here
  Heuristic heuristic = Heuristic::lowest_apex;
  // 1D only: replace the vertical diagonal of each two-triangle tent by the diagonal between
  // its neighbours when that gives two positive triangles and a causal diagonal (k = 1).
  bool split_1d = false;
  // For callers that run Fig. 5's adjustment loop themselves (propose / adjust / commit):
  // how many times to lower one apex before giving up. pitch_slab does not iterate; it uses
  // apex_for_own_cone (pitch_slab.hpp).
  int max_adjustments = 64;
  // The progress rule that bounds each apex beyond causality (progress_mode.hpp).
  ProgressMode mode = ProgressMode::paper;
  // erickson: the eps of tau'(p) <= max tau + (1 - eps) h, in (0, 1/2] (a double is the
  // rational it denotes).
  double erickson_eps = 0.5;
};

struct TentProposal {
  int base = -1;
  double bottom = 0.0;
  double apex = 0.0;
  bool capped = false;  // apex == T
  int adjustments = 0;  // how many times the apex was lowered for its own cone
};

// A committed tent, as handed to the sink. Spans are valid during the call only.
struct TentView {
  long id = 0;
  int base = -1;
  double bottom = 0.0;
  double top = 0.0;
  long level = 0;                      // 0 for tents on the initial front
  std::span<const int> elements;       // space simplices of the base's star
  std::span<const long> dependencies;  // tents right below this one's bottom faces
  long bottom_vertex = -1;             // space-time vertex ids
  long top_vertex = -1;
  int simplex_size = 0;             // n + 2
  std::span<const long> simplices;  // simplex_size ids each, positively oriented
  int groups = 1;                   // coupled groups in the tent (2 with the 1D split)
};

class TentSink {
 public:
  virtual ~TentSink() = default;
  // A new space-time vertex at (x, t) with the cone it carries; returns its id.
  virtual long add_vertex(std::span<const double> x, double t, const Cone& cone) = 0;
  virtual void add_tent(const TentView& tent) = 0;
};

struct PitchStats {
  long tents = 0;
  long simplices = 0;
  int largest_group = 0;  // k
  long levels = 0;        // longest dependency chain + 1
  long adjustments = 0;
  long capped = 0;
  double min_height = 0.0;
  double total_height = 0.0;
  long split_tents = 0;
  // Tents whose apex lies below the progress rule's ceiling: causality, not the rule, held
  // them down. The box rule proves this never happens (its box is causal; with rule cones
  // at least as strict as every cone carried); the other rules make no such promise.
  long below_rule_ceiling = 0;
};

class Pitcher {
 public:
  virtual ~Pitcher() = default;
  virtual std::optional<TentProposal> propose() = 0;
  // True when every new face of the proposed tent is causal at `apex_cone` as it stands.
  virtual bool satisfies(const TentProposal& tent, const Cone& apex_cone) const = 0;
  // Lowers the apex to the largest double at which every new face is also causal at
  // `apex_cone`. False (tent unchanged) when no apex above the base qualifies.
  virtual bool adjust(TentProposal& tent, const Cone& apex_cone) = 0;
  // The largest double t in [max(low, bottom), min(high, T)] at which every new face of the
  // tent at `base` (a legal base) is causal at its neighbours' cones and at `cone`, or
  // nullopt when there is none above the base. Exact: the causal set at fixed cones is an
  // interval (apex_guess.hpp), found by largest_true_double from the guessed top; an
  // interval that contains neither the floor, the guess, the ceiling nor a probe can be
  // missed (kernel/src/pitch/largest_true_double.hpp states the contract).
  virtual std::optional<double> highest_causal_apex(int base, double low, double high,
                                                    const Cone& cone) = 0;
  // Takes `base` out of the candidates until a neighbour's tent changes its neighbourhood
  // (used when no apex above it is causal at its own cone).
  virtual void set_aside(int base) = 0;
  // Commits the tent; the apex becomes a front vertex carrying `apex_cone`. The tent must
  // satisfy apex_cone (checked; std::logic_error otherwise).
  virtual void commit(const TentProposal& tent, const Cone& apex_cone) = 0;
  // Every active vertex has reached T.
  virtual bool finished() const = 0;
  virtual double front_time(int vertex) const = 0;
  virtual const PitchStats& stats() const = 0;
  // The largest double the progress rule lets the legal base reach on the current front
  // (T in the paper's mode, and for a vertex that is not a legal base).
  virtual double rule_ceiling(int base) const = 0;
  // The rule's proved bound on the number of tents from the initial front to T, if any.
  virtual std::optional<double> tent_bound() const = 0;
};

// Throws InputError if the initial front is not causal or a time is not finite or above T,
// std::invalid_argument unless there is one initial time and one cone per vertex (and one
// rule cone per vertex, or none).
// rule_cones: for the modes other than paper, one cone per vertex at least as strict as every
// cone the vertex will carry in the slab (the box rule's proof of progress rests on them);
// empty: the initial cones (right for a field that does not change in time). Every apex is
// confirmed causal at the cones the caller gives, whatever these are.
std::unique_ptr<Pitcher> make_pitcher(const SpaceMesh& mesh, std::span<const double> initial_times,
                                      std::span<const Cone> initial_cones,
                                      const PitchOptions& options, TentSink& sink,
                                      std::span<const Cone> rule_cones = {});

}  // namespace tents
