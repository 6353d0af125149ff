#include "RunSummary.hpp"

namespace ancf {

Json inversionToJson(const InversionReport& r, const char* timeKey) {
  return {{timeKey, r.t},    {"element", r.element},     {"xi", r.xi}, {"eta", r.eta}, {"zeta", r.zeta},
          {"det_F", r.detF}, {"max_points", r.maxPoints}};
}

Json RunSummary::toJson() const {
  Json j;
  j["scene"] = scene;
  j["analysis"] = analysis;
  j["status"] = runStatusName(status);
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
  if (maxConstraintViolation >= 0) j["constraint_violation_max"] = maxConstraintViolation;
  if (inversion.happened()) j["inversion"] = inversionToJson(inversion, "first_t");
  j["warnings"] = warnings;
  return j;
}

}  // namespace ancf
