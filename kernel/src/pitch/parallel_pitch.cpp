#include "tents/pitch/parallel_pitch.hpp"

#include <algorithm>
#include <exception>
#include <memory>
#include <stdexcept>
#include <vector>

#include "apex_for_own_cone.hpp"
#include "parallel_rounds.hpp"
#include "tents/number/sign.hpp"

#ifdef TENTS_PITCH_TBB
#include <tbb/info.h>
#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include <atomic>
#include <thread>
#endif

namespace tents {

int resolve_thread_count(int threads) {
#ifdef TENTS_PITCH_TBB
  // More threads than oneTBB offers would only wait for one another (and oneTBB warns).
  const int cores = std::max(1, tbb::info::default_concurrency());
  return threads <= 0 ? cores : std::min(threads, cores);
#else
  (void)threads;
  return 1;
#endif
}

bool parallel_pitch_available() {
#ifdef TENTS_PITCH_TBB
  return true;
#else
  return false;
#endif
}

namespace {

// What pitch_slab's loop body does with one base, decided on a worker copy; recorded on the
// original afterwards, in base order.
// Cache-line aligned: neighbouring outcomes are written by different threads.
struct alignas(64) Outcome {
  enum class Kind { stuck, set_aside, tent, failed };
  Kind kind = Kind::stuck;
  TentProposal tent;
  Cone cone;
  bool proved = false;
  bool confirmed = false;  // satisfies(tent, cone), the check commit() makes
  std::exception_ptr error;
};

void pitch_base(RoundPitcher& pitcher, const SpaceMesh& mesh, const ConeField& field, int base,
                Outcome& out) {
  out.kind = Outcome::Kind::stuck;
  out.error = nullptr;
  try {
    const std::optional<TentProposal> proposed = pitcher.propose_at(base);
    if (!proposed) return;
    const OwnConeApex found = apex_for_own_cone(pitcher, mesh, field, *proposed);
    if (!found.tent) {
      out.kind = Outcome::Kind::set_aside;
      return;
    }
    out.tent = *found.tent;
    out.cone = found.cone;
    out.proved = found.proved;
    out.confirmed = pitcher.satisfies(out.tent, out.cone);
    out.kind = Outcome::Kind::tent;
  } catch (...) {
    out.kind = Outcome::Kind::failed;
    out.error = std::current_exception();
  }
}

class Rounds {
 public:
  Rounds(RoundPitcher& pitcher, const SpaceMesh& mesh, const ConeField& field, int threads,
         int min_parallel_round, SlabResult& result)
      : pitcher_(pitcher),
        heap_(pitcher.candidates()),
        time_(pitcher.front_times()),
        mesh_(mesh),
        field_(field),
        threads_(std::max(1, threads)),
        min_round_(std::max(2, min_parallel_round)),
        result_(result),
        stamp_(static_cast<std::size_t>(mesh.vertex_count()), 0) {
    const auto nv = static_cast<std::size_t>(mesh.vertex_count());
    ready_.reserve(nv);
    next_.reserve(nv);
    touched_.reserve(nv);
    dropped_.reserve(nv);
    outcomes_.reserve(nv);
    log_.reserve(nv);
    for (int c = 1; c < threads_; ++c) copies_.push_back(pitcher.worker_copy());
    synced_.assign(copies_.size(), 0);
    result_.rounds.threads = threads_;
    result_.rounds.rounds = true;
#ifdef TENTS_PITCH_TBB
    helper_filter_.assign(copies_.size(), FilterStats{});
    done_ = std::make_unique<Done[]>(nv);
    if (threads_ > 1) arena_ = std::make_unique<tbb::task_arena>(threads_);
#endif
  }

  void run() {
    for (int v = 0; v < mesh_.vertex_count(); ++v) {
      if (ready(v)) ready_.push_back(v);
    }
    for (;;) {
      if (!ready_.empty()) {
        round();
      } else if (!serial_step()) {
        return;
      }
    }
  }

 private:
  struct Followed {
    int base;
    double apex;
    Cone cone;
  };

  // (t(a), a) < (t(b), b): the serial loop's order of candidates.
  bool below(int a, int b) const {
    const double ta = time_[static_cast<std::size_t>(a)];
    const double tb = time_[static_cast<std::size_t>(b)];
    return ta < tb || (ta == tb && a < b);
  }

  // The serial loop takes v before any of its neighbours, with the tent it would get now
  // (parallel_pitch.hpp): v is a candidate, and every neighbour q below v is out of the
  // candidates (stuck or set aside) with all its other neighbours above v, so that nothing
  // can bring q back before v is pitched.
  bool ready(int v) const {
    if (!heap_.contains(v)) return false;
    for (const int q : mesh_.neighbours(v)) {
      if (!below(q, v)) continue;
      if (heap_.contains(q)) return false;
      for (const int w : mesh_.neighbours(q)) {
        if (w != v && below(w, v)) return false;
      }
    }
    return true;
  }

