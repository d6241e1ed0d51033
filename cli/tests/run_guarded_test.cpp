// Every exception that reaches the top of the program gives one `error:` line and a
// documented exit code; none escapes (that would abort the program).

#include "run_guarded.hpp"

#include <gtest/gtest.h>

#include <new>
#include <sstream>
#include <stdexcept>
#include <string>

#include "exit_codes.hpp"
#include "tents/field/cone_field.hpp"
#include "tents/number/error.hpp"

namespace tents::cli {
namespace {

struct Outcome {
  int code;
  std::string err;
};

template <class Body>
Outcome guarded(Body body) {
  std::ostringstream err;
  const int code = run_guarded(body, err);
  return {code, err.str()};
}

TEST(RunGuarded, ExitCodeOfTheBodyWhenNothingIsThrown) {
  const Outcome o = guarded([] { return kNotCompleted; });
  EXPECT_EQ(o.code, kNotCompleted);
  EXPECT_EQ(o.err, "");
}

TEST(RunGuarded, InputErrorIsBadInputWithFileAndLine) {
  const Outcome o = guarded([]() -> int { throw InputError("mesh.sm", 7, "not a number: 'x'"); });
  EXPECT_EQ(o.code, kBadInput);
  EXPECT_EQ(o.err, "error: mesh.sm:7: not a number: 'x'\n");
}

TEST(RunGuarded, FieldErrorIsBadInput) {
  const Outcome o = guarded([]() -> int { throw FieldError("slope must be positive"); });
  EXPECT_EQ(o.code, kBadInput);
  EXPECT_EQ(o.err, "error: field: slope must be positive\n");
}

TEST(RunGuarded, OutOfMemoryIsNotBadInput) {
  const Outcome o = guarded([]() -> int { throw std::bad_alloc(); });
  EXPECT_EQ(o.code, kInternalError);
  EXPECT_EQ(o.code, 3);
  EXPECT_EQ(o.err, "error: out of memory\n");
}

TEST(RunGuarded, OtherExceptionsAreInternalErrors) {
  Outcome o = guarded([]() -> int { throw std::logic_error("commit: the tent is stale"); });
  EXPECT_EQ(o.code, kInternalError);
  EXPECT_EQ(o.err, "error: internal: commit: the tent is stale\n");

  o = guarded([]() -> int { throw std::out_of_range("vector::at\nsecond line"); });
  EXPECT_EQ(o.code, kInternalError);
  EXPECT_EQ(o.err, "error: internal: vector::at\\x0asecond line\n");  // still one line

  o = guarded([]() -> int { throw 42; });
  EXPECT_EQ(o.code, kInternalError);
  EXPECT_EQ(o.err.rfind("error: internal: ", 0), 0u);
  EXPECT_EQ(o.err.find('\n'), o.err.size() - 1);
}

}  // namespace
}  // namespace tents::cli
