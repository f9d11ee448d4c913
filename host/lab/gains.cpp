#include "host/lab/gains.hpp"

#include <algorithm>
#include <numbers>
#include <stdexcept>

namespace c30::lab {

plant::Vector4d nominal_inertia() {
  const plant::ScaraModel nominal;  // Table 2 arm, no payload, rotor inertia included
  const plant::Vector4d q{0.0, std::numbers::pi / 2, 0.0, 0.0};
  return plant::mass_matrix(nominal, q).diagonal();
}

AdaptivePreset adaptive_preset(const std::string& name) {
  // Nominal gravity of m3 + m4 without payload: the quill's holding force.
  const plant::Vector4d gravity_hold{0.0, 0.0, -(3.0 + 1.0) * plant::kStandardGravity, 0.0};
  if (name == "rec2") {
    // controls.md §1.3.5: one shared r = 10 E + E'; gains per unit D̂.
    return AdaptivePreset{{10, 10, 10, 10, 10, 10},       {1, 1, 1, 1, 1, 1},
                          {0, 0, 1, 1, 0.5, 20},          {2000, 200, 50, 200, 50, 5000},
                          {100, 100, 0, 0, 1, 0},         gravity_hold,
                          true};
  }
  if (name == "han1996_literal") {
    // controls.md §1.3.4, reading R12: the printed numbers as SI values, unscaled.
    // The P_f weights are missing from the print: the P_p weights (20, 30) are used.
    // P(0) is REC2's nominal set (T1.11), converted to absolute values below.
    AdaptivePreset p{{20, 10, 0.5, 0.01, 1e-5, 20}, {30, 15, 0.4, 0.05, 1e-4, 30},
                     {0.01, 0.2, 0.05, 10, 0.1, 0.5}, {0.3, 0.3, 0.1, 20, 10, 0.02},
                     {100, 100, 0, 0, 1, 0},          gravity_hold,
                     false};
    return p;
  }
  throw std::invalid_argument("unknown adaptive preset '" + name + "' (expected rec2 or han1996_literal)");
}

namespace {

int law_index(const std::string& law) {
  static const char* kLaws[] = {"p", "v", "c", "b", "a", "f"};
  for (int x = 0; x < 6; ++x)
    if (law == kLaws[x]) return x;
  throw std::invalid_argument("unknown adaptation law '" + law + "' (expected p, v, c, b, a or f)");
}

link::ControllerParameters adaptive_parameters(const ExperimentConfig& config) {
  const AdaptivePreset p = adaptive_preset(config.adaptive.preset);
  const plant::Vector4d d = nominal_inertia();
  const double T = config.sample_period;
  std::array<bool, 6> frozen{};
  for (const std::string& law : config.adaptive.freeze) frozen[law_index(law)] = true;
  link::ControllerParameters out;
  for (int j = 0; j < link::kJoints; ++j) {
    out[j].kind = config.adaptive.form == "central" ? SCARA_CTRL_ADAPTIVE_CENTRAL : SCARA_CTRL_ADAPTIVE;
    std::vector<double>& v = out[j].values;
    v.assign(SCARA_ADAPTIVE_PARAMS, 0.0);
    const double gain_scale = p.scaled ? d[j] : 1.0;
    for (int x = 0; x < 6; ++x) {
      v[SCARA_ADAPTIVE_W1 + x] = p.w1[x];
      v[SCARA_ADAPTIVE_W2 + x] = p.w2[x];
      v[SCARA_ADAPTIVE_K1 + x] = frozen[x] ? 0.0 : p.k1[x] * gain_scale;
      v[SCARA_ADAPTIVE_K2T + x] = frozen[x] ? 0.0 : p.k2[x] * gain_scale * T;
      // P(0) of laws p..a is always per unit D̂ (the nominal model); P_f(0) absolute.
      v[SCARA_ADAPTIVE_P0 + x] = x == 5 ? p.P0_f[j] : p.P0[x] * d[j];
    }
  }
  return out;
}

link::ControllerParameters pid_parameters(const ExperimentConfig& config) {
  // controls.md §1.5.1: triple pole at −ω_c on D̂: Kp = 3 D̂ ω², Kd = 3 D̂ ω, Ki = D̂ ω³.
  const plant::Vector4d d = nominal_inertia();
  const double w = config.pid.bandwidth;
  const double T = config.sample_period;
  link::ControllerParameters out;
  for (int j = 0; j < link::kJoints; ++j) {
    out[j].kind = SCARA_CTRL_PID;
    out[j].values = {3.0 * d[j] * w * w, d[j] * w * w * w * T, 3.0 * d[j] * w,
                     config.pid.clamp / T};  // the firmware clamps the sum of E, i.e. ∫E dt / T
  }
  return out;
}

}  // namespace

link::ControllerParameters controller_parameters(const ExperimentConfig& config, const std::string& kind) {
  if (kind == "adaptive") return adaptive_parameters(config);
  if (kind == "pid") return pid_parameters(config);
  throw std::invalid_argument("unknown controller '" + kind + "' (expected adaptive or pid)");
}

}  // namespace c30::lab
