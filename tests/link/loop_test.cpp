// The whole loop of Fig. 3.4 in one process: simulated vehicles and the link joined by
// in-memory queues of MAVLink bytes (every frame encoded and parsed, none lost), on one clock,
// so an encounter plays out deterministically. tests/e2e/link_test.cpp runs the same loop
// through real sockets between `uavca sitl` and `uavca link`.
#include <gtest/gtest.h>

#include <deque>
#include <iterator>
#include <random>

#include "link/avoidance_link.hpp"
#include "link/simulated_fleet.hpp"
#include "planners/registry.hpp"
#include "support/planner_context.hpp"

namespace uavca::mavlink {
namespace {

struct LoopResult {
  FleetSummary fleet;
  LinkCounters link;
};

Scenario head_on() {
  Scenario s;
  s.field = {500.0, 5.0};
  UavMission a;
  a.id = "a";
  a.start = {100, 250};
  a.waypoints = {{400, 250}};
  UavMission b = a;
  b.id = "b";
  b.start = {400, 250};
  b.waypoints = {{100, 250}};
  s.uavs = {a, b};
  return s;
}

LoopResult fly(const Scenario& scenario, const PlannerFactory& make_planner, bool with_link = true,
               Preset preset = preset_by_name("thesis")) {
  std::deque<std::vector<std::uint8_t>> to_link, to_fleet;
  FleetConfig fleet_config;
  fleet_config.preset = preset;
  fleet_config.origin = {32.6, -85.49};
  SimulatedFleet fleet(scenario, fleet_config,
                       [&](std::vector<std::uint8_t> b) { to_link.push_back(std::move(b)); });
  LinkConfig link_config;
  link_config.preset = preset;
  // The link's field is the scenario's, so that grid planners see the cells the simulator's see.
  link_config.origin = fleet_config.origin;
  link_config.field_m = scenario.field.size_m;
  AvoidanceLink link(link_config, make_planner,
                     [&](std::vector<std::uint8_t> b) { to_fleet.push_back(std::move(b)); });
  FrameParser link_parser(&known_message), fleet_parser(&known_message);
  std::vector<Frame> frames;
  const auto deliver = [&](double now) {
    while (!to_link.empty() || !to_fleet.empty()) {
      while (!to_link.empty()) {
        frames.clear();
        link_parser.feed(to_link.front(), frames);
        link_parser.end_of_datagram(frames);
        to_link.pop_front();
        if (!with_link) continue;
        for (const auto& f : frames) link.on_frame(f, now);
      }
      link.on_time(now);
      while (!to_fleet.empty()) {
        frames.clear();
        fleet_parser.feed(to_fleet.front(), frames);
        fleet_parser.end_of_datagram(frames);
        to_fleet.pop_front();
        for (const auto& f : frames) fleet.on_frame(f, now);
      }
    }
  };
  const double tick = preset.sim.tick_s;
  double now = -2.0;  // two seconds at the starts: the link downloads the missions
  for (; now < 0.0; now += tick) {
    fleet.announce(now);
    deliver(now);
  }
  for (now = 0.0; !fleet.finished(now); now += tick) {
    fleet.step(now);
    deliver(now + tick);
  }
  EXPECT_EQ(link_parser.counters().dropped(), 0u);
  EXPECT_EQ(fleet_parser.counters().dropped(), 0u);
  return {fleet.summary(), link.counters()};
}

LoopResult fly(const Scenario& scenario, const std::string& planner, bool with_link = true) {
  return fly(scenario,
             find_planner(planner)->configure({}, testing_support::test_planner_context()),
             with_link);
}

TEST(AvoidanceLoop, HeadOnWithoutTheLinkCrashes) {
  const auto r = fly(head_on(), "none", /*with_link=*/false);
  EXPECT_EQ(r.fleet.crashes, 1);
}

// The link decides through the simulator's own controller (sim/avoidance_controller.hpp): a
// planner that records what it is asked sees, through the link, the controller's re-plan
// cadence and its intruders by the link's identities (the other vehicle's system id).
struct Asked {
  double now_s = 0.0;
  std::vector<std::uint64_t> intruder_ids;
};

class Recording : public PathPlanner {
 public:
  Recording(Planner inner, std::vector<Asked>* asked) : inner_(std::move(inner)), asked_(asked) {}
  PlanResult plan(const PlanRequest& r) override {
    asked_->push_back({r.now_s, {r.intruder_ids.begin(), r.intruder_ids.end()}});
    return inner_.path_planner()->plan(r);
  }

