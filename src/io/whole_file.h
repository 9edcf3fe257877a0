#pragma once
// A file that exists under its name is whole: written under NAME.tmp in the same folder, then
// renamed (an atomic replacement), so a crash or a full disk leaves at most the .tmp behind.
#include <string>

namespace pdamp {

/// Writes `text` to `path` that way. Throws RunError naming the file when it cannot.
void write_whole_file(const std::string& path, const std::string& text);

/// Renames the finished `temporary` over `path`; throws RunError naming both when it cannot (the
/// temporary is left as it is: it may be the only copy).
void rename_into_place(const std::string& temporary, const std::string& path);

}  // namespace pdamp
