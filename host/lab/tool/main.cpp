// c30lab: runs SCARA DSP-in-the-loop experiments (docs/experiments.md).
//   c30lab run EXPERIMENT.toml [--set section.key=value]... [--out DIR]
//   c30lab budget EXPERIMENT.toml   (cycle budget of the firmware, per function; runs/<name>-budget/)
//   c30lab params EXPERIMENT.toml   (the parameter blocks the firmware is sent)
#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <string>
#include <vector>
#include <unistd.h>

#include "host/lab/config.hpp"
#include "host/lab/gains.hpp"
#include "host/lab/runner.hpp"

namespace {

using namespace c30::lab;

// `given` false: no experiment file on the command line, the defaults (an
// empty name given as "" is an error, not the defaults).
ExperimentConfig resolve(bool given, const std::string& path, const std::vector<std::string>& sets) {
  ExperimentConfig config = given ? load_config(path) : ExperimentConfig{};
  for (const std::string& s : sets) apply_override(config, s);
  validate(config);
  return config;
}

// One line per folder: a file left by an earlier run in a folder this run
// wrote would otherwise pass for this run's (plots/ after --no-plots, say).
void warn_stale_files(const std::string& out_dir, const std::vector<std::string>& stale) {
  std::map<std::string, std::vector<std::string>> by_folder;
  for (const std::string& rel : stale) {
    const size_t slash = rel.rfind('/');
    by_folder[slash == std::string::npos ? "" : rel.substr(0, slash + 1)].push_back(rel.substr(slash + 1));
  }
  for (const auto& [folder, names] : by_folder) {
    if (names.size() == 1) {
      std::fprintf(stderr, "c30lab: warning: %s/%s%s is from an earlier run, not this one (left as it was)\n",
                   out_dir.c_str(), folder.c_str(), names[0].c_str());
      continue;
    }
    std::string list;
    for (size_t i = 0; i < names.size() && i < 4; ++i) list += (i ? ", " : "") + names[i];
    if (names.size() > 4) list += ", ...";
    std::fprintf(stderr, "c30lab: warning: %s/%s holds %zu files from an earlier run, not this one: %s (left as they were)\n",
                 out_dir.c_str(), folder.c_str(), names.size(), list.c_str());
  }
}

// What `run` and `budget` say after a run: folders and files left from an
// earlier one, and every outcome that fails the run (exit 1). True if none did.
bool report_outcome(const ExperimentConfig& config, const std::string& out_dir, const ExperimentOutcome& outcome) {
  for (const std::string& stale : outcome.stale_folders) {
    std::fprintf(stderr, "c30lab: warning: %s/%s/ is from an earlier run, not this one (left as it was)\n",
                 out_dir.c_str(), stale.c_str());
  }
  warn_stale_files(out_dir, outcome.stale_files);
  bool ok = true;
  for (const ControllerRun& r : outcome.runs) {
    const char* who = r.summary.controller.c_str();
    if (!r.summary.dsp_stopped.empty())
      std::fprintf(stderr, "c30lab: error: %s: %s, after %u samples (incidents.csv)\n", who, r.summary.dsp_stopped.c_str(),
                   r.summary.samples);
    if (r.summary.diverged)
      std::fprintf(stderr, "c30lab: error: %s: the plant diverged after %u samples (incidents.csv)\n", who, r.summary.samples);
    if (r.summary.deadline_misses)
      std::fprintf(stderr, "c30lab: error: %s: %u deadline misses, the first at %.6f s (incidents.csv)\n", who,
                   r.summary.deadline_misses, r.summary.first_miss_t);
    if (r.summary.overruns)
      std::fprintf(stderr, "c30lab: error: %s: %u mailbox overruns (incidents.csv)\n", who, r.summary.overruns);
    if (r.summary.unexpected_replies)
      std::fprintf(stderr, "c30lab: error: %s: %llu unexpected replies from the firmware (incidents.csv)\n", who,
                   static_cast<unsigned long long>(r.summary.unexpected_replies));
    if (r.summary.bus_warnings)  // a warning, as c30run's default --on-unmapped warn
      std::fprintf(stderr, "c30lab: warning: %s: the firmware used %llu unmapped or reserved addresses (incidents.csv)\n",
                   who, static_cast<unsigned long long>(r.summary.bus_warnings));
    ok = ok && r.summary.dsp_stopped.empty() && !r.summary.diverged && r.summary.deadline_misses == 0 && r.summary.overruns == 0 &&
         r.summary.unexpected_replies == 0;
    if (r.summary.cycles_per_sample && r.summary.budget_used_max > config.budget_limit) {
      std::fprintf(stderr, "c30lab: error: %s used %.2f %% of the sample period in its slowest sample (limit %.4g %%, "
                   "dsp.budget_limit)\n", who, 100 * r.summary.budget_used_max, 100 * config.budget_limit);
      ok = false;
    }
  }
  return ok;
}

bool is_subcommand(CLI::App& app, const std::string& name) {
  try {
    app.get_subcommand(name);
    return true;
  } catch (const CLI::OptionNotFound&) {
    return false;
  }
}

// Usage errors exit 2 with "c30lab: error:", as the other tools do (CLI11's
// own codes are 106, 109, ...); CLI11 calls an unknown subcommand "required".
int parse_command_line(CLI::App& app, int argc, char** argv) {
  const char* subcommands = "run, budget or params";
  if (argc < 2) {
    std::fprintf(stderr, "c30lab: error: a subcommand is required: %s (see c30lab --help)\n", subcommands);
    return 2;
  }
  const std::string first = argv[1];
  const bool help = first == "-h" || first == "--help";
  if (!help && !is_subcommand(app, first)) {
    // The only option before the subcommand is --help.
    std::fprintf(stderr, "c30lab: error: unknown %s '%s' (expected a subcommand: %s; see c30lab --help)\n",
                 first[0] == '-' ? "option" : "subcommand", first.c_str(), subcommands);
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    std::fprintf(stderr, "c30lab: error: %s (see c30lab %s--help)\n", e.what(),
                 help ? "" : (first + " ").c_str());
    return 2;
  }
  return -1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"c30lab: the SCARA robot DSP-in-the-loop lab on an emulated TMS320C30 (docs/experiments.md)"};
  app.footer("Exit status: 0 clean run; 1 a deadline miss, mailbox overrun, unexpected reply, divergence, a controller over "
             "dsp.budget_limit, or failed plots (each said on stderr); 2 bad usage or bad input (experiment file, --set, firmware).");
  app.require_subcommand(1);
  std::string config_path, out_dir, firmware, python;
  std::vector<std::string> sets;
  bool quiet = false, no_plots = false, no_capture = false;

