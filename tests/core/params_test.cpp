// ParamTable: named parameters over a plain struct, checked strictly (unknown keys, values out
// of range, non-numbers, non-integers and unknown choices are InputErrors naming the key).
#include "core/params.hpp"

#include <gtest/gtest.h>

#include <string>

#include "core/error.hpp"

namespace uavca {
namespace {

enum class Mode { kFast, kSlow, kExact };

struct Knobs {
  double gain = 1.5;
  int count = 3;
  bool enabled = false;
  Mode mode = Mode::kFast;
};

// A struct built on Knobs, whose table takes Knobs's keys under a prefix.
struct MoreKnobs : Knobs {
  double extra = 7.0;
};

const ParamTable<Knobs>& knobs_table() {
  static const auto t = [] {
    ParamTable<Knobs> p;
    p.real("gain", &Knobs::gain, "m", 0.0, 10.0, "a real in [0, 10]")
        .integer("count", &Knobs::count, "", 1, 5, "an integer in [1, 5]")
        .flag("enabled", &Knobs::enabled, "a flag")
        .choice("mode", &Knobs::mode, {"fast", "slow", "exact"}, "a choice");
    return p;
  }();
  return t;
}

// The message of the InputError that `f` throws; fails the test when it throws none.
template <class F>
std::string input_error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an InputError";
  return {};
}

TEST(ParamTable, SetsRealIntegerFlagAndChoice) {
  Knobs k;
  const auto& t = knobs_table();
  t.set(k, "gain", "2.5");
  EXPECT_EQ(k.gain, 2.5);
  t.set(k, "gain", "0");
  EXPECT_EQ(k.gain, 0.0);
  t.set(k, "gain", "10");  // the bounds are inclusive
  EXPECT_EQ(k.gain, 10.0);
  t.set(k, "gain", "1e-3");
  EXPECT_EQ(k.gain, 1e-3);
  t.set(k, "gain", "+4");
  EXPECT_EQ(k.gain, 4.0);
  t.set(k, "count", "5");
  EXPECT_EQ(k.count, 5);
  t.set(k, "count", "2.0");  // an integral value written as a real is still an integer
  EXPECT_EQ(k.count, 2);
  t.set(k, "enabled", "true");
  EXPECT_TRUE(k.enabled);
  t.set(k, "enabled", "0");
  EXPECT_FALSE(k.enabled);
  t.set(k, "enabled", "1");
  EXPECT_TRUE(k.enabled);
  t.set(k, "enabled", "false");
  EXPECT_FALSE(k.enabled);
  t.set(k, "mode", "exact");
  EXPECT_EQ(k.mode, Mode::kExact);
  t.set(k, "mode", "fast");
  EXPECT_EQ(k.mode, Mode::kFast);
}

TEST(ParamTable, RejectsUnknownKeyNamingIt) {
  Knobs k;
  const std::string msg = input_error_of([&] { knobs_table().set(k, "gian", "1"); });
  EXPECT_NE(msg.find("gian"), std::string::npos) << msg;
  EXPECT_FALSE(knobs_table().has("gian"));
  EXPECT_TRUE(knobs_table().has("gain"));
}

TEST(ParamTable, RejectsOutOfRangeAndLeavesTheValue) {
  Knobs k;
  const auto& t = knobs_table();
  for (const char* bad : {"-0.001", "10.0001", "-1", "1e6"}) {
    const std::string msg = input_error_of([&] { t.set(k, "gain", bad); });
    EXPECT_NE(msg.find("gain"), std::string::npos) << msg;
    EXPECT_NE(msg.find("range"), std::string::npos) << msg;
  }
  EXPECT_EQ(k.gain, 1.5);
  for (const char* bad : {"0", "6", "-3"}) {
    const std::string msg = input_error_of([&] { t.set(k, "count", bad); });
    EXPECT_NE(msg.find("count"), std::string::npos) << msg;
  }
  EXPECT_EQ(k.count, 3);
}

TEST(ParamTable, RejectsTextThatIsNotAFiniteNumber) {
  Knobs k;
  const auto& t = knobs_table();
  for (const char* bad : {"", "abc", "2.5x", "x2.5", " 2", "2 ", "nan", "NaN", "inf", "-inf",
                          "infinity", "1e999", "0x10", "1,5", "--1"}) {
    const std::string msg = input_error_of([&] { t.set(k, "gain", bad); });
    EXPECT_NE(msg.find("gain"), std::string::npos) << "'" << bad << "': " << msg;
  }
  EXPECT_EQ(k.gain, 1.5);
}

TEST(ParamTable, IntegerFieldsRejectFractions) {
  Knobs k;
  for (const char* bad : {"1.5", "2.0001", "4.9"}) {
    const std::string msg = input_error_of([&] { knobs_table().set(k, "count", bad); });
    EXPECT_NE(msg.find("count"), std::string::npos) << msg;
    EXPECT_NE(msg.find("integer"), std::string::npos) << msg;
  }
  EXPECT_EQ(k.count, 3);
}

TEST(ParamTable, FlagsAndChoicesRejectOtherWords) {
  Knobs k;
  const auto& t = knobs_table();
  for (const char* bad : {"yes", "TRUE", "2", ""}) {
    const std::string msg = input_error_of([&] { t.set(k, "enabled", bad); });
    EXPECT_NE(msg.find("enabled"), std::string::npos) << msg;
  }
  for (const char* bad : {"medium", "Fast", "1", ""}) {
    const std::string msg = input_error_of([&] { t.set(k, "mode", bad); });
    EXPECT_NE(msg.find("mode"), std::string::npos) << msg;
    EXPECT_NE(msg.find("fast|slow|exact"), std::string::npos) << msg;
  }
  EXPECT_FALSE(k.enabled);
  EXPECT_EQ(k.mode, Mode::kFast);
}

TEST(ParamTable, CheckRefusesAChoiceHoldingNoNamedEnumerator) {
  Knobs k;
  EXPECT_NO_THROW(knobs_table().check(k));
  k.mode = Mode(3);  // past kExact: only a cast makes it
  EXPECT_EQ(knobs_table().value_text(k, "mode"), "(enumerator 3)");
  const std::string msg = input_error_of([&] { knobs_table().check(k); });
  EXPECT_NE(msg.find("'mode'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("fast|slow|exact"), std::string::npos) << msg;
}

TEST(ParamTable, AddTakesABaseStructsKeysUnderAPrefix) {
  ParamTable<MoreKnobs> t;
  t.real("more.extra", &MoreKnobs::extra, "", 0, 10, "its own").add(knobs_table(), "more.");
  EXPECT_TRUE(t.has("more.gain"));
  EXPECT_TRUE(t.has("more.mode"));
  EXPECT_FALSE(t.has("gain"));
  MoreKnobs m;
  t.set(m, "more.gain", "2");
  t.set(m, "more.count", "4");
  t.set(m, "more.enabled", "true");
  t.set(m, "more.mode", "slow");
  t.set(m, "more.extra", "1");
  EXPECT_EQ(m.gain, 2.0);
  EXPECT_EQ(m.count, 4);
  EXPECT_TRUE(m.enabled);
  EXPECT_EQ(m.mode, Mode::kSlow);
  EXPECT_EQ(m.extra, 1.0);
  // The ranges and docs come along; the messages name the prefixed key.
  const std::string msg = input_error_of([&] { t.set(m, "more.count", "9"); });
  EXPECT_NE(msg.find("'more.count'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("[1, 5]"), std::string::npos) << msg;
  const auto infos = t.describe(m);
  ASSERT_EQ(infos.size(), 5u);
  EXPECT_EQ(infos[0].name, "more.extra");
  EXPECT_EQ(infos[4].name, "more.mode");
  EXPECT_EQ(infos[4].value, "slow");
  EXPECT_EQ(infos[4].doc, "a choice");
}

TEST(ParamTable, DescribeListsDefaultsAndRanges) {
  const auto infos = knobs_table().describe(Knobs{});
  ASSERT_EQ(infos.size(), 4u);
  EXPECT_EQ(infos[0].name, "gain");
  EXPECT_EQ(infos[0].unit, "m");
  EXPECT_EQ(infos[0].range, "[0, 10]");
  EXPECT_EQ(infos[0].value, "1.5");
  EXPECT_EQ(infos[0].doc, "a real in [0, 10]");
  EXPECT_EQ(infos[1].name, "count");
  EXPECT_EQ(infos[1].range, "[1, 5]");
  EXPECT_EQ(infos[1].value, "3");
  EXPECT_EQ(infos[2].range, "true|false");
  EXPECT_EQ(infos[2].value, "false");
  EXPECT_EQ(infos[3].range, "fast|slow|exact");
  EXPECT_EQ(infos[3].value, "fast");

  Knobs k;
  knobs_table().set(k, "mode", "slow");
  EXPECT_EQ(knobs_table().value_text(k, "mode"), "slow");
  EXPECT_EQ(knobs_table().value_text(k, "gain"), "1.5");
  EXPECT_EQ(knobs_table().value_text(k, "nope"), "");
}

TEST(ParseOverride, SplitsAtTheFirstEquals) {
  const ParamOverride a = parse_override("lookahead_s=20");
  EXPECT_EQ(a.key, "lookahead_s");
  EXPECT_EQ(a.value, "20");
  const ParamOverride b = parse_override("k=a=b");
  EXPECT_EQ(b.key, "k");
  EXPECT_EQ(b.value, "a=b");
  const ParamOverride c = parse_override("k=");
  EXPECT_EQ(c.key, "k");
  EXPECT_EQ(c.value, "");
}

TEST(ParseOverride, RejectsTextWithoutKeyOrEquals) {
  for (const char* bad : {"lookahead_s", "=20", ""}) {
    const std::string msg = input_error_of([&] { (void)parse_override(bad); });
    EXPECT_NE(msg.find(std::string("'") + bad + "'"), std::string::npos) << msg;
  }
}

TEST(ParseFiniteDouble, AcceptsNumbersOnly) {
  EXPECT_EQ(parse_finite_double("k", "-2.5e1"), -25.0);
  EXPECT_EQ(parse_finite_double("k", "+0.5"), 0.5);
  EXPECT_THROW((void)parse_finite_double("k", "nan"), InputError);
  EXPECT_THROW((void)parse_finite_double("k", "1e400"), InputError);
  EXPECT_THROW((void)parse_finite_double("k", "+"), InputError);
}

TEST(FormatNumber, ShortAndInfinities) {
  EXPECT_EQ(format_number(5.0), "5");
  EXPECT_EQ(format_number(0.25), "0.25");
  EXPECT_EQ(format_number(kUnbounded), "inf");
  EXPECT_EQ(format_number(-kUnbounded), "-inf");
}

}  // namespace
}  // namespace uavca