  // pitch_slab's loop body once, on the lowest candidate (what propose() takes): when none
  // is ready, a lower neighbour of every candidate was set aside or found stuck.
  bool serial_step() {
    const int lowest = pitcher_.lowest_candidate();
    if (lowest < 0) return false;
    ++result_.rounds.serial_steps;
    ready_.assign(1, lowest);
    outcomes_.resize(1);
    pitch_base(pitcher_, mesh_, field_, lowest, outcomes_[0]);
    record(0);
    finish_round();
    return true;
  }

  // The copies that fell behind are brought up to date here once the log holds a front's
  // worth of tents, so that it never grows beyond that.
  void compact_log() {
    std::size_t lowest = log_.size();
    for (const std::size_t s : synced_) lowest = std::min(lowest, s);
    if (lowest < log_.size() && log_.size() < static_cast<std::size_t>(mesh_.vertex_count())) {
      return;
    }
    for (std::size_t c = 0; c < copies_.size(); ++c) sync(c);
    log_.clear();
    std::fill(synced_.begin(), synced_.end(), 0);
  }

  void sync(std::size_t copy) {
    std::size_t& at = synced_[copy];
    for (; at < log_.size(); ++at)
      copies_[copy]->follow(log_[at].base, log_[at].apex, log_[at].cone);
  }

  void round() {
    const std::size_t m = ready_.size();
    const bool split = threads_ > 1 && m >= static_cast<std::size_t>(min_round_);
    compact_log();
    outcomes_.resize(m);
    RoundStats& stats = result_.rounds;
    ++stats.round_count;
    stats.largest_round = std::max(stats.largest_round, static_cast<long>(m));
    if (split) {
      ++stats.parallel_rounds;
      stats.round_span += static_cast<long>((m + threads_ - 1) / threads_);
      pitch_and_record_concurrently();
    } else {
      stats.round_span += static_cast<long>(m);
      for (std::size_t i = 0; i < m; ++i)
        pitch_base(pitcher_, mesh_, field_, ready_[i], outcomes_[i]);
      for (std::size_t i = 0; i < m; ++i) record(i);
    }
    stats.round_tents += static_cast<long>(touched_.size());
    finish_round();
  }

  // The round's bases are handed out in increasing id to this thread (on the original) and
  // to helpers (each on its copy), and this thread records each outcome as soon as it and
  // all before it are known: recording the tents of a round changes no star of another of
  // its bases, so the original may be pitched from in between.
  void pitch_and_record_concurrently() {
#ifdef TENTS_PITCH_TBB
    const std::size_t m = ready_.size();
    const unsigned long round = ++round_serial_;
    std::atomic<std::size_t> next{0};
    std::exception_ptr error;
    arena_->execute([&] {
      tbb::task_group helpers;
      for (std::size_t c = 0; c < copies_.size(); ++c) {
        helpers.run([this, c, m, round, &next] { help(c, m, round, next); });
      }
      try {
        std::size_t recorded = 0;
        while (recorded < m) {
          if (done_[recorded].round.load(std::memory_order_acquire) == round) {
            record(recorded++);
            continue;
          }
          const std::size_t i = next.fetch_add(1);
          if (i < m) {
            pitch_base(pitcher_, mesh_, field_, ready_[i], outcomes_[i]);
            done_[i].round.store(round, std::memory_order_release);
          } else {
            std::this_thread::yield();  // a helper is on the next outcome
          }
        }
      } catch (...) {
        error = std::current_exception();
        next.store(m);
      }
      helpers.wait();
    });
    // The filter's counts are thread-local: the helpers' are moved to this thread's, so that
    // the report counts the serial run's decisions.
    FilterStats& mine = filter_stats();
    for (FilterStats& delta : helper_filter_) {
      mine.decided_by_filter += delta.decided_by_filter;
      mine.needed_exact += delta.needed_exact;
      mine.needed_rational += delta.needed_rational;
      delta = FilterStats{};
    }
    if (error) std::rethrow_exception(error);
#endif
  }

#ifdef TENTS_PITCH_TBB
  void help(std::size_t c, std::size_t m, unsigned long round, std::atomic<std::size_t>& next) {
    FilterStats& stats = filter_stats();
    const FilterStats before = stats;
    sync(c);
    for (std::size_t i = next.fetch_add(1); i < m; i = next.fetch_add(1)) {
      pitch_base(*copies_[c], mesh_, field_, ready_[i], outcomes_[i]);
      done_[i].round.store(round, std::memory_order_release);
    }
    FilterStats& delta = helper_filter_[c];
    delta.decided_by_filter = stats.decided_by_filter - before.decided_by_filter;
    delta.needed_exact = stats.needed_exact - before.needed_exact;
    delta.needed_rational = stats.needed_rational - before.needed_rational;
    stats = before;
  }
#endif

