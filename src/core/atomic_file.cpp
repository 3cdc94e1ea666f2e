#include "core/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <functional>
#include <system_error>
#include <thread>

#include "core/error.hpp"

namespace uavca {
namespace fs = std::filesystem;

namespace {

// The checks a write makes before it starts: the folder is there and the path is no folder.
fs::path folder_of_target(const fs::path& path) {
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw InputError("cannot write '" + path.string() + "': folder '" + dir.string() +
                     "' does not exist");
  }
  if (fs::is_directory(path, ec)) {
    throw InputError("cannot write '" + path.string() + "': it is a folder");
  }
  return dir;
}

std::string unique_suffix() {
  return std::to_string(::getpid()) + "-" +
         std::to_string(std::hash<std::thread::id>{}(std::this_thread::get_id()));
}

}  // namespace

void check_writable(const fs::path& path) {
  const fs::path dir = folder_of_target(path);
  // A file is made and removed there: the permission bits alone do not tell (root may write
  // wherever they say no, and still not into /proc or a read-only mount).
  const fs::path probe = dir / (".uavca-write-check-" + unique_suffix());
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
  if (fd < 0) {
    throw InputError("cannot write '" + path.string() + "': folder '" + dir.string() +
                     "': " + std::strerror(errno));
  }
  ::close(fd);
  ::unlink(probe.c_str());
}

void write_file_atomically(const fs::path& path, std::string_view content) {
  (void)folder_of_target(path);
  // Unique among concurrent writers (processes, and threads of one: a study's runs may write
  // one cache file at once); each renames a whole file over the target.
  fs::path tmp = path;
  tmp += ".tmp-" + unique_suffix();
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) {  // nothing is written: the path cannot be made, as check_writable would say
      throw InputError("cannot write '" + path.string() + "': " + std::strerror(errno) +
                       " (making its temporary file '" + tmp.filename().string() + "' beside it)");
    }
    out.write(content.data(), std::streamsize(content.size()));
    out.flush();
    if (!out) {
      const int why = errno;
      out.close();
      std::error_code ec;
      fs::remove(tmp, ec);
      throw WriteError("failed writing '" + path.string() + "': " + std::strerror(why));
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
