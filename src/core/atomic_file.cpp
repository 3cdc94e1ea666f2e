#include "core/atomic_file.hpp"

#include <unistd.h>

#include <fstream>
#include <functional>
#include <system_error>
#include <thread>

#include "core/error.hpp"

namespace uavca {
namespace fs = std::filesystem;

void check_writable(const fs::path& path) {
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw InputError("cannot write '" + path.string() + "': folder '" + dir.string() +
                     "' does not exist");
  }
  if (fs::is_directory(path, ec)) {
    throw InputError("cannot write '" + path.string() + "': it is a folder");
  }
  if (::access(dir.c_str(), W_OK) != 0) {
    throw InputError("cannot write '" + path.string() + "': folder is not writable");
  }
}

void write_file_atomically(const fs::path& path, std::string_view content) {
  check_writable(path);
  // Unique among concurrent writers (processes, and threads of one: a study's runs may write
  // one cache file at once); each renames a whole file over the target.
  fs::path tmp = path;
  tmp += ".tmp-" + std::to_string(::getpid()) + "-" +
         std::to_string(std::hash<std::thread::id>{}(std::this_thread::get_id()));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw WriteError("cannot write '" + tmp.string() + "'");
    out.write(content.data(), std::streamsize(content.size()));
    out.flush();
    if (!out) {
      out.close();
      std::error_code ec;
      fs::remove(tmp, ec);
      throw WriteError("failed writing '" + path.string() + "'");
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw WriteError("cannot write '" + path.string() + "': " + ec.message());
  }
}

}  // namespace uavca
