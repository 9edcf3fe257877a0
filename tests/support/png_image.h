#pragma once
// A PNG file's pixels, read back with VTK (for the tests in unit/viz/, whose binary links VTK::IOImage).
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkSmartPointer.h>

#include <filesystem>

namespace pdamp::test {

/// An image as VTK reads it: row 0 is the bottom.
struct PngImage {
  int width = 0, height = 0;
  int components = 0;  ///< per pixel: 3 (RGB) or 4 (RGBA)
  vtkSmartPointer<vtkImageData> image;

  /// Pixel (x, y): its red, green and blue first.
  const unsigned char* pixel(int x, int y) const {
    return static_cast<const unsigned char*>(image->GetScalarPointer(x, y, 0));
  }
};

inline PngImage read_png(const std::filesystem::path& png) {
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(png.c_str());
  reader->Update();
  PngImage p;
  p.image = reader->GetOutput();
  int dims[3];
  p.image->GetDimensions(dims);
  p.width = dims[0];
  p.height = dims[1];
  p.components = p.image->GetNumberOfScalarComponents();
  return p;
}

}  // namespace pdamp::test
