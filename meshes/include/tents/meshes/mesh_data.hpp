#pragma once
// The reader output types live in the kernel's mesh layer (readers depend on the kernel,
// never the reverse); this header is kept so that readers can include it by this name.
#include "tents/mesh/mesh_data.hpp"
