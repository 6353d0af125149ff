// VTK XML export of a run: per output step, the sampled mid-surface with every field
// (surface_NNNNN.vtp) and the nodes with their gradients as vectors (nodes_NNNNN.vtp), in a
// multibody scene also its rigid bodies and joints (bodies_NNNNN.vtp, BodyMarks.hpp), plus a
// ParaView collection run.pvd listing each step's time. Every file is written atomically
// (temp file, then rename), and run.pvd is rewritten after each step, so an interrupted run
// leaves a complete, openable series.
#pragma once
#include <string>
#include <vector>

#include "BodyMarks.hpp"
#include "MidSurface.hpp"

namespace ancf::render {

void writeSurfaceVtp(const SampledSurface& s, const std::string& path);
void writeNodesVtp(const Model& m, const VecX& e, const std::string& path);
/// The bodies and joints at their coordinates q (State::bodies.q) as polydata with the cell
/// arrays `part` (0 shape, 1–3 triad a1–a3, 4 joint, 5 anchor), `body` (−1: a joint's) and `rgb`.
void writeBodiesVtp(const BodySet& set, const VecX& q, const std::string& path);

class VtkSeriesWriter {
 public:
  VtkSeriesWriter(const Model& m, std::string dir, int sampling, double zeta = 0);
  /// Also write the bodies (bodies_NNNNN.vtp) from now on; nothing for an empty set.
  void setBodies(const BodySet& set) { bodies_ = set; }
  /// One step: e, and the bodies' coordinates q where setBodies was given some.
  void write(const VecX& e, double t, const VecX& q = VecX());
  /// The files the next write() makes or replaces (names in the folder), for its manifest.
  std::vector<std::string> nextFiles() const;
  int steps() const { return step_; }
  std::string collection() const { return dir_ + "/run.pvd"; }

 private:
  const Model& m_;
  std::string dir_;
  int sampling_;
  double zeta_;
  int step_ = 0;
  std::string entries_;
  BodySet bodies_;
};

}  // namespace ancf::render
