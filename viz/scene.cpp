#include "viz/scene.h"

#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkProperty.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "viz/png_file.h"

namespace pdamp::viz {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kViewAngle = 30.0;  // vertical, degrees

// Solid, lit spheres drawn as camera-facing imposters (vtkPointGaussianMapper). offsetVCVSOutput is
// the fragment's offset from the centre in units of the sphere's radius (the `radius` array), so
// the disc of radius 1 is the sphere's outline; inside it the view-space normal is
// (x, y, sqrt(1 - x^2 - y^2)). Lambert and Blinn-Phong terms for a light above-left of the camera;
// the mapper runs these shaders without VTK's lights, so ambient + diffuse is the final colour.
const char* kSphereSplat = R"(//VTK::Color::Impl
  float dist2 = dot(offsetVCVSOutput, offsetVCVSOutput);
  if (dist2 > 1.0) { discard; }
  vec3 sphereNormal = vec3(offsetVCVSOutput, sqrt(1.0 - dist2));
  vec3 lightDir = normalize(vec3(-0.35, 0.5, 1.0));
  float lambert = max(dot(sphereNormal, lightDir), 0.0);
  vec3 halfway = normalize(lightDir + vec3(0.0, 0.0, 1.0));
  float highlight = pow(max(dot(sphereNormal, halfway), 0.0), 40.0);
  diffuseColor = diffuseColor * (0.28 + 0.72 * lambert) + vec3(0.3 * highlight);
  ambientColor = vec3(0.0);
)";

// Viridis (perceptually uniform, readable in grey and by colour-blind viewers), sampled at 9 points.
constexpr double kViridis[9][3] = {{0.267, 0.005, 0.329}, {0.283, 0.141, 0.458}, {0.254, 0.265, 0.530},
                                   {0.207, 0.372, 0.553}, {0.164, 0.471, 0.558}, {0.128, 0.567, 0.551},
                                   {0.135, 0.659, 0.518}, {0.267, 0.749, 0.441}, {0.478, 0.821, 0.318}};
constexpr double kViridisTop[3] = {0.993, 0.906, 0.144};

void fill_viridis(vtkLookupTable* lut) {
  vtkNew<vtkColorTransferFunction> f;
  for (int i = 0; i < 9; ++i) f->AddRGBPoint(i / 10.0, kViridis[i][0], kViridis[i][1], kViridis[i][2]);
  f->AddRGBPoint(0.9, 0.741, 0.873, 0.150);
  f->AddRGBPoint(1.0, kViridisTop[0], kViridisTop[1], kViridisTop[2]);
  const int n = 256;
  lut->SetNumberOfTableValues(n);
  for (int i = 0; i < n; ++i) {
    double rgb[3];
    f->GetColor(static_cast<double>(i) / (n - 1), rgb);
    lut->SetTableValue(i, rgb[0], rgb[1], rgb[2], 1.0);
  }
}

}  // namespace

Scene::Scene(int width, int height, double speed_max, const std::vector<Point>& view) : width_(width), height_(height) {
  window_->SetOffScreenRendering(1);
  window_->SetSize(width, height);
  window_->SetMultiSamples(0);
  window_->AddRenderer(renderer_);
  renderer_->GradientBackgroundOn();
  renderer_->SetBackground(0.20, 0.22, 0.27);   // bottom
  renderer_->SetBackground2(0.06, 0.07, 0.09);  // top

  fill_viridis(colours_);
  colours_->SetRange(0.0, speed_max);

  sphere_mapper_->SetScaleArray("radius");
  sphere_mapper_->SetScaleFactor(1.0);
  sphere_mapper_->EmissiveOff();
  sphere_mapper_->SetSplatShaderCode(kSphereSplat);
  sphere_mapper_->SetTriangleScale(1.05f);  // just holds the unit disc: few wasted fragments
  sphere_mapper_->SetLookupTable(colours_);
  sphere_mapper_->UseLookupTableScalarRangeOn();
  sphere_mapper_->SetScalarModeToUsePointFieldData();
  sphere_mapper_->SelectColorArray("speed");
  sphere_mapper_->ScalarVisibilityOn();
  spheres_->SetMapper(sphere_mapper_);
  renderer_->AddActor(spheres_);

  // See-through walls, with their sharp edges drawn so the shape reads at a glance.
  wall_mapper_->ScalarVisibilityOff();
  walls_->SetMapper(wall_mapper_);
  walls_->GetProperty()->SetColor(0.78, 0.84, 0.92);
  walls_->GetProperty()->SetOpacity(0.16);
  walls_->GetProperty()->SetSpecular(0.2);
  renderer_->AddActor(walls_);
  edges_->BoundaryEdgesOn();
  edges_->FeatureEdgesOn();
  edges_->SetFeatureAngle(30.0);
  edges_->NonManifoldEdgesOff();
  edges_->ManifoldEdgesOff();
  edges_->ColoringOff();
  edge_mapper_->SetInputConnection(edges_->GetOutputPort());
  edge_mapper_->ScalarVisibilityOff();
  edge_lines_->SetMapper(edge_mapper_);
  edge_lines_->GetProperty()->SetColor(0.80, 0.86, 0.95);
  edge_lines_->GetProperty()->SetOpacity(0.55);
  edge_lines_->GetProperty()->SetLineWidth(1.5f);
  edge_lines_->GetProperty()->LightingOff();
  renderer_->AddActor(edge_lines_);

  const int font = std::max(12, height / 32);
  bar_->SetLookupTable(colours_);
  bar_->SetTitle("speed");
  bar_->SetNumberOfLabels(5);
  bar_->SetLabelFormat("%-#7.3g");
  bar_->SetPosition(0.885, 0.12);
  bar_->SetWidth(0.075);
  bar_->SetHeight(0.76);
  bar_->UnconstrainedFontSizeOn();
  for (vtkTextProperty* t : {bar_->GetTitleTextProperty(), bar_->GetLabelTextProperty()}) {
    t->SetColor(0.92, 0.92, 0.92);
    t->SetFontSize(font);
    t->BoldOff();
    t->ItalicOff();
    t->ShadowOff();
  }
  renderer_->AddViewProp(bar_);

  stamp_->GetTextProperty()->SetFontSize(font + 2);
  stamp_->GetTextProperty()->SetColor(0.95, 0.95, 0.95);
  stamp_->GetTextProperty()->SetFontFamilyToCourier();
  stamp_->GetTextProperty()->SetVerticalJustificationToTop();
  stamp_->SetDisplayPosition(font, height - font);
  renderer_->AddViewProp(stamp_);

  fit_camera(view);

  grab_->SetInput(window_);
  grab_->SetInputBufferTypeToRGB();
  grab_->ReadFrontBufferOff();
  grab_->ShouldRerenderOff();  // write_png renders once itself (environment.md)
  png_->SetInputConnection(grab_->GetOutputPort());
}

