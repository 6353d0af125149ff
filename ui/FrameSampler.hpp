// Sampling the plate off the UI thread: the UI asks for a state to be sampled (the newest
// request replaces any not yet begun), one worker thread samples it into a PreparedFrame
// (render::SurfacePipeline::prepare, which only reads the model) and publishes the result with
// one store into a SharedSlot; `ready` is then called on the worker thread (the view posts itself a
// queued call to take it). No lock is held while sampling.
#pragma once
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "SharedSlot.hpp"

#include "SurfacePipeline.hpp"

namespace ancf::ui {

class FrameSampler {
 public:
  struct Result {
    std::shared_ptr<const render::PreparedFrame> frame;
    long serial = 0;                                    ///< of the request
    int sampling = 0;                                   ///< samples per element edge
    double seconds = 0;                                 ///< sampling time on the worker
    std::chrono::steady_clock::time_point requestedAt;  ///< when the UI asked for it
  };
  FrameSampler(const render::SurfacePipeline& pipe, std::function<void()> ready);
  ~FrameSampler();
  FrameSampler(const FrameSampler&) = delete;
  FrameSampler& operator=(const FrameSampler&) = delete;

  /// Sample e at time t with `sampling` per element edge, drawn with `geometry` (thickness,
  /// deformation scale); returns the request's serial.
  long request(const VecX& e, double t, int sampling, const render::FrameGeometry& geometry = {});
  /// The newest finished result not taken yet, or null.
  std::shared_ptr<const Result> take();
  /// Serial of the newest request, and of the newest finished one.
  long requested() const { return requested_.load(); }
  long finished() const { return finished_.load(); }
  /// A finished result is waiting to be taken.
  bool untaken() const {
    const auto r = latest_.load();
    return r && r->serial > taken_.load();
  }

 private:
  void loop();
  struct Request {
    VecX e;
    double t = 0;
    int sampling = 0;
    render::FrameGeometry geometry;
    long serial = 0;
    std::chrono::steady_clock::time_point at;
  };
  const render::SurfacePipeline& pipe_;
  std::function<void()> ready_;
  std::mutex mutex_;  ///< guards pending_ and quit_ only (held for a swap, never while sampling)
  std::condition_variable wake_;
  std::optional<Request> pending_;
  bool quit_ = false;
  std::atomic<long> requested_{0}, finished_{0};
  SharedSlot<const Result> latest_;
  std::atomic<long> taken_{0};
  std::thread thread_;
};

}  // namespace ancf::ui
