#include "Profile.hpp"

#include <stdexcept>

#include "MidSurface.hpp"

namespace ancf {

Profile profileAlong(const Model& m, const VecX& e, const std::vector<int>& elements, const std::string& along,
                     double at, int samples) {
  if (along != "xi" && along != "eta") throw std::invalid_argument("a profile runs along \"xi\" or \"eta\"");
  if (elements.empty()) throw std::invalid_argument("a profile needs at least one element");
  Profile p;
  for (int q = 1; q < kVectorsPerNode; ++q)  // the gradients r_x, r_y, r_z
    for (int c = 0; c < kComponents; ++c)
      p.gradients.push_back({std::string(kNodalVectorNames[q]) + "_" + kComponentNames[c], {}});
  for (const char* n : {"norm_rx", "norm_ry", "norm_rz", "rx_dot_ry", "ry_dot_rz", "rx_dot_rz"})
    p.normsAndDots.push_back({n, {}});
  for (const char* n : {"E", "F", "G"}) p.fundamentalForm.push_back({n, {}});
  double s0 = 0;
  for (size_t k = 0; k < elements.size(); ++k) {
    const int element = elements[k];
    if (element < 0 || element >= m.mesh.elementCount())
      throw std::invalid_argument("no element " + std::to_string(element));
    const Mat3x16 E = m.mesh.gather(element, e);
    const ElementSize& size = m.mesh.elements[element].size;
    const double length = along == "xi" ? size.a : size.b;
    for (int i = k == 0 ? 0 : 1; i < samples; ++i) {  // shared nodes once
      const double u = double(i) / (samples - 1);
      const double xi = along == "xi" ? u : at, eta = along == "xi" ? at : u;
      const FundamentalForm f = fundamentalForm(size, E, xi, eta);
      p.s.push_back(s0 + u * length);
      const Vec3 g[3] = {f.rx, f.ry, f.rz};
      for (int q = 0; q < 3; ++q)
        for (int c = 0; c < 3; ++c) p.gradients[3 * q + c].y.push_back(g[q][c]);
      const double nd[6] = {f.rx.norm(), f.ry.norm(), f.rz.norm(), f.rx.dot(f.ry), f.ry.dot(f.rz), f.rx.dot(f.rz)};
      for (int j = 0; j < 6; ++j) p.normsAndDots[j].y.push_back(nd[j]);
      p.fundamentalForm[0].y.push_back(f.E);
      p.fundamentalForm[1].y.push_back(f.F);
      p.fundamentalForm[2].y.push_back(f.G);
    }
    s0 += length;
  }
  return p;
}

}  // namespace ancf
