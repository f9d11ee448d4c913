#include "host/lab/runner.hpp"

#include <cstdio>
#include <cstdlib>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "coff/coff.hpp"
#include "core/loader.hpp"
#include "host/lab/budget.hpp"
#include "host/link/dsp_link.hpp"
#include "host/link/native_link.hpp"
#include "host/trace/sha256.hpp"

#ifndef C30LAB_FIRMWARE
#define C30LAB_FIRMWARE ""
#endif
#ifndef C30LAB_SOURCE_DIR
#define C30LAB_SOURCE_DIR ""
#endif

namespace c30::lab {

namespace fs = std::filesystem;

std::string default_firmware_path() { return C30LAB_FIRMWARE; }

namespace {

coff::File load_firmware(const std::string& path) {
  if (!fs::exists(path)) {
    throw std::runtime_error(path + ": no such firmware image (build it with `make` or pass --firmware; a relative "
                             "dsp.firmware or --firmware is taken from the current directory)");
  }
  if (fs::is_directory(path)) throw std::runtime_error(path + ": is a directory, not a C30 COFF image");
  coff::ReadResult r = coff::read_file(path);
  if (!r.file)
    throw std::runtime_error(path + (r.error.in_file ? ": not a valid C30 COFF image: " : ": cannot read it: ") +
                             r.error.describe());
  // An object file (not linked) is named here with its path, not later by the machine without it.
  if (const std::string why = core::not_runnable(*r.file); !why.empty()) throw std::runtime_error(path + ": " + why);
  return std::move(*r.file);
}

link::DspLinkConfig dsp_config(const ExperimentConfig& config) {
  link::DspLinkConfig d;
  d.machine.clkin_hz = config.clkin_hz;
  d.machine.mode = config.mode == "functional" ? sim::Mode::kFunctional : sim::Mode::kCycle;
  d.sample_period = config.sample_period;
  return d;
}

std::string firmware_for(const ExperimentConfig& config, const std::string& override_path) {
  if (!override_path.empty()) return override_path;
  if (!config.firmware.empty()) return config.firmware;
  return default_firmware_path();
}

void write_file(const fs::path& path, const std::function<void(std::ostream&)>& body) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error(path.string() + ": cannot write");
  body(out);
  if (!out) throw std::runtime_error(path.string() + ": write failed");
}

class ProgressBar {
 public:
  ProgressBar(bool on, std::string label) : on_(on), label_(std::move(label)) {}
  void operator()(double f) {
    if (!on_) return;
    const int pct = static_cast<int>(f * 100.0 + 0.5);
    if (pct == last_) return;
    last_ = pct;
    const int width = 30, filled = pct * width / 100;
    std::fprintf(stderr, "\r  %-10s [%s%s] %3d%%", label_.c_str(), std::string(static_cast<size_t>(filled), '#').c_str(),
                 std::string(static_cast<size_t>(width - filled), '.').c_str(), pct);
    if (pct == 100) std::fputc('\n', stderr);
    std::fflush(stderr);
  }

 private:
  bool on_;
  std::string label_;
  int last_ = -1;
};

std::string python_for(const RunnerOptions& options) {
  if (!options.python.empty()) return options.python;
  const fs::path venv = fs::path(C30LAB_SOURCE_DIR) / ".venv" / "bin" / "python";
  if (std::string(C30LAB_SOURCE_DIR).size() && fs::exists(venv)) return venv.string();
  return "python3";
}

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

RunResult run_controller(const ExperimentConfig& config, const std::string& controller,
                         const std::string& firmware_path, const Progress& progress) {
  if (config.link == "native") {
    link::NativeLink native;
    return run_experiment(config, controller, native, progress);
  }
  const coff::File firmware = load_firmware(firmware_for(config, firmware_path));
  link::DspLink dsp(firmware, dsp_config(config));
  return run_experiment(config, controller, dsp, progress);
}

namespace {

// What an earlier run left in the folder this one wrote: every file that is
// not one of this run's (plots/ counts as written whole when the plots ran),
// outside the stale controller folders, which are reported on their own.
std::vector<std::string> files_not_written(const fs::path& root, const ExperimentOutcome& outcome) {
  const bool plots_written = std::find(outcome.files.begin(), outcome.files.end(), "plots/") != outcome.files.end();
  std::vector<std::string> stale;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (!entry.is_regular_file()) continue;
    const std::string rel = fs::relative(entry.path(), root).generic_string();
    const std::string top = rel.substr(0, rel.find('/'));
    if (std::find(outcome.files.begin(), outcome.files.end(), rel) != outcome.files.end()) continue;
    if (std::find(outcome.stale_folders.begin(), outcome.stale_folders.end(), top) != outcome.stale_folders.end()) continue;
    if (top == "plots" && plots_written) continue;
    stale.push_back(rel);
  }
  std::sort(stale.begin(), stale.end());
  return stale;
}

}  // namespace

