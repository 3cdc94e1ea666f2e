#include "io/course_folder.hpp"

#include <algorithm>
#include <map>

#include "core/digest.hpp"
#include "core/error.hpp"
#include "io/course_file.hpp"
#include "io/scenario_json.hpp"

namespace uavca {
std::vector<GivenScenario> read_course_folder(const std::filesystem::path& dir,
                                              const WorldDefaults& defaults) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw InputError("--courses: '" + dir.string() + "' is not a folder");
  }
  std::vector<fs::path> files;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->path().extension() == ".course" && it->is_regular_file(ec)) files.push_back(it->path());
  }
  if (ec) throw InputError("--courses: cannot read '" + dir.string() + "': " + ec.message());
  if (files.empty()) throw InputError("--courses: '" + dir.string() + "' holds no .course file");
  std::sort(files.begin(), files.end());

  // Every name before any file is read: a clash is named, not the first parse error.
  std::vector<GivenScenario> courses(files.size());
  std::map<std::string, fs::path> seen;
  for (std::size_t i = 0; i < files.size(); ++i) {
    std::string name = run_id_name(files[i].stem().string());
    if (name.empty()) name = "-";
    if (const auto [at, fresh] = seen.emplace(name, files[i]); !fresh) {
      throw InputError("--courses: '" + at->second.filename().string() + "' and '" +
                       files[i].filename().string() + "' both name course '" + name +
                       "' in run ids; rename one");
    }
    courses[i].name = std::move(name);
  }
  for (std::size_t i = 0; i < files.size(); ++i) {
    const std::string text = read_text_file(files[i]);
    courses[i].digest = fnv1a(text);  // a changed course is a different study
    courses[i].scenario = parse_course(text, defaults, files[i].string()).scenario;
  }
  return courses;
}

}  // namespace uavca
