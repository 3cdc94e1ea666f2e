// The limits that refuse inputs which would exhaust the machine: their names, how
// $UAVCA_LIMITS raises them, and a message that says the limit and how to raise it.
#include "core/limits.hpp"

#include <gtest/gtest.h>

#include <string>

#include "core/error.hpp"

namespace uavca {
namespace {

TEST(Limits, TextRaisesTheNamedLimitsAndKeepsTheRest) {
  const Limits l = parse_limits("uavs=2e6,runs=1e8");
  EXPECT_EQ(l.uavs, 2e6);
  EXPECT_EQ(l.runs, 1e8);
  EXPECT_EQ(l.field_m, Limits{}.field_m);
  EXPECT_EQ(l.of(Limit::kUavs), 2e6);
  EXPECT_EQ(parse_limits("").ticks, Limits{}.ticks);
}

TEST(Limits, MalformedTextIsRefusedNamingIt) {
  for (const char* text : {"uavs", "bogus=3", "uavs=-1", "uavs=abc", "uavs=inf"}) {
    EXPECT_THROW((void)parse_limits(text), InputError) << text;
  }
}

TEST(Limits, AValueOverTheLimitSaysTheLimitAndHowToRaiseIt) {
  EXPECT_NO_THROW(check_limit(Limit::kUavs, limits().uavs, "UAVs"));
  try {
    check_limit(Limit::kUavs, 1e6, "UAVs in the scenario");
    FAIL() << "a million UAVs accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("UAVs in the scenario: 1000000 is over the limit of 100000"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("UAVCA_LIMITS=uavs=1000000"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace uavca
