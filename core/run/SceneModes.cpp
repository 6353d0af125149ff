// Free vibration of a scene about its reference or its static equilibrium (see SceneModes.hpp).
#include "SceneModes.hpp"

#include <string>

#include "Simulation.hpp"

namespace ancf {

SceneModes sceneModes(const Scene& scene, int count, ModesAbout about) {
  SceneModes out;
  if (about == ModesAbout::Reference) {
    out.modes = vibrationModes(scene.model, count);
    out.about = scene.model.mesh.referenceVector();
    return out;
  }
  if (scene.analysis.kind != AnalysisSettings::Kind::Static)
    throw SceneError("modes about the static state need a static scene (analysis.kind = \"static\"), not " +
                     std::string(AnalysisSettings::kindName(scene.analysis.kind)));
  Simulation sim(scene);
  sim.run();
  if (!sim.summary().ok())
    throw StaticStateError("the static analysis did not reach its load: " + sim.summary().message);
  out.about = sim.state().solver.e;
  out.modes = vibrationModes(scene.model, count, &out.about);
  return out;
}

}  // namespace ancf
