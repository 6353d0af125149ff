// VTK XML export of a run: per output step, the sampled mid-surface with every field
// (surface_NNNNN.vtp) and the nodes with their gradients as vectors (nodes_NNNNN.vtp), plus a
// ParaView collection run.pvd listing each step's time. Every file is written atomically
// (temp file, then rename), and run.pvd is rewritten after each step, so an interrupted run
// leaves a complete, openable series.
#pragma once
#include <string>
#include <vector>

#include "MidSurface.hpp"

namespace ancf::render {

void writeSurfaceVtp(const SampledSurface& s, const std::string& path);
void writeNodesVtp(const Model& m, const VecX& e, const std::string& path);

class VtkSeriesWriter {
 public:
  VtkSeriesWriter(const Model& m, std::string dir, int sampling, double zeta = 0);
  void write(const VecX& e, double t);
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
};

}  // namespace ancf::render
