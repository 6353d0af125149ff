// One run or study per output folder, with a manifest of what it wrote (OutputFolder.hpp).
#include "OutputFolder.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <random>

#include "AtomicFile.hpp"
#include "Errors.hpp"

namespace ancf {

namespace fs = std::filesystem;

const std::vector<std::string> kRunFileKinds = {"points.csv", "energy.csv", "summary.json", "checkpoint.json",
                                                "pulls.csv",  "edits.csv",  "plots/"};
const std::vector<std::string> kVtkSeriesFileKinds = {"run.pvd", "surface_*.vtp", "nodes_*.vtp", "bodies_*.vtp"};
const std::vector<std::string> kStudyFileKinds = {"study.csv", "study.md", "study.png", "reference/", "cases/"};

namespace {

constexpr const char* kHeader = "# ancf manifest 1";

/// A manifest read back: the run's id, who wrote it, and its paths.
struct Manifest {
  bool present = false;
  std::string run, by;
  std::vector<std::string> paths;
  /// Whether rel (a file's path relative to the folder) is one of these files, or inside one of
  /// these folders.
  bool covers(const std::string& rel) const {
    for (const std::string& p : paths)
      if (p == rel || (p.back() == '/' && rel.rfind(p, 0) == 0)) return true;
    return false;
  }
};

/// A path that stays inside the folder: relative, without "." or ".." parts.
bool insideFolder(const std::string& p) {
  if (p.empty() || p[0] == '/') return false;
  const std::string body = p.back() == '/' ? p.substr(0, p.size() - 1) : p;
  size_t start = 0;
  for (;;) {
    const size_t slash = body.find('/', start);
    const std::string part = body.substr(start, slash == std::string::npos ? std::string::npos : slash - start);
    if (part.empty() || part == "." || part == "..") return false;
    if (slash == std::string::npos) return true;
    start = slash + 1;
  }
}

Manifest readManifest(const std::string& dir) {
  const std::string path = dir + "/" + OutputFolder::kManifest;
  std::error_code ec;
  Manifest m;
  if (!fs::exists(fs::symlink_status(path, ec))) return m;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  m.present = true;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (in.eof()) break;  // a last line without its newline: its file was never made
    if (n == 1 && line != kHeader)
      throw std::runtime_error(path + " is not an ancf manifest (its first line is not \"" + kHeader + "\")");
    if (line.rfind("# run ", 0) == 0) m.run = line.substr(6);
    else if (line.rfind("# by ", 0) == 0) m.by = line.substr(5);
    else if (line.empty() || line[0] == '#') continue;
    else if (!insideFolder(line))
      throw std::runtime_error(path + " line " + std::to_string(n) + ": \"" + line +
                               "\" is not a path inside the folder; nothing there is removed");
    else m.paths.push_back(line);
  }
  return m;
}

/// "prefix*suffix" against a file name.
bool matches(const std::string& pattern, const std::string& name) {
  const size_t star = pattern.find('*');
  if (star == std::string::npos) return pattern == name;
  const std::string pre = pattern.substr(0, star), post = pattern.substr(star + 1);
  return name.size() >= pre.size() + post.size() && name.compare(0, pre.size(), pre) == 0 &&
         name.compare(name.size() - post.size(), post.size(), post) == 0;
}

/// The files of these kinds in dir, relative to it.
std::vector<std::string> filesOfKinds(const std::string& dir, const std::vector<std::string>& kinds) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const std::string& k : kinds) {
    if (k.back() == '/') {
      const fs::path sub = fs::path(dir) / k.substr(0, k.size() - 1);
      if (!fs::is_directory(sub, ec)) {
        if (fs::exists(fs::symlink_status(sub, ec))) out.push_back(k.substr(0, k.size() - 1));
        continue;
      }
      for (fs::recursive_directory_iterator it(sub, ec), end; !ec && it != end; it.increment(ec))
        if (!it->is_directory(ec)) out.push_back(fs::relative(it->path(), dir, ec).generic_string());
    } else if (k.find('*') != std::string::npos) {
      for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
        if (matches(k, it->path().filename().string())) out.push_back(it->path().filename().string());
    } else if (fs::exists(fs::symlink_status(fs::path(dir) / k, ec))) {
      out.push_back(k);
    }
  }
  return out;
}

/// Throws OutputIsAnInput where the file or folder dir/rel is, or holds, an input.
void refuseRemovingInputs(const std::string& dir, const std::string& rel, const std::vector<CommandInput>& inputs) {
  const fs::path p = fs::path(dir) / rel;
  std::error_code ec;
  if (!fs::is_directory(p, ec)) return refuseOverwritingInputs(p.string(), inputs);
  const std::string folder = fs::weakly_canonical(p, ec).string() + "/";
  for (const CommandInput& in : inputs) {
    const std::string file = fs::weakly_canonical(in.path, ec).string();
    if (!ec && file.rfind(folder, 0) == 0)
      throw OutputIsAnInput("the output folder " + p.string() + " holds the " + in.role + " " + in.path +
                            ", which a new run there would remove; write the output elsewhere");
  }
}

