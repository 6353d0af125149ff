// The mutable state of an analysis, apart from the constant Model (the MuJoCo split of mjModel
// and mjData): time, coordinates e, velocities ė, accelerations ë, and everything the
// integrators remember between steps, so that a State copied out and restored later (in the
// same process or through a checkpoint file) continues bit for bit as if it never stopped.
// What can be recomputed from it (the Newton matrix and its factors) is a cache of the
// integrator, rebuilt from the point recorded here.
#pragma once
#include "Model.hpp"

namespace ancf {

/// Where the Newton matrix A = k_K (K − ∂Q_e/∂e) + k_M M that modified Newton keeps was
/// assembled: A is a function of (e, t, h) alone, so a restored state rebuilds the same matrix.
struct NewtonMatrixPoint {
  bool valid = false;  ///< false: no matrix kept (full Newton, or none assembled yet)
  double t = 0;        ///< time of the assembly [s]
  double h = 0;        ///< step length the factors k_K, k_M were made for [s]
  VecX e;              ///< coordinates of the assembly, all of them
};

/// Load stepping of a static analysis (t is the load level τ ∈ [0, 1]).
struct LoadStepping {
  double step = 0;           ///< the next load increment Δτ (0: not started)
  double previousLevel = 0;  ///< τ of the level before the last converged one
  VecX previous;             ///< e at that level (secant predictor)
};

/// The rigid bodies of a multibody model (core/multibody/): their natural coordinates q (12 per
/// body: r, a1, a2, a3, world frame), rates, accelerations, the generalized-α residual R_n of
/// those coordinates and the constraints' Lagrange multipliers λ. All empty in a model without
/// bodies, joints or attachments.
struct MultibodyState {
  VecX q, v, a, residual, lambda;
};

struct State {
  double t = 0;  ///< time [s], or the load level τ in statics
  VecX e, v, a;  ///< coordinates, velocities, accelerations (all coordinates)
  /// Generalized-α: R_n = Q_k + Q_d − Q_e at (t, e, ė), all coordinates; empty before the
  /// integrator's initialize().
  VecX residual;
  NewtonMatrixPoint newtonMatrix;
  LoadStepping loadStepping;
  MultibodyState bodies;
};

/// Initial state of a model (e, ė as given, prescribed coordinates at t = 0, accelerations
/// zero until an analysis sets them).
State initialState(const Model& m);

}  // namespace ancf
