#include "viz/png_file.h"

#include <vtkPNGWriter.h>

#include <filesystem>

#include "core/error.h"
#include "viz/vtk_errors.h"

namespace pdamp::viz {

void write_png_file(vtkPNGWriter* png, const std::string& path, const std::string& who) {
  const std::string tmp = path + ".tmp";
  ErrorCatcher errors(png);
  png->SetFileName(tmp.c_str());
  png->Write();
  std::error_code ec;
  if (errors.failed()) {
    std::filesystem::remove(tmp, ec);
    throw RunError(who + ": cannot write " + path + ": " + errors.message());
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw RunError(who + ": cannot rename " + tmp + " to " + path + ": " + ec.message());
  }
}

}  // namespace pdamp::viz
