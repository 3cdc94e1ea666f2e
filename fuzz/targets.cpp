#include "fuzz/targets.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.hpp"
#include "core/params.hpp"
#include "io/course_file.hpp"
#include "io/geo_frame.hpp"
#include "io/qgc_wpl.hpp"
#include "io/scenario_json.hpp"
#include "io/trace_json.hpp"
#include "link/frame.hpp"
#include "link/messages.hpp"
#include "sim/sim_params.hpp"
#include "world/scenario.hpp"

namespace uavca::fuzz {
namespace {

// The name the readers put in their messages.
constexpr std::string_view kSource = "fuzz-input";

// The Auburn test field, where the test bed's missions were flown: a realistic origin, so that
// mission files written for that field land near local (0, 0).
constexpr GeoOrigin kAuburn{32.6, -85.49};

std::string_view as_text(std::span<const std::uint8_t> data) {
  return {reinterpret_cast<const char*>(data.data()), data.size()};
}

// A broken promise of a reader, as opposed to input it rightly refused: thrown as something
// other than InputError, so that it escapes the target and is reported.
[[noreturn]] void finding(const std::string& what) { throw std::logic_error(what); }

// What every reader of a scenario promises of one it accepts: a field of positive, finite size,
// UAVs of positive, finite speed and turn rate, each with a waypoint, every point in the field
// (which also rules out NaN). A field too large to simulate is the run's to refuse, not theirs.
void check_scenario(const Scenario& scenario) {
  const Field& field = scenario.field;
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(field.size_m) || !positive(field.cell_m)) {
    finding("accepted a field of size " + format_number(field.size_m) + " m, cell " +
            format_number(field.cell_m) + " m");
  }
  for (const UavMission& m : scenario.uavs) {
    if (!positive(m.spec.speed_mps) || !positive(m.spec.max_turn_rate_rad_s)) {
      finding("accepted UAV " + m.id + " with a speed or turn rate that is not positive");
    }
    if (m.waypoints.empty()) finding("accepted UAV " + m.id + " without a waypoint");
    if (m.heading_rad && !std::isfinite(*m.heading_rad)) {
      finding("accepted UAV " + m.id + " with a heading that is not finite");
    }
    const auto in_field = [&](Vec2 p) {
      if (!field.contains(p)) {
        finding("accepted UAV " + m.id + "'s point (" + format_number(p.x) + ", " +
                format_number(p.y) + ") outside the field");
      }
    };
    in_field(m.start);
    for (const Vec2 w : m.waypoints) in_field(w);
  }
}

// How many of the message types `M...` read `frame`: a frame the parser hands out must be
// exactly one of them, since it checked the frame against that message's CRC_EXTRA.
template <class... M>
int unpacked_types(const mavlink::Frame& frame) {
  return (int(mavlink::unpack<M>(frame).has_value()) + ...);
}

// Reads each frame as the link does: every unpacker, the addressee, and the mission items
// converted between the float and the integer protocol (which must cope with any float).
void read_frames(const std::vector<mavlink::Frame>& frames) {
  using namespace mavlink;
  for (const Frame& frame : frames) {
    std::uint8_t crc_extra = 0;
    std::size_t full_length = 0;
    if (!known_message(frame.message_id, crc_extra, full_length)) {
      finding("the parser yielded a frame of unknown message " + std::to_string(frame.message_id));
    }
    if (frame.payload.size() < full_length) {
      finding("the parser yielded a payload shorter than its message's full length");
    }
    const int types =
        unpacked_types<Heartbeat, GlobalPositionInt, MissionItem, MissionRequest, MissionSetCurrent,
                       MissionCurrent, MissionRequestList, MissionCount, MissionItemReached,
                       MissionAck, MissionRequestInt, MissionItemInt, AdsbVehicle>(frame);
    if (types != 1) {
      finding("message " + std::to_string(frame.message_id) + " unpacked as " +
              std::to_string(types) + " types");
    }
    (void)target_system_of(frame);
    if (const auto item = unpack<MissionItem>(frame)) (void)to_int_item(*item);
    if (const auto item = unpack<MissionItemInt>(frame)) (void)to_float_item(*item);
  }
}

struct Cut {
  std::size_t at = 0;          // offset into the stream
  bool ends_datagram = false;  // or only splits a read
};

}  // namespace

