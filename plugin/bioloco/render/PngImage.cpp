#include "bioloco/render/PngImage.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include <vtkImageData.h>
#include <vtkPNGReader.h>
#include <vtkSmartPointer.h>

namespace bioloco {

RgbImage readPng(const std::string& path) {
  if (!std::filesystem::exists(path)) throw std::runtime_error(path + ": not found");
  auto r = vtkSmartPointer<vtkPNGReader>::New();
  if (!r->CanReadFile(path.c_str())) throw std::runtime_error(path + ": not a PNG file");
  r->SetFileName(path.c_str());
  r->Update();
  vtkImageData* img = r->GetOutput();
  int d[3];
  img->GetDimensions(d);
  const int comps = img->GetNumberOfScalarComponents();
  if (d[0] <= 0 || d[1] <= 0 || comps < 1 || img->GetScalarType() != VTK_UNSIGNED_CHAR)
    throw std::runtime_error(path + ": unsupported PNG (need 8-bit)");
  RgbImage out;
  out.width = d[0], out.height = d[1];
  out.rgb.resize(std::size_t(d[0]) * d[1] * 3);
  const auto* p = static_cast<const unsigned char*>(img->GetScalarPointer());
  for (std::size_t i = 0; i < std::size_t(d[0]) * d[1]; ++i)
    for (int k = 0; k < 3; ++k) out.rgb[3 * i + k] = p[comps * i + (comps >= 3 ? k : 0)];
  return out;
}

}  // namespace bioloco
