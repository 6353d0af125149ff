#include "Outputs.hpp"

#include <cerrno>
#include <cstring>
#include <system_error>

#include <filesystem>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "AtomicFile.hpp"

namespace ancf {

namespace fs = std::filesystem;

namespace {

/// Shortest decimal text that reads back as the same double (17 significant digits).
std::string exactNumber(double v) {
  std::ostringstream os;
  os << std::setprecision(17) << v;
  return os.str();
}

/// The header and first `rows` complete rows of a CSV file; throws where it has fewer.
std::string firstRows(const std::string& path, long rows) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw std::runtime_error(path + " is a folder, not the CSV file of the checkpoint's run: it cannot be continued");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path + " to continue it");
  std::string kept, line;
  long lines = 0;
  while (lines < rows + 1 && std::getline(in, line)) {
    if (in.eof()) break;  // a last line without its newline is a partial row: drop it
    kept += line + "\n";
    ++lines;
  }
  if (lines < rows + 1)
    throw std::runtime_error(path + " has " + std::to_string(std::max(0L, lines - 1)) +
                             " complete rows, but the checkpoint was taken after " + std::to_string(rows) +
                             ": these files do not belong to that checkpoint");
  return kept;
}

}  // namespace

CsvOutput::CsvOutput(const Scene& sc, const std::string& dir, long keepRows) : sc_(sc), dir_(dir) {
  const std::string points = dir + "/points.csv", energy = dir + "/energy.csv", bodies = dir + "/bodies.csv";
  const std::string joints = dir + "/joints.csv";
  const bool withBodies = sc.multibody.bodyCount() > 0, withJoints = !sc.multibody.spec().joints.empty();
  if (keepRows >= 0) {
    // All files checked before any is cut: a refused resume leaves them as they were.
    const std::string p = firstRows(points, keepRows), e = firstRows(energy, keepRows);
    const std::string b = withBodies ? firstRows(bodies, keepRows) : std::string();
    const std::string jo = withJoints ? firstRows(joints, keepRows) : std::string();
    writeFileAtomically(points, p);
    writeFileAtomically(energy, e);
    points_.open(points, std::ios::app);
    energy_.open(energy, std::ios::app);
    if (withBodies) {
      writeFileAtomically(bodies, b);
      bodies_.open(bodies, std::ios::app);
    }
    if (withJoints) {
      writeFileAtomically(joints, jo);
      joints_.open(joints, std::ios::app);
    }
    if (!points_ || !energy_ || (withBodies && !bodies_) || (withJoints && !joints_))
      throw std::runtime_error("cannot append to the files in " + dir);
    return;
  }
  makeFolder(dir);
  points_.open(points, std::ios::trunc);
  if (!points_) throw std::runtime_error(cannotWriteSentence(points));
  energy_.open(energy, std::ios::trunc);
  if (!energy_) throw std::runtime_error(cannotWriteSentence(energy));
  std::string h = "t";
  for (const TrackedPoint& p : sc.output.points) h += "," + p.name + "_x," + p.name + "_y," + p.name + "_z";
  writeRow(points_, h, "points.csv");
  writeRow(energy_, "t,kinetic,strain,gravity,external_work,constraint_work,dissipated,total,error,inverted_points",
           "energy.csv");
  if (withBodies) {
    bodies_.open(bodies, std::ios::trunc);
    if (!bodies_) throw std::runtime_error(cannotWriteSentence(bodies));
    std::string b = "t";
    for (const RigidBodySpec& body : sc.multibody.spec().bodies)
      for (const char* c : {"x", "y", "z", "qw", "qx", "qy", "qz", "wx", "wy", "wz"}) b += "," + body.name + "_" + c;
    writeRow(bodies_, b, "bodies.csv");
  }
  if (!withJoints) return;
  joints_.open(joints, std::ios::trunc);
  if (!joints_) throw std::runtime_error(cannotWriteSentence(joints));
  std::string jh = "t";
  for (const JointSpec& jt : sc.multibody.spec().joints)
    for (const char* c : {"fx", "fy", "fz", "mx", "my", "mz"}) jh += "," + jt.name + "_" + c;
  writeRow(joints_, jh, "joints.csv");
}

void CsvOutput::writeRow(std::ofstream& f, const std::string& row, const std::string& name) {
  const std::streampos before = f.tellp();
  errno = 0;
  f << row << "\n" << std::flush;
  if (f) return;
  // A full disk can take part of a row: cut the file back to its last whole row.
  const int err = errno;
  std::error_code ec;
  if (before != std::streampos(-1)) fs::resize_file(dir_ + "/" + name, static_cast<std::uintmax_t>(before), ec);
  throw std::runtime_error("cannot write " + dir_ + "/" + name + (err ? std::string(": ") + std::strerror(err) : ""));
}

void CsvOutput::output(const Simulation&, const State& s, const EnergyRow& er) {
  std::string row = exactNumber(s.t);
  for (const TrackedPoint& p : sc_.output.points) {
    const Vec3 r = materialPosition(sc_.model, s.e, p.element, p.xi, p.eta, p.zeta);
    row += "," + exactNumber(r.x()) + "," + exactNumber(r.y()) + "," + exactNumber(r.z());
  }
  writeRow(points_, row, "points.csv");
  std::string e = exactNumber(er.t);
  for (double v :
       {er.kinetic, er.strain, er.gravity, er.externalWork, er.constraintWork, er.dissipated, er.total, er.error})
    e += "," + exactNumber(v);
  e += "," + std::to_string(er.invertedPoints);
  writeRow(energy_, e, "energy.csv");
  const Multibody& mb = sc_.multibody;
  if (!mb.spec().joints.empty()) {
    std::string jr = exactNumber(s.t);
    for (int k = 0; k < static_cast<int>(mb.spec().joints.size()); ++k) {
      const auto [f, m] = s.bodies.lambda.size() == mb.constraintCount()
                              ? mb.jointReaction(s.e, s.bodies.q, s.t, s.bodies.lambda, k)
                              : std::pair<Vec3, Vec3>{Vec3::Zero(), Vec3::Zero()};
      for (double v : {f.x(), f.y(), f.z(), m.x(), m.y(), m.z()}) jr += "," + exactNumber(v);
    }
    writeRow(joints_, jr, "joints.csv");
  }
  if (mb.bodyCount() == 0) return;
  std::string b = exactNumber(s.t);
  for (int k = 0; k < mb.bodyCount(); ++k) {
    const Vec3 r = mb.position(s.bodies.q, k), w = mb.angularVelocity(s.bodies.q, s.bodies.v, k);
    const Eigen::Vector4d q = mb.quaternion(s.bodies.q, k);
    for (double v : {r.x(), r.y(), r.z(), q[0], q[1], q[2], q[3], w.x(), w.y(), w.z()}) b += "," + exactNumber(v);
  }
  writeRow(bodies_, b, "bodies.csv");
}

void SummaryOutput::write(const RunSummary& sum) {
  reserve_.release();
  fs::create_directories(dir_);
  writeFileAtomically(dir_ + "/summary.json", sum.toJson().dump(2, ' ', false, Json::error_handler_t::replace) + "\n");
}

}  // namespace ancf
