// The files of a run, as observers of its Simulation: points.csv (t and each tracked point's
// position), energy.csv (the energy account), bodies.csv (t and each rigid body's centre of
// mass, quaternion [w, x, y, z] and world angular velocity, in scenes with bodies), joints.csv
// (t and each joint's reaction force and moment about its point, world frame, in scenes with
// joints) and summary.json. Rows are written whole and
// flushed one by one; summary.json appears atomically at the end. A resumed run appends to the
// CSV files after cutting them back to the rows its checkpoint had seen, so that they hold no
// duplicate and no missing row.
#pragma once
#include <fstream>
#include <string>

#include "Simulation.hpp"
#include "SpaceReserve.hpp"

namespace ancf {

class CsvOutput : public RunObserver {
 public:
  /// Fresh files in dir (created), or, with keepRows ≥ 0, the existing files cut back to their
  /// header and first keepRows rows and appended to. Throws std::runtime_error with a sentence
  /// where the files cannot be written or hold fewer rows than keepRows.
  CsvOutput(const Scene& sc, const std::string& dir, long keepRows = -1);
  void output(const Simulation& sim, const State& s, const EnergyRow& row) override;

 private:
  void writeRow(std::ofstream& f, const std::string& row, const std::string& name);
  const Scene& sc_;
  std::string dir_;
  std::ofstream points_, energy_, bodies_, joints_;
};

/// summary.json in dir when the run ends, with disk space held back for it from the start
/// (SpaceReserve) so that a run that fills its disk still says so.
class SummaryOutput : public RunObserver {
 public:
  explicit SummaryOutput(std::string dir) : dir_(std::move(dir)), reserve_(dir_) {}
  void finished(const Simulation&, const RunSummary& sum) override { write(sum); }
  /// Gives back the reserved space and writes summary.json atomically; throws where it cannot.
  void write(const RunSummary& sum);

 private:
  std::string dir_;
  SpaceReserve reserve_;
};

}  // namespace ancf
