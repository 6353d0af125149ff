// Files that appear under their final name only when complete: written under a temporary
// name beside the target, then renamed over it (rename is atomic within one file system), so
// that a reader, or a run interrupted at any moment, never sees a partial file.
#pragma once
#include <string>

namespace ancf {

/// A file written under temporaryPath() and renamed to path() by commit(). Destroyed without
/// commit(), it removes the temporary file (the old file at path(), if any, stays).
class AtomicFile {
 public:
  /// suffix: appended to path for the temporary name (".tmp" by default; a writer that picks
  /// its format by extension may want ".tmp.png"). A symlink is followed (its target is
  /// replaced, the link stays); a folder, device or other non-regular file is refused with
  /// std::runtime_error.
  explicit AtomicFile(std::string path, const std::string& suffix = ".tmp");
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::string& path() const { return path_; }
  const std::string& temporaryPath() const { return tmp_; }
  /// Rename the finished temporary file over path(). Throws std::runtime_error with a sentence
  /// where the temporary file is missing or cannot be renamed.
  void commit();
  /// Remove the temporary file (no-op when committed).
  void discard() noexcept;

 private:
  std::string path_, tmp_;
  bool done_ = false;
};

/// Create the folder dir and its parents. Where that cannot be done the sentence says why: a
/// link to a place that does not exist (not "File exists"), a file in the way, or the
/// system's reason. Throws std::runtime_error.
void makeFolder(const std::string& dir);

/// Why a file at path cannot be opened for writing, in a sentence ("… is a folder, not a
/// file"), from the state of path and errno just after the failure.
std::string cannotWriteSentence(const std::string& path);

/// Write text to path atomically; throws std::runtime_error("cannot write …") on any failure.
void writeFileAtomically(const std::string& path, const std::string& text);

}  // namespace ancf
