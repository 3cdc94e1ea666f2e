// The README and every command's --help name the same flags (issue 20, point 12): each flag the
// README's command table gives a command is one its --help lists, and each flag its --help lists
// is named in the README (the command's row, the study's flag table, the MAVLink section for
// link and sitl, or the paragraph on --preset and --set that every command shares).
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "e2e/cli.hpp"

namespace uavca::e2e {
namespace {

std::string readme() {
  std::ifstream in(UAVCA_SOURCE_DIR "/README.md");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The text between the first line starting with `from` and the next starting with `to`.
std::string section(const std::string& text, const std::string& from, const std::string& to) {
  const auto a = text.find("\n" + from);
  if (a == std::string::npos) return "";
  const auto b = text.find("\n" + to, a + 1);
  return text.substr(a, b == std::string::npos ? std::string::npos : b - a);
}

// Flags named in a text: --long, and the one-letter -o.
std::set<std::string> flags_in(const std::string& text) {
  std::set<std::string> out;
  static const std::regex flag(R"((^|[\s`\[\(|,])(--[a-z][a-z0-9-]*|-[a-z])(?=[\s`\]\)|,=.]|$))");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), flag); it != std::sregex_iterator();
       ++it) {
    out.insert((*it)[2]);
  }
  return out;
}

// A command's options as --help lists them: each line's names ("-o", "--out").
std::vector<std::set<std::string>> help_options(const std::string& help) {
  std::vector<std::set<std::string>> out;
  static const std::regex line(R"(^  ((?:-[A-Za-z],)?--[a-z][a-z0-9-]*(?:,--[a-z][a-z0-9-]*)*))");
  std::istringstream in(help);
  for (std::string l; std::getline(in, l);) {
    std::smatch m;
    if (!std::regex_search(l, m, line)) continue;
    std::set<std::string> names;
    std::stringstream parts(m[1].str());
    for (std::string n; std::getline(parts, n, ',');) names.insert(n);
    out.push_back(names);
  }
  return out;
}

class HelpAndReadme : public CliTest {};

TEST_F(HelpAndReadme, NameTheSameFlagsForEveryCommand) {
  const std::string text = readme();
  ASSERT_FALSE(text.empty());
  const std::string commands = section(text, "## Commands", "## Scenario file");
  const std::string shared = section(text, "Every command that runs the world", "Exit status");
  const std::string study_flags = section(text, "| flag | default |", "- **Parallel");
  const std::string mavlink = section(text, "## Flying it: MAVLink", "## Limits");
  ASSERT_FALSE(shared.empty());
  ASSERT_FALSE(study_flags.empty());
  static const std::regex row(R"(\n\| `uavca ([a-z-]+)([^`]*)` \| ([^\n]*) \|)");
  int rows = 0;
  for (auto it = std::sregex_iterator(commands.begin(), commands.end(), row);
       it != std::sregex_iterator(); ++it) {
    ++rows;
    const std::string command = (*it)[1];
    // What the row says of other commands (`simulate --trace`, `uavca study`) is theirs.
    const std::string what =
        std::regex_replace((*it)[3].str(), std::regex(R"(`(uavca|simulate) [^`]*`)"), "");
    const std::string own = (*it)[2].str() + " " + what;
    std::string described = own + shared;
    if (command == "study") described += study_flags;
    if (command == "link" || command == "sitl") described += mavlink;
    const CliResult help = run(command + " --help");
    ASSERT_EQ(help.status, 0) << command;
    const auto options = help_options(help.out);
    ASSERT_FALSE(options.empty()) << command << "\n" << help.out;
    const auto named = flags_in(described);
    for (const std::string& f : flags_in(own)) {
      bool listed = false;
      for (const auto& o : options) listed = listed || o.count(f) > 0;
      EXPECT_TRUE(listed) << "the README gives `uavca " << command << "` " << f
                          << ", which its --help does not list";
    }
    for (const auto& o : options) {
      if (o.count("--help")) continue;
      bool in_readme = false;
      for (const std::string& n : o) in_readme = in_readme || named.count(n) > 0;
      EXPECT_TRUE(in_readme) << "`uavca " << command << " --help` lists " << *o.rbegin()
                             << ", which the README does not name";
    }
  }
  EXPECT_GE(rows, 15);
}

}  // namespace
}  // namespace uavca::e2e
