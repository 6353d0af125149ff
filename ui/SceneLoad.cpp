// A scene file loaded on a thread of its own (SceneLoad.hpp).
#include "SceneLoad.hpp"

#include <stdexcept>
#include <utility>

namespace ancf::ui {

SceneLoad::SceneLoad(std::string path, std::vector<std::string> overrides) : path_(std::move(path)) {
  thread_ = std::thread([this, overrides = std::move(overrides)] {
    std::unique_ptr<Scene> scene;
    std::exception_ptr error;
    try {
      scene = std::make_unique<Scene>(loadSceneFile(path_, overrides));
    } catch (...) { error = std::current_exception(); }
    std::lock_guard<std::mutex> lock(mutex_);
    scene_ = std::move(scene);
    error_ = error;
    done_ = true;
  });
}

SceneLoad::~SceneLoad() { wait(); }

bool SceneLoad::done() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return done_;
}

void SceneLoad::wait() {
  if (thread_.joinable()) thread_.join();
}

std::unique_ptr<Scene> SceneLoad::take() {
  wait();  // done() was seen, or this blocks until it is
  std::lock_guard<std::mutex> lock(mutex_);
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
  if (!scene_) throw std::logic_error("SceneLoad::take: the scene of " + path_ + " was taken already");
  return std::move(scene_);
}

}  // namespace ancf::ui
