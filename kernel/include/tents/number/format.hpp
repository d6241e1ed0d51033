#pragma once
// Writing doubles so that the text denotes EXACTLY the double (formats.md): the shortest
// decimal when that decimal is the double, otherwise the full exact decimal expansion.

#include <string>

namespace tents {

std::string exact_decimal(double value);

}  // namespace tents
