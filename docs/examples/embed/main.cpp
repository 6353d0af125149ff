// A program of its own that links the installed ANCF plate library (README.md here): it loads a
// scene file, runs its analysis to the end, and prints the final position of every tracked point
// (output.points of the scene; global frame, m) as one CSV row: t, then x, y, z of each point,
// with 17 significant digits. That is the text of the last row of `ancf run`'s points.csv, so
// the two can be compared character for character (scripts/embed-check.sh does).
#include <ancf/ancf.hpp>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>

namespace {

/// Shortest text that reads back as the same double, as points.csv writes it.
std::string exact(double v) {
  std::ostringstream os;
  os << std::setprecision(17) << v;
  return os.str();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: embed SCENE.json\n";
    return 1;
  }
  try {
    const ancf::Scene scene = ancf::loadSceneFile(argv[1]);
    ancf::Simulation sim(scene);
    const ancf::RunSummary summary = sim.run();
    std::cerr << scene.name << ": " << ancf::runStatusName(summary.status) << " after " << summary.steps << " steps\n";
    const ancf::State& s = sim.state().solver;
    std::string header = "t", row = exact(s.t);
    for (const ancf::TrackedPoint& p : scene.output.points) {
      const ancf::Vec3 r = ancf::materialPosition(scene.model, s.e, p.element, p.xi, p.eta, p.zeta);
      header += "," + p.name + "_x," + p.name + "_y," + p.name + "_z";
      row += "," + exact(r.x()) + "," + exact(r.y()) + "," + exact(r.z());
    }
    std::cout << header << "\n" << row << "\n";
    return summary.status == ancf::RunStatus::Completed ? 0 : 3;
  } catch (const ancf::SceneError& e) {  // a bad scene: every problem with its JSON path
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
}
