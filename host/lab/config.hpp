// An experiment's settings: read from TOML (host/experiments/*.toml), with
// command-line overrides `section.key=value`, validated, and written back out
// resolved (every value, defaults included) into the run folder.
// docs/experiments.md §"Experiment files" lists every key.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace c30::lab {

enum class ControllerKind { kAdaptive, kAdaptiveCentral, kPid };
const char* controller_kind_name(ControllerKind k);

struct AdaptiveSettings {
  std::string preset = "rec2";        // rec2 | han1996_literal
  std::string form = "decentral";     // decentral | central
  std::vector<std::string> freeze;    // laws whose adaptation is off (P kept at P(0)): p v c b a f
};

struct PidSettings {
  double bandwidth = 20.0;  // ω_c [rad/s]: triple pole at −ω_c on the nominal inertia (controls.md §1.5.1)
  double clamp = 0.0;       // |∫E dt| limit [rad·s; m·s]; 0 = none
};

struct ExperimentConfig {
  // [experiment]
  std::string name = "scara_adaptive_5kg";
  std::string trajectory = "A";       // A | B | C | D (controls.md §1.4)
  double duration = 3.0;              // [s]
  std::vector<std::string> controllers{"adaptive"};  // adaptive | pid; several = overlaid runs
  // [plant]
  double payload = 5.0;               // [kg], unknown to the controller
  double link_scale = 1.0;            // true link masses/inertias × this (1.05, 1.10: §1.4 T1.6)
  std::string drive = "current";      // current (the paper's ideal drive) | voltage
  // [sensor]
  std::string quantisation = "none";  // none | floor | nearest
  double pulses_per_rev = 8096.0;     // per motor revolution
  std::string velocity = "exact";     // exact | backward_difference
  std::array<double, 4> position_noise{};  // σ [rad; m]
  std::array<double, 4> velocity_noise{};  // σ [rad/s; m/s]
  uint64_t seed = 1;
  // [loop]
  double sample_period = 1e-3;        // [s]
  double substep = 1e-4;              // [s], RK4
  int delay_samples = 1;              // 1: τ(k) applies from sample k+1 (the paper's set-up); 0: at once
  // [dsp]
  std::string link = "emulator";      // emulator | native (host-compiled controller, IEEE float)
  std::string mode = "cycle";         // cycle | functional
  double clkin_hz = 40e6;             // CLKIN; one instruction cycle is 2 CLKIN periods
  std::string firmware;               // empty: the firmware built with c30lab
  double budget_limit = 0.10;         // fraction of the sample period the controller may use
  // [report]
  bool plots = true;
  bool profile = true;                // per-function cycle budget (slower: observes every instruction)
  int chrome_trace_samples = 3;       // samples recorded into the Chrome trace; 0 = none
  bool capture = true;                // mailbox traffic as a CAN log + sidecar (docs/traces.md)
  // [adaptive], [pid]
  AdaptiveSettings adaptive;
  PidSettings pid;

  // Not a setting: "section.key" -> where its value came from ("exp.toml:3:11",
  // "--set plant.payload=60"), so validate() names that place; keys left at
  // their defaults are absent. Not written by to_toml().
  std::map<std::string, std::string> origins;
};

// Parses TOML text (`origin` names it in errors); throws std::runtime_error
// "origin:line:column: message" for syntax errors, unknown keys and bad values.
ExperimentConfig parse_config(const std::string& text, const std::string& origin);
ExperimentConfig load_config(const std::string& path);
// Applies "section.key=value" (value in TOML syntax; a bare word is a string).
// Checks the key and the value's type; call validate() after the last one.
void apply_override(ExperimentConfig& config, const std::string& assignment);
// Throws std::runtime_error naming the key if a value is out of range, after
// the place the value came from (config.origins), else "invalid experiment".
void validate(const ExperimentConfig& config);
// The samples a run takes: experiment.duration / loop.sample_period rounded to
// the nearest whole number (0.0025 s at 1 ms: 3, at t = 0, 1, 2 ms).
// validate() makes it at least 1.
uint32_t sample_count(const ExperimentConfig& config);
// The most samples a run may have (validate() refuses more): its rows stay in memory.
inline constexpr double kMaxSamples = 3.6e6;
// The whole configuration as TOML, every key present.
std::string to_toml(const ExperimentConfig& config);
// One line saying what this run is: trajectory, payload and link scale, then
// every other setting that differs from the defaults ("preset han1996_literal,
// central form, nearest quantisation at 8096 pulses/rev, ..."): the summary's
// header and the plots' titles, so that variants are told apart.
std::string setup_text(const ExperimentConfig& config);

}  // namespace c30::lab
