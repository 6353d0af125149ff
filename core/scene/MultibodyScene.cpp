// bodies[], joints[], attachments[] of a scene → MultibodySpec (core/multibody/Multibody.hpp),
// with the problems of the graph that the rule table cannot see, each with its JSON path: a
// body named twice or `ground`, a joint or attachment to an unknown body ("did you mean"), a
// joint between a body and itself, an axis of zero length, a zero quaternion, an inertia that
// is not symmetric or violates the triangle inequality, plate coordinates over-constrained (an
// attachment on a coordinate that constraints[] fixes, or on one another attachment already
// ties), and an explicit analysis (refused: the central-difference scheme has no constraint
// solver).
#include <algorithm>
#include <cmath>
#include <map>

#include "Scene.hpp"

namespace ancf {

namespace {

Vec3 vec3(const Json& j) { return Vec3(j[0].get<double>(), j[1].get<double>(), j[2].get<double>()); }

Mat3 inertiaOf(const Json& j) {
  Mat3 I = Mat3::Zero();
  if (j[0].is_number()) {
    for (int i = 0; i < 3; ++i) I(i, i) = j[i];
  } else {
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) I(i, k) = j[i][k];
  }
  return I;
}

RigidBodySpec readBody(const Json& b, const std::string& path, std::vector<SceneIssue>& issues) {
  RigidBodySpec s;
  s.name = b["name"];
  s.mass = b["mass"];
  s.inertia = inertiaOf(b["inertia"]);
  const double size = s.inertia.cwiseAbs().maxCoeff();
  if (!((s.inertia - s.inertia.transpose()).cwiseAbs().maxCoeff() <= 1e-12 * size)) {
    issues.push_back({path + ".inertia", "the inertia tensor must be symmetric"});
  } else {
    const Eigen::SelfAdjointEigenSolver<Mat3> eig(s.inertia);
    const Vec3 p = eig.eigenvalues();  // ascending
    if (!(p[0] > 0) || !(p[0] + p[1] > p[2] * (1 + 1e-12)))
      issues.push_back(
          {path + ".inertia", "the principal moments (" + std::to_string(p[0]) + ", " + std::to_string(p[1]) + ", " +
                                  std::to_string(p[2]) +
                                  ") must be positive and obey the triangle inequality I1 + I2 > I3 strictly (a rigid "
                                  "body with mass off its axes)"});
  }
  s.position = vec3(b["position"]);
  const Json& q = b["orientation"];
  s.orientation = Eigen::Vector4d(q[0], q[1], q[2], q[3]);
  if (!(s.orientation.norm() > 1e-12)) issues.push_back({path + ".orientation", "a quaternion of zero length"});
  else s.orientation.normalize();
  s.velocity = vec3(b["velocity"]);
  s.angularVelocity = vec3(b["angular_velocity"]);
  return s;
}

/// A body's index (−1: ground) by name; an issue where there is no such body.
int bodyIndex(const Json& name, const std::string& path, const std::map<std::string, int>& index,
              std::vector<SceneIssue>& issues) {
  const std::string n = name;
  if (n == "ground") return -1;
  const auto it = index.find(n);
  if (it != index.end()) return it->second;
  std::string best;
  int bestD = 1 << 30;
  std::vector<std::string> names{"ground"};
  for (const auto& [k, v] : index) names.push_back(k);
  for (const std::string& o : names)
    if (editDistance(n, o) < bestD) bestD = editDistance(n, o), best = o;
  issues.push_back({path, "no body is named \"" + n + "\"" +
                              (bestD <= std::max<int>(2, static_cast<int>(n.size()) / 3) ? "; did you mean \"" + best + "\"?"
                                                                                         : std::string())});
  return -2;
}

}  // namespace

