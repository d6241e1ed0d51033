#pragma once
// The exact measure (length, area, volume) of a space mesh: the sum of its simplices'
// orientation determinants over dim!. Rational determinants cost a gcd and an allocation
// per operation, which on a mesh of tens of thousands of simplices took longer than every
// validity check together; the coordinates of a typical mesh are small integer multiples of
// one power of two, and then the same sum is exact in 128-bit integers.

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

// measure_by_integers when it applies, otherwise measure_by_rationals: the same number.
Rational exact_measure(const SpaceMesh& mesh);

// Every coordinate an integer multiple of one power of two 2^E, the multiples below 2^31 in
// magnitude: differences below 2^32 and determinants (products of up to three differences)
// below 2^99, exact in 128-bit integers, summed exactly. nullopt for any other mesh.
std::optional<Rational> measure_by_integers(const SpaceMesh& mesh);

// Rational determinants: any finite coordinates.
Rational measure_by_rationals(const SpaceMesh& mesh);

}  // namespace tents::mesh_measure
