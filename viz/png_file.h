#pragma once
// A PNG written whole: under NAME.tmp, then renamed, so a frame or plot with its final name is never
// half-written (render frames and plots share it).
#include <string>

class vtkPNGWriter;

namespace pdamp::viz {

/// Writes `png`'s input (already connected and up to date) to `path`. Throws RunError starting
/// with `who` ("render", "plot") when VTK cannot write or the rename fails; no .tmp is left then.
void write_png_file(vtkPNGWriter* png, const std::string& path, const std::string& who);

}  // namespace pdamp::viz
