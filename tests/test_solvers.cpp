// The explicit scheme's solvers against independent truth: the component-wise mass solve
// against the global mass product (M̄ ⊗ I₃ element by element), the element bound of ω²_max
// against the global power iteration (equal for one free element, an upper bound with
// constraints) and against the dense generalized eigenproblem of the assembly in every element
// formulation.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cstdio>
#include <string>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "Assembly.hpp"
#include "Errors.hpp"
#include "LinearSolver.hpp"
#include "MassSolver.hpp"
#include "Model.hpp"
#include "Scene.hpp"
#include "StableStep.hpp"
#include "Statics.hpp"
#include "TestHelpers.hpp"

using namespace ancf;

namespace {

Model clampedGrid(int nx, int ny, double nu = 0.3) {
  ModelSpec spec;
  spec.mesh = gridMesh(nx, ny, 1.0, 0.6, 0.02);
  spec.material = {2e8, nu, 1000};
  for (int j = 0; j <= ny; ++j)
    for (int c : {0, 1, 2, 7})  // r and one component of r_y at x = 0: constraints on single components
      spec.prescribed.push_back({nodeStart(j * (nx + 1)) + c, {}});
  return Model::compile(spec);
}

}  // namespace

TEST(MassSolver, SolvesTheAssembledMassComponentByComponent) {
  const Model m = clampedGrid(5, 3);
  const MassSolver ms(m);
  VecX x(m.freeCount());
  for (int i = 0; i < x.size(); ++i) x[i] = std::sin(0.37 * i) + 0.1 * std::cos(1.9 * i);
  // M_ff x by the element-by-element product of all coordinates (prescribed ones zero).
  VecX full = VecX::Zero(m.dofCount());
  m.setFree(full, x);
  const VecX Mx = m.freePart(massTimes(m, full));
  EXPECT_LT((ms.times(x) - Mx).norm(), 1e-13 * Mx.norm());
  EXPECT_LT((ms.solve(Mx) - x).norm(), 1e-9 * x.norm());
}

TEST(StableStep, ElementBoundIsTheExactEigenvalueOfOneFreeElement) {
  ModelSpec spec;
  spec.mesh = gridMesh(1, 1, 0.3, 0.2, 0.01);
  spec.material = {1e7, 0.3, 7810};
  const Model m = Model::compile(spec);
  VecX e = m.initialPositions;
  for (int i = 0; i < e.size(); ++i) e[i] += 1e-3 * std::cos(0.7 * i);
  const double bound = elementFrequencyBound(m, e);
  // Truth: the dense generalized eigenproblem K φ = λ M φ of the whole (free) element.
  Mat48 K;
  elasticTerms(m.elements[0], m.material, m.mesh.gather(0, e), nullptr, nullptr, &K);
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> ges(K, expandMass(*m.elements[0].scalarMass),
                                                                      Eigen::EigenvaluesOnly);
  const double truth = ges.eigenvalues().maxCoeff();
  EXPECT_NEAR(bound, truth, 1e-9 * truth);
  // The power iteration approaches it from below (to its tolerance on the Rayleigh quotient).
  const double power = maxEigenFrequencySquared(m, e, 0.0);
  EXPECT_LE(power, truth * (1 + 1e-9));
  EXPECT_GT(power, 0.99 * truth);
}

TEST(StableStep, ElementBoundIsAnUpperBoundOfTheAssembly) {
  for (double nu : {0.0, 0.3}) {
    const Model m = clampedGrid(6, 4, nu);
    VecX e = m.initialPositions;  // deformed: the tangent of a strained state
    for (int i = 0; i < e.size(); ++i)
      if (m.freeIndex[i] >= 0) e[i] += 2e-3 * std::sin(0.3 * i);
    const double bound = elementFrequencyBound(m, e);
    const double power = maxEigenFrequencySquared(m, e, 0.0);
    EXPECT_GE(bound, power * (1 - 1e-6)) << nu;
    EXPECT_LT(bound, 1.1 * power) << nu;  // and sharp: the highest modes (thickness stretch) live in single elements
    RecordProperty("bound_over_power_nu" + std::to_string(static_cast<int>(10 * nu)), std::to_string(bound / power));
    std::printf("nu = %.1f: element bound / power iteration = %.3f\n", nu, bound / power);
  }
}

