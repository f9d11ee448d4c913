// Controller parameters as the firmware loads them: the named presets of
// controls.md §1.3.4/§1.3.5 (adaptive) and §1.5.1 (PID), scaled to the
// nominal arm the controller designer knows (never the true plant).
#pragma once

#include <string>

#include "host/lab/config.hpp"
#include "host/link/controller_link.hpp"
#include "host/plant/scara.hpp"

namespace c30::lab {

// D̂: the diagonal of M(q2 = 90°) of the nominal arm without payload, rotor
// inertia included (controls.md §1.3.5): (3.3387, 0.7193, 4.3532, 0.0143).
plant::Vector4d nominal_inertia();

// Per-law tables of an adaptive preset before scaling (laws p v c b a f).
struct AdaptivePreset {
  double w1[6], w2[6];  // weights of E and E' in r_x
  double k1[6], k2[6];  // proportional and integral gains (per unit D̂ if scaled)
  double P0[6];         // P_x(0), per unit D̂ (law f: see P0_f)
  plant::Vector4d P0_f; // P_f(0) per joint, absolute [N·m; N]
  bool scaled;          // true: k1, k2, P0 (p..a) are multiplied by D̂_j
};
// "rec2" or "han1996_literal"; throws std::invalid_argument otherwise.
AdaptivePreset adaptive_preset(const std::string& name);

// The four joints' parameter blocks for `kind` ("adaptive" or "pid") under `config`.
link::ControllerParameters controller_parameters(const ExperimentConfig& config, const std::string& kind);

}  // namespace c30::lab
