#include "RunSummary.hpp"

#include "Format.hpp"

namespace ancf {

Json InversionReport::toJson(const char* timeKey) const {
  return {{timeKey, t}, {"element", element}, {"xi", xi}, {"eta", eta}, {"zeta", zeta}, {"det_F", detF}, {"max_points", maxPoints}};
}

std::string InversionReport::sentence() const {
  return "det F <= 0 first at t = " + formatNumber(t, 6) + " s in element " + std::to_string(element) +
         " at (xi, eta, zeta) = (" + formatNumber(xi) + ", " + formatNumber(eta) + ", " + formatNumber(zeta) +
         "), det F = " + formatNumber(detF, 3) + "; the run went on (analysis.inversion = \"warn\"), with at most " +
         std::to_string(maxPoints) + " quadrature points inverted at once";
}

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
  if (inversion.happened()) j["inversion"] = inversion.toJson("first_t");
  j["warnings"] = warnings;
  return j;
}

}  // namespace ancf
