// PNG files of frames (see Frame.hpp).
#include "Frame.hpp"

#include <vtkImageData.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "AtomicFile.hpp"
#include "QuietVtk.hpp"

namespace ancf::render {

std::string encodePng(const Frame& f) {
  auto img = vtkSmartPointer<vtkImageData>::New();
  img->SetDimensions(f.width, f.height, 1);
  img->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* dst = static_cast<unsigned char*>(img->GetScalarPointer());
  const size_t row = static_cast<size_t>(f.width) * 3;
  for (int y = 0; y < f.height; ++y)  // VTK images are bottom-up
    std::copy(f.rgb.begin() + (f.height - 1 - y) * row, f.rgb.begin() + (f.height - y) * row, dst + y * row);
  // Encoded in memory: libpng's file I/O would print its own "libpng error: Write Error" lines
  // on a full disk.
  auto w = vtkSmartPointer<vtkPNGWriter>::New();
  w->WriteToMemoryOn();
  w->SetInputData(img);
  {
    QuietVtk quiet;
    w->Write();
  }
  vtkUnsignedCharArray* bytes = w->GetResult();
  if (w->GetErrorCode() != vtkErrorCode::NoError || !bytes || bytes->GetNumberOfValues() == 0)
    throw std::runtime_error("the PNG could not be encoded");
  return std::string(reinterpret_cast<const char*>(bytes->GetPointer(0)),
                     static_cast<size_t>(bytes->GetNumberOfValues()));
}

void writePng(const Frame& f, const std::string& path) {
  std::string png;
  try {
    png = encodePng(f);
  } catch (const std::runtime_error& e) { throw std::runtime_error("cannot write " + path + ": " + e.what()); }
  writeFileAtomically(path, png);  // our own checked, atomic write
}

ImageDifference comparePng(const std::string& a, const std::string& b) {
  auto read = [](const std::string& p) {
    if (!std::filesystem::exists(p)) throw std::runtime_error("no image at " + p);
    auto r = vtkSmartPointer<vtkPNGReader>::New();
    r->SetFileName(p.c_str());
    r->Update();
    vtkSmartPointer<vtkImageData> img = r->GetOutput();
    return img;
  };
  auto A = read(a), B = read(b);
  int da[3], db[3];
  A->GetDimensions(da);
  B->GetDimensions(db);
  if (da[0] != db[0] || da[1] != db[1]) throw std::runtime_error("images differ in size: " + a + " and " + b);
  const int ca = A->GetNumberOfScalarComponents(), cb = B->GetNumberOfScalarComponents();
  const auto* pa = static_cast<const unsigned char*>(A->GetScalarPointer());
  const auto* pb = static_cast<const unsigned char*>(B->GetScalarPointer());
  const size_t n = static_cast<size_t>(da[0]) * da[1];
  double sum = 0;
  size_t changed = 0;
  for (size_t i = 0; i < n; ++i) {
    int worst = 0;
    for (int c = 0; c < 3; ++c) {
      const int d = std::abs(int(pa[i * ca + c]) - int(pb[i * cb + c]));
      sum += d;
      worst = std::max(worst, d);
    }
    if (worst > 16) ++changed;
  }
  return {sum / (3.0 * n), double(changed) / n};
}

}  // namespace ancf::render
