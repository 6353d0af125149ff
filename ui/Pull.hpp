// The pull gesture of the 3D view without a window (so that tests reach it): picking the
// material point of the mid-surface under the mouse, the Ctrl+drag that grabs it, moves the
// spring's target in the view plane through the grabbed point and releases it, with the spring
// chosen by the model (core/solve/PullSpring.hpp), and the mailbox that carries the gesture's
// events to the solver's thread (SolverWorker), which takes them between two steps.
// Pixels: Qt widget coordinates, origin top-left, y down (Manipulation.hpp).
#pragma once
#include <optional>
#include <vector>

#include "Mailbox.hpp"
#include "Manipulation.hpp"
#include "Pull.hpp"
#include "PullSpring.hpp"

namespace ancf::ui {

/// A material point of the mid-surface (ζ = 0) and where it is [m, world frame].
struct MaterialPick {
  int element = -1;
  double xi = 0, eta = 0;
  Vec3 point = Vec3::Zero();
};

/// The material point of the mid-surface at e whose projection lies at pixel (x, y): the nearest
/// of a 9 × 9 sampling of every element within radius pixels (the nearest to the camera among
/// those equally near); where no sample is that near (a zoomed-in plate, its samples far apart
/// on screen), the point under the mouse in the plate's screen image (each cell of the sampling
/// as two triangles), the nearest to the camera; then refined by Gauss–Newton on (ξ, η) in
/// screen space. None where neither holds (off the plate, farther than radius from it).
std::optional<MaterialPick> pickMaterialPoint(const Model& m, const VecX& e, const ViewProjection& vp, double x,
                                              double y, double radius = 12);

/// One event of a pull as the GUI gives it; the worker stamps its time (Simulation::pullNow).
struct PullRequest {
  PullEvent::Kind kind = PullEvent::Kind::Start;
  PullLoad pull;
};

/// A move replaces a move not yet taken (Mailbox.hpp).
inline bool replaces(const PullRequest& newer, const PullRequest& older) {
  return newer.kind == PullEvent::Kind::Move && older.kind == PullEvent::Kind::Move;
}

/// From the GUI thread to the solver's (Mailbox.hpp).
using PullMailbox = Mailbox<PullRequest>;

/// The Ctrl+drag: grab(), move() while the button is held, release() on its release. Each
/// returns the request to post (none where nothing changed).
class PullGesture {
 public:
  /// omegaMax: the model's stable frequency bound [rad/s] (PullSpringRule).
  PullGesture(const Model& m, double omegaMax) : m_(m), rule_(m, omegaMax) {}
  /// Grab the material point under pixel (x, y) at state e with the slider's strength and the
  /// damping ratio ζ; the spring's target starts at the point itself (no force at first).
  std::optional<PullRequest> grab(const VecX& e, const ViewProjection& vp, double x, double y, double strength = 1,
                                  double dampingRatio = 1);
  /// The target follows the mouse in the view plane through the point where it was grabbed.
  std::optional<PullRequest> move(const ViewProjection& vp, double x, double y);
  std::optional<PullRequest> release();
  bool active() const { return active_; }
  const PullLoad& pull() const { return pull_; }
  const PullSpring& spring() const { return spring_; }
  /// The spring's force k (p − r) on the grabbed point at e [N] (the damper's part needs ė).
  Vec3 springForce(const VecX& e) const;

 private:
  const Model& m_;
  PullSpringRule rule_;
  bool active_ = false;
  PullLoad pull_;
  PullSpring spring_;
  Vec3 anchor_ = Vec3::Zero();
  double fromX_ = 0, fromY_ = 0;
};

}  // namespace ancf::ui
