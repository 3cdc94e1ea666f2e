#pragma once
// Output files appear whole or not at all: content goes to a temporary file beside the target,
// which is then renamed over it, so a failed or interrupted command leaves nothing half-written.
#include <filesystem>
#include <string_view>

namespace uavca {

// Throws InputError when the file cannot be made (missing folder, no permission, a read-only
// place; the message names the file and the reason), WriteError when writing it fails.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);
// Checks early, before a long computation, that `path` could be written: by making a file in
// its folder, and removing it.
void check_writable(const std::filesystem::path& path);

}  // namespace uavca
