#include "external_script.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "core/error.hpp"

namespace uavca::app {

int run_python_script(const std::string& default_script, const char* env_override,
                      const std::vector<std::string>& args) {
  const char* script_env = std::getenv(env_override);
  const std::string script = script_env ? script_env : default_script;
  const char* python_env = std::getenv("UAVCA_PYTHON");
  const std::string python = python_env ? python_env : "/usr/bin/python3";
  if (::access(script.c_str(), R_OK) != 0) throw InputError("script '" + script + "' not found");
  if (::access(python.c_str(), X_OK) != 0) {
    throw InputError("'" + python + "' not found: the figures need Debian's python3-matplotlib");
  }
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(python.c_str()));
  argv.push_back(const_cast<char*>(script.c_str()));
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("cannot start " + script);
  if (pid == 0) {
    ::execv(python.c_str(), argv.data());
    std::_Exit(127);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return 0;
  if (WIFEXITED(status) && WEXITSTATUS(status) == 2) return 2;
  std::fprintf(stderr, "uavca: %s failed\n", script.c_str());
  return 1;
}

}  // namespace uavca::app
