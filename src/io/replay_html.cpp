#include "io/replay_html.hpp"

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "io/trace_json.hpp"
#include "io/viewer_template.hpp"

namespace uavca {

std::string replay_html(std::string_view trace_json, std::string_view source) {
  const auto doc = nlohmann::json::parse(trace_json, nullptr, /*allow_exceptions=*/false);
  if (doc.is_discarded() || !doc.is_object()) {
    throw InputError(std::string(source) + ": not a JSON document");
  }
  if (doc.value("format", "") != "uavca-trace") {
    throw InputError(std::string(source) + ": not a uavca trace (format is not \"uavca-trace\")");
  }
  if (!doc.contains("version") || !doc["version"].is_number_integer() ||
      doc["version"].get<int>() > kTraceFormatVersion) {
    throw InputError(std::string(source) + ": trace version not supported (this uavca reads " +
                     std::to_string(kTraceFormatVersion) + ")");
  }
  for (const char* key : {"uavs", "plans", "metrics", "field", "params"}) {
    if (!doc.contains(key)) throw InputError(std::string(source) + ": trace has no '" + key + "'");
  }
  // Inside <script> a "</" can end the element early and a "<!--" can make the browser swallow
  // what follows; JSON lets every "<" be written "\u003c" with the same meaning.
  const std::string data = doc.dump();
  std::string escaped;
  escaped.reserve(data.size() + 64);
  for (const char c : data) {
    if (c == '<')
      escaped += "\\u003c";
    else
      escaped += c;
  }
  const std::string_view page = viewer_template();
  constexpr std::string_view kSlot = "/*UAVCA_TRACE*/";
  const auto at = page.find(kSlot);
  std::string html;
  html.reserve(page.size() + escaped.size());
  html.append(page.substr(0, at));
  html.append(escaped);
  html.append(page.substr(at + kSlot.size()));
  return html;
}

}  // namespace uavca
