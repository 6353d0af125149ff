// The problems of a scene that must fail to load, as the tests compare them.
#pragma once
#include <string>
#include <vector>

#include "Scene.hpp"

namespace ancf::test {

/// All messages of a scene that must fail (loaded as "test.json" with `--set` lines sets), one
/// string per problem; empty where it loads.
inline std::vector<std::string> problems(const Json& j, const std::vector<std::string>& sets = {}) {
  try {
    sceneFromJson(j, "test.json", sets);
  } catch (const SceneLoadError& e) {
    std::vector<std::string> out;
    for (const SceneIssue& i : e.issues) out.push_back(i.str());
    return out;
  }
  return {};
}

}  // namespace ancf::test
