// Index-3 generalized-α for a plate with rigid bodies, joints and attachments: the plate's
// force-averaged Chung–Hulbert scheme of GeneralizedAlpha.cpp (HHT-α as its α_m = 0 case)
// extended by the constraint forces Φ_xᵀ λ, averaged like every other force, and the position
// constraints Φ(x_{n+1}, t_{n+1}) = 0 imposed at the end of the step (Negrut, Rampalli, Ottarsson
// & Sajdak 2007 for HHT; Arnold & Brüls 2007 for generalized-α). Newton on the scaled
// saddle-point system of SaddlePoint.hpp (Bottasso, Bauchau & Cardona 2007) with the exact
// tangent (the constraints' second derivatives included). Without any multibody item the
// plate's own GeneralizedAlpha runs instead, so plate-only scenes are unchanged.
#pragma once
#include <memory>

#include "Integrators.hpp"
#include "Multibody.hpp"

namespace ancf {

class MultibodyAlpha : public Integrator {
 public:
  static std::unique_ptr<MultibodyAlpha> chungHulbert(const Model& m, const Multibody& mb, double rhoInf,
                                                      NewtonSettings ns);
  static std::unique_ptr<MultibodyAlpha> hht(const Model& m, const Multibody& mb, double alpha, NewtonSettings ns);
  /// Projects the initial velocities onto the velocity constraints Φ_x ẋ + Φ_t = 0 (the least
  /// change in kinetic energy) where they violate them, then solves for consistent ẍ, λ.
  void initialize(State& s) override;
  StepReport step(State& s, double h) override;

 private:
  MultibodyAlpha(const Model& m, const Multibody& mb, double am, double af, NewtonSettings ns);
  /// Solve the saddle system S [x; y] = [top; bottom]; throws NumericalError where singular.
  VecX solveSaddle(const SparseMatrix& S, const VecX& top, const VecX& bottom, double t);
  const Model& m_;
  const Multibody& mb_;
  double am_, af_, beta_, gamma_;
  NewtonSettings ns_;
  double residualFloor_;
  SystemPattern pattern_;
  LinearSolver solver_;
};

}  // namespace ancf
