// The energy balance of a run, T + U + V_g − W_ext − W_c + D, which stays constant for an exact
// solution: kinetic energy T = ½ ėᵀMė, strain energy U, gravity potential V_g, work of the
// other loads W_ext and of the reactions of prescribed coordinates W_c, dissipated work D.
// Work integrals are trapezoidal over the coordinate increments of the accepted steps
// (W = ∫ Q · de), so statics and dynamics are accounted alike; gravity counts as a potential
// where its scale is constant in time (dynamics), as work otherwise.
#pragma once
#include <vector>

#include "Assembly.hpp"
#include "RunSummary.hpp"
#include "State.hpp"

namespace ancf {

class EnergyAccount {
 public:
  /// What the account carries from step to step (part of a run's resumable state).
  struct Memory {
    bool started = false;
    VecX ePrevious, workForcePrevious, reactionPrevious;
    double tPrevious = 0, dampingPowerPrevious = 0;
    double externalWork = 0, constraintWork = 0, dissipated = 0;
    double total0 = 0, gravity0 = 0;
    double scale = 0;  ///< largest energy seen: the scale of the relative error [J]
    EnergyRow last;
  };

  EnergyAccount(const Model& m, bool statics);
  /// Account the accepted state s with its forces f into mem; returns its row (also mem.last).
  EnergyRow update(Memory& mem, const State& s, const AssemblyResult& f) const;

 private:
  VecX gravityForceAt(double t) const;
  const Model& m_;
  bool statics_;
  std::vector<Load> gravityLoads_;
  std::vector<VecX> unitGravity_;  ///< Q_g of each gravity load at scale 1
  bool gravityAsWork_ = false;
  double floor_;  ///< smallest energy scale: 1e-24 E V, the energy of a strain of about 1e-12 (roundoff is far below)
};

}  // namespace ancf