namespace {

/// The largest eigenvalue of K_ff φ = λ M_ff φ at e by the dense generalized eigenproblem of the
/// assembled matrices (the truth, for small models).
double exactLargestEigenvalue(const Model& m, const VecX& e) {
  const SystemPattern p(m);
  AssemblyRequest req;
  req.wantMatrix = true;
  AssemblyResult r;
  assemble(m, p, e, req, r);
  const Eigen::MatrixXd K(r.A);
  req.kK = 0;
  req.kM = 1;
  assemble(m, p, e, req, r);
  const Eigen::MatrixXd M(r.A);
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> ges(
      0.5 * (K + K.transpose()), 0.5 * (M + M.transpose()), Eigen::EigenvaluesOnly);
  return ges.eigenvalues().maxCoeff();
}

/// A small scene: a flat grid clamped at x = 0, a free annulus sector (flat, distorted elements
/// with curved edges) or a free spherical cap (curved and distorted), in formulation f.
Json smallScene(const std::string& kind, const char* f) {
  Json j = {{"version", 1},
            {"material", {{"E", 2e8}, {"nu", 0.3}, {"rho", 1000}}},
            {"element", {{"formulation", f}}},
            {"analysis", {{"kind", "kinematic"}}}};
  if (kind == "flat") {
    j["mesh"] = {{"kind", "grid"}, {"nx", 4}, {"ny", 3}, {"Lx", 1.0}, {"Ly", 0.6}, {"thickness", 0.02}};
    j["constraints"] = Json::array({{{"where", {{"x", 0}}}, {"type", "clamp"}}});
  } else if (kind == "distorted") {
    j["mesh"] = {{"kind", "annulus"}, {"inner_radius", 0.3}, {"outer_radius", 0.6}, {"angle", 90}, {"nx", 2},
                 {"ny", 3},           {"thickness", 0.02}};
  } else {
    j["mesh"] = {{"kind", "sphere"}, {"radius", 1.0}, {"longitude", {0, 90}}, {"latitude", {0, 72}},
                 {"nx", 3},          {"ny", 3},       {"thickness", 0.03}};
  }
  return j;
}

}  // namespace

// The element bound is an upper bound of ω²_max in every formulation: the element tangents of
// "ans" and of "ans-eas" (condensed at the element) assemble to the global tangent like the
// paper's, so StableStep.hpp's Rayleigh-quotient argument holds for them; checked against the
// dense eigenproblem at rest and in a strained state, with the power iteration below both.
TEST(StableStep, ElementBoundIsAnUpperBoundInEveryFormulation) {
  for (const std::string kind : {"flat", "distorted", "curved"})
    for (const char* f : {"paper", "ans", "ans-eas"})
      for (double amp : {0.0, 3e-3}) {
        SCOPED_TRACE(kind + " " + f + " " + std::to_string(amp));
        const Scene sc = sceneFromJson(smallScene(kind, f));
        const Model& m = sc.model;
        VecX e = m.initialPositions;
        for (int i = 0; i < e.size(); ++i)
          if (m.freeIndex[i] >= 0) e[i] += amp * std::sin(0.3 * i + 0.2);
        const double bound = elementFrequencyBound(m, e);
        const double truth = exactLargestEigenvalue(m, e);
        const double power = maxEigenFrequencySquared(m, e, 0.0);
        EXPECT_GE(bound, truth * (1 - 1e-9));
        EXPECT_LT(bound, 4 * truth);  // and not loose
        EXPECT_LE(power, truth * (1 + 1e-9));
        std::printf("%-9s %-7s amp %.0e: bound / exact = %.4f, power / exact = %.4f\n", kind.c_str(), f, amp,
                    bound / truth, power / truth);
      }
}