  auto add_common = [&](CLI::App* sub) {
    sub->add_option("experiment", config_path, "experiment file (TOML, e.g. host/experiments/scara_adaptive_5kg.toml); "
                                               "omitted: the defaults (adaptive, 5 kg, trajectory A)");
    sub->add_option("--set", sets, "override a setting: section.key=value (e.g. plant.payload=10, "
                                   "experiment.controllers=[\"adaptive\",\"pid\"])")
        ->allow_extra_args(false);
  };
  // --firmware is dsp.firmware (given after every --set, it wins), so the
  // resolved config.toml names the image the run used.
  auto add_firmware = [&](CLI::App* sub) {
    sub->add_option("--firmware", firmware, "DSP firmware image, as --set dsp.firmware=PATH (default: the one c30lab builds)");
  };
  CLI::App* run = app.add_subcommand("run", "run an experiment and write its run folder");
  add_common(run);
  add_firmware(run);
  run->add_option("-o,--out", out_dir, "run folder (default runs/<experiment name>)");
  run->add_option("--python", python, "Python for the plots (default: the project's .venv)");
  run->add_flag("--no-plots", no_plots, "skip the PNG plots");
  run->add_flag("--no-capture", no_capture, "do not record the mailbox traffic (mailbox.log, docs/traces.md)");
  run->add_flag("-q,--quiet", quiet, "no progress bar and no summary table");
  CLI::App* budget = app.add_subcommand("budget", "run an experiment with the profiler, write its run folder "
                                                "(runs/<experiment name>-budget) and print the DSP cycle budget");
  add_common(budget);
  add_firmware(budget);
  budget->add_option("-o,--out", out_dir, "run folder (default runs/<experiment name>-budget)");
  budget->add_flag("--no-capture", no_capture, "do not record the mailbox traffic (mailbox.log, docs/traces.md)");
  budget->add_flag("-q,--quiet", quiet, "no progress bar (the budget tables are still printed)");
  budget->footer("Exit status: 0 clean run; 1 a deadline miss, mailbox overrun, unexpected reply, divergence or a "
                 "controller over dsp.budget_limit (each said on stderr); 2 bad usage or bad input (experiment file, --set, "
                 "firmware).");
  CLI::App* params = app.add_subcommand("params", "print the controller parameter blocks sent to the firmware");
  add_common(params);
  params->footer("Exit status: 0 printed; 2 bad usage or bad input (experiment file, --set).");
  if (const int status = parse_command_line(app, argc, argv); status >= 0) return status;

