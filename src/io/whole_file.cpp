#include "io/whole_file.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/error.h"

namespace pdamp {

void write_whole_file(const std::string& path, const std::string& text) {
  const std::string temporary = path + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw RunError("cannot write " + temporary + ": " + std::strerror(errno));
    out << text;
    out.flush();
    if (!out) {
      out.close();
      std::error_code ec;
      std::filesystem::remove(temporary, ec);  // cut short: only the earlier whole file stays
      throw RunError("cannot write " + temporary + " (disk full?)");
    }
  }
  rename_into_place(temporary, path);
}

void rename_into_place(const std::string& temporary, const std::string& path) {
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) throw RunError("cannot rename " + temporary + " to " + path + ": " + ec.message());
}

}  // namespace pdamp