 private:
  Planner inner_;
  std::vector<Asked>* asked_;
};

TEST(AvoidanceLoop, TheLinkDecidesThroughTheSimulatorsController) {
  Preset preset = preset_by_name("thesis");
  preset.detect.replan_period_s = 3.0;
  std::vector<std::vector<Asked>> asked(2);
  std::size_t made = 0;
  const PlannerFactory inner = find_planner("astar-conservative")->configure({});
  const PlannerFactory recording = [&]() -> Planner {
    return std::make_unique<Recording>(inner(), &asked.at(made++));
  };
  const auto r = fly(head_on(), recording, true, preset);
  EXPECT_EQ(r.fleet.crashes, 0);
  EXPECT_EQ(r.fleet.completed, 2);
  ASSERT_EQ(made, 2u);
  for (std::size_t v = 0; v < 2; ++v) {
    ASSERT_GE(asked[v].size(), 2u) << "vehicle " << v;
    int at_cadence = 0;
    for (std::size_t k = 1; k < asked[v].size(); ++k) {
      // Decision steps come 1 s apart on the link's clock (give or take its 0.1 s tick); an
      // avoiding vehicle is asked again after 3 of them, or later while its last plan is being
      // uploaded or once a new encounter starts.
      const double gap = asked[v][k].now_s - asked[v][k - 1].now_s;
      EXPECT_GE(gap, 3.0 - 0.1 - 1e-6) << "vehicle " << v << " request " << k;
      if (gap < 3.1 + 1e-6) ++at_cadence;
    }
    EXPECT_GE(at_cadence, int(asked[v].size()) / 2) << "mostly asked at the cadence";
    // Each sees one intruder, always by the same identity: the other's system id (1 or 2).
    for (const auto& a : asked[v]) EXPECT_EQ(a.intruder_ids, asked[v].front().intruder_ids);
  }
  ASSERT_EQ(asked[0].front().intruder_ids.size(), 1u);
  ASSERT_EQ(asked[1].front().intruder_ids.size(), 1u);
  EXPECT_EQ(asked[0].front().intruder_ids[0] + asked[1].front().intruder_ids[0], 3u)
      << "system ids 1 and 2, each seeing the other";
}

class HeadOnThroughTheLink : public ::testing::TestWithParam<std::string> {};

TEST_P(HeadOnThroughTheLink, AvoidsAndRestoresTheMissions) {
  const auto r = fly(head_on(), GetParam());
  EXPECT_EQ(r.link.vehicles, 2);
  EXPECT_GT(r.link.avoidance_uploads, 0);
  EXPECT_EQ(r.link.restores, 2) << "each vehicle gets its own mission back";
  EXPECT_EQ(r.link.uploads_failed, 0);
  EXPECT_EQ(r.fleet.crashes, 0);
  EXPECT_EQ(r.fleet.completed, 2);
  std::printf("%s: min separation %.2f m, %d uploads\n", GetParam().c_str(),
              r.fleet.min_separation_m, r.link.avoidance_uploads);
}

// The intruder is not ours: it is heard only through ADS-B and never gives way, so the own
// vehicle must avoid alone.
TEST(AvoidanceLoop, NonCooperativeIntruderHeardThroughAdsb) {
  Scenario s = head_on();
  s.uavs[1].cooperative = false;
  for (const std::string planner : {"orca", "cooperative", "sipp"}) {
    const auto r = fly(s, planner);
    EXPECT_EQ(r.link.vehicles, 1) << planner;
    EXPECT_EQ(r.link.traffic, 1) << planner;
    EXPECT_GT(r.link.avoidance_uploads, 0) << planner;
    EXPECT_EQ(r.fleet.crashes, 0) << planner;
    EXPECT_EQ(r.fleet.completed, 2) << planner;
  }
}

INSTANTIATE_TEST_SUITE_P(Planners, HeadOnThroughTheLink,
                         ::testing::Values("astar-conservative", "cooperative", "orca", "sipp",
                                           "pca", "apf", "mdp", "dsas"),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

}  // namespace
}  // namespace uavca::mavlink

namespace uavca::mavlink {
namespace {

// Frames no honest vehicle sends: every message the link reads, with random payloads (positions
// off the earth, missions of 65,535 items, items out of order, NaN altitudes), from random
// systems, mixed with random and cut-short bytes. The link must neither crash nor stall.
TEST(AvoidanceLinkFuzz, HostileFramesAreSurvived) {
  std::mt19937 rng(20261216);
  LinkConfig config;
  config.preset = preset_by_name("thesis");
  int sent = 0;
  AvoidanceLink link(config, find_planner("astar-conservative")->configure({}),
                     [&](std::vector<std::uint8_t>) { ++sent; });
  FrameParser parser(&known_message);
  const std::uint32_t ids[] = {
      Heartbeat::kId,      GlobalPositionInt::kId,  MissionRequest::kId, MissionSetCurrent::kId,
      MissionCurrent::kId, MissionRequestList::kId, MissionCount::kId,   MissionItemReached::kId,
      MissionAck::kId,     MissionRequestInt::kId,  MissionItemInt::kId, AdsbVehicle::kId};
  std::vector<Frame> frames;
  double now = 0.0;
  for (int round = 0; round < 20000; ++round) {
    std::vector<std::uint8_t> datagram;
    const int kind = int(rng() % 4);
    if (kind == 0) {
      datagram.resize(rng() % 300);
      for (auto& b : datagram) b = std::uint8_t(rng());
    } else {
      const std::uint32_t id = ids[rng() % std::size(ids)];
      std::uint8_t crc = 0;
      std::size_t length = 0;
      known_message(id, crc, length);
      Frame f{std::uint8_t(rng()), std::uint8_t(1 + rng() % 4), 1, id, {}};
      f.payload.resize(length);
      for (auto& b : f.payload) b = std::uint8_t(rng());
      if (id == Heartbeat::kId) f.payload[4] = kMavTypeFixedWing, f.payload[5] = 3;
      datagram = encode_frame(f, crc);
      if (kind == 3) datagram.resize(rng() % (datagram.size() + 1));  // cut short
    }
    frames.clear();
    parser.feed(datagram, frames);
    parser.end_of_datagram(frames);
    for (const auto& f : frames) link.on_frame(f, now);
    now += 0.01;
    link.on_time(now);
  }
  EXPECT_GT(parser.counters().frames, 5000u);
  EXPECT_GT(parser.counters().dropped(), 1000u);
  EXPECT_GT(link.counters().vehicles, 0);
  EXPECT_GT(link.counters().decisions, 100);
  EXPECT_GT(sent, 0);  // it went on downloading missions throughout
}

}  // namespace
}  // namespace uavca::mavlink