Verdict fuzz_scenario_json(std::span<const std::uint8_t> data) {
  try {
    check_scenario(parse_scenario(as_text(data), WorldDefaults{}, kSource));
  } catch (const InputError&) {
    return Verdict::kRejected;
  }
  return Verdict::kAccepted;
}

Verdict fuzz_course_file(std::span<const std::uint8_t> data) {
  try {
    check_scenario(parse_course(as_text(data), WorldDefaults{}, kSource).scenario);
  } catch (const InputError&) {
    return Verdict::kRejected;
  }
  return Verdict::kAccepted;
}

Verdict fuzz_qgc_wpl(std::span<const std::uint8_t> data) {
  try {
    const UavMission m = parse_qgc_wpl(as_text(data), kAuburn, kSource);
    // Latitude and longitude are range-checked, so local metres are always finite.
    const auto finite = [](Vec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); };
    if (!finite(m.start) || !std::all_of(m.waypoints.begin(), m.waypoints.end(), finite)) {
      finding("accepted a mission with a point that is not finite");
    }
  } catch (const InputError&) {
    return Verdict::kRejected;
  }
  return Verdict::kAccepted;
}

Verdict fuzz_trace_json(std::span<const std::uint8_t> data) {
  const std::string_view text = as_text(data);
  // Outside the try: is_trace promises never to throw, InputError included.
  const bool trace = is_trace(text);
  try {
    (void)read_flown_run(text, kSource);
  } catch (const InputError&) {
    return Verdict::kRejected;
  }
  if (!trace) finding("read_flown_run read a document that is_trace says is no trace");
  return Verdict::kAccepted;
}

Verdict fuzz_mavlink_frame(std::span<const std::uint8_t> data) {
  constexpr std::size_t kCutBytes = 2;
  constexpr std::uint16_t kOffsetBits = 0x7FFF;
  constexpr std::uint16_t kEndsDatagram = 0x8000;
  if (data.empty()) return Verdict::kRejected;
  const std::size_t wanted_cuts = data[0] & 0x07;
  const std::size_t cut_count = std::min(wanted_cuts, (data.size() - 1) / kCutBytes);
  const auto plan = data.subspan(1, cut_count * kCutBytes);
  const auto stream = data.subspan(1 + plan.size());

  std::vector<Cut> cuts;
  for (std::size_t i = 0; i < cut_count; ++i) {
    const auto word = std::uint16_t(plan[2 * i] | (plan[2 * i + 1] << 8));
    cuts.push_back(
        {std::size_t(word & kOffsetBits) % (stream.size() + 1), (word & kEndsDatagram) != 0});
  }
  std::stable_sort(cuts.begin(), cuts.end(), [](Cut a, Cut b) { return a.at < b.at; });

  mavlink::FrameParser parser(mavlink::known_message);
  std::vector<mavlink::Frame> frames;
  std::size_t from = 0;
  for (const Cut cut : cuts) {
    parser.feed(stream.subspan(from, cut.at - from), frames);
    if (cut.ends_datagram) parser.end_of_datagram(frames);
    from = cut.at;
  }
  parser.feed(stream.subspan(from), frames);
  parser.end_of_datagram(frames);

  if (parser.counters().frames != frames.size()) {
    finding("the parser counted " + std::to_string(parser.counters().frames) +
            " frames and yielded " + std::to_string(frames.size()));
  }
  read_frames(frames);
  return !frames.empty() && parser.counters().dropped() == 0 ? Verdict::kAccepted
                                                             : Verdict::kRejected;
}

}  // namespace uavca::fuzz
