#include "tents/pitch/parallel_pitch.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <memory>
#include <stdexcept>
#include <utility>
#include <vector>

#include "apex_for_own_cone.hpp"
#include "parallel_rounds.hpp"
#include "tents/number/sign.hpp"

#ifdef TENTS_PITCH_TBB
#include <tbb/info.h>
#include <tbb/task_arena.h>
#include <tbb/task_group.h>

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
  PlannedRecord record;    // plan_record's, when confirmed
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
    if (out.confirmed) pitcher.plan_record(out.tent, out.record);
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
        in_heap_(),
        time_(pitcher.front_times()),
        mesh_(mesh),
        field_(field),
        threads_(std::max(1, threads)),
        min_round_(std::max(2, min_parallel_round)),
        result_(result),
        stamp_(static_cast<std::size_t>(mesh.vertex_count()), 0),
        refreshed_(static_cast<std::size_t>(mesh.vertex_count()), 0) {
    const auto nv = static_cast<std::size_t>(mesh.vertex_count());
    ready_.reserve(nv);
    next_.reserve(nv);
    touched_.reserve(nv);
    dropped_.reserve(nv);
    log_.reserve(nv);
    round_log_.reserve(nv);
    for (int c = 1; c < threads_; ++c) copies_.push_back(pitcher.worker_copy());
    in_heap_ = pitcher.defer_ordering();  // after the copies: they never order candidates
    pitcher.defer_refresh();
    synced_.assign(copies_.size(), 0);
    found_.resize(copies_.size());
    result_.rounds.threads = threads_;
    result_.rounds.rounds = true;
#ifdef TENTS_PITCH_TBB
    helper_filter_.assign(copies_.size(), FilterStats{});
    helper_error_.assign(copies_.size(), nullptr);
    done_ = std::make_unique<Done[]>(nv);
    if (threads_ > 1) arena_ = std::make_unique<tbb::task_arena>(threads_);
#endif
  }

  void run() {
    for (int v = 0; v < mesh_.vertex_count(); ++v) {
      if (ready(v)) ready_.push_back(v);
    }
#ifdef TENTS_PITCH_TBB
    if (!copies_.empty()) {
      // The helpers stay in the arena for the whole slab, waiting for each job, so that no
      // round waits for a thread to wake up and join.
      std::exception_ptr error;
      arena_->execute([&] {
        tbb::task_group helpers;
        for (std::size_t c = 0; c < copies_.size(); ++c) helpers.run([this, c] { serve(c); });
        try {
          loop();
        } catch (...) {
          error = std::current_exception();
        }
        quit_.store(true);
        orders_.fetch_add(1);
        orders_.notify_all();
        helpers.wait();
      });
      if (error) std::rethrow_exception(error);
      return;
    }
#endif
    loop();
  }

 private:
  void loop() {
    for (;;) {
      if (!ready_.empty()) {
        round();
      } else if (!serial_step()) {
        return;
      }
    }
  }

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
    if (!in_heap(v)) return false;
    for (const int q : mesh_.neighbours(v)) {
      if (!below(q, v)) continue;
      if (in_heap(q)) return false;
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
    reserve_outcomes(1);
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
    for (; at < log_.size(); ++at) copies_[copy]->follow(log_[at]);
  }

  void round() {
    const std::size_t m = ready_.size();
    const bool split = threads_ > 1 && m >= static_cast<std::size_t>(min_round_);
    compact_log();
    reserve_outcomes(m);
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
    open_job(Job::pitch, m);
    try {
      std::size_t recorded = 0;
      while (recorded < m) {
        if (done_[recorded].round.load(std::memory_order_acquire) == job_round_) {
          record(recorded++);
          continue;
        }
        const std::size_t i = job_next_.fetch_add(1);
        if (i < m) {
          pitch_base(pitcher_, mesh_, field_, ready_[i], outcomes_[i]);
          done_[i].round.store(job_round_, std::memory_order_release);
        } else {
          std::this_thread::yield();  // a helper is on the next outcome
        }
      }
    } catch (...) {
      job_next_.store(m);
      close_job();
      throw;
    }
    close_job();
    // The filter's counts are thread-local: the helpers' are moved to this thread's, so that
    // the report counts the serial run's decisions.
    FilterStats& mine = filter_stats();
    for (FilterStats& delta : helper_filter_) {
      mine.decided_by_filter += delta.decided_by_filter;
      mine.needed_exact += delta.needed_exact;
      mine.needed_rational += delta.needed_rational;
      delta = FilterStats{};
    }
#endif
  }