// The same on the shipped shell benchmarks (loads removed: the bound is of the elastic tangent;
// meshes coarsened to at most 8 × 8 for the dense eigenproblem), at rest and strained: the ratios
// bound / exact of docs/element.md#formulations.
TEST(StableStepLong, ShippedScenesInEveryFormulation) {
  for (const char* name : {"macneal-scordelis-lo-roof", "macneal-twisted-beam", "macneal-hemisphere", "sze-hemisphere",
                           "sze-annular-plate", "sze-cantilever-strip", "clamped-plate-pressure"})
    for (const char* f : {"paper", "ans", "ans-eas"}) {
      Json j = parseJsonText(test::readFile(std::string(ANCF_SOURCE_DIR) + "/scenes/" + name + ".json"), name);
      j.erase("loads");
      j.erase("output");
      for (const char* n : {"nx", "ny"})
        if (j["mesh"].contains(n)) j["mesh"][n] = std::min(j["mesh"][n].get<int>(), 8);
      j["element"]["formulation"] = f;
      const Scene sc = sceneFromJson(j, name);
      const Model& m = sc.model;
      for (double amp : {0.0, 1e-3}) {
        SCOPED_TRACE(std::string(name) + " " + f + " " + std::to_string(amp));
        VecX e = m.initialPositions;
        for (int i = 0; i < e.size(); ++i)
          if (m.freeIndex[i] >= 0) e[i] += amp * std::sin(0.3 * i + 0.2);
        const double bound = elementFrequencyBound(m, e);
        const double truth = exactLargestEigenvalue(m, e);
        const double power = maxEigenFrequencySquared(m, e, 0.0);
        EXPECT_GE(bound, truth * (1 - 1e-9));
        EXPECT_LE(power, truth * (1 + 1e-9));
        std::printf("%-26s %-7s amp %.0e (%d free): bound / exact = %.4f, power / exact = %.4f\n", name, f, amp,
                    m.freeCount(), bound / truth, power / truth);
      }
    }
}

TEST(LinearSolver, CholmodForDefiniteMatricesLdltForIndefiniteOnes) {
  // A 1-D Laplacian (positive definite), shifted to be indefinite; the same solution from
  // every method, checked by the residual.
  const int n = 50;
  std::vector<Eigen::Triplet<double, int>> t;
  for (int i = 0; i < n; ++i) {
    t.emplace_back(i, i, 2.0);
    if (i > 0) t.emplace_back(i, i - 1, -1.0), t.emplace_back(i - 1, i, -1.0);
  }
  SparseMatrix A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  SparseMatrix I(n, n);
  I.setIdentity();
  VecX b(n);
  for (int i = 0; i < n; ++i) b[i] = std::sin(0.3 * i);
  struct Case {
    SparseMatrix M;
    LinearSolverKind kind;
    int denseBelow;
    const char* method;
  };
  for (const Case& c :
       {Case{A, LinearSolverKind::Cholmod, 0, "cholmod-llt"}, Case{A, LinearSolverKind::Eigen, 0, "eigen-ldlt"},
        Case{A - 1.5 * I, LinearSolverKind::Cholmod, 0, "eigen-ldlt"},
        Case{A, LinearSolverKind::Cholmod, n + 1, "dense-ldlt"},
        Case{A - 1.5 * I, LinearSolverKind::Cholmod, n + 1, "dense-ldlt"}}) {
    LinearSolver s(true, c.kind, c.denseBelow);
    ASSERT_TRUE(s.factorize(c.M));
    EXPECT_STREQ(s.method(), c.method);
    const VecX x = s.solve(b);
    EXPECT_LT((c.M * x - b).norm(), 1e-10 * b.norm()) << c.method;
  }
  for (int denseBelow : {0, n + 1}) {
    LinearSolver u(false, LinearSolverKind::Cholmod, denseBelow);
    ASSERT_TRUE(u.factorize(A));
    EXPECT_STREQ(u.method(), denseBelow ? "dense-lu" : "eigen-lu");
    EXPECT_LT((A * u.solve(b) - b).norm(), 1e-10 * b.norm());
    SparseMatrix Z(n, n);  // singular: no method succeeds
    LinearSolver z(true, LinearSolverKind::Cholmod, denseBelow);
    EXPECT_FALSE(z.factorize(Z));
    // Singular with nonzeros (the Laplacian of a free chain: constant vectors in its kernel).
    SparseMatrix F = A;
    F.coeffRef(0, 0) = 1.0;
    F.coeffRef(n - 1, n - 1) = 1.0;
    LinearSolver f(true, LinearSolverKind::Cholmod, denseBelow);
    if (denseBelow) {
      EXPECT_FALSE(f.factorize(F));  // the dense pivots see it; the sparse ones only exact zeros
    }
  }
}

