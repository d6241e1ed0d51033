#pragma once
// Pitching on several threads (issue 14): bases whose stars do not overlap pitched at once,
// in rounds, with the same tents as the serial loop.
//
// The argument (lowest-node, with no progress rule or an element-reach rule: box, hybrid,
// erickson). The serial loop (pitch_slab) always takes the candidate lowest by (time, id)
// (IndexedHeap breaks ties by vertex id); a candidate is a legal base not found stuck or set
// aside since its star last changed, and its key is its time, fixed until it is pitched.
// What the loop does with a base v (its proposal, the search for its own cone's apex, the
// check; or dropping it as stuck or set aside) reads only v's star: the times and cones of v
// and its neighbours, the field at v, and the rule's ceiling, which reads the star's times.
// Call a candidate v ready when every neighbour q below v by (time, id) is out of the
// candidates and has every other neighbour above v. (1) From any state, the serial loop
// takes v before anything happens in v's star: v stays a candidate with its key until v or
// a neighbour is pitched; a neighbour above v is never the lowest candidate while v waits;
// one below v is out, and comes back only when one of its own neighbours is pitched, none
// of which (v aside) can go before v, being above v. (2) Taking v first changes nothing in
// what the loop does before it, up to order: those steps are at vertices outside v's star
// whose keys lie below v's; v's tent only brings candidates into v's star, above v or out
// neighbours below v, which (all their other neighbours above v) can then only be pitched
// themselves, independently of those steps, as the serial loop does right after v. So the
// serial run from a state is, up to the order of steps in disjoint stars, "every ready
// base's step, then the serial run from the state after them" (two ready bases are never
// neighbours, nor share a neighbour below either, so each stays ready after the other):
// by induction the round schedule below pitches, at every vertex, the serial run's
// sequence of tents (same bottom, top, cone, star, level, and dependencies on the same
// tents), and stops at the same final front. Two ready bases' stars share no element: the
// tents of a round are built concurrently on copies of the front, each reading its star.
//
// The round schedule: the ready bases of a round are handed out in increasing id to the
// calling thread, which pitches on the pitcher itself, and to threads - 1 helpers, each on
// its own copy of the front (times, cones, per-simplex constructions and the search's
// scratch: threads - 1 copies of the pitcher's memory), brought up to date with the tents
// committed since its last round. The calling thread records each outcome (commit, or drop
// as stuck or set aside, as pitch_slab's loop does) as soon as it and every outcome before
// it are known, so recording overlaps pitching; a recorded tent changes no star of another
// base of its round. Once the round is recorded, the bases whose readiness it may have
// changed are checked: those of its tents and their neighbours, the neighbours of those
// neighbours now out of the candidates, and the neighbours of the bases it dropped. When no
// candidate is ready (a lower neighbour was set aside or found stuck with a lower neighbour of its
// own: time-dependent or anisotropic fields), one serial step takes the lowest candidate, exactly
// as pitch_slab does. The sink is called from the calling thread only, in the order above.
//
// What differs from the serial output: only the order. Tent ids, space-time vertex ids and
// the order of the simplices follow the rounds; the set of tents (as bottom, top, base,
// star, level and the tents depended on) is the serial run's, so `tents certify` reports
// the same tents, simplices, k, levels and exact volume. The order is the same on any
// number of threads (and without oneTBB), so the output of --threads N > 1 is
// reproducible. PitchStats::total_height is summed in the rounds' order (its last bits may
// differ from the serial sum); every other count is the serial run's, the filter's decision
// counts included. An exception (a bad cone from the field, say) is thrown for the first
// failing base in the rounds' order, which need not be the serial run's first.
//
// Other heuristics (lowest-apex, face-angle, max-volume: keys that a tent two vertices away
// can lower) and ngstents' rules (a base may wait on a global condition) run the serial
// loop whatever `threads` says; RoundStats::serial_reason says so.

#include <string>

namespace tents {

struct ParallelOptions {
  // 1: the serial loop. 0: as many threads as oneTBB offers. N > 1: the round schedule on N
  // threads (on one, in the same order, without oneTBB).
  int threads = 1;
  // Rounds with fewer ready bases than this run on the calling thread alone (a round's
  // hand-off costs a few microseconds; a tent costs one to ten).
  int min_parallel_round = 8;
};

struct RoundStats {
  int threads = 1;            // threads the slab was pitched on
  bool rounds = false;        // the round schedule ran (else the serial loop)
  std::string serial_reason;  // why the serial loop ran although threads != 1
  long round_count = 0;
  long round_tents = 0;      // tents pitched in rounds (the rest in serial steps)
  long largest_round = 0;    // ready bases in the largest round (stuck ones included)
  long parallel_rounds = 0;  // rounds split over more than one thread
  long serial_steps = 0;     // steps taken as the serial loop does (no base ready)
  // Sum over the rounds of ceil(bases / threads) for the rounds split over threads and of
  // the bases for the others: with every base the same cost and no cost in between, the
  // best a round schedule can do on `threads` threads is round_tents / this.
  long round_span = 0;
};

// The threads `threads` stands for: 0 is every core oneTBB offers, and no more than that
// are used; without oneTBB, 1.
int resolve_thread_count(int threads);

// True when the kernel was built with oneTBB.
bool parallel_pitch_available();

}  // namespace tents
