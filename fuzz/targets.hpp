#pragma once
// The bodies of the fuzz targets: each hands untrusted bytes to one reader of the project. A
// reader may reject its input only with InputError (the MAVLink parser only by counting a drop);
// every other exception escapes, so that libFuzzer and the replay test both see it as a finding.
// Built twice: by clang with libFuzzer and the sanitizers (fuzz/*_fuzzer.cpp), and by the normal
// build for tests/fuzz/replay_corpus_test.cpp, which runs every seed and past finding again.
#include <cstdint>
#include <span>

namespace uavca::fuzz {

// What a reader made of one input.
enum class Verdict {
  kAccepted,  // read whole (for MAVLink: at least one frame, nothing dropped)
  kRejected,  // InputError (for MAVLink: no frame, or a frame dropped)
};

// parse_scenario (io/scenario_json.hpp) with the default world. What it accepts is checked
// too: a field of positive size, UAVs of positive speed and turn rate, every point in the field.
[[nodiscard]] Verdict fuzz_scenario_json(std::span<const std::uint8_t> data);
// parse_course (io/course_file.hpp) with the default world, its scenario checked the same way.
[[nodiscard]] Verdict fuzz_course_file(std::span<const std::uint8_t> data);
// parse_qgc_wpl (io/qgc_wpl.hpp), the origin at the Auburn test field; every point finite.
[[nodiscard]] Verdict fuzz_qgc_wpl(std::span<const std::uint8_t> data);
// is_trace, which must never throw, then read_flown_run (io/trace_json.hpp).
[[nodiscard]] Verdict fuzz_trace_json(std::span<const std::uint8_t> data);

// mavlink::FrameParser (link/frame.hpp), then every unpacker of link/messages.hpp on each frame.
// The input is a plan of how the bytes arrive, then the bytes:
//   byte 0         the number of cuts, n (its low three bits: 0 to 7);
//   2 n bytes      the cuts, 16-bit little-endian: the low 15 bits an offset into the stream
//                  (modulo its length + 1), the top bit whether the cut also ends a datagram
//                  (end_of_datagram) or only splits a read (two feed calls);
//   the rest       the stream, which always ends a datagram.
// A seed of whole frames in one datagram is a zero byte followed by the frames.
[[nodiscard]] Verdict fuzz_mavlink_frame(std::span<const std::uint8_t> data);

}  // namespace uavca::fuzz
