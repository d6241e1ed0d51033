// The certificate for people (summary), for scripts (JSON: every figure of the summary) and
// for a DG solver (the order file).

#include <charconv>
#include <cmath>
#include <optional>
#include <ostream>
#include <string>

#include "tents/verify/certify.hpp"

namespace tents::verify {
namespace {

std::string shortest(double x) {
  if (!std::isfinite(x)) return x > 0 ? "inf" : "nan";
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, result.ptr);
}

std::string exact_and_decimal(const Rational& x) {
  return exact_text(x) + " (" + approximate_decimal(x, 17) + ")";
}

double filter_share(const Certificate& c) {
  const double all = static_cast<double>(c.filter_decisions + c.exact_decisions);
  return all == 0 ? 0.0 : static_cast<double>(c.filter_decisions) / all;
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char ch : s) {
    if (ch == '"' || ch == '\\') {
      out += '\\';
      out += ch;
    } else if (static_cast<unsigned char>(ch) < 0x20) {
      out += ' ';
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

std::string json_rational(const Rational& x) {
  return "{\"exact\": " + quoted(exact_text(x)) +
         ", \"decimal\": " + quoted(approximate_decimal(x, 20)) + "}";
}

// JSON has no infinity: a non-finite double is written as a string.
std::string json_double(double x) {
  return std::isfinite(x) ? shortest(x) : quoted(shortest(x));
}

const char* yes(bool b) {
  return b ? "true" : "false";
}

// A check that was not asked for is null, not a pass.
const char* yes(const std::optional<bool>& b) {
  return b ? yes(*b) : "null";
}

}  // namespace

void write_summary(const Certificate& c, std::ostream& out) {
  out << (c.certified ? "CERTIFIED" : "NOT CERTIFIED") << "\n";
  out << "  numbers: " << c.numbers << " (" << c.arithmetic << "); vertices " << c.vertices
      << " (welded points " << c.welded_points << "), simplices " << c.simplices << "\n";
  out << "  1 volumes: " << c.zero_volume << " zero; smallest "
      << exact_and_decimal(c.smallest_volume) << "\n";
  out << "  2 conformity: " << c.interior_faces << " interior faces, " << c.boundary_faces
      << " boundary faces, " << c.nonconforming_faces << " non-conforming (" << c.cracked_faces
      << " in cracks); " << c.winding_faces << " codimension-2 faces not wound once\n";
  out << "  3 causality: " << c.causal_faces << " causal, " << c.noncausal_faces
      << " non-causal interior faces; largest slope ratio " << shortest(c.largest_slope_ratio)
      << " (non-vertical faces; correctly rounded from the exact ratio)\n";
  out << "  4 groups: " << c.groups << ", k = " << c.k;
  if (c.max_group && c.k_ok) {
    out << " (K = " << *c.max_group << (*c.k_ok ? ", ok)" : ", EXCEEDED)");
  } else {
    out << " (K not asked)";
  }
  out << "\n";
  out << "  5 order: " << (c.acyclic ? "acyclic, " + std::to_string(c.levels) + " levels" : "CYCLE")
      << "\n";
  out << "  6 coverage: total volume " << exact_and_decimal(c.total_volume) << ", slab height "
      << exact_and_decimal(c.slab_height);
  if (c.domain_volume && c.volume_ok) {
    out << "; domain volume " << exact_text(*c.domain_volume)
        << (*c.volume_ok ? ", matches" : ", MISMATCH");
  } else if (c.coverage == "domain" && c.volume_ok) {
    out << "; the region's volume " << (*c.volume_ok ? "matches" : "MISMATCH");
  } else {
    out << "; domain volume not asked";
  }
  out << "\n    " << c.coverage;
  if (c.coverage_ok) {
    out << (*c.coverage_ok ? ": covered exactly once" : ": NOT COVERED") << " (slab "
        << exact_text(c.t0) << " to " << exact_text(c.t1) << "; boundary faces: " << c.bottom_faces
        << " bottom, " << c.top_faces << " top, " << c.lateral_faces << " lateral, "
        << c.open_boundary_faces << " elsewhere; " << c.outside_domain
        << " simplices outside the region";
    if (c.coverage == "domain") out << "; " << c.domain_components << " domain components";
    out << ")";
    if (c.coverage == "domain-volume") {
      out << "\n    (weaker than --domain: every vertical segment of the slab is covered a whole "
             "number of times, their integral is the domain volume)";
    }
  }
  out << "\n";
  out << "  predicates: " << c.filter_decisions << " decided by the filter, " << c.exact_decisions
      << " exactly (filter share " << shortest(filter_share(c)) << ")\n";
  if (c.violations.empty()) return;
  out << "  violations (first of each kind; non-causal faces only explain k):\n";
  for (const Violation& v : c.violations) {
    out << "    " << v.kind;
    if (v.simplex >= 0) out << " simplex " << v.simplex;
    if (v.other_simplex >= 0) out << " / " << v.other_simplex;
    if (!v.vertices.empty()) {
      out << " vertices";
      for (const long id : v.vertices) out << " " << id;
    }
    out << ": " << v.value << "\n";
  }
}

void write_json_report(const Certificate& c, std::ostream& out) {
  out << "{\n";
  out << "  \"certified\": " << yes(c.certified) << ",\n";
  out << "  \"numbers\": " << quoted(c.numbers) << ",\n";
  out << "  \"arithmetic\": " << quoted(c.arithmetic) << ",\n";
  out << "  \"vertices\": " << c.vertices << ",\n";
  out << "  \"simplices\": " << c.simplices << ",\n";
  out << "  \"welded_points\": " << c.welded_points << ",\n";
  out << "  \"zero_volume\": " << c.zero_volume << ",\n";
  out << "  \"smallest_volume\": " << json_rational(c.smallest_volume) << ",\n";
  out << "  \"interior_faces\": " << c.interior_faces << ",\n";
  out << "  \"boundary_faces\": " << c.boundary_faces << ",\n";
  out << "  \"nonconforming_faces\": " << c.nonconforming_faces << ",\n";
  out << "  \"causal_faces\": " << c.causal_faces << ",\n";
  out << "  \"noncausal_faces\": " << c.noncausal_faces << ",\n";
  out << "  \"largest_slope_ratio\": " << json_double(c.largest_slope_ratio) << ",\n";
  out << "  \"groups\": " << c.groups << ",\n";
  out << "  \"k\": " << c.k << ",\n";
  out << "  \"largest_group\": " << c.largest_group << ",\n";
  out << "  \"max_group\": " << (c.max_group ? std::to_string(*c.max_group) : "null") << ",\n";
  out << "  \"k_ok\": " << yes(c.k_ok) << ",\n";
  out << "  \"acyclic\": " << yes(c.acyclic) << ",\n";
  out << "  \"levels\": " << c.levels << ",\n";
  out << "  \"total_volume\": " << json_rational(c.total_volume) << ",\n";
  out << "  \"slab_height\": " << json_rational(c.slab_height) << ",\n";
  out << "  \"domain_volume\": " << (c.domain_volume ? json_rational(*c.domain_volume) : "null")
      << ",\n";
  out << "  \"volume_ok\": " << yes(c.volume_ok) << ",\n";
  out << "  \"coverage\": " << quoted(c.coverage) << ",\n";
  out << "  \"coverage_ok\": " << (c.coverage_ok ? yes(*c.coverage_ok) : "null") << ",\n";
  out << "  \"t0\": " << json_rational(c.t0) << ",\n";
  out << "  \"t1\": " << json_rational(c.t1) << ",\n";
  out << "  \"bottom_faces\": " << c.bottom_faces << ",\n";
  out << "  \"top_faces\": " << c.top_faces << ",\n";
  out << "  \"lateral_faces\": " << c.lateral_faces << ",\n";
  out << "  \"open_boundary_faces\": " << c.open_boundary_faces << ",\n";
  out << "  \"outside_domain\": " << c.outside_domain << ",\n";
  out << "  \"domain_components\": " << c.domain_components << ",\n";
  out << "  \"cracked_faces\": " << c.cracked_faces << ",\n";
  out << "  \"winding_faces\": " << c.winding_faces << ",\n";
  out << "  \"filter_decisions\": " << c.filter_decisions << ",\n";
  out << "  \"exact_decisions\": " << c.exact_decisions << ",\n";
  out << "  \"filter_share\": " << json_double(filter_share(c)) << ",\n";
  out << "  \"violations\": [";
  for (std::size_t i = 0; i < c.violations.size(); ++i) {
    const Violation& v = c.violations[i];
    out << (i == 0 ? "\n" : ",\n") << "    {\"kind\": " << quoted(v.kind)
        << ", \"simplex\": " << v.simplex << ", \"other_simplex\": " << v.other_simplex
        << ", \"vertices\": [";
    for (std::size_t j = 0; j < v.vertices.size(); ++j) out << (j ? ", " : "") << v.vertices[j];
    out << "], \"value\": " << quoted(v.value) << "}";
  }
  out << (c.violations.empty() ? "]\n" : "\n  ]\n") << "}\n";
}

void write_order(const Certificate& c, std::ostream& out) {
  out << "# simplex group level\n";
  for (std::size_t s = 0; s < c.group_of.size(); ++s) {
    out << s << " " << c.group_of[s] << " " << c.level_of[s] << "\n";
  }
}

}  // namespace tents::verify
