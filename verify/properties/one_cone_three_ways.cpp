// One number, one cone (issue 17): the cone a user names is the cone every part of the
// program uses. For a drawn acute mesh scaled by 2^k (k in [-1000, 1000]), a field whose
// parameters are decimals that are (mostly) not doubles, and a start time, `tents pitch`
// either completes or refuses with exit 1 / 2 and writes nothing; when it completes, its
// output certifies the same way three times:
//   1. `tents certify OUT FIELD` (the cone the user named, read exactly),
//   2. `tents certify OUT` (the cones stored in the file: the kernel's own),
//   3. `tents pitch ... --certify` (the pitch re-read and certified in the same run),
// all three against the domain (the space mesh, t0 = start, t1 = T): CERTIFIED each time.
// The property runs the `tents` program of this build (or $TENTS_BIN), so it checks exactly what
// users run.

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tents/number/format.hpp"
#include "tents/number/rational.hpp"
#include "tents/support/a15_blocks.hpp"
#include "tents/support/acute_meshes.hpp"

namespace tents::properties {
namespace {

namespace fs = std::filesystem;

// Every number on a command line or in a file is the double's exact decimal: certify reads
// decimals exactly, so a shortest round-trip decimal would name another number there.
std::string shortest(double v) {
  return exact_decimal(v);
}

// m x 10^e as decimal text.
std::string decimal(int m, int e) {
  return std::to_string(m) + "e" + std::to_string(e);
}
Rational decimal_value(int m, int e) {
  Rational ten_power(1);
  for (int i = 0; i < std::abs(e); ++i) ten_power *= 10;
  return e >= 0 ? Rational(m) * ten_power : Rational(m) / ten_power;
}
Rational power_of_two(int k) {
  Rational p(1);
  for (int i = 0; i < std::abs(k); ++i) p *= 2;
  return k >= 0 ? p : Rational(1) / p;
}

struct Case {
  int dimension = 1;
  int scale = 0;                   // coordinates and times x 2^scale
  std::vector<double> points;      // dimension per vertex
  std::vector<int> simplices;      // dimension + 1 per simplex
  std::vector<std::string> field;  // the field option, as argv words
  double slope_floor = 0;          // a lower bound of every slope the field gives (doubles)
  bool may_get_stuck = false;      // time-dependent or anisotropic cones
  double start = 0;
  double end = 0;
  bool far_start = false;
};

std::string describe(const Case& c) {
  std::ostringstream out;
  out << "dimension " << c.dimension << ", scale 2^" << c.scale << ", field";
  for (const auto& w : c.field) out << ' ' << w;
  out << ", start " << shortest(c.start) << ", until " << shortest(c.end);
  return out.str();
}

rc::Gen<Case> gen_case() {
  return rc::gen::exec([] {
    Case c;
    c.dimension = *rc::gen::inRange(1, 4);
    c.scale = *rc::gen::oneOf(rc::gen::inRange(-1000, 1001), rc::gen::inRange(-4, 5));
    SpaceMeshData base;
    if (c.dimension == 1) {
      const int cells = *rc::gen::inRange(1, 7);
      std::vector<double> x{0.0};
      for (int i = 0; i < cells; ++i) x.push_back(x.back() + *rc::gen::inRange(4, 17) / 8.0);
      std::vector<int> s;
      for (int i = 0; i < cells; ++i) s.insert(s.end(), {i, i + 1});
      base = support::mesh_data(1, x, s);
    } else if (c.dimension == 2) {
      base = support::equilateral_patch(*rc::gen::inRange(1, 3), *rc::gen::inRange(1, 3));
    } else if (*rc::gen::arbitrary<bool>()) {
      base = support::icosahedral_star();
    } else {
      // An A15 block of up to 2 x 2 x 2 cells (125 vertices), sometimes jittered.
      base = support::a15_block(*rc::gen::inRange(1, 3), *rc::gen::inRange(1, 3),
                                *rc::gen::inRange(1, 3), *rc::gen::element(0, 0, 32, 64),
                                *rc::gen::arbitrary<std::uint32_t>());
    }
    for (const Rational& x : base.coordinates) {
      c.points.push_back(std::ldexp(nearest_double(x), c.scale));
    }
    c.simplices = base.simplices;

    // Parameters m x 10^e with m not a multiple of 10: 0.3, 1.7, 2.9e-1 ... (doubles only
    // when m x 10^e is dyadic, which the draw rarely gives).
    auto dec = [] {
      const int m = *rc::gen::suchThat(rc::gen::inRange(1, 100), [](int v) { return v % 10 != 0; });
      const int e = *rc::gen::inRange(-2, 1);
      return std::make_pair(m, e);
    };
    const auto [sm, se] = dec();
    const std::string s = decimal(sm, se);
    const double s_low = nearest_double(decimal_value(sm, se)) * (1 - 1e-15);
    // A parameter of length (or of 1 / length) follows the scale: written as the exact
    // rational m 10^e 2^(+-scale).
    auto scaled = [&](int m, int e, int sign) {
      return exact_text(Rational(decimal_value(m, e) * power_of_two(sign * c.scale)));
    };
    const int kind = *rc::gen::inRange(0, c.dimension >= 2 ? 8 : 7);
    switch (kind) {
      case 0:
        c.field = {"--slope", s};
        c.slope_floor = s_low;
        break;
      case 1:  // wave speed C = s: slope 1 / s
        c.field = {"--wave-speed", s};
        c.slope_floor = 1 / nearest_double(decimal_value(sm, se)) * (1 - 1e-15);
        break;
      case 2: {  // ramp S0 + K x with |K x| <= S0 / 4 on the mesh: K = S0 / (4 R), R >= |x|
        double reach = 1;
        for (std::size_t i = 0; i < base.coordinates.size(); i += c.dimension) {
          reach = std::max(reach, std::ceil(std::fabs(nearest_double(base.coordinates[i]))));
        }
        const Rational k =
            decimal_value(sm, se) / Rational(4 * static_cast<long>(reach)) * power_of_two(-c.scale);
        c.field = {"--field", "ramp:" + s + "," + exact_text(k)};
        c.slope_floor = s_low * 0.75;
        break;
      }
      case 3: {
        const auto [s2m, s2e] = dec();
        const auto [xm, xe] = dec();
        c.field = {"--field", "layered:" + s + "," + decimal(s2m, s2e) + "," + scaled(xm, xe, 1) +
                                  "," + scaled(3, -1, 1)};
        c.slope_floor = std::min(s_low, nearest_double(decimal_value(s2m, s2e)) * (1 - 1e-15));
        break;
      }
      case 4: {  // sine S0 (1 + A sin(2 pi K x)), |A| < 1
        const auto [km, ke] = dec();
        c.field = {"--field", "sine:" + s + ",0.3," + scaled(km, ke, -1)};
        c.slope_floor = s_low * 0.7 * (1 - 1e-12);
        break;
      }
      case 5:
      case 6: {  // pulse S0 (1 + A sin(W t)): time-dependent
        const auto [wm, we] = dec();
        c.field = {"--field", "pulse:" + s + ",0.7," + scaled(wm, we, -1)};
        c.slope_floor = s_low * 0.3 * (1 - 1e-12);
        c.may_get_stuck = true;
        break;
      }
      default: {  // aniso S, R, THETA (2D, 3D)
        const auto [rm, re] = dec();
        c.field = {"--field", "aniso:" + s + "," + decimal(rm, re) + ",0.7"};
        c.slope_floor = s_low * std::min(1.0, nearest_double(decimal_value(rm, re)));
        c.may_get_stuck = true;
        break;
      }
    }
    // A few tent layers: the smallest edge of these meshes is at least 1/2 (x 2^scale).
    const double layer = std::ldexp(c.slope_floor * 0.5, c.scale);
    c.far_start = *rc::gen::inRange(0, 8) == 0;
    if (c.far_start) {
      c.start = *rc::gen::element(1e300, -1e300, 1e15, 2e77, -0x1p1000);
    } else {
      c.start = std::ldexp(*rc::gen::inRange(-16, 17) / 8.0, c.scale);
    }
    c.end = c.start + layer * *rc::gen::inRange(1, 17) / 4.0;
    return c;
  });
}

std::string quoted(const std::string& s) {
  return "'" + s + "'";
}

// Runs `tents ARGS` quietly; returns its exit status (-1: killed by a signal).
int tents(const std::vector<std::string>& args) {
  const char* bin = std::getenv("TENTS_BIN");  // to run another build's program
  std::string command = quoted(bin != nullptr ? bin : TENTS_BIN_PATH);
  for (const auto& a : args) command += " " + quoted(a);
  command += " >/dev/null 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

void write_space_mesh(const Case& c, const fs::path& file) {
  std::ofstream out(file);
  out << "tents-space 1\ndimension " << c.dimension << "\nvertices "
      << c.points.size() / c.dimension << "\n";
  for (std::size_t i = 0; i < c.points.size(); ++i) {
    out << shortest(c.points[i]) << ((i + 1) % c.dimension == 0 ? "\n" : " ");
  }
  out << "simplices " << c.simplices.size() / (c.dimension + 1) << "\n";
  for (std::size_t i = 0; i < c.simplices.size(); ++i) {
    out << c.simplices[i] << ((i + 1) % (c.dimension + 1) == 0 ? "\n" : " ");
  }
}

RC_GTEST_PROP(OneNumberOneCone, PitchAndTheThreeCertificatesAgree, ()) {
  const Case c = *gen_case();
  RC_PRE(std::isfinite(c.end) && c.end > c.start);
  RC_TAG(c.dimension,
         c.field[0] == "--field" ? c.field[1].substr(0, c.field[1].find(':')) : c.field[0]);
  const fs::path dir = fs::temp_directory_path() / ("tents-one-cone-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path mesh = dir / "space.sm", out = dir / "slab.stm", again = dir / "again.stm";
  fs::remove(out);
  fs::remove(again);
  write_space_mesh(c, mesh);
  std::vector<std::string> pitch = {"pitch",   mesh.string(),     "--until", shortest(c.end),
                                    "--start", shortest(c.start), "--quiet"};
  pitch.insert(pitch.end(), c.field.begin(), c.field.end());
  std::vector<std::string> first = pitch;
  first.insert(first.end(), {"-o", out.string()});
  const int pitched = tents(first);
  if (pitched != 0) {
    RC_LOG() << describe(c) << ": pitch exit " << pitched << "\n";
    // Stuck (1) or a slab doubles cannot represent (2): only where that can happen, and
    // nothing written.
    RC_ASSERT(pitched == 1 || pitched == 2);
    RC_ASSERT(c.far_start || c.may_get_stuck);
    RC_ASSERT(!fs::exists(out));
    return;
  }
  const std::vector<std::string> domain = {"--domain",        mesh.string(), "--t0",
                                           shortest(c.start), "--t1",        shortest(c.end)};
  std::vector<std::string> with_field = {"certify", out.string()};
  with_field.insert(with_field.end(), c.field.begin(), c.field.end());
  with_field.insert(with_field.end(), domain.begin(), domain.end());
  std::vector<std::string> stored = {"certify", out.string()};
  stored.insert(stored.end(), domain.begin(), domain.end());
  std::vector<std::string> in_run = pitch;
  in_run.insert(in_run.end(), {"-o", again.string(), "--certify"});
  const int by_field = tents(with_field);
  const int by_stored = tents(stored);
  const int by_pitch = tents(in_run);
  RC_LOG() << describe(c) << ": certify with the field " << by_field << ", with the stored cones "
           << by_stored << ", pitch --certify " << by_pitch << "\n";
  RC_ASSERT(by_field == 0);
  RC_ASSERT(by_stored == 0);
  RC_ASSERT(by_pitch == 0);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tents::properties
