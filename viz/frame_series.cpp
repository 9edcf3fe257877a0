#include "viz/frame_series.h"

#include <vtkNew.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>

#include <cstring>
#include <filesystem>

#include "core/error.h"
#include "core/text.h"
#include "viz/vtk_errors.h"

namespace pdamp::viz {

namespace fs = std::filesystem;

std::vector<FrameFiles> read_frame_series(const std::string& out_dir) {
  const fs::path pvd = fs::path(out_dir) / "frames.pvd";
  if (!fs::exists(pvd)) throw InputError("render: " + pvd.string() + " not found (does the deck have *DATABASE_VTK?)");
  vtkNew<vtkXMLDataParser> parser;
  ErrorCatcher errors(parser);
  parser->SetFileName(pvd.c_str());
  if (!parser->Parse() || errors.failed() || !parser->GetRootElement())
    throw InputError("render: " + pvd.string() + " is not a VTK collection: " + errors.message());
  vtkXMLDataElement* collection = parser->GetRootElement()->FindNestedElementWithName("Collection");
  if (!collection) throw InputError("render: " + pvd.string() + " has no <Collection>");

  std::vector<FrameFiles> frames;
  for (int i = 0; i < collection->GetNumberOfNestedElements(); ++i) {
    vtkXMLDataElement* e = collection->GetNestedElement(i);
    if (std::strcmp(e->GetName(), "DataSet") != 0) continue;
    const char* file = e->GetAttribute("file");
    const char* step = e->GetAttribute("timestep");
    const char* name = e->GetAttribute("name");
    const char* part = e->GetAttribute("part");
    if (!file || !step) throw InputError("render: " + pvd.string() + ": a DataSet without file or timestep");
    const auto time = parse_real(step);
    if (!time) throw InputError("render: " + pvd.string() + ": timestep '" + step + "' is not a number");
    const bool is_cavity = name ? std::strcmp(name, "cavity") == 0 : (part && std::strcmp(part, "1") == 0);
    const std::string path = (fs::path(out_dir) / file).string();
    if (!is_cavity) {
      frames.push_back({*time, path, ""});
    } else if (!frames.empty() && frames.back().time == *time) {
      frames.back().cavity = path;
    }
  }
  if (frames.empty()) throw InputError("render: " + pvd.string() + " lists no particle frames");
  return frames;
}

}  // namespace pdamp::viz