ExperimentOutcome run_experiment_to_folder(const ExperimentConfig& config, const RunnerOptions& options) {
  ExperimentOutcome outcome;
  const fs::path root(options.out_dir);
  if (root.empty()) throw std::runtime_error("the output folder (-o) is empty");
  if (fs::exists(root) && !fs::is_directory(root)) {
    throw std::runtime_error(root.string() + ": is a file, not a folder for the run (-o names the run's folder)");
  }
  std::error_code made;
  fs::create_directories(root, made);
  if (made) throw std::runtime_error(root.string() + ": cannot create the run folder: " + made.message());
  for (const auto& entry : fs::directory_iterator(root)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_directory() && fs::exists(entry.path() / "summary.json") &&
        std::find(config.controllers.begin(), config.controllers.end(), name) == config.controllers.end()) {
      outcome.stale_folders.push_back(name);
    }
  }
  std::sort(outcome.stale_folders.begin(), outcome.stale_folders.end());
  std::optional<coff::File> firmware;
  std::string firmware_note;
  if (config.link == "emulator") {
    const std::string path = firmware_for(config, options.firmware);
    firmware = load_firmware(path);
    // A comment, so the file still reproduces the run with the firmware of the
    // tree it is run in; the image's hash says which one this run used.
    firmware_note = "# firmware used: " + path + " (sha256 " + trace::sha256_file(path) + ")\n";
  }
  // A relative dsp.firmware is taken from the current directory: the file
  // names it absolutely, so that it reproduces the run from anywhere.
  ExperimentConfig resolved = config;
  if (!resolved.firmware.empty()) resolved.firmware = fs::absolute(resolved.firmware).lexically_normal().string();
  write_file(root / "config.toml", [&](std::ostream& o) { o << firmware_note << to_toml(resolved); });
  outcome.files.push_back("config.toml");

  nlohmann::json all = nlohmann::json::object();
  all["experiment"] = config.name;
  all["setup"] = setup_text(config);  // what the plots' titles say
  all["runs"] = nlohmann::json::array();
  std::ostringstream tables;
  for (const std::string& controller : config.controllers) {
    const fs::path dir = root / controller;
    fs::create_directories(dir);
    ProgressBar bar(options.progress, controller);
    ControllerRun run;
    std::unique_ptr<BudgetRecorder> budget;
    if (firmware) {
      // The capture: every mailbox message with its exact cycle (docs/traces.md).
      std::unique_ptr<trace::TraceWriter> capture;
      if (config.capture) {
        capture = std::make_unique<trace::TraceWriter>(
            dir / "mailbox.log",
            trace::info_for(dsp_config(config).machine, firmware_for(config, options.firmware), to_toml(config)));
      }
      link::DspLink dsp(*firmware, dsp_config(config), capture.get());
      if (config.profile) budget = std::make_unique<BudgetRecorder>(*firmware, dsp, config.chrome_trace_samples);
      // configure() runs inside run_experiment; the budget starts with sample 0.
      struct StartOnFirstPost : link::ControllerLink {
        link::DspLink& inner;
        BudgetRecorder* budget;
        explicit StartOnFirstPost(link::DspLink& d, BudgetRecorder* b) : inner(d), budget(b) {}
        void configure(const link::ControllerParameters& p) override {
          inner.configure(p);
          if (budget) budget->start_sampling();
        }
        link::SampleReply exchange(const link::SampleInput& in) override { return inner.exchange(in); }
        std::string name() const override { return inner.name(); }
      } wrapped(dsp, budget.get());
      run.result = run_experiment(config, controller, wrapped, std::ref(bar));
      run.result.cycles_per_sample = dsp.cycles_per_sample();
      run.result.late_replies = dsp.late_replies();
      if (capture) {
        dsp.drain();
        capture->set_end_cycle(dsp.machine().cycle());
        capture->close();
        outcome.files.insert(outcome.files.end(), {controller + "/mailbox.log", controller + "/mailbox.json"});
      }
      run.summary = summarise(config, run.result);
      if (budget) {
        const auto n = static_cast<uint32_t>(run.result.rows.size());
        write_file(dir / "budget.txt", [&](std::ostream& o) { budget->write_table(o, n, run.summary.cycles_max, run.summary.deadline_misses); });
        write_file(dir / "budget.json",
                   [&](std::ostream& o) { o << budget->to_json(n, run.summary.cycles_max).dump(2) << "\n"; });
        write_file(dir / "stacks.folded", [&](std::ostream& o) { budget->write_folded(o); });
        outcome.files.insert(outcome.files.end(), {controller + "/budget.txt", controller + "/budget.json",
                                                   controller + "/stacks.folded"});
        if (config.chrome_trace_samples > 0) {
          write_file(dir / "trace.json", [&](std::ostream& o) { budget->write_chrome_trace(o, controller + " firmware (emulated C30)"); });
          outcome.files.push_back(controller + "/trace.json");
        }
        budget.reset();
      }
    } else {
      // No DSP, no mailbox: nothing to capture or profile.
      if (options.log && (config.capture || config.profile) && controller == config.controllers.front())
        *options.log << "(dsp.link = native: no mailbox capture and no cycle budget)\n";
      link::NativeLink native;
      run.result = run_experiment(config, controller, native, std::ref(bar));
      run.summary = summarise(config, run.result);
    }
    write_file(dir / "samples.csv", [&](std::ostream& o) { write_samples_csv(o, run.result); });
    write_file(dir / "incidents.csv", [&](std::ostream& o) { write_incidents(o, run.result); });
    const nlohmann::json js = to_json(run.summary);
    write_file(dir / "summary.json", [&](std::ostream& o) { o << js.dump(2) << "\n"; });
    std::ostringstream table;
    write_table(table, run.summary, config);
    if (firmware && config.profile) {
      std::ifstream b(dir / "budget.txt");
      table << b.rdbuf();
    }
    write_file(dir / "summary.txt", [&](std::ostream& o) { o << table.str(); });
    outcome.files.insert(outcome.files.end(), {controller + "/samples.csv", controller + "/incidents.csv",
                                               controller + "/summary.json", controller + "/summary.txt"});
    tables << table.str() << "\n";
    all["runs"].push_back(js);
    outcome.runs.push_back(std::move(run));
  }
  write_file(root / "summary.json", [&](std::ostream& o) { o << all.dump(2) << "\n"; });
  write_file(root / "summary.txt", [&](std::ostream& o) { o << tables.str(); });
  outcome.files.insert(outcome.files.end(), {"summary.json", "summary.txt"});
  if (options.log) *options.log << tables.str();

  if (config.plots) {
    const std::string py = python_for(options);
    const std::string pythonpath = (fs::path(C30LAB_SOURCE_DIR) / "host" / "python").string();
    const std::string cmd = "PYTHONPATH=" + shell_quote(pythonpath) + " " + shell_quote(py) + " -m c30lab.plots " +
                            shell_quote(root.string()) + " 2>&1";
    std::string text;
    if (FILE* p = popen(cmd.c_str(), "r")) {
      char buf[512];
      while (fgets(buf, sizeof buf, p)) text += buf;
      const int rc = pclose(p);
      outcome.plots_ok = rc == 0;
    } else {
      outcome.plots_ok = false;
    }
    if (!outcome.plots_ok) outcome.plot_error = "plots failed (" + cmd + "):\n" + text;
    else outcome.files.push_back("plots/");
  }
  outcome.stale_files = files_not_written(root, outcome);
  return outcome;
}

}  // namespace c30::lab