  try {
    CLI::App* sub = params->parsed() ? params : budget->parsed() ? budget : run;
    ExperimentConfig config = resolve(sub->get_option("experiment")->count() > 0, config_path, sets);
    if (params->parsed()) {
      // The blocks as the firmware receives them (scara_protocol.h), labelled.
      for (const std::string& controller : config.controllers) {
        const auto blocks = controller_parameters(config, controller);
        std::printf("%s:\n", controller.c_str());
        for (int j = 0; j < 4; ++j) {
          const auto& v = blocks[j].values;
          std::printf("  joint %d kind %u (%s)\n", j + 1, blocks[j].kind,
                      blocks[j].kind == SCARA_CTRL_PID ? "PID" : blocks[j].kind == SCARA_CTRL_ADAPTIVE ? "adaptive" : "adaptive, central");
          if (blocks[j].kind == SCARA_CTRL_PID) {
            std::printf("    Kp %.6g  Ki*T %.6g  Kd %.6g  clamp %.6g\n", v[0], v[1], v[2], v[3]);
            continue;
          }
          const char* rows[] = {"w1 ", "w2 ", "k1 ", "k2T", "P0 "};
          for (int r = 0; r < 5; ++r) {
            std::printf("    %s (p v c b a f):", rows[r]);
            for (int x = 0; x < 6; ++x) std::printf(" %11.6g", v[static_cast<size_t>(6 * r + x)]);
            std::printf("\n");
          }
        }
      }
      return 0;
    }
    if (!firmware.empty()) config.firmware = firmware;  // recorded in config.toml
    RunnerOptions options;
    options.python = python;
    if (sub->get_option("-o")->count() > 0 && out_dir.empty()) throw std::runtime_error("-o: an empty folder name");
    if (budget->parsed()) {
      config.profile = true;
      config.plots = false;
      if (config.link != "emulator") throw std::runtime_error("budget needs dsp.link = emulator");
      options.out_dir = out_dir.empty() ? "runs/" + config.name + "-budget" : out_dir;
      if (no_capture) config.capture = false;
      options.progress = !quiet && isatty(2);
      const ExperimentOutcome outcome = run_experiment_to_folder(config, options);
      for (const std::string& controller : config.controllers) {
        std::ifstream b(std::filesystem::path(options.out_dir) / controller / "budget.txt");
        std::cout << controller << ":\n" << b.rdbuf() << "\n";
      }
      std::cout << (config.chrome_trace_samples > 0 ? "Chrome/Perfetto trace and folded stacks: " + options.out_dir +
                                                          "/<controller>/trace.json, stacks.folded\n"
                                                    : "Folded stacks: " + options.out_dir +
                                                          "/<controller>/stacks.folded (no trace.json: "
                                                          "report.chrome_trace_samples = 0)\n");
      // A budget of a run that missed deadlines or overran counts only the samples computed: it fails as `run` does.
      return report_outcome(config, options.out_dir, outcome) ? 0 : 1;
    }
    if (no_plots) config.plots = false;
    if (no_capture) config.capture = false;
    options.out_dir = out_dir.empty() ? "runs/" + config.name : out_dir;
    options.progress = !quiet && isatty(2);
    if (!quiet) options.log = &std::cout;
    const ExperimentOutcome outcome = run_experiment_to_folder(config, options);
    const bool ok = report_outcome(config, options.out_dir, outcome);
    if (!outcome.plots_ok) std::fprintf(stderr, "c30lab: error: %s\n", outcome.plot_error.c_str());
    std::cout << "run folder: " << options.out_dir << "/ (summary.txt, summary.json, <controller>/samples.csv"
              << (config.plots && outcome.plots_ok ? ", plots/*.png" : "") << ")\n";
    return ok && outcome.plots_ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "c30lab: error: %s\n", e.what());
    return 2;
  }
}