  // What pitch_slab's loop does with the outcome of ready_[i], on the original.
  void record(std::size_t i) {
    Outcome& out = outcomes_[i];
    const int base = ready_[i];
    switch (out.kind) {
      case Outcome::Kind::failed:
        std::rethrow_exception(out.error);
      case Outcome::Kind::stuck:
        pitcher_.set_aside(base);  // what propose() does with a stuck top
        dropped_.push_back(base);
        break;
      case Outcome::Kind::set_aside:
        pitcher_.set_aside(base);
        ++result_.set_aside;
        dropped_.push_back(base);
        break;
      case Outcome::Kind::tent:
        if (!out.confirmed) {
          throw std::logic_error("commit: the tent is stale or not causal at its apex cone");
        }
        if (!out.proved) ++result_.apexes_not_proved_largest;
        pitcher_.commit_confirmed(out.tent, out.cone);
        touched_.push_back(base);
        break;
    }
  }

  // Once the whole round is recorded: the copies' log, and the next round's bases
  // (readiness reads the times and candidacies the round changed).
  void finish_round() {
    for (const int p : touched_) {
      const std::size_t i = static_cast<std::size_t>(
          std::lower_bound(ready_.begin(), ready_.end(), p) - ready_.begin());
      log_.push_back({p, outcomes_[i].tent.apex, outcomes_[i].cone});
    }
    ++epoch_;
    next_.clear();
    for (const int p : touched_) touch(p);
    for (const int p : dropped_) dropped(p);
    touched_.clear();
    dropped_.clear();
    std::sort(next_.begin(), next_.end());
    ready_.swap(next_);
  }

  // Readiness reads a vertex's candidacy and its neighbours' times and candidacy, and for a
  // neighbour out of the candidates, that one's neighbours' times. A tent at p changes p's
  // time and the candidacy of p's star: p and its neighbours are checked, and the
  // neighbours of those neighbours of p that are now out (a candidate below a vertex keeps
  // it from being ready whatever else changed). A base dropped from the candidates (stuck or
  // set aside) changes its own candidacy only.
  void consider(int u) {
    if (stamp_[static_cast<std::size_t>(u)] == epoch_) return;
    stamp_[static_cast<std::size_t>(u)] = epoch_;
    if (ready(u)) next_.push_back(u);
  }
  void touch(int p) {
    consider(p);
    for (const int q : mesh_.neighbours(p)) {
      consider(q);
      if (heap_.contains(q)) continue;
      for (const int w : mesh_.neighbours(q)) consider(w);
    }
  }
  void dropped(int p) {
    consider(p);
    for (const int q : mesh_.neighbours(p)) consider(q);
  }

  RoundPitcher& pitcher_;
  const IndexedHeap& heap_;       // the original's candidates
  std::span<const double> time_;  // the original's front
  const SpaceMesh& mesh_;
  const ConeField& field_;
  int threads_;
  int min_round_;
  SlabResult& result_;
  std::vector<int> ready_;  // this round's bases, increasing
  std::vector<int> next_;
  std::vector<int> touched_;  // the round's committed bases
  std::vector<int> dropped_;  // the round's bases found stuck or set aside
  std::vector<Outcome> outcomes_;
  std::vector<unsigned long> stamp_;
  unsigned long epoch_ = 0;
  std::vector<std::unique_ptr<RoundPitcher>> copies_;  // one per thread but the first
  std::vector<Followed> log_;        // tents committed since the oldest copy's sync
  std::vector<std::size_t> synced_;  // per copy: how much of log_ it has followed
#ifdef TENTS_PITCH_TBB
  std::vector<FilterStats> helper_filter_;  // per copy: its last round's decisions
  // Per round slot: the round whose outcome it holds (one cache line each, as the outcomes).
  struct alignas(64) Done {
    std::atomic<unsigned long> round{0};
  };
  std::unique_ptr<Done[]> done_;
  unsigned long round_serial_ = 0;
  std::unique_ptr<tbb::task_arena> arena_;
#endif
};

}  // namespace

void pitch_in_rounds(RoundPitcher& pitcher, const SpaceMesh& mesh, const ConeField& field,
                     int threads, int min_parallel_round, SlabResult& result) {
  Rounds(pitcher, mesh, field, threads, min_parallel_round, result).run();
}

}  // namespace tents
