#pragma once
// Writing doubles so that the text denotes EXACTLY the double (formats.md): the shortest
// decimal when that decimal is the double, otherwise the full exact decimal expansion.

#include <string>

namespace tents {

// Throws std::domain_error for NaN and infinity (no decimal denotes them).
std::string exact_decimal(double value);

}  // namespace tents