#ifdef TENTS_PITCH_TBB
  enum class Job { pitch, refresh, check };
  static constexpr std::size_t kCheckChunk = 64;

  // A job for the helpers: its data is written while no helper is in a job (close_job), and
  // read by a helper only once it is counted in active_ and has seen the job open.
  void open_job(Job job, std::size_t size) {
    job_ = job;
    job_size_ = size;
    ++job_round_;
    job_next_.store(0, std::memory_order_relaxed);
    for (std::vector<int>& found : found_) found.clear();
    open_.store(true);
    orders_.fetch_add(1, std::memory_order_release);
    orders_.notify_all();
  }
  // Once this thread is done with the job: helpers still in it finish their item (the items
  // are all taken), and none joins it any more. Rethrows what a helper's check threw.
  void close_job() {
    open_.store(false);
    while (active_.load() != 0) std::this_thread::yield();
    for (std::exception_ptr& error : helper_error_) {
      if (error) std::rethrow_exception(std::exchange(error, nullptr));
    }
  }

  // A helper: waits for each job (yielding a little first, then asleep) until quit_.
  void serve(std::size_t c) {
    constexpr int kSpins = 64;
    unsigned long seen = 0;
    for (;;) {
      unsigned long now = orders_.load(std::memory_order_acquire);
      for (int spin = 0; now == seen && spin < kSpins; ++spin) {
        std::this_thread::yield();
        now = orders_.load(std::memory_order_acquire);
      }
      if (now == seen) {
        orders_.wait(seen, std::memory_order_acquire);
        continue;
      }
      seen = now;
      if (quit_.load()) return;
      active_.fetch_add(1);
      if (open_.load()) {
        try {
          if (job_ == Job::pitch) {
            help(c);
          } else if (job_ == Job::refresh) {
            refresh_items(found_[c]);
          } else {
            check_items(found_[c]);
          }
        } catch (...) {
          helper_error_[c] = std::current_exception();
        }
      }
      active_.fetch_sub(1);
    }
  }

  void help(std::size_t c) {
    FilterStats& stats = filter_stats();
    const FilterStats before = stats;
    sync(c);
    const std::size_t m = job_size_;
    for (std::size_t i = job_next_.fetch_add(1); i < m; i = job_next_.fetch_add(1)) {
      pitch_base(*copies_[c], mesh_, field_, ready_[i], outcomes_[i]);
      done_[i].round.store(job_round_, std::memory_order_release);
    }
    FilterStats& delta = helper_filter_[c];
    delta.decided_by_filter += stats.decided_by_filter - before.decided_by_filter;
    delta.needed_exact += stats.needed_exact - before.needed_exact;
    delta.needed_rational += stats.needed_rational - before.needed_rational;
    stats = before;
  }

  void refresh_items(std::vector<int>& listed) {
    const std::size_t work = job_size_;
    for (std::size_t at = job_next_.fetch_add(kCheckChunk); at < work;
         at = job_next_.fetch_add(kCheckChunk)) {
      refresh_stars(at, std::min(work, at + kCheckChunk), listed);
    }
  }

  void check_items(std::vector<int>& into) {
    const std::size_t work = job_size_;
    for (std::size_t at = job_next_.fetch_add(kCheckChunk); at < work;
         at = job_next_.fetch_add(kCheckChunk)) {
      check(at, std::min(work, at + kCheckChunk), into);
    }
  }
