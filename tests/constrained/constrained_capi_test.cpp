// SPDX-License-Identifier: MIT
// The C API of the constrained triangulation (<sweepcircle/sweepcircle_constrained.h>): a
// domain with a hole through C, checked by the C verifier and against the C++ result; errors
// as status codes naming the segments; a caller's edit caught by sweepcircle_verify_constrained.
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <sweepcircle/constrained.h>
#include <sweepcircle/sweepcircle_constrained.h>

namespace {

const std::vector<double> xy = {0, 0, 10, 0, 10, 10, 0, 10, 3, 3, 7, 3, 7, 7, 3, 7, 5, 1};
const std::vector<std::uint32_t> seg = {0, 1, 1, 2, 2, 3, 3, 0, 4, 5, 5, 6, 6, 7, 7, 4};

TEST(ConstrainedCapi, DomainWithHoleMatchesCpp) {
  const double hole[2] = {5, 5};
  const double region[4] = {1, 1, 2.5, 0};
  sweepcircle_cdt_options o{};
  o.domain = SWEEPCIRCLE_DOMAIN_REMOVE_EXTERIOR;
  o.holes = hole;
  o.num_holes = 1;
  o.regions = region;
  o.num_regions = 1;
  sweepcircle_cdt t;
  sweepcircle_error err;
  ASSERT_EQ(sweepcircle_triangulate_constrained(xy.data(), xy.size() / 2, seg.data(), seg.size() / 2, &o, &t, &err),
            SWEEPCIRCLE_OK)
      << err.message;
  EXPECT_EQ(sweepcircle_verify_constrained(&t, seg.data(), seg.size() / 2, &o, &err), SWEEPCIRCLE_OK) << err.message;
  std::vector<sweepcircle::Point2> p;
  for (std::size_t i = 0; i < xy.size(); i += 2) p.push_back({xy[i], xy[i + 1]});
  std::vector<sweepcircle::Segment> s;
  for (std::size_t k = 0; k < seg.size(); k += 2) s.push_back({seg[k], seg[k + 1]});
  sweepcircle::ConstrainedOptions co;
  co.domain = sweepcircle::DomainRule::remove_exterior;
  co.holes = {{5, 5}};
  co.regions = {{{1, 1}, 2.5, 0}};
  const auto r = sweepcircle::triangulate_constrained(p.data(), p.size(), s.data(), s.size(), co);
  ASSERT_EQ(t.num_triangles, r.triangle_count());
  EXPECT_EQ(std::vector<std::uint32_t>(t.triangles, t.triangles + 3 * t.num_triangles), r.triangles);
  EXPECT_EQ(std::vector<std::uint32_t>(t.segment_of, t.segment_of + 3 * t.num_triangles), r.segment_of);
  EXPECT_EQ(std::vector<std::uint32_t>(t.region, t.region + t.num_triangles), r.region);
  ASSERT_EQ(t.num_vertices, p.size());
  EXPECT_EQ(t.vertices[16], 5.0);
  // A caller's edit is what gets judged: unmark a segment edge (on the domain's boundary).
  for (std::size_t e = 0; e < 3 * t.num_triangles; ++e)
    if (t.segment_of[e] != SWEEPCIRCLE_NONE) {
      t.segment_of[e] = SWEEPCIRCLE_NONE;
      break;
    }
  EXPECT_EQ(sweepcircle_verify_constrained(&t, seg.data(), seg.size() / 2, &o, &err), SWEEPCIRCLE_NOT_CONSTRAINED_DELAUNAY);
  EXPECT_GE(err.count, 1u);
  sweepcircle_cdt_free(&t);
  EXPECT_EQ(t.triangles, nullptr);
  sweepcircle_cdt_free(&t);  // idempotent
}

TEST(ConstrainedCapi, ErrorsAreStatusCodes) {
  const std::vector<double> square = {0, 0, 1, 1, 0, 1, 1, 0};
  const std::vector<std::uint32_t> cross = {0, 1, 2, 3};
  sweepcircle_cdt t;
  sweepcircle_error err;
  EXPECT_EQ(sweepcircle_triangulate_constrained(square.data(), 4, cross.data(), 2, nullptr, &t, &err),
            SWEEPCIRCLE_SEGMENTS_CROSS);
  EXPECT_EQ(err.index, 0u);
  EXPECT_EQ(err.count, 1u);
  EXPECT_NE(std::string(err.message).find("crosses"), std::string::npos) << err.message;
  EXPECT_EQ(t.triangles, nullptr);
  const std::vector<std::uint32_t> bad = {0, 1, 2, 9};
  EXPECT_EQ(sweepcircle_triangulate_constrained(square.data(), 4, bad.data(), 2, nullptr, &t, &err),
            SWEEPCIRCLE_BAD_SEGMENT);
  EXPECT_EQ(err.index, 1u);
  const std::vector<double> nan = {0, 0, 1, 0, 0, std::numeric_limits<double>::quiet_NaN()};
  EXPECT_EQ(sweepcircle_triangulate_constrained(nan.data(), 3, nullptr, 0, nullptr, &t, &err),
            SWEEPCIRCLE_NON_FINITE_INPUT);
  EXPECT_EQ(err.index, 2u);
  EXPECT_EQ(sweepcircle_triangulate_constrained(square.data(), 4, nullptr, 1, nullptr, &t, &err),
            SWEEPCIRCLE_INVALID_ARGUMENT);
}

TEST(ConstrainedCapi, SplitCrossingsThroughOptions) {
  const std::vector<double> square = {0, 0, 2, 2, 0, 2, 2, 0};
  const std::vector<std::uint32_t> cross = {0, 1, 2, 3};
  sweepcircle_cdt_options o{};
  o.crossings = SWEEPCIRCLE_CROSSINGS_SPLIT;
  sweepcircle_cdt t;
  sweepcircle_error err;
  ASSERT_EQ(sweepcircle_triangulate_constrained(square.data(), 4, cross.data(), 2, &o, &t, &err), SWEEPCIRCLE_OK)
      << err.message;
  ASSERT_EQ(t.num_vertices, 5u);  // the crossing (1, 1) added
  EXPECT_EQ(t.vertices[8], 1.0);
  EXPECT_EQ(t.vertices[9], 1.0);
  EXPECT_EQ(t.num_triangles, 4u);
  EXPECT_EQ(sweepcircle_verify_constrained(&t, cross.data(), 2, &o, &err), SWEEPCIRCLE_OK) << err.message;
  sweepcircle_cdt_free(&t);
  o.crossings = 2;
  EXPECT_EQ(sweepcircle_triangulate_constrained(square.data(), 4, cross.data(), 2, &o, &t, &err),
            SWEEPCIRCLE_INVALID_ARGUMENT);
  EXPECT_NE(std::string(err.message).find("crossings"), std::string::npos) << err.message;
}

/// Adds every `<lead>SWEEPCIRCLE_<A-Z_>+<sep><digits>` of text to codes. (Not <regex>: GCC 12
/// warns inside libstdc++'s regex under ASan, and CI builds with -Werror.)
void scan_codes(const std::string& text, const std::string& lead, const std::string& sep,
                std::map<std::string, int>& codes) {
  const std::string start = lead + "SWEEPCIRCLE_";
  for (std::size_t p = text.find(start); p != std::string::npos; p = text.find(start, p + 1)) {
    std::size_t q = p + start.size();
    while (q < text.size() && ((text[q] >= 'A' && text[q] <= 'Z') || text[q] == '_')) ++q;
    if (q == p + start.size() || text.compare(q, sep.size(), sep) != 0) continue;
    std::size_t d = q + sep.size(), e = d;
    while (e < text.size() && text[e] >= '0' && text[e] <= '9') ++e;
    if (e > d) codes[text.substr(p + lead.size(), q - p - lead.size())] = std::stoi(text.substr(d, e - d));
  }
}

/// Every status code the C headers define, read from the headers themselves (so a code added
/// later is checked without editing this test): the enum of sweepcircle.h that starts with
/// SWEEPCIRCLE_OK, and the #defines under "Status codes" in sweepcircle_constrained.h.
std::map<std::string, int> defined_status_codes() {
  const auto slurp = [](const std::string& name) {
    std::ifstream f(std::string(SWEEPCIRCLE_CAPI_INCLUDE_DIR) + "/sweepcircle/" + name);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
  };
  std::map<std::string, int> codes;
  const std::string base = slurp("sweepcircle.h");
  const std::size_t begin = base.find("SWEEPCIRCLE_OK = 0");
  const std::size_t end = base.find("};", begin);
  if (begin == std::string::npos || end == std::string::npos) return codes;
  scan_codes(base.substr(begin, end - begin), "", " = ", codes);
  const std::string cdt = slurp("sweepcircle_constrained.h");
  const std::size_t status = cdt.find("Status codes");
  if (status != std::string::npos) scan_codes(cdt.substr(status), "#define ", " ", codes);
  return codes;
}

TEST(ConstrainedCapi, EveryStatusCodeHasItsOwnMessage) {
  const std::map<std::string, int> codes = defined_status_codes();
  // The headers as this test knows them: at least these, with these values.
  EXPECT_EQ(codes.at("SWEEPCIRCLE_OK"), SWEEPCIRCLE_OK);
  EXPECT_EQ(codes.at("SWEEPCIRCLE_INTERNAL_ERROR"), SWEEPCIRCLE_INTERNAL_ERROR);
  EXPECT_EQ(codes.at("SWEEPCIRCLE_SEGMENTS_CROSS"), SWEEPCIRCLE_SEGMENTS_CROSS);
  EXPECT_EQ(codes.at("SWEEPCIRCLE_BAD_SEGMENT"), SWEEPCIRCLE_BAD_SEGMENT);
  EXPECT_EQ(codes.at("SWEEPCIRCLE_NOT_CONSTRAINED_DELAUNAY"), SWEEPCIRCLE_NOT_CONSTRAINED_DELAUNAY);
  ASSERT_EQ(codes.size(), 10u);
  const std::string unknown = sweepcircle_status_string(-1);
  EXPECT_EQ(unknown, "unknown status");
  std::set<std::string> messages;
  std::set<int> values;
  for (const auto& [name, code] : codes) {
    const char* m = sweepcircle_status_string(code);
    ASSERT_NE(m, nullptr) << name;
    EXPECT_NE(std::string(m), unknown) << name << " = " << code << " has no message";
    EXPECT_FALSE(std::string(m).empty()) << name;
    EXPECT_TRUE(messages.insert(m).second) << name << " shares its message '" << m << "'";
    EXPECT_TRUE(values.insert(code).second) << name << " shares its value " << code;
  }
  // Anything else is unknown.
  for (int s = -100; s <= 1000; ++s) {
    if (values.count(s) == 0) {
      EXPECT_EQ(sweepcircle_status_string(s), unknown) << s;
    }
  }
}

}  // namespace
