#pragma once
// Writing a failing case so that the command line reproduces it: the space mesh as native
// `.sm` text (tents-space 1, formats.md) with every number written exactly
// (tents::exact_decimal), the initial front as its `times` section and per-vertex slopes as
// its `slopes` section; the field spec and the `tents pitch` / `tents certify` commands in
// a shell script next to it.

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "tents/mesh/mesh_data.hpp"
#include "tents/support/scenario.hpp"

namespace tents::support {

// `tents-space 1` text. `times` / `slopes` (one per vertex) override the data's own sections.
void write_space_mesh(const SpaceMeshData& data, std::ostream& out,
                      const std::optional<std::vector<double>>& times = std::nullopt,
                      const std::optional<std::vector<double>>& slopes = std::nullopt);

// The directory counterexamples go to: $TENTS_COUNTEREXAMPLES, else
// $TMPDIR/tents-counterexamples, else /tmp/tents-counterexamples.
std::string counterexample_root();

// Writes ROOT/NAME/{space.sm, reproduce.sh, case.txt} (overwriting: the last failing run of
// a property is RapidCheck's shrunk one) and returns the directory.
std::string save_counterexample(const std::string& name, const Scenario& scenario,
                                const std::string& failure);

}  // namespace tents::support