MultibodySpec readMultibody(const Json& j, const Mesh& mesh, const std::vector<PrescribedCoordinate>& prescribed,
                            std::vector<SceneIssue>& issues) {
  MultibodySpec spec;
  std::map<std::string, int> index;
  for (size_t i = 0; i < j["bodies"].size(); ++i) {
    const std::string path = "bodies[" + std::to_string(i) + "]";
    RigidBodySpec b = readBody(j["bodies"][i], path, issues);
    if (b.name == "ground") issues.push_back({path + ".name", "\"ground\" is the name of the fixed world frame"});
    else if (index.count(b.name))
      issues.push_back(
          {path + ".name", "the name \"" + b.name + "\" is already bodies[" + std::to_string(index[b.name]) + "]'s"});
    else index[b.name] = static_cast<int>(i);
    spec.bodies.push_back(b);
  }
  for (size_t i = 0; i < j["joints"].size(); ++i) {
    const Json& jt = j["joints"][i];
    const std::string path = "joints[" + std::to_string(i) + "]";
    JointSpec s;
    s.kind = valueOf(kJointKinds, jt["kind"].get<std::string>());
    s.name = jt["name"].get<std::string>().empty() ? "j" + std::to_string(i) : jt["name"].get<std::string>();
    s.body1 = bodyIndex(jt["body1"], path + ".body1", index, issues);
    s.body2 = bodyIndex(jt["body2"], path + ".body2", index, issues);
    if (s.body1 == s.body2 && s.body1 != -2)
      issues.push_back({path + ".body2",
                        s.body1 < 0 ? "a joint between the ground and itself" : "a joint between a body and itself"});
    s.at = vec3(jt["at"]);
    if (jt.contains("axis")) {
      s.axis = vec3(jt["axis"]);
      if (!(s.axis.norm() > 1e-12)) issues.push_back({path + ".axis", "the axis has zero length"});
    }
    if (jt.contains("motion")) {
      s.driven = true;
      s.motion = timeFunctionOf(jt["motion"]);
    }
    spec.joints.push_back(s);
  }
  // Plate coordinates: each may be fixed (constraints[]) or attached once, not both.
  std::map<int, std::string> taken;
  for (const PrescribedCoordinate& p : prescribed) taken[p.dof] = "constraints[]";
  for (size_t i = 0; i < j["attachments"].size(); ++i) {
    const Json& at = j["attachments"][i];
    const std::string path = "attachments[" + std::to_string(i) + "]";
    AttachmentSpec s;
    s.kind = valueOf(kAttachmentKinds, at["type"].get<std::string>());
    s.body = bodyIndex(at["body"], path + ".body", index, issues);
    s.nodes = constrainedNodes(at, path, mesh, issues);
    const int vectors = s.kind == AttachmentKind::Spherical ? 1 : s.kind == AttachmentKind::Clamp ? 3 : 4;
    for (int n : s.nodes)
      for (int q = 0; q < vectors; ++q)
        for (int c = 0; c < 3; ++c) {
          const int dof = coordinateIndex(n, q, c);
          const auto it = taken.find(dof);
          if (it != taken.end()) {
            issues.push_back({path, "coordinate " + coordinateName(q, c) + " of node " + std::to_string(n) +
                                        " is also fixed by " + it->second + ": over-constrained"});
            q = vectors;  // one sentence per node
            break;
          }
          taken[dof] = path;
        }
    spec.attachments.push_back(s);
  }
  if (!spec.empty() && j["analysis"]["kind"] == "explicit")
    issues.push_back({"analysis.kind",
                      "an explicit analysis cannot run bodies, joints or attachments (the central "
                      "difference scheme has no constraint solver); use \"implicit\""});
  for (const SceneIssue& i : issues)
    if (i.path.rfind("bodies", 0) == 0 || i.path.rfind("joints", 0) == 0 || i.path.rfind("attachments", 0) == 0)
      return MultibodySpec{};  // a graph with holes is not compiled
  for (const JointSpec& s : spec.joints)
    if (s.body1 == -2 || s.body2 == -2) return MultibodySpec{};
  return spec;
}

}  // namespace ancf
