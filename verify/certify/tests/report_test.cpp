// The three outputs: summary for people, JSON for scripts, the order file for a solver.

#include <gtest/gtest.h>

#include <sstream>

#include "test_meshes.hpp"

namespace tents::verify {
namespace {

using namespace testing;

TEST(Report, SummaryJsonAndOrder) {
  CertifyOptions options = wave_speed_one();
  options.domain_volume = Rational(2);
  options.max_group = 2;
  const Certificate c = certify(capped_slab(), options);
  std::ostringstream summary, json, order;
  write_summary(c, summary);
  write_json_report(c, json);
  write_order(c, order);
  EXPECT_EQ(summary.str().rfind("CERTIFIED\n", 0), 0u) << summary.str();
  EXPECT_NE(summary.str().find("total volume 2 (2)"), std::string::npos) << summary.str();
  EXPECT_NE(summary.str().find("k = 2 (K = 2, ok)"), std::string::npos) << summary.str();
  for (const char* key :
       {"\"certified\": true", "\"k\": 2", "\"levels\": 2", "\"groups\": 3", "\"max_group\": 2",
        "\"total_volume\": {\"exact\": \"2\"", "\"smallest_volume\": {\"exact\": \"1/2\"",
        "\"filter_share\": ", "\"violations\": []", "\"volume_ok\": true", "\"k_ok\": true"}) {
    EXPECT_NE(json.str().find(key), std::string::npos) << key << "\n" << json.str();
  }
  EXPECT_EQ(order.str(), "# simplex group level\n0 0 0\n1 0 0\n2 1 1\n3 2 1\n");
}

// A bound that was not asked for was not checked: null in JSON, "not asked" for people,
// never a pass.
TEST(Report, ChecksNotAskedAreNullNotPassed) {
  const Certificate c = certify(capped_slab(), wave_speed_one());
  EXPECT_TRUE(c.certified);
  EXPECT_FALSE(c.k_ok.has_value());
  EXPECT_FALSE(c.volume_ok.has_value());
  std::ostringstream summary, json;
  write_summary(c, summary);
  write_json_report(c, json);
  EXPECT_NE(summary.str().find("k = 2 (K not asked)"), std::string::npos) << summary.str();
  EXPECT_NE(summary.str().find("; domain volume not asked"), std::string::npos) << summary.str();
  for (const char* key : {"\"k_ok\": null", "\"volume_ok\": null", "\"max_group\": null",
                          "\"domain_volume\": null"}) {
    EXPECT_NE(json.str().find(key), std::string::npos) << key << "\n" << json.str();
  }
}

TEST(Report, FailedChecksAreFalse) {
  CertifyOptions options = wave_speed_one();
  options.domain_volume = Rational(3);
  options.max_group = 1;
  const Certificate c = certify(capped_slab(), options);
  EXPECT_FALSE(c.certified);
  EXPECT_EQ(c.k_ok, false);
  EXPECT_EQ(c.volume_ok, false);
  std::ostringstream summary, json;
  write_summary(c, summary);
  write_json_report(c, json);
  EXPECT_NE(summary.str().find("(K = 1, EXCEEDED)"), std::string::npos) << summary.str();
  EXPECT_NE(summary.str().find("domain volume 3, MISMATCH"), std::string::npos) << summary.str();
  EXPECT_NE(json.str().find("\"k_ok\": false"), std::string::npos) << json.str();
  EXPECT_NE(json.str().find("\"volume_ok\": false"), std::string::npos) << json.str();
}

TEST(Report, ViolationsInJson) {
  SpaceTimeMeshData mesh = capped_slab();
  set_vertex(mesh, 3, {q("1"), q("0")});
  CertifyOptions options = wave_speed_one();
  options.weld = false;  // vertex 3 now repeats vertex 1: keep the ids apart
  const Certificate c = certify(mesh, options);
  std::ostringstream summary, json;
  write_summary(c, summary);
  write_json_report(c, json);
  EXPECT_EQ(summary.str().rfind("NOT CERTIFIED\n", 0), 0u);
  EXPECT_NE(summary.str().find("zero-volume simplex 0 vertices 0 1 3: 0"), std::string::npos)
      << summary.str();
  EXPECT_NE(json.str().find("{\"kind\": \"zero-volume\", \"simplex\": 0, \"other_simplex\": -1, "
                            "\"vertices\": [0, 1, 3], \"value\": \"0\"}"),
            std::string::npos)
      << json.str();
}

}  // namespace
}  // namespace tents::verify
