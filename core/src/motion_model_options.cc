#include "mocomp/core/motion_model_options.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <utility>

#include "mocomp/core/check.h"

namespace mocomp {

bool MotionModelOptions::IsValid(std::string* why) const {
  auto fail = [why](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (acceleration_model != AccelerationModel::kImuInput &&
      acceleration_model != AccelerationModel::kStateWithJerkPrior &&
      acceleration_model != AccelerationModel::kStateWithSnapPrior) {
    return fail("unknown acceleration_model");
  }
  if (!(jerk_density > 0.0)) return fail("jerk_density must be positive");
  if (!(snap_density > 0.0)) return fail("snap_density must be positive");
  if (motion_bank.size() > static_cast<size_t>(kMaxMotionBank)) {
    return fail("a motion bank has at most 8 priors");
  }
  for (const MotionPrior& prior : motion_bank) {
    if (ChainOrder(prior.model) > 0 && !(prior.density > 0.0)) {
      return fail("a motion bank's densities must be positive");
    }
  }
  if (!NestedIsValid(process_noise, "process_noise", why)) return false;
  if (!(bank_switch_probability > 0.0 && bank_switch_probability < 1.0)) {
    return fail("bank_switch_probability must be in (0, 1)");
  }
  if (!(bank_coast_after_s >= 0.0) || !std::isfinite(bank_coast_after_s)) {
    return fail("bank_coast_after_s must be >= 0 and finite");
  }
  return true;
}

std::string MotionPriorName(const MotionPrior& prior) {
  std::string name = AccelerationModelName(prior.model);
  if (ChainOrder(prior.model) == 0) return name;
  char density[32];
  std::snprintf(density, sizeof(density), ":%g", prior.density);
  return name + density;
}

bool ParseMotionPrior(const std::string& name, MotionPrior* prior) {
  const size_t colon = name.find(':');
  MotionPrior p;
  if (!ParseAccelerationModel(name.substr(0, colon), &p.model)) return false;
  if (ChainOrder(p.model) == 0) {
    if (colon != std::string::npos) return false;
    *prior = p;
    return true;
  }
  if (colon == std::string::npos) return false;
  const std::string number = name.substr(colon + 1);
  char* end = nullptr;
  p.density = std::strtod(number.c_str(), &end);
  if (number.empty() || *end != '\0' || !(p.density > 0.0) || !std::isfinite(p.density)) {
    return false;
  }
  *prior = p;
  return true;
}

bool ParseMotionBank(const std::vector<std::string>& names, std::vector<MotionPrior>* bank,
                     std::string* bad_name) {
  std::vector<MotionPrior> parsed(names.size());
  for (size_t i = 0; i < names.size(); ++i) {
    if (!ParseMotionPrior(names[i], &parsed[i])) {
      *bad_name = names[i];
      return false;
    }
  }
  *bank = std::move(parsed);
  return true;
}

}  // namespace mocomp