// PCG (conjugate gradients, incomplete Cholesky) on the five-point Laplacian of a 20 × 20 grid
// (SPD; incomplete Cholesky is inexact there, so CG iterates): the residual it was asked for;
// an unreachable tolerance (below roundoff) is not met, and PCG says so as a
// NumericalError; an unsymmetric system is refused at construction.
TEST(LinearSolver, PcgMeetsItsToleranceOrSaysItDidNot) {
  const int k = 20, n = k * k;
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < k; ++j) {
      const int r = i * k + j;
      t.emplace_back(r, r, 4.0);
      if (i > 0) t.emplace_back(r, r - k, -1.0), t.emplace_back(r - k, r, -1.0);
      if (j > 0) t.emplace_back(r, r - 1, -1.0), t.emplace_back(r - 1, r, -1.0);
    }
  SparseMatrix A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  VecX b(n);
  for (int i = 0; i < n; ++i) b[i] = std::sin(0.3 * i) + 0.2 * std::cos(2.1 * i);
  LinearSolver s(true, LinearSolverKind::Pcg, 0);
  s.setTolerance(1e-10);
  ASSERT_TRUE(s.factorize(A));
  EXPECT_STREQ(s.method(), "pcg-block-jacobi");
  const VecX x = s.solve(b);
  EXPECT_LE((A * x - b).norm(), 1e-10 * b.norm());
  EXPECT_GT(s.pcgIterations(), 0);
  s.setTolerance(1e-300);
  try {
    (void)s.solve(b);
    FAIL() << "a tolerance below roundoff was met";
  } catch (const NumericalError& e) {
    EXPECT_EQ(e.kind(), NumericalError::Kind::NewtonDiverged);
    EXPECT_NE(std::string(e.what()).find("PCG did not converge in "), std::string::npos) << e.what();
  }
  EXPECT_THROW(LinearSolver(false, LinearSolverKind::Pcg), std::invalid_argument);
}

namespace {

/// A 5 × 3 cantilever (1 × 0.6 × 0.02 m, clamped along x = 0) under gravity: 240 free
/// coordinates, above the dense solvers' threshold.
Model cantileverUnderGravity() {
  ModelSpec spec;
  spec.mesh = gridMesh(5, 3, 1.0, 0.6, 0.02);
  spec.material = {2e8, 0.3, 1000};
  for (int j = 0; j <= 3; ++j)
    for (int c = 0; c < kCoordinatesPerNode; ++c) spec.prescribed.push_back({nodeStart(j * 6) + c, {}});
  Load g;
  g.kind = Load::Kind::Gravity;
  g.vector = Vec3(0, 0, -9.81);
  spec.loads.push_back(g);
  return Model::compile(spec);
}

/// The largest difference of two states' coordinates against the largest displacement of a.
double relativeDifference(const Model& m, const State& a, const State& b) {
  return (a.e - b.e).lpNorm<Eigen::Infinity>() / (a.e - m.initialPositions).lpNorm<Eigen::Infinity>();
}

}  // namespace

