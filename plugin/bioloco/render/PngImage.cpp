#include "bioloco/render/PngImage.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include <vtkImageData.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

#include "bioloco/io/AtomicFile.h"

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

void writePng(const std::string& path, const RgbImage& image) {
  if (image.width <= 0 || image.height <= 0 || image.rgb.size() != std::size_t(image.width) * image.height * 3)
    throw std::invalid_argument(path + ": image size and pixel count differ");
  auto img = vtkSmartPointer<vtkImageData>::New();
  img->SetDimensions(image.width, image.height, 1);
  img->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  std::copy(image.rgb.begin(), image.rgb.end(), static_cast<unsigned char*>(img->GetScalarPointer()));
  auto w = vtkSmartPointer<vtkPNGWriter>::New();
  w->SetInputData(img);
  w->WriteToMemoryOn();
  w->Write();
  vtkUnsignedCharArray* bytes = w->GetResult();
  writeFileAtomically(path, std::string(reinterpret_cast<const char*>(bytes->GetPointer(0)),
                                        std::size_t(bytes->GetNumberOfTuples() * bytes->GetNumberOfComponents())));
}

RgbImage stackVertically(const RgbImage& top, const RgbImage& bottom) {
  if (top.width != bottom.width) throw std::invalid_argument("stackVertically: widths differ");
  RgbImage out;
  out.width = top.width, out.height = top.height + bottom.height;
  out.rgb = bottom.rgb;   // rows bottom to top: the bottom image first
  out.rgb.insert(out.rgb.end(), top.rgb.begin(), top.rgb.end());
  return out;
}

}  // namespace bioloco
