#pragma once
// The exact measure (length, area, volume) of a space mesh: the sum of its simplices'
// orientation determinants over dim!. Rational determinants cost a gcd and allocations per
// operation, which on a mesh of tens of thousands of simplices took longer than every
// validity check together. Every coordinate is an integer multiple of 2^E, E the lowest
// bit of any of them: scaled by 2^-E once per vertex they are integers, and the sum of the
// determinants is an integer sum (times 2^(dim E) / dim!), exact without any gcd.

#include <optional>

#include "tents/mesh/space_mesh.hpp"
#include "tents/number/rational.hpp"

namespace tents::mesh_measure {

__extension__ typedef __int128 Wide;

// An exact sum of 128-bit terms: a 128-bit partial sum, moved into an Integer before it
// would overflow.
class WideSum {
 public:
  void add(Wide term);
  Integer total() const;

 private:
  Integer total_ = 0;
  Wide partial_ = 0;
};

// measure_by_small_integers when it applies, otherwise measure_by_integers: one number.
Rational exact_measure(const SpaceMesh& mesh);

// The multiples of 2^E below 2^31 in magnitude: differences below 2^32 and determinants
// (products of up to three differences) below 2^99, exact in 128-bit integers. nullopt for
// a mesh whose coordinates span more bits.
std::optional<Rational> measure_by_small_integers(const SpaceMesh& mesh);

// Integers of any size (GMP), for any finite coordinates.
Rational measure_by_integers(const SpaceMesh& mesh);

// Rational determinants, the plain formula (the reference of the tests).
Rational measure_by_rationals(const SpaceMesh& mesh);

}  // namespace tents::mesh_measure
