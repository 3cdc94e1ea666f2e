#include "study/study_settings.hpp"

#include <map>
#include <nlohmann/json.hpp>

namespace uavca {

std::string study_settings_json(const StudySpec& spec, const Preset& preset,
                                const std::vector<ParamOverride>& planner_overrides) {
  nlohmann::json params = nlohmann::json::object();
  for (const auto& p : preset.describe()) params[p.name] = p.value;
  // The planners' parameters as run: the preset's, then --set's over them.
  nlohmann::json planner = nlohmann::json::object();
  for (const auto& o : preset.planner_defaults) planner[o.key] = o.value;
  for (const auto& o : planner_overrides) planner[o.key] = o.value;
  nlohmann::json settings{{"seed", std::to_string(spec.seed)},
                          {"preset", preset.name},
                          {"params", params},
                          {"planner_params", planner}};
  if (!spec.courses.empty()) {
    // Which files, and what they held: an edited, added or removed course is another study.
    nlohmann::json courses = nlohmann::json::object();
    for (const auto& c : spec.courses) courses[c.name] = std::to_string(c.digest);
    settings["courses"] = courses;
    settings.erase("seed");  // nothing is drawn
  }
  return settings.dump();
}

std::string settings_for_store(const std::string& ours, const std::string& stored,
                               const std::function<std::string(std::string_view key)>& name_of) {
  if (stored.empty() || stored == ours) return ours;
  const nlohmann::json theirs = nlohmann::json::parse(stored, nullptr, false);
  nlohmann::json respelt = nlohmann::json::parse(ours);
  if (!theirs.is_object() || !theirs.contains("planner_params") ||
      !theirs["planner_params"].is_object()) {
    return ours;
  }
  // Each of our planner keys as the store spells the same parameter.
  std::map<std::string, std::string> their_spelling;
  for (const auto& [key, value] : theirs["planner_params"].items()) {
    their_spelling[name_of(key)] = key;
  }
  nlohmann::json planner = nlohmann::json::object();
  for (const auto& [key, value] : respelt["planner_params"].items()) {
    const auto spelt = their_spelling.find(key);
    planner[spelt == their_spelling.end() ? key : spelt->second] = value;
  }
  respelt["planner_params"] = planner;
  return respelt.dump();
}

}  // namespace uavca
