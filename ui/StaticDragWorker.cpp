// The static drag's solver thread (StaticDragWorker.hpp).
#include "StaticDragWorker.hpp"

#include <algorithm>
#include <chrono>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "CpuTime.hpp"

namespace ancf::ui {

StaticDragWorker::~StaticDragWorker() { end(); }

void StaticDragWorker::begin(const Model& m, const VecX& equilibrium, int node, std::vector<HeldNode> held,
                             StaticSettings st) {
  end();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    quit_ = false;
    targetSerial_ = 1;  // the first solve: the node held where it is
    solvedSerial_ = 0;
    target_ = equilibrium.segment<3>(positionIndex(node));
  }
  supersede_ = false;
  ending_ = false;
  reached_ = 0;
  superseded_ = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stats_ = {};
  }
  latest_.store(nullptr);
  thread_ =
      std::thread([this, &m, equilibrium, node, held = std::move(held), st] { loop(m, equilibrium, node, held, st); });
}

void StaticDragWorker::moveTo(const Vec3& target) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    target_ = target;
    ++targetSerial_;
    supersede_ = true;  // acts between substeps, or on the way to the scene's tolerance
  }
  wake_.notify_all();
}

void StaticDragWorker::end() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    quit_ = true;
    supersede_ = true;
    ending_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
  done_.notify_all();
}

StaticDragWorker::Stats StaticDragWorker::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

bool StaticDragWorker::idle() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return solvedSerial_ >= targetSerial_ || !thread_.joinable();
}

bool StaticDragWorker::waitIdle(double timeoutSeconds) const {
  std::unique_lock<std::mutex> lock(mutex_);
  return done_.wait_for(lock, std::chrono::duration<double>(timeoutSeconds),
                        [this] { return solvedSerial_ >= targetSerial_ || quit_; });
}

void StaticDragWorker::publish(const StaticDrag& d, const Vec3& target, bool reached, const StaticDrag::Report& rep,
                               const std::string& error, double cpuSeconds) {
  auto s = std::make_shared<DragSolution>();
  s->serial = ++serial_;
  s->e = d.equilibrium();
  s->node = d.node();
  s->target = target;
  s->position = d.position();
  s->reaction = d.reaction();
  s->reached = reached;
  s->report = rep;
  s->error = error;
  s->cpuSeconds = cpuSeconds;
  latest_.store(std::move(s));
}

void StaticDragWorker::loop(const Model& m, VecX equilibrium, int node, std::vector<HeldNode> held, StaticSettings st) {
#ifdef _OPENMP
  // One thread for the element loops: the view's sampling and llvmpipe's rendering need the
  // other core of a small machine while the solver runs (the bits do not depend on it).
  omp_set_num_threads(kSolverThreads);
#endif
  std::unique_ptr<StaticDrag> drag;
  std::string failure;
  try {
    drag = std::make_unique<StaticDrag>(m, equilibrium, node, held, st);  // the model's compile: off the UI thread
  } catch (const std::exception& e) { failure = e.what(); }
  for (;;) {
    Vec3 target;
    long serial = 0;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [this] { return quit_ || targetSerial_ > solvedSerial_; });
      if (quit_) return;
      target = target_;
      serial = targetSerial_;
      supersede_ = false;  // a target given from here on redirects this solve
    }
    bool answered = true;
    const double cpu0 = threadCpuSeconds();
    const StaticDrag::Report work0 = drag ? drag->totals() : StaticDrag::Report{};
    auto spent = [&] {  // this solve's CPU time, into the drag's stats
      const double cpu = threadCpuSeconds() - cpu0;
      std::lock_guard<std::mutex> lock(mutex_);
      ++stats_.solves;
      stats_.cpuSeconds += cpu;
      StaticDrag::Report w = drag->totals();
      w.substeps -= work0.substeps, w.newtonIterations -= work0.newtonIterations, w.tangents -= work0.tangents;
      w.halvings -= work0.halvings, w.assemblies -= work0.assemblies;
      stats_.work += w;
      return cpu;
    };
    if (drag) {
      try {
        StaticDrag::Report rep =
            drag->moveTo(target, &ending_, std::max(kMovingTolerance, st.newton.tolerance), &supersede_);
        // No newer target: on to the scene's tolerance (what release keeps), stopped at once by
        // a newer target (the equilibrium at the looser tolerance is then the one published).
        bool polish = false;
        {
          std::lock_guard<std::mutex> lock(mutex_);
          polish = st.newton.tolerance < kMovingTolerance && targetSerial_ == serial;
        }
        if (polish) {
          try {
            const StaticDrag::Report more = drag->moveTo(target, &supersede_);
            rep.newtonIterations += more.newtonIterations;
            rep.tangents += more.tangents;
            rep.residual = more.residual;
          } catch (const StopRequested&) { supersede_ = false; }
        }
        ++reached_;
        publish(*drag, target, true, rep, "", spent());
      } catch (const StopRequested&) {
        ++superseded_;
        answered = false;
        publish(*drag, target, false, {}, "", spent());  // the substeps reached on the way
      } catch (const std::exception& e) { publish(*drag, target, false, {}, e.what(), spent()); }
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (answered || !drag) solvedSerial_ = std::max(solvedSerial_, serial);
    }
    if (!drag && !failure.empty()) {
      auto s = std::make_shared<DragSolution>();
      s->serial = ++serial_;
      s->e = equilibrium;
      s->node = node;
      s->error = failure;
      latest_.store(std::move(s));
    }
    done_.notify_all();
  }
}

}  // namespace ancf::ui
