#include "Model.hpp"

#include <algorithm>
#include <string>

#include "Errors.hpp"
#include "ShapeFunctions.hpp"

namespace ancf {

bool Model::hasFollowerLoads() const {
  for (const Load& l : loads)
    if (l.kind == Load::Kind::Pressure && l.follower) return true;
  return false;
}

void Model::finalize() {
  mesh.check();
  elements.clear();
  elements.reserve(mesh.elements.size());
  for (int el = 0; el < mesh.elementCount(); ++el) {
    try {
      elements.push_back(makeElementReference(mesh.elements[el].size, mesh.referenceOf(el),
                                              material, quadrature));
    } catch (const InvertedElementError& err) {
      throw InvertedElementError(el, err.xi, err.eta, err.zeta, err.detF);
    }
  }
  const int n = dofCount();
  if (initialPositions.size() == 0) initialPositions = mesh.referenceVector();
  if (initialVelocities.size() == 0) initialVelocities = VecX::Zero(n);
  if (initialPositions.size() != n || initialVelocities.size() != n)
    throw SceneError("initial coordinates have the wrong length");
  std::sort(prescribed.begin(), prescribed.end(),
            [](const PrescribedCoordinate& x, const PrescribedCoordinate& y) { return x.dof < y.dof; });
  for (size_t i = 1; i < prescribed.size(); ++i)
    if (prescribed[i].dof == prescribed[i - 1].dof)
      throw SceneError("coordinate " + std::to_string(prescribed[i].dof) +
                       " is constrained twice");
  freeIndex.assign(n, -1);
  freeDofs.clear();
  std::vector<char> constrained(n, 0);
  for (const PrescribedCoordinate& p : prescribed) {
    if (p.dof < 0 || p.dof >= n) throw SceneError("constrained coordinate out of range");
    constrained[p.dof] = 1;
  }
  for (int i = 0; i < n; ++i)
    if (!constrained[i]) {
      freeIndex[i] = static_cast<int>(freeDofs.size());
      freeDofs.push_back(i);
    }
  prescribedOffset0.clear();
  for (const PrescribedCoordinate& p : prescribed) prescribedOffset0.push_back(p.offset(0.0));
  for (const Load& l : loads) {
    if ((l.kind == Load::Kind::Point || l.kind == Load::Kind::Line) &&
        (l.element < 0 || l.element >= mesh.elementCount()))
      throw SceneError("a load refers to element " + std::to_string(l.element) +
                       ", which does not exist");
    for (int el : l.elements)
      if (el < 0 || el >= mesh.elementCount())
        throw SceneError("a pressure load refers to element " + std::to_string(el) +
                         ", which does not exist");
  }
}

VecX Model::freePart(const VecX& x) const {
  VecX y(freeCount());
  for (int i = 0; i < freeCount(); ++i) y[i] = x[freeDofs[i]];
  return y;
}

void Model::setFree(VecX& x, const VecX& f) const {
  for (int i = 0; i < freeCount(); ++i) x[freeDofs[i]] = f[i];
}

void Model::addFree(VecX& x, const VecX& f, double s) const {
  for (int i = 0; i < freeCount(); ++i) x[freeDofs[i]] += s * f[i];
}

void Model::applyPrescribed(double t, VecX& e, VecX* v, VecX* a) const {
  for (size_t i = 0; i < prescribed.size(); ++i) {
    const PrescribedCoordinate& p = prescribed[i];
    e[p.dof] = initialPositions[p.dof] + p.offset(t) - prescribedOffset0[i];
    if (v) (*v)[p.dof] = p.offset.rateAt(t);
    if (a) (*a)[p.dof] = p.offset.accelerationAt(t);
  }
}

VecX massTimes(const Model& m, const VecX& x) {
  VecX y = VecX::Zero(x.size());
  for (int el = 0; el < m.mesh.elementCount(); ++el) {
    const Mat3x16 X = m.mesh.gather(el, x);
    const Mat3x16 Y = X * (*m.elements[el].scalarMass);  // M̄ symmetric
    for (int j = 0; j < 4; ++j) {
      const int base = 12 * m.mesh.elements[el].nodes[j];
      for (int k = 0; k < 4; ++k) y.segment<3>(base + 3 * k) += Y.col(4 * j + k);
    }
  }
  return y;
}

double kineticEnergy(const Model& m, const VecX& v) { return 0.5 * v.dot(massTimes(m, v)); }

Vec3 materialPosition(const Model& m, const VecX& e, int el, double xi, double eta,
                      double zeta) {
  return position(shapeFunctions(m.mesh.elements[el].size, xi, eta, zeta), m.mesh.gather(el, e));
}

}  // namespace ancf