/// Removes the files and folders of a previous run's manifest, and the folders that leaves empty.
void removeRecorded(const std::string& dir, const Manifest& m) {
  for (const std::string& p : m.paths) {
    const bool folder = p.back() == '/';
    const fs::path f = fs::path(dir) / (folder ? p.substr(0, p.size() - 1) : p);
    std::error_code ec;
    if (folder) fs::remove_all(f, ec);
    else if (!fs::is_directory(fs::symlink_status(f, ec))) fs::remove(f, ec);
    if (ec)
      throw std::runtime_error("cannot remove " + f.string() + ", a file of the previous run there: " + ec.message());
    for (fs::path up = f.parent_path(); up != fs::path(dir) && up.string().size() > dir.size(); up = up.parent_path())
      if (!fs::is_empty(up, ec) || ec || !fs::remove(up, ec)) break;
  }
}

std::string newRunId() {
  std::random_device rd;
  const auto now = static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count());
  const std::uint64_t v =
      ((static_cast<std::uint64_t>(rd()) << 32) | rd()) ^ now ^ (static_cast<std::uint64_t>(getpid()) << 20);
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

}  // namespace

void refuseOverwritingInputs(const std::string& output, const std::vector<CommandInput>& inputs) {
  std::error_code ec;
  if (!fs::exists(output, ec)) return;
  for (const CommandInput& in : inputs)
    if (!in.path.empty() && fs::exists(in.path, ec) && fs::equivalent(output, in.path, ec))
      throw OutputIsAnInput("the output " + output + " would overwrite the " + in.role + " " + in.path +
                            "; write the output elsewhere");
}

OutputFolder::OutputFolder(const std::string& dir, const std::string& what) : lock_(dir, what), dir_(dir) {}

OutputFolder::OutputFolder(const std::string& dir, const std::string& what, const std::vector<std::string>& kinds,
                           const std::vector<CommandInput>& inputs)
    : OutputFolder(dir, what) {
  const Manifest previous = readManifest(dir);
  const std::vector<std::string> present = filesOfKinds(dir, kinds);
  for (const std::string& p : previous.paths) refuseRemovingInputs(dir, p, inputs);
  for (const std::string& p : present) refuseRemovingInputs(dir, p, inputs);
  std::vector<std::string> unknown;
  for (const std::string& p : present)
    if (!previous.covers(p)) unknown.push_back(p);
  if (!unknown.empty()) {
    std::string list;
    for (size_t i = 0; i < unknown.size() && i < 3; ++i) list += (i ? ", " : "") + unknown[i];
    if (unknown.size() > 3) list += " and " + std::to_string(unknown.size() - 3) + " more";
    throw std::runtime_error(dir + " holds " + list +
                             ", which no manifest of an ancf run there names (files of an older ancf, or put there "
                             "by hand): the new files would mix with them; move them away, or write elsewhere");
  }
  removeRecorded(dir, previous);
  run_ = newRunId();
  start(what);
}

std::unique_ptr<OutputFolder> OutputFolder::resume(const std::string& dir, const std::string& what,
                                                   const std::string& run) {
  std::unique_ptr<OutputFolder> f(new OutputFolder(dir, what));
  const Manifest m = readManifest(dir);
  if (!m.present) {
    if (!run.empty())
      throw SceneError(dir + ": checkpoint.json is of run " + run + ", but the folder has no manifest (" + kManifest +
                       ") to show that its files are that run's; resuming would append to files of unknown origin");
    f->run_ = newRunId();  // a checkpoint and folder from before manifests: adopted
    f->start(what);
    return f;
  }
  if (m.run != run)
    throw SceneError(dir + ": the files there are those of run " + m.run + " (" + m.by + "), but checkpoint.json is " +
                     (run.empty() ? std::string("of a run without an id") : "of run " + run) +
                     ": a stale checkpoint of another run; resuming would mix the rows of two runs (start the run "
                     "afresh instead)");
  f->run_ = m.run;
  f->names_.insert(m.paths.begin(), m.paths.end());
  f->manifest_.open(dir + "/" + kManifest, std::ios::app | std::ios::binary);
  if (!f->manifest_) throw std::runtime_error("cannot append to " + dir + "/" + kManifest);
  return f;
}

void OutputFolder::start(const std::string& what) {
  std::string by = what;
  for (char& c : by)
    if (c == '\n' || c == '\r') c = ' ';
  const std::string path = dir_ + "/" + kManifest;
  writeFileAtomically(path, std::string(kHeader) + "\n# run " + run_ + "\n# by " + by + "\n");
  manifest_.open(path, std::ios::app | std::ios::binary);
  if (!manifest_) throw std::runtime_error("cannot append to " + path);
}

void OutputFolder::add(const std::string& path) {
  if (!names_.insert(path).second) return;
  manifest_ << path << "\n" << std::flush;
  if (!manifest_) throw std::runtime_error("cannot write " + dir_ + "/" + kManifest);
}

}  // namespace ancf
