#include "SolverWorker.hpp"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

#include "Format.hpp"

namespace ancf::ui {

std::string failureAsShown(const std::string& message, bool anyFrame, double lastFrame) {
  // The solver's last good state lies between two output steps, and the GUI never stored it:
  // the sentence names the last frame the GUI holds instead (issue 23, item 28).
  const std::string good = " (last good state: t = ";
  const size_t at = message.rfind(good);
  if (at == std::string::npos || message.back() != ')') return message;
  return message.substr(0, at) +
         (anyFrame ? " (the last stored frame: t = " + formatNumber(lastFrame, 4) + ")" : " (no frame stored)");
}

SolverWorker::~SolverWorker() { stop(); }

void SolverWorker::start(const Scene& scene, bool paused) {
  stop();
  scene_ = std::make_unique<Scene>(scene);
  stopRequested_ = false;
  running_ = true;
  paused_ = paused;
  holding_ = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stepRequested_ = false;
    untaken_.clear();
  }
  latest_.store(nullptr);
  status_.store(nullptr);
  invertedElement_ = -1;
  pulls_.clear();
  pullRecord_.store(nullptr);
  edits_.clear();
  editRecord_.store(nullptr);
  thread_ = std::thread([this] {
    // The GUI shows, it does not write: no file observers, only the snapshot publisher.
    long serial = 0;
    double lastFrame = 0;
    const bool statics = scene_->analysis.kind == AnalysisSettings::Kind::Static;
    const double tEnd = statics ? 1.0 : scene_->analysis.tEnd;
    FunctionObserver publisher;
    publisher.onOutput = [&](const Simulation& sim, const State& s, const EnergyRow& row) {
      auto snap = std::make_shared<Snapshot>();
      snap->serial = ++serial;
      snap->t = lastFrame = s.t;
      snap->e = s.e;
      snap->bodies = s.bodies.q;
      snap->energy = row;
      snap->progress = tEnd > 0 ? std::clamp(s.t / tEnd, 0.0, 1.0) : 1.0;
      snap->record = sim.state().record;
      if (const std::optional<PullLoad>& p = sim.pulls().active) {
        snap->pull = p;
        snap->pullForce = pullForceVector(sim.model(), *p, s.e, &s.v);
      }
      std::shared_ptr<const Snapshot> published = std::move(snap);
      latest_.store(published);
      std::lock_guard<std::mutex> lock(mutex_);
      untaken_.push_back(std::move(published));
    };
    std::string status;
    try {
      Simulation sim(*scene_, &stopRequested_);  // stop answers within one Newton iteration
      sim.addObserver(publisher);
      bool more = true;
      while (more) {
        bool one = false;
        {
          std::unique_lock<std::mutex> lock(mutex_);
          holding_ = paused_ && !stepRequested_;
          wake_.wait(lock, [this] { return stopRequested_ || !paused_ || stepRequested_; });
          holding_ = false;
          one = stepRequested_;
          stepRequested_ = false;
        }
        if (stopRequested_) break;
        if (pulls_.pending()) takePulls(sim);
        if (edits_.pending()) takeEdits(sim);
        more = one ? sim.advanceToNextOutput() : sim.advance();
        // The first Step of a run shows its first step, not only the t = 0 frame of its start.
        if (one && more && serial == 1) more = sim.advanceToNextOutput();
        if (one) paused_ = true;
      }
      const RunSummary sum = sim.summary();
      if (!sim.finished()) status = "stopped";  // stopped while paused, between steps
      else
        status = sum.ok()                           ? "completed"
                 : sum.status == RunStatus::Stopped ? "stopped"
                                                    : "failed: " + failureAsShown(sum.message, serial > 0, lastFrame);
      if (sum.inversion.happened()) {
        status += "; " + sum.inversion.sentence();
        invertedElement_ = sum.inversion.element;
      } else if (const auto at = sum.message.find("element ");
                 !sum.ok() && at != std::string::npos && sum.message.find("inverted") != std::string::npos) {
        // analysis.inversion = "stop": the run failed with InvertedElementError, whose message
        // ("element N is inverted: …") is the only place the summary keeps the element.
        invertedElement_ = std::atoi(sum.message.c_str() + at + 8);
      }
    } catch (const std::exception& e) { status = std::string("failed: ") + e.what(); }
    status_.store(std::make_shared<const std::string>(status));
    holding_ = true;
    running_ = false;
  });
}

void SolverWorker::pause() { paused_ = true; }

void SolverWorker::resume() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    paused_ = false;
  }
  wake_.notify_all();
}

void SolverWorker::step() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    paused_ = true;
    stepRequested_ = true;
  }
  wake_.notify_all();
}

void SolverWorker::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopRequested_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
  running_ = false;
}

void SolverWorker::clear() {
  stop();
  std::lock_guard<std::mutex> lock(mutex_);
  untaken_.clear();
  latest_.store(nullptr);
  status_.store(nullptr);  // nothing of the forgotten run is reported either
  invertedElement_ = -1;
  pullRecord_.store(nullptr);
  editRecord_.store(nullptr);
}

std::vector<std::shared_ptr<const Snapshot>> SolverWorker::takeNew() {
  std::vector<std::shared_ptr<const Snapshot>> out;
  std::lock_guard<std::mutex> lock(mutex_);
  out.swap(untaken_);
  return out;
}

void SolverWorker::takePulls(Simulation& sim) {
  bool taken = false;
  for (const PullRequest& r : pulls_.take()) try {
      sim.pullNow(r.kind, r.pull);
      taken = true;
    } catch (const std::invalid_argument&) {  // a static run, or a pull off the model: not a pull
    }
  if (taken) pullRecord_.store(std::make_shared<const std::vector<PullEvent>>(sim.pulls().events));
}

void SolverWorker::takeEdits(Simulation& sim) {
  bool taken = false;
  for (const EditRequest& r : edits_.take()) try {
      sim.editNow(r.edit);
      taken = true;
    } catch (const std::invalid_argument&) {  // a static run, or a value the model cannot take: not an edit
    }
  if (taken) editRecord_.store(std::make_shared<const std::vector<LiveEdit>>(sim.edits().events));
}

std::vector<LiveEdit> SolverWorker::recordedEdits() const {
  const auto r = editRecord_.load();
  return r ? *r : std::vector<LiveEdit>{};
}

std::vector<PullEvent> SolverWorker::recordedPulls() const {
  const auto r = pullRecord_.load();
  return r ? *r : std::vector<PullEvent>{};
}

std::string SolverWorker::lastStatus() const {
  const auto s = status_.load();
  return s ? *s : std::string();
}

}  // namespace ancf::ui