Scene::~Scene() = default;

// A fixed camera that holds every point of `view`: looking at the centre of their bounding box from
// above the (+x, -y) side with +z up, at the distance where each point projects inside the image
// (the horizontal extent kept left of the colour bar).
void Scene::fit_camera(const std::vector<Point>& view) {
  Bounds box = {1e300, -1e300, 1e300, -1e300, 1e300, -1e300};
  for (const Point& p : view)
    for (size_t k = 0; k < 3; ++k) {
      box[2 * k] = std::min(box[2 * k], p[k]);
      box[2 * k + 1] = std::max(box[2 * k + 1], p[k]);
    }
  if (view.empty()) box = {-1, 1, -1, 1, -1, 1};
  const double c[3] = {0.5 * (box[0] + box[1]), 0.5 * (box[2] + box[3]), 0.5 * (box[4] + box[5])};
  double d[3] = {0.55, -1.0, 0.55};  // from the centre towards the eye
  const double dn = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  for (double& x : d) x /= dn;
  // Camera frame (right, up, d) right-handed: right = z x d (normalised), up = d x right.
  double right[3] = {-d[1], d[0], 0.0};
  const double rn = std::sqrt(right[0] * right[0] + right[1] * right[1]);
  for (double& x : right) x /= rn;
  const double up[3] = {d[1] * right[2] - d[2] * right[1], d[2] * right[0] - d[0] * right[2],
                        d[0] * right[1] - d[1] * right[0]};
  const double tan_y = std::tan(0.5 * kViewAngle * kPi / 180.0) * 0.9;
  const double tan_x = tan_y * width_ / height_ * 0.74;  // the colour bar takes the right edge
  double distance = 0.0, reach = 0.0;
  for (const Point& q : view) {
    const double p[3] = {q[0] - c[0], q[1] - c[1], q[2] - c[2]};
    const double x = p[0] * right[0] + p[1] * right[1] + p[2] * right[2];
    const double y = p[0] * up[0] + p[1] * up[1] + p[2] * up[2];
    const double z = p[0] * d[0] + p[1] * d[1] + p[2] * d[2];
    distance = std::max({distance, z + std::abs(x) / tan_x, z + std::abs(y) / tan_y});
    reach = std::max(reach, std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]));
  }
  if (!(distance > 0.0)) distance = 1.0, reach = 0.5;
  vtkCamera* camera = renderer_->GetActiveCamera();
  camera->SetViewAngle(kViewAngle);
  camera->SetFocalPoint(c);
  camera->SetPosition(c[0] + distance * d[0], c[1] + distance * d[1], c[2] + distance * d[2]);
  camera->SetViewUp(up);
  // Everything drawn lies within `reach` of the centre: one clipping range serves every frame.
  camera->SetClippingRange(std::max(distance - 1.5 * reach, 1e-3 * distance), distance + 1.5 * reach);
}

void Scene::show(vtkPolyData* particles, vtkPolyData* cavity, double time) {
  sphere_mapper_->SetInputData(particles);
  if (cavity && cavity->GetNumberOfCells() > 0) {
    wall_mapper_->SetInputData(cavity);
    edges_->SetInputData(cavity);
    walls_->VisibilityOn();
    edge_lines_->VisibilityOn();
  } else {
    walls_->VisibilityOff();
    edge_lines_->VisibilityOff();
  }
  char text[64];
  std::snprintf(text, sizeof text, "t = %.6g", time);
  stamp_->SetInput(text);
}

void Scene::write_png(const std::string& path) {
  window_->Render();
  grab_->Modified();
  write_png_file(png_, path, "render");
}

}  // namespace pdamp::viz
