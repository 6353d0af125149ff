// A scene file read and checked on a thread of its own, so that File → Open never blocks the
// window's UI thread (issue 23, item 22: a regular file up to loadSceneFile's 256 MiB limit takes
// seconds to read and parse; the window must stay responsive meanwhile). Qt-free: the window
// polls done() from a timer and takes the scene, or the loader's exception, on its own thread.
// The hand-off is under a std::mutex, which ThreadSanitizer sees (docs/reliability.md).
#pragma once
#include <cstdint>
#include <exception>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "Scene.hpp"

namespace ancf::ui {

class SceneLoad {
 public:
  /// Files up to this size are loaded in milliseconds: the window waits for them at once (one
  /// behaviour for the shipped scenes, which are under 10 kB); larger ones are polled for.
  static constexpr std::uintmax_t kWaitAtOnceBytes = 1u << 20;

  /// Starts loadSceneFile(path, overrides) on a thread of its own.
  explicit SceneLoad(std::string path, std::vector<std::string> overrides = {});
  /// Waits for the thread: a load is bounded by loadSceneFile's size limit.
  ~SceneLoad();
  SceneLoad(const SceneLoad&) = delete;
  SceneLoad& operator=(const SceneLoad&) = delete;

  const std::string& path() const { return path_; }
  /// Whether the load has ended, with a scene or with an exception.
  bool done() const;
  /// Blocks until done().
  void wait();
  /// Once done(): the scene, or rethrows what loadSceneFile threw. Once only.
  std::unique_ptr<Scene> take();

 private:
  std::string path_;
  mutable std::mutex mutex_;
  bool done_ = false;
  std::unique_ptr<Scene> scene_;
  std::exception_ptr error_;
  std::thread thread_;
};

}  // namespace ancf::ui
