// Assembly of Eq. 20–22 and the generalized external forces Q_e = ∫ Sᵀ f.
#include "Assembly.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "Errors.hpp"
#include "MomentLoad.hpp"
#include "Quadrature.hpp"
#include "ShapeFunctions.hpp"

namespace ancf {

namespace {

Mat3 skew(const Vec3& v) {
  Mat3 s;
  s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return s;
}

void scatterVector(const Mesh& mesh, int el, const Vec48& local, double s, VecX& global) {
  for (int j = 0; j < 4; ++j)
    global.segment<kCoordinatesPerNode>(nodeStart(mesh.elements[el].nodes[j])) +=
        s * local.segment<kCoordinatesPerNode>(nodeStart(j));
}

/// Greedy coloring: each element takes the first group none of whose elements shares a node.
std::vector<std::vector<int>> elementColoring(const Mesh& mesh) {
  std::vector<std::vector<int>> colors;
  std::vector<std::vector<int>> groupsOfNode(mesh.nodeCount());
  for (int el = 0; el < mesh.elementCount(); ++el) {
    int g = 0;
    for (;; ++g) {
      bool taken = false;
      for (int node : mesh.elements[el].nodes)
        for (int h : groupsOfNode[node]) taken = taken || h == g;
      if (!taken) break;
    }
    if (g == static_cast<int>(colors.size())) colors.emplace_back();
    colors[g].push_back(el);
    for (int node : mesh.elements[el].nodes) groupsOfNode[node].push_back(g);
  }
  return colors;
}

}  // namespace

SystemPattern::SystemPattern(const Model& m, bool withMatrix) : hasMatrix(withMatrix) {
  colors = elementColoring(m.mesh);
  if (!withMatrix) return;
  const int nf = m.freeCount();
  // Nodes that share an element couple all their coordinates: build the pattern node by node
  // (sorted, unique neighbours), then column by column in free order. Rows come out sorted,
  // because free indices grow with the global index.
  std::vector<std::vector<int>> neighbours(m.mesh.nodeCount());
  for (const MeshElement& el : m.mesh.elements)
    for (int a : el.nodes)
      for (int b : el.nodes) neighbours[a].push_back(b);
  for (std::vector<int>& nb : neighbours) {
    std::sort(nb.begin(), nb.end());
    nb.erase(std::unique(nb.begin(), nb.end()), nb.end());
  }
  std::vector<int> starts(nf + 1, 0), rows;
  for (int c = 0; c < nf; ++c) {
    for (int nb : neighbours[nodeOf(m.freeDofs[c])])
      for (int k = 0; k < kCoordinatesPerNode; ++k) {
        const int fi = m.freeIndex[nodeStart(nb) + k];
        if (fi >= 0) rows.push_back(fi);
      }
    starts[c + 1] = static_cast<int>(rows.size());
  }
  std::vector<double> zeros(rows.size(), 0.0);
  matrix = Eigen::Map<const SparseMatrix>(nf, nf, static_cast<Eigen::Index>(rows.size()), starts.data(), rows.data(),
                                          zeros.data());
  matrix.makeCompressed();
  // Value index of (r, c): position of r within column c.
  valueIndex.assign(m.mesh.elementCount(), std::vector<int>(48 * 48, -1));
  const int* outer = matrix.outerIndexPtr();
  const int* inner = matrix.innerIndexPtr();
  for (int el = 0; el < m.mesh.elementCount(); ++el)
    for (int j = 0; j < 48; ++j) {
      const int fj = m.freeIndex[m.mesh.globalDof(el, j)];
      if (fj < 0) continue;
      for (int i = 0; i < 48; ++i) {
        const int fi = m.freeIndex[m.mesh.globalDof(el, i)];
        if (fi < 0) continue;
        const int* begin = inner + outer[fj];
        const int* end = inner + outer[fj + 1];
        const int* pos = std::lower_bound(begin, end, fi);
        valueIndex[el][48 * j + i] = static_cast<int>(pos - inner);
      }
    }
  SparseMatrix M = matrix;
  for (int el = 0; el < m.mesh.elementCount(); ++el) scatter(el, expandMass(*m.elements[el].scalarMass), M);
  massValues.assign(M.valuePtr(), M.valuePtr() + M.nonZeros());
}

VecX gravityForce(const Model& m, const Vec3& g) {
  VecX Q = VecX::Zero(m.dofCount());
  for (int el = 0; el < m.mesh.elementCount(); ++el) {
    const Vec16& mi = m.elements[el].massMoments;
    Vec48 q;
    for (int i = 0; i < 16; ++i) q.segment<3>(columnCoordinate(i)) = mi(i) * g;
    scatterVector(m.mesh, el, q, 1.0, Q);
  }
  return Q;
}

void SystemPattern::scatter(int element, const Mat48& local, SparseMatrix& into, double s) const {
  double* val = into.valuePtr();
  const int* sl = valueIndex[element].data();
  const double* a = local.data();
  for (int k = 0; k < 48 * 48; ++k)
    if (sl[k] >= 0) val[sl[k]] += s * a[k];
}

double loadScale(const Load& l, double t, bool statics) {
  if (l.scale) return (*l.scale)(t);
  return statics ? t : 1.0;
}

VecX externalForce(const Model& m, const VecX& e, double t, bool statics, std::vector<Mat48>* dQde,
                   double* gravityPotential) {
  const Mesh& mesh = m.mesh;
  VecX Q = VecX::Zero(m.dofCount());
  double Vg = 0;
  for (const Load& l : m.loads) {
    const double s = loadScale(l, t, statics);
    switch (l.kind) {
      case Load::Kind::Gravity: {
        const VecX Qg = s * gravityForce(m, l.vector);
        Q += Qg;
        Vg -= Qg.dot(e);
        break;
      }
      case Load::Kind::Point: {
        ShapeValues sv = shapeFunctions(mesh.elements[l.element].size, l.xi, l.eta, 0.0);
        Vec48 q;
        for (int i = 0; i < 16; ++i) q.segment<3>(columnCoordinate(i)) = sv.S(i) * l.vector;
        scatterVector(mesh, l.element, q, s, Q);
        break;
      }
      case Load::Kind::Line: {
        const ElementReference& ref = m.elements[l.element];
        const GaussRule& g = gaussRule01(6);
        Vec48 q = Vec48::Zero();
        for (size_t k = 0; k < g.x.size(); ++k) {
          const double u = g.x[k];
          double xi, eta;
          int dir;  // 0: along ξ, 1: along η
          switch (l.edge) {
            case 0:
              xi = u;
              eta = 0;
              dir = 0;
              break;
            case 1:
              xi = 1;
              eta = u;
              dir = 1;
              break;
            case 2:
              xi = 1 - u;
              eta = 1;
              dir = 0;
              break;
            default:
              xi = 0;
              eta = 1 - u;
              dir = 1;
              break;
          }
          ShapeValues sv = shapeFunctions(ref.size, xi, eta, 0.0);
          const Mat3 J0 = gradient(sv, ref.E0);
          const double len = (dir == 0 ? ref.size.a : ref.size.b) * J0.col(dir).norm();
          for (int i = 0; i < 16; ++i) q.segment<3>(columnCoordinate(i)) += g.w[k] * len * sv.S(i) * l.vector;
        }
        scatterVector(mesh, l.element, q, s, Q);
        break;
      }
      case Load::Kind::Pressure: {
        const GaussRule& g = gaussRule01(std::max(4, m.quadrature.inPlane));
        for (int el : l.elements) {
          const ElementReference& ref = m.elements[el];
          const Mat3x16 E = l.follower ? mesh.gather(el, e) : ref.E0;
          const double ab = ref.size.a * ref.size.b;
          Vec48 q = Vec48::Zero();
          Mat48 dq = Mat48::Zero();
          for (size_t i = 0; i < g.x.size(); ++i)
            for (size_t j = 0; j < g.x.size(); ++j) {
              ShapeValues sv = shapeFunctions(ref.size, g.x[i], g.x[j], 0.0);
              const Mat3 J = gradient(sv, E);
              const Vec3 rx = J.col(0), ry = J.col(1);
              const Vec3 n = rx.cross(ry);  // n dA = (r_x × r_y) dx dy
              const double w = g.w[i] * g.w[j] * ab * l.pressure;
              for (int a = 0; a < 16; ++a) q.segment<3>(columnCoordinate(a)) += w * sv.S(a) * n;
              if (l.follower && dQde) {
                const Mat3 Sy = skew(ry), Sx = skew(rx);
                for (int a = 0; a < 16; ++a)
                  for (int k = 0; k < 16; ++k)
                    dq.block<3, 3>(columnCoordinate(a), columnCoordinate(k)) +=
                        w * sv.S(a) * (-sv.dS(k, 0) * Sy + sv.dS(k, 1) * Sx);
              }
            }
          scatterVector(mesh, el, q, s, Q);
          if (l.follower && dQde) (*dQde)[el] += s * dq;
        }
        break;
      }
      case Load::Kind::Moment: {  // MomentLoad.hpp
        Vec48 q;
        Mat48 dq;
        momentLoad(m.elements[l.element], l.edge, l.vector, mesh.gather(l.element, e), q, dQde ? &dq : nullptr);
        scatterVector(mesh, l.element, q, s, Q);
        if (dQde) (*dQde)[l.element] += s * dq;
        break;
      }
    }
  }
  if (gravityPotential) *gravityPotential = Vg;
  return Q;
}

void swapResults(AssemblyResult& a, AssemblyResult& b) {
  std::swap(a.strainEnergy, b.strainEnergy);
  a.Qk.swap(b.Qk);
  a.Qd.swap(b.Qd);
  a.Qe.swap(b.Qe);
  std::swap(a.gravityPotential, b.gravityPotential);
  a.A.swap(b.A);
  std::swap(a.inversions, b.inversions);
}

void assemble(const Model& m, const SystemPattern& pattern, const VecX& e, const AssemblyRequest& req,
              AssemblyResult& out) {
  const Mesh& mesh = m.mesh;
  const int ne = mesh.elementCount();
  const int n = m.dofCount();
  const bool damp = req.velocity && (m.damping.mass != 0 || m.damping.stiffness != 0);
  const bool stiffDamp = damp && m.damping.stiffness != 0;
  const bool follower = req.wantMatrix && m.hasFollowerLoads();
  std::vector<Mat48> dQde;
  if (follower) dQde.assign(ne, Mat48::Zero());
  out.Qe = externalForce(m, e, req.time, req.statics, follower ? &dQde : nullptr, &out.gravityPotential);
  if (req.pull) addPullForce(m, *req.pull, e, req.velocity, out.Qe);
  out.Qk.setZero(n);
  out.Qd.setZero(n);
  if (req.wantMatrix && !pattern.hasMatrix)
    throw std::logic_error("assemble: a matrix asked of a pattern built without one");
  if (req.wantMatrix) {
    // A = k_M M + k_K (K − ∂Q_e/∂e): the mass is already in the pattern's value order.
    if (out.A.rows() != pattern.matrix.rows() || out.A.nonZeros() != pattern.matrix.nonZeros()) out.A = pattern.matrix;
    double* val = out.A.valuePtr();
    for (size_t k = 0; k < pattern.massValues.size(); ++k) val[k] = req.kM * pattern.massValues[k];
  }
#ifdef _OPENMP
  out.workspaces.resize(std::max<size_t>(out.workspaces.size(), omp_get_max_threads()));
#else
  out.workspaces.resize(1);
#endif
  std::vector<double> Ue(ne, 0.0);
  std::vector<InversionCount> inv(req.allowInversion ? ne : 0);
  int failedElement = ne;  // the lowest failing element's NumericalError is thrown after the loops
  std::exception_ptr failure;
  // Groups of fewer elements than this run on one thread (the team costs more than it gains).
  constexpr int kParallelGroup = 16;
  bool parallel = false;
  for (const std::vector<int>& group : pattern.colors) parallel = parallel || group.size() >= kParallelGroup;
#ifdef _OPENMP
  const int threads = parallel ? out.governor.threads(omp_get_max_threads()) : 1;
#else
  const int threads = 1;
#endif
  const auto loopsStart = std::chrono::steady_clock::now();
  // One element's terms into out (and its failure into failure, the lowest element's kept).
  auto element = [&](int el) {
#ifdef _OPENMP
    ElasticWorkspace& work = out.workspaces[omp_get_thread_num()];
#else
    ElasticWorkspace& work = out.workspaces[0];
#endif
    try {
      const Mat3x16 E = mesh.gather(el, e);
      Vec48 Q;
      Mat48 K;
      Mat48* Kp = req.wantMatrix ? &K : nullptr;
      elasticTerms(m.elements[el], m.material, E, work, &Ue[el], &Q, Kp, el, req.allowInversion ? &inv[el] : nullptr);
      scatterVector(mesh, el, Q, 1.0, out.Qk);  // the group's elements share no node
      if (stiffDamp) {
        const Mat3x16 V = mesh.gather(el, *req.velocity);
        const Vec48 Qd =
            m.damping.stiffness * (Kp ? Vec48(K * asVector(V)) : tangentTimes(m.elements[el], m.material, E, V, work));
        scatterVector(mesh, el, Qd, 1.0, out.Qd);
      }
      if (Kp) {
        pattern.scatter(el, K, out.A, req.kK);
        if (follower) pattern.scatter(el, dQde[el], out.A, -req.kK);
      }
    } catch (const NumericalError&) {
#pragma omp critical
      if (el < failedElement) failedElement = el, failure = std::current_exception();
    }
  };
  for (const std::vector<int>& group : pattern.colors) {
    const int ng = static_cast<int>(group.size());
    if (ng >= kParallelGroup && threads > 1) {
#pragma omp parallel for schedule(dynamic, 4) num_threads(threads)
      for (int g = 0; g < ng; ++g) element(group[g]);
    } else {  // no parallel region at all: even an inactive one costs a small model's step measurable time
      for (int g = 0; g < ng; ++g) element(group[g]);
    }
    if (failure) std::rethrow_exception(failure);
  }
  if (parallel)
    out.governor.record(threads, std::chrono::duration<double>(std::chrono::steady_clock::now() - loopsStart).count());
  if (req.pull && req.wantMatrix) {
    const double w = req.kE * req.pull->stiffness + req.kV * req.pull->damping;
    if (w != 0) pattern.scatter(req.pull->element, pullShapeProduct(m, *req.pull), out.A, w);
  }
  out.inversions = {};
  for (const InversionCount& c : inv) out.inversions.merge(c);  // element order: deterministic
  out.strainEnergy = 0;
  for (int el = 0; el < ne; ++el) out.strainEnergy += Ue[el];
  if (damp && m.damping.mass != 0) out.Qd += m.damping.mass * massTimes(m, *req.velocity);
  if (!std::isfinite(out.strainEnergy) || !out.Qk.allFinite() || !out.Qe.allFinite())
    throw NumericalError(NumericalError::Kind::NotFinite, "the elastic or external forces are not finite (NaN or Inf)");
}

}  // namespace ancf
