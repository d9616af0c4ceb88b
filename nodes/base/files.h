#pragma once
// Every file the project writes goes through here: a reader (a resumed run, rdh_report, a browser
// polling an SVG) never sees half a file, and a file that cannot be written is an input error
// naming it (exit 2).
#include <filesystem>
#include <string>

namespace rdh::nodes {

// Writes `bytes` to `path` atomically (a temporary file in the same folder, then rename);
// InputError naming the path when it cannot be written.
void WriteFileAtomically(const std::filesystem::path& path, const std::string& bytes);

}  // namespace rdh::nodes
