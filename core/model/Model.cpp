#include "Model.hpp"

#include <algorithm>
#include <limits>
#include <string>

#include "Errors.hpp"
#include "ShapeFunctions.hpp"

namespace ancf {

bool Model::hasFollowerLoads() const {
  for (const Load& l : loads)
    if ((l.kind == Load::Kind::Pressure && l.follower) || l.kind == Load::Kind::Moment) return true;
  return false;
}

Model::Model(ModelSpec&& s, Derived&& d)
    : mesh(std::move(s.mesh)),
      material(s.material),
      quadrature(s.quadrature),
      loads(std::move(s.loads)),
      damping(s.damping),
      prescribed(std::move(s.prescribed)),
      initialPositions(std::move(s.initialPositions)),
      initialVelocities(std::move(s.initialVelocities)),
      formulation(s.formulation),
      elements(std::move(d.elements)),
      freeDofs(std::move(d.freeDofs)),
      freeIndex(std::move(d.freeIndex)),
      prescribedOffset0(std::move(d.prescribedOffset0)) {}

ModelSpec Model::spec() const {
  return {mesh, material, quadrature, loads, damping, prescribed, initialPositions, initialVelocities, formulation};
}

namespace {

/// Positions enter the gradients through differences of nodal positions (∂S/∂x e): an element
/// whose nodes lie at a distance R from the origin but only a apart keeps a relative precision
/// of about ε R / a in its gradients. Past 1e-8 (R / a > 4.5e7) the strains drown in rounding
/// and, further out, the element collapses to det F = 0; say so instead of calling it inverted.
void checkPositionsResolved(const Mesh& mesh, int el) {
  const Mat3x16 X = mesh.referenceOf(el);
  double R = 0;
  for (int j = 0; j < 4; ++j) R = std::max(R, X.col(nodalColumn(j, 0)).cwiseAbs().maxCoeff());
  const ElementSize& s = mesh.elements[el].size;
  const double a = std::min(s.a, s.b);
  constexpr double kLimit = 1e-8;
  const double resolution = R * std::numeric_limits<double>::epsilon();
  if (resolution > kLimit * a)
    throw ReferenceMeshError("element " + std::to_string(el) + "'s nodes lie " + formatNumber(R) +
                             " from the origin but the element is only " + formatNumber(a) +
                             " wide: at that distance double precision resolves only " + formatNumber(resolution) +
                             ", a relative rounding of " + formatNumber(resolution / a) +
                             " in the element's gradients (at most 1e-08 is accepted); move the mesh near the "
                             "origin (a rigid translation changes nothing in the mechanics)");
}

}  // namespace

Model Model::compile(ModelSpec spec) {
  const Mesh& mesh = spec.mesh;
  mesh.check();
  Derived d;
  d.elements.reserve(mesh.elements.size());
  ElementReferenceCache shapes;  // elements of one shape share their basis and mass
  for (int el = 0; el < mesh.elementCount(); ++el) {
    checkPositionsResolved(mesh, el);
    try {
      d.elements.push_back(makeElementReference(mesh.elements[el].size, mesh.referenceOf(el), spec.material,
                                                spec.quadrature, &shapes, spec.formulation));
    } catch (const InvertedElementError& err) { throw InvertedElementError(el, err.xi, err.eta, err.zeta, err.detF); }
  }
  const int n = mesh.dofCount();
  if (spec.initialPositions.size() == 0) spec.initialPositions = mesh.referenceVector();
  if (spec.initialVelocities.size() == 0) spec.initialVelocities = VecX::Zero(n);
  if (spec.initialPositions.size() != n || spec.initialVelocities.size() != n)
    throw SceneError("initial coordinates have the wrong length");
  std::vector<PrescribedCoordinate>& prescribed = spec.prescribed;
  std::sort(prescribed.begin(), prescribed.end(),
            [](const PrescribedCoordinate& x, const PrescribedCoordinate& y) { return x.dof < y.dof; });
  for (size_t i = 1; i < prescribed.size(); ++i)
    if (prescribed[i].dof == prescribed[i - 1].dof)
      throw SceneError("coordinate " + std::to_string(prescribed[i].dof) + " is constrained twice");
  d.freeIndex.assign(n, -1);
  std::vector<char> constrained(n, 0);
  for (const PrescribedCoordinate& p : prescribed) {
    if (p.dof < 0 || p.dof >= n) throw SceneError("constrained coordinate out of range");
    constrained[p.dof] = 1;
  }
  for (int i = 0; i < n; ++i)
    if (!constrained[i]) {
      d.freeIndex[i] = static_cast<int>(d.freeDofs.size());
      d.freeDofs.push_back(i);
    }
  for (const PrescribedCoordinate& p : prescribed) d.prescribedOffset0.push_back(p.offset(0.0));
  for (const Load& l : spec.loads) {
    if ((l.kind == Load::Kind::Point || l.kind == Load::Kind::Line || l.kind == Load::Kind::Moment) &&
        (l.element < 0 || l.element >= mesh.elementCount()))
      throw SceneError("a load refers to element " + std::to_string(l.element) + ", which does not exist");
    for (int el : l.elements)
      if (el < 0 || el >= mesh.elementCount())
        throw SceneError("a pressure load refers to element " + std::to_string(el) + ", which does not exist");
  }
  return Model(std::move(spec), std::move(d));
}

double Model::elasticForceScale() const {
  double t = 0;
  for (const MeshElement& el : mesh.elements) t = std::max(t, el.size.t);
  return material.E * t * mesh.lengthScale();
}

double Model::elasticEnergyScale() const {
  double V = 0;
  for (const ElementReference& r : elements) V += r.volume;
  return material.E * V;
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
  VecX y;
  massTimes(m, x, y);
  return y;
}

void massTimes(const Model& m, const VecX& x, VecX& y) {
  y.setZero(x.size());
  for (int el = 0; el < m.mesh.elementCount(); ++el) {
    const Mat3x16 X = m.mesh.gather(el, x);
    const Mat3x16 Y = X * (*m.elements[el].scalarMass);  // M̄ symmetric
    for (int j = 0; j < 4; ++j) {
      const int node = m.mesh.elements[el].nodes[j];
      for (int k = 0; k < 4; ++k) y.segment<3>(coordinateIndex(node, k)) += Y.col(nodalColumn(j, k));
    }
  }
}

double kineticEnergy(const Model& m, const VecX& v) { return 0.5 * v.dot(massTimes(m, v)); }

Vec3 materialPosition(const Model& m, const VecX& e, int el, double xi, double eta, double zeta) {
  return position(shapeFunctions(m.mesh.elements[el].size, xi, eta, zeta), m.mesh.gather(el, e));
}

}  // namespace ancf
