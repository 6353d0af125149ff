// `ancf modes SCENE [--count N] [--out DIR] [--set key=value ...]`: K φ = ω² M φ about the
// reference on the free coordinates (core/solve/Modes.hpp); one JSON object on stdout, the mode
// shapes as a VTK series (render/VtkExport) in DIR.
#include "ModesCommand.hpp"

#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "ArgParse.hpp"
#include "Cli.hpp"
#include "SceneModes.hpp"
#include "HelpText.hpp"
#include "OutputFolder.hpp"
#include "ProgressLine.hpp"
#include "Scene.hpp"
#include "Simulation.hpp"
#include "VtkExport.hpp"

namespace ancf::cli {

const CommandSpec& modesSpec() {
  static const CommandSpec spec{
      "ancf modes",
      "scene",
      "free-vibration frequencies (JSON) and mode shapes (VTK)",
      {{"--count", "N", "The N lowest modes (default 6)."},
       {"--about", "reference|static",
        "reference (the default): about the scene's reference state (unloaded, unstressed); static: about the "
        "equilibrium its static analysis reaches under its loads (the stress of that state stiffens or softens the "
        "modes: a hanging plate swings, a tensioned membrane rings higher, a compressed one lower; the scene must be "
        "static, with no follower loads)."},
       {"--out", "DIR",
        "Write each mode shape as DIR/surface_NNNNN.vtp and nodes_NNNNN.vtp, the reference plus the mode scaled to a "
        "largest nodal displacement of 10 % of the plate's size, and DIR/run.pvd with the mode number as the time "
        "(ParaView steps through the modes)."},
       {"--set", "key=value", "Override a scene value by its JSON path (as for run); repeatable.", Use::Repeatable}},
      "Free vibration of the scene: solves K phi = omega^2 M phi on the free coordinates (constraints eliminated "
      "exactly) for the lowest modes by shift-and-invert Lanczos (Spectra), and prints one JSON object:\n"
      "  {\"scene\", \"about\", \"free_dofs\", \"count\", \"frequencies_hz\" (ascending), \"omega_rad_s\", "
      "\"warnings\",\n"
      "   \"wall_seconds\", \"vtk\" (the collection written, or null)}\n"
      "The problem is scaled to O(1) first (units, size and material do not matter) and every pair is checked by its "
      "relative residual |K phi - omega^2 M phi|: a pair that is not an eigenpair of the model is an error (exit 3), "
      "never a frequency.",
      "A free structure's rigid-body modes come first, at about 0 Hz. A mode with omega^2 < 0 (about a static state "
      "that is unstable: compressed past buckling) is printed with a negative frequency, -|omega| / 2 pi (its omega is "
      "imaginary: it grows as exp(|omega| t)), and \"warnings\" (and stderr) says so."};
  return spec;
}

int modesCommand(const std::vector<std::string>& a, std::ostream& out, std::ostream& err) {
  ParsedArgs p;
  if (!parseArgs(modesSpec(), a, 1, p, err)) return Usage;
  const std::string scene = p.positionals.empty() ? "" : p.positionals[0], dir = p.value("--out"),
                    about = p.value("--about", "reference");
  const std::vector<std::string> sets = p.all("--set");
  int count = 6;
  if (p.has("--count") && !parseInt(p.value("--count"), 1, 100000, count)) {
    err << "ancf modes: --count needs an integer in [1, 100000], got \"" << p.value("--count") << "\"\n";
    return Usage;
  }
  const std::optional<ModesAbout> aboutKind = findValue(kModesAbout, about);
  if (!aboutKind) {
    err << "ancf modes: --about takes reference or static, not \"" << about << "\"\n";
    return Usage;
  }
  if (scene.empty()) {
    err << "ancf modes: give a scene\n" << commandHelp(modesSpec());
    return Usage;
  }
  const Scene sc = loadSceneFile(scene, sets);
  std::unique_ptr<OutputFolder> folder;  // claimed before the solve: held while it runs
  if (!dir.empty())
    folder = std::make_unique<OutputFolder>(dir, "modes of " + (sc.name.empty() ? scene : sc.name), kVtkSeriesFileKinds,
                                            std::vector<CommandInput>{{"scene", scene}});
  const auto t0 = std::chrono::steady_clock::now();
  ProgressLine progress;  // one line while the solver works (a 64 x 64 plate takes tens of seconds)
  progress.show("modes: " + std::to_string(count) + " modes of " + std::to_string(sc.model.freeCount()) +
                " free coordinates (shift-and-invert Lanczos) ...");
  SceneModes found;
  try {
    found = sceneModes(sc, count, *aboutKind);
  } catch (const SceneError& e) {
    progress.done();
    err << "ancf modes: " << e.what() << "\n";
    return BadScene;
  } catch (const StaticStateError& e) {
    progress.done();
    err << "ancf modes: " << e.what() << "\n";
    return AnalysisFailed;
  }
  const VibrationModes& modes = found.modes;
  progress.done();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  Json j;
  j["scene"] = sc.name;
  j["about"] = about;
  j["free_dofs"] = sc.model.freeCount();
  j["count"] = modes.omega2.size();
  j["frequencies_hz"] = Json::array();
  j["omega_rad_s"] = Json::array();
  for (double w2 : modes.omega2) {
    j["frequencies_hz"].push_back(signedFrequencyHz(w2, modes.zeroBelow));
    j["omega_rad_s"].push_back(2 * M_PI * signedFrequencyHz(w2, modes.zeroBelow));
  }
  j["warnings"] = modeWarnings(modes);
  for (const std::string& w : modeWarnings(modes)) err << "warning: " << w << "\n";
  j["wall_seconds"] = wall;
  j["vtk"] = nullptr;
  if (!dir.empty()) {
    const VecX& e0 = found.about;
    Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
    for (int n = 0; n < sc.model.mesh.nodeCount(); ++n) {
      lo = lo.cwiseMin(e0.segment<3>(positionIndex(n)));
      hi = hi.cwiseMax(e0.segment<3>(positionIndex(n)));
    }
    const double size = (hi - lo).norm();
    render::VtkSeriesWriter vtk(sc.model, dir, sc.output.sampling, sc.output.zeta);
    for (size_t k = 0; k < modes.shapes.size(); ++k) {
      const VecX& phi = modes.shapes[k];
      double largest = 0;
      for (int n = 0; n < sc.model.mesh.nodeCount(); ++n)
        largest = std::max(largest, phi.segment<3>(positionIndex(n)).norm());
      const double scale = largest > 0 ? 0.1 * size / largest : 0.0;
      for (const std::string& f : vtk.nextFiles()) folder->add(f);
      vtk.write(e0 + scale * phi, static_cast<double>(k + 1));
    }
    j["vtk"] = vtk.collection();
  }
  out << j.dump() << "\n";
  return Ok;
}

}  // namespace ancf::cli
