#include "SolverWorker.hpp"

namespace ancf::ui {

SolverWorker::~SolverWorker() { stop(); }

void SolverWorker::start(const Scene& scene) {
  stop();
  scene_ = std::make_unique<Scene>(scene);
  stopRequested_ = false;
  running_ = true;
  latest_.store(nullptr);
  thread_ = std::thread([this] {
    // The GUI shows, it does not write: no file observers, only the snapshot publisher.
    long serial = 0;
    FunctionObserver publisher;
    publisher.onOutput = [&](const Simulation&, const State& s, const EnergyRow& row) {
      auto snap = std::make_shared<Snapshot>();
      snap->serial = ++serial;
      snap->t = s.t;
      snap->e = s.e;
      snap->energy = row;
      latest_.store(std::move(snap));
    };
    std::string status;
    try {
      Simulation sim(*scene_, &stopRequested_);  // stop answers within one Newton iteration
      sim.addObserver(publisher);
      const RunSummary sum = sim.run();
      status = sum.ok() ? "completed" : sum.status == "stopped" ? "stopped" : "failed: " + sum.message;
      if (sum.inversion.happened()) status += "; " + sum.inversion.sentence();
    } catch (const std::exception& e) {
      status = std::string("failed: ") + e.what();
    }
    status_.store(std::make_shared<const std::string>(status));
    running_ = false;
  });
}

void SolverWorker::stop() {
  stopRequested_ = true;
  if (thread_.joinable()) thread_.join();
  running_ = false;
}

std::string SolverWorker::lastStatus() const {
  const auto s = status_.load();
  return s ? *s : std::string();
}

}  // namespace ancf::ui