// The converged answer does not depend on the linear solver: PCG's Newton iterations reach the
// equilibrium (statics: a large deflection, 0.1 m on 1 m) and the generalized-α steps of CHOLMOD's
// to the Newton tolerance. The bound 1e-6 is the Newton tolerance (1e-9 statics, 1e-8 dynamics)
// times the system's conditioning headroom; a solver that stopped early, or solved the wrong
// system, is off by the size of a Newton increment (1e-2 and more).
TEST(LinearSolver, PcgConvergesToCholmodsAnswerInStaticsAndDynamics) {
  const Model m = cantileverUnderGravity();
  ASSERT_EQ(m.freeCount(), 240);
  auto statics = [&](LinearSolverKind kind) {
    StaticSettings st;
    st.steps = 2;
    st.newton.linearSolver = kind;
    StaticSolver solver(m, st);
    State s = initialState(m);
    solver.initialize(s);
    while (!solver.finished(s)) solver.step(s);
    return s;
  };
  const State sc = statics(LinearSolverKind::Cholmod), sp = statics(LinearSolverKind::Pcg);
  EXPECT_GT((sc.e - m.initialPositions).lpNorm<Eigen::Infinity>(), 0.05);
  EXPECT_LT(relativeDifference(m, sc, sp), 1e-6);
  auto dynamics = [&](LinearSolverKind kind) {
    NewtonSettings ns;
    ns.linearSolver = kind;
    auto integ = GeneralizedAlpha::chungHulbert(m, 0.8, ns);
    State s = initialState(m);
    integ->initialize(s);
    for (int k = 0; k < 5; ++k) integ->step(s, 2e-3);
    return s;
  };
  const State dc = dynamics(LinearSolverKind::Cholmod), dp = dynamics(LinearSolverKind::Pcg);
  EXPECT_LT(relativeDifference(m, dc, dp), 1e-6);
}

// The assembly's groups of elements share no node, so every entry receives its terms in element
// order whatever the threads: one thread, two threads, and the thread governor's own choices
// (ThreadGovernor.hpp, which switches between them) give the same bits.
TEST(Assembly, BitIdenticalAcrossThreadCounts) {
  const Model m = clampedGrid(12, 8);  // groups of 24 elements: parallel
  const SystemPattern pattern(m, true);
  VecX e = m.initialPositions, v = VecX::Zero(m.dofCount());
  for (int i = 0; i < e.size(); ++i) {
    e[i] += 1e-3 * std::sin(0.31 * i);
    v[i] = std::cos(0.7 * i);
  }
  AssemblyRequest req;
  req.velocity = &v;
  req.wantMatrix = true;
  req.kM = 3.0;
#ifdef _OPENMP
  const int saved = omp_get_max_threads();
#endif
  auto run = [&](int threads, bool adaptive, int calls) {
#ifdef _OPENMP
    omp_set_num_threads(threads);
#endif
    AssemblyResult r;
    if (!adaptive) r.governor.fix();
    for (int k = 0; k < calls; ++k) assemble(m, pattern, e, req, r);
    return r;
  };
  const AssemblyResult one = run(1, false, 1);
  auto same = [&](const AssemblyResult& r) {
    EXPECT_EQ(r.strainEnergy, one.strainEnergy);
    EXPECT_TRUE(r.Qk == one.Qk);
    EXPECT_TRUE(r.Qd == one.Qd);
    ASSERT_EQ(r.A.nonZeros(), one.A.nonZeros());
    EXPECT_TRUE(std::equal(r.A.valuePtr(), r.A.valuePtr() + r.A.nonZeros(), one.A.valuePtr()));
  };
  same(run(2, false, 1));
  same(run(4, false, 1));
  same(run(2, true, 9));  // through a trial of one and two threads
#ifdef _OPENMP
  omp_set_num_threads(saved);
#endif
}
