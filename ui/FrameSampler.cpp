#include "FrameSampler.hpp"

#include <chrono>

namespace ancf::ui {

FrameSampler::FrameSampler(const render::SurfacePipeline& pipe, std::function<void()> ready)
    : pipe_(pipe), ready_(std::move(ready)), thread_([this] { loop(); }) {}

FrameSampler::~FrameSampler() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    quit_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

long FrameSampler::request(const VecX& e, double t, int sampling, const render::FrameGeometry& geometry) {
  long serial;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    serial = requested_.load() + 1;
    pending_ = Request{e, t, sampling, geometry, serial, std::chrono::steady_clock::now()};
    requested_ = serial;
  }
  wake_.notify_one();
  return serial;
}

std::shared_ptr<const FrameSampler::Result> FrameSampler::take() {
  auto r = latest_.load();
  if (!r || r->serial <= taken_.load()) return nullptr;
  taken_ = r->serial;
  return r;
}

void FrameSampler::loop() {
  for (;;) {
    Request req;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [this] { return quit_ || pending_.has_value(); });
      if (quit_) return;
      req = std::move(*pending_);
      pending_.reset();
    }
    auto result = std::make_shared<Result>();
    const auto t0 = std::chrono::steady_clock::now();
    try {
      result->frame = pipe_.prepare(req.e, req.t, req.sampling, req.geometry);
    } catch (const std::exception&) {
      // A shape the sampler cannot handle (coordinates beyond double's range while the user
      // types): nothing is shown for it, the last good frame stays.
      result->frame = nullptr;
    }
    result->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    result->serial = req.serial;
    result->requestedAt = req.at;
    result->sampling = req.sampling;
    latest_.store(std::move(result));
    finished_ = req.serial;
    if (ready_) ready_();
  }
}

}  // namespace ancf::ui