#endif

  // Grows only: each outcome keeps its plan's buffers from round to round.
  void reserve_outcomes(std::size_t m) {
    if (outcomes_.size() < m) outcomes_.resize(m);
  }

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
        round_log_.push_back(pitcher_.commit_planned(out.tent, out.cone, out.record));
        touched_.push_back(base);
        break;
    }
  }

  // Once the whole round is recorded: the copies' log, and the next round's bases
  // (readiness reads the times and candidacies the round changed).
  // On several threads when the round was: readiness only reads the front, and each
  // thread lists what it finds (a vertex two threads both check is listed twice).
  void finish_round() {
    log_.insert(log_.end(), round_log_.begin(), round_log_.end());
    round_log_.clear();
    ++epoch_;
    next_.clear();
    const bool split = threads_ > 1 && touched_.size() >= static_cast<std::size_t>(min_round_);
    relisted_.clear();
    if (split) {
      refresh_concurrently();
    } else {
      refresh_stars(0, touched_.size(), relisted_);
      pitcher_.adopt_listed(relisted_);
    }
    const std::size_t work = touched_.size() + dropped_.size();
    if (threads_ > 1 && work >= static_cast<std::size_t>(min_round_)) {
      check_concurrently();
    } else {
      check(0, work, next_);
    }
    touched_.clear();
    dropped_.clear();
    std::sort(next_.begin(), next_.end());
    next_.erase(std::unique(next_.begin(), next_.end()), next_.end());
    ready_.swap(next_);
  }

  // Re-keys the stars of touched_[from, to) (what commit does at once in the serial loop):
  // each vertex once, by the thread that claims it.
  void refresh_stars(std::size_t from, std::size_t to, std::vector<int>& listed) {
    auto claim = [this](int v) {
      std::atomic_ref<unsigned long> stamp(refreshed_[static_cast<std::size_t>(v)]);
      return stamp.load(std::memory_order_relaxed) != epoch_ &&
             stamp.exchange(epoch_, std::memory_order_relaxed) != epoch_;
    };
    for (std::size_t i = from; i < to; ++i) {
      const int p = touched_[i];
      if (claim(p)) pitcher_.refresh_vertex(p, listed);
      for (const int q : mesh_.neighbours(p)) {
        if (claim(q)) pitcher_.refresh_vertex(q, listed);
      }
    }
  }

  void refresh_concurrently() {
#ifdef TENTS_PITCH_TBB
    open_job(Job::refresh, touched_.size());
    try {
      refresh_items(relisted_);
    } catch (...) {
      close_job();
      throw;
    }
    close_job();
    pitcher_.adopt_listed(relisted_);
    for (const std::vector<int>& found : found_) pitcher_.adopt_listed(found);
#else
    refresh_stars(0, touched_.size(), relisted_);
    pitcher_.adopt_listed(relisted_);
#endif
  }

  // The readiness checks for touched_[i] (i below its size) and dropped_[i - its size].
  void check(std::size_t from, std::size_t to, std::vector<int>& into) {
    const std::size_t touched = touched_.size();
    for (std::size_t i = from; i < to; ++i) {
      if (i < touched) {
        touch(touched_[i], into);
      } else {
        dropped(dropped_[i - touched], into);
      }
    }
  }

  void check_concurrently() {
#ifdef TENTS_PITCH_TBB
    open_job(Job::check, touched_.size() + dropped_.size());
    try {
      check_items(next_);
    } catch (...) {
      close_job();
      throw;
    }
    close_job();
    for (const std::vector<int>& found : found_) {
      next_.insert(next_.end(), found.begin(), found.end());
    }
#else
    check(0, touched_.size() + dropped_.size(), next_);
#endif
  }

  // Readiness reads a vertex's candidacy and its neighbours' times and candidacy, and for a
  // neighbour out of the candidates, that one's neighbours' times. A tent at p changes p's
  // time and the candidacy of p's star: p and its neighbours are checked, and the
  // neighbours of those neighbours of p that are now out (a candidate below a vertex keeps
  // it from being ready whatever else changed). A base dropped from the candidates (stuck or
  // set aside) changes its own candidacy only.
  // The stamps are atomic (relaxed: plain loads and stores) because threads may check the
  // same vertex: each then lists it, and finish_round keeps one.
  void consider(int u, std::vector<int>& into) {
    std::atomic_ref<unsigned long> stamp(stamp_[static_cast<std::size_t>(u)]);
    if (stamp.load(std::memory_order_relaxed) == epoch_) return;
    stamp.store(epoch_, std::memory_order_relaxed);
    if (ready(u)) into.push_back(u);
  }
  void touch(int p, std::vector<int>& into) {
    consider(p, into);
    for (const int q : mesh_.neighbours(p)) {
      consider(q, into);
      if (in_heap(q)) continue;
      for (const int w : mesh_.neighbours(q)) consider(w, into);
    }
  }
  void dropped(int p, std::vector<int>& into) {
    consider(p, into);
    for (const int q : mesh_.neighbours(p)) consider(q, into);
  }

  RoundPitcher& pitcher_;
  bool in_heap(int v) const {
    return in_heap_[static_cast<std::size_t>(v)] == 1;
  }
  std::span<const unsigned char> in_heap_;  // the original's candidacy (defer_ordering)
  std::span<const double> time_;            // the original's front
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
  std::vector<unsigned long> refreshed_;  // per vertex: the epoch it was last re-keyed in
  std::vector<int> relisted_;             // this thread's refresh_vertex lists
  unsigned long epoch_ = 0;
  std::vector<std::unique_ptr<RoundPitcher>> copies_;  // one per thread but the first
  std::vector<std::vector<int>> found_;  // per copy's thread: the bases it found ready
  std::vector<FollowedTent> log_;        // tents committed since the oldest copy's sync
  // The round's tents, for log_ once the round is over (helpers read log_ during a round).
  std::vector<FollowedTent> round_log_;
  std::vector<std::size_t> synced_;  // per copy: how much of log_ it has followed
#ifdef TENTS_PITCH_TBB
  std::vector<FilterStats> helper_filter_;  // per copy: its last round's decisions
  // Per round slot: the round whose outcome it holds (one cache line each, as the outcomes).
  struct alignas(64) Done {
    std::atomic<unsigned long> round{0};
  };
  std::unique_ptr<Done[]> done_;
  std::unique_ptr<tbb::task_arena> arena_;
  // The helpers' current job (open_job, close_job, serve).
  Job job_ = Job::pitch;
  std::size_t job_size_ = 0;
  unsigned long job_round_ = 0;  // the pitch jobs' done_ mark
  std::atomic<std::size_t> job_next_{0};
  std::atomic<unsigned long> orders_{0};  // bumped for each job and to quit
  std::atomic<bool> open_{false};
  std::atomic<int> active_{0};  // helpers in a job
  std::atomic<bool> quit_{false};
  std::vector<std::exception_ptr> helper_error_;
#endif
};

}  // namespace

void pitch_in_rounds(RoundPitcher& pitcher, const SpaceMesh& mesh, const ConeField& field,
                     int threads, int min_parallel_round, SlabResult& result) {
  Rounds(pitcher, mesh, field, threads, min_parallel_round, result).run();
}

}  // namespace tents
