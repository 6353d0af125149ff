#include "RunSummary.hpp"

namespace ancf {

Json RunSummary::toJson() const {
  Json j;
  j["scene"] = scene;
  j["analysis"] = analysis;
  j["status"] = status;
  j["message"] = message;
  if (!failureKind.empty()) j["failure"] = failureKind;
  j["t_reached"] = tReached;
  j["steps"] = steps;
  j["rejected_steps"] = rejectedSteps;
  j["newton_iterations"] = newtonIterations;
  j["newton_iterations_per_step"] = steps > 0 ? double(newtonIterations) / double(steps) : 0.0;
  j["tangent_evaluations"] = tangentEvaluations;
  j["wall_seconds"] = wallSeconds;
  j["energy_error_max"] = maxEnergyError;
  j["energy_error_final"] = finalEnergyError;
  if (stableStep > 0) j["stable_step_estimate"] = stableStep;
  j["dofs"] = dofs;
  j["free_dofs"] = freeDofs;
  j["elements"] = elements;
  if (resumes > 0) j["resumes"] = resumes;
  j["warnings"] = warnings;
  return j;
}

}  // namespace ancf
