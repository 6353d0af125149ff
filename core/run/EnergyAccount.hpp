// The energy balance of a run, T + U + V_g − W_ext − W_c + D, which stays constant for an exact
// solution: kinetic energy T = ½ ėᵀMė, strain energy U, gravity potential V_g, work of the
// other loads W_ext and of the reactions of prescribed coordinates W_c, dissipated work D.
// Work integrals are trapezoidal over the coordinate increments of the accepted steps
// (W = ∫ Q · de), so statics and dynamics are accounted alike; gravity counts as a potential
// where its scale is constant in time (dynamics), as work otherwise.
#pragma once
#include <vector>

#include "Assembly.hpp"
#include "Multibody.hpp"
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
    /// Multibody models only (empty otherwise): the bodies' q, the gravity force on them (where
    /// gravity counts as work) and the constraint forces −Φ_xᵀλ on plate and bodies, last step.
    VecX qPrevious, bodyGravityPrevious, linkForcePrevious;
  };

  /// mb: the scene's bodies, joints and attachments (null or inactive: none): their kinetic
  /// energy and gravity join the account, the work of the multipliers' forces (drivers, joints
  /// and attachments to moving bodies) joins W_c.
  EnergyAccount(const Model& m, bool statics, const Multibody* mb = nullptr);
  /// Account the accepted state s with its forces f into mem; returns its row (also mem.last).
  EnergyRow update(Memory& mem, const State& s, const AssemblyResult& f) const;
  /// A live edit changed the model at the accepted state s (RunState::edits): mem is carried on
  /// with f, the forces at s under this (the new) account's model, without a step: the next
  /// step's work integrals start from them, and whatever the stored energies jumped by at the
  /// fixed coordinates (for a new gravity g' the potential's ΔV_g = −(Q_g' − Q_g) · e) is work
  /// the edit did, added to W_ext, so the total stays where it was. Returns the row at s.
  EnergyRow rebase(Memory& mem, const State& s, const AssemblyResult& f) const;

 private:
  VecX gravityForceAt(double t) const;
  /// update (accumulate: the step's work integrals added) or rebase's recount (not added).
  EnergyRow record(Memory& M, const State& s, const AssemblyResult& f, bool accumulate) const;
  /// The bodies' part of the account: their work into M (before M's plate state moves on;
  /// accumulate false: none), their kinetic energy and gravity potential returned.
  /// r's total and error (against the first row's total, over the largest energy seen) and M.last.
  void close(Memory& M, EnergyRow& r) const;
  std::pair<double, double> updateBodies(Memory& M, const State& s, bool accumulate) const;
  const Model& m_;
  const Multibody* mb_;
  bool statics_;
  std::vector<Load> gravityLoads_;
  std::vector<VecX> unitGravity_;  ///< Q_g of each gravity load at scale 1
  bool gravityAsWork_ = false;
  double floor_;  ///< smallest energy scale: 1e-24 E V, the energy of a strain of about 1e-12 (roundoff is far below)
  VecX gravityConstant_;  ///< gravityForceAt(t) where gravity counts as a potential (its scale is constant)
  /// Scratch of update(), kept so that a step allocates nothing (no state: an account serves one
  /// run at a time): the work force, the reactions, M ë, M ė and the coordinate increment.
  mutable VecX work_, reaction_, massA_, massV_, de_;
};

}  // namespace ancf
