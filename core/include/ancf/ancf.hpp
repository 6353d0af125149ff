// The one header a program that links the installed library includes (#include <ancf/ancf.hpp>,
// CMake target ancf::core; docs/building.md#install-and-use-from-your-own-cmake-project): a
// scene read from its JSON file (docs/scene-format.md), run as a Simulation value, the tracked
// points and nodal coordinates read off its state. The installed headers sit flat in
// include/ancf/, so these bare names are found next to this file; in the build tree they come
// from the per-layer include folders of core/.
#pragma once
#include "Errors.hpp"      // SceneError, the typed errors of a bad scene
#include "Model.hpp"       // Model, TrackedPoint, materialPosition (global frame, m)
#include "RunSummary.hpp"  // RunSummary: how a run ended (summary.json)
#include "Scene.hpp"       // Scene, loadSceneFile, sceneFromJson
#include "Simulation.hpp"  // Simulation: advance(), run(), state(), restore(), observers
