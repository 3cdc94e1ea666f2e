#pragma once
// The replay viewer (viewer/replay.html): one self-contained HTML file, script and trace inside
// it, that opens from disk in a browser with no server and no network.
#include <string>
#include <string_view>

namespace uavca {

// The viewer with `trace_json` (a trace file's text, docs/trace-format.md) inside it. Throws
// InputError when the text is not a uavca trace.
[[nodiscard]] std::string replay_html(std::string_view trace_json, std::string_view source);

}  // namespace uavca
