#include "host/lab/config.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <map>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#define TOML_EXCEPTIONS 1
#include <toml++/toml.h>

namespace c30::lab {

const char* controller_kind_name(ControllerKind k) {
  switch (k) {
    case ControllerKind::kAdaptive: return "adaptive";
    case ControllerKind::kAdaptiveCentral: return "adaptive_central";
    case ControllerKind::kPid: return "pid";
  }
  return "?";
}

namespace {

// An override's text is internal ("[plant]\npayload = ..."): its errors name
// the override ("--set plant.payload=abc: ..."), not a line in that text.
bool is_override(const std::string& origin) { return origin.rfind("--set ", 0) == 0; }

[[noreturn]] void fail_at(const toml::source_region& s, const std::string& origin, const std::string& message) {
  if (is_override(origin)) throw std::runtime_error(origin + ": " + message);
  throw std::runtime_error(origin + ":" + std::to_string(s.begin.line) + ":" + std::to_string(s.begin.column) + ": " +
                           message);
}

[[noreturn]] void fail(const toml::node& n, const std::string& origin, const std::string& message) {
  fail_at(n.source(), origin, message);
}

// Reads one table's keys into fields; every key must be known.
class TableReader {
 public:
  // `where` collects "section.key" -> "origin:line:col" of every value read
  // (for range errors found later); with `positions` false (a --set override)
  // errors name the override instead of a line in its internal text.
  TableReader(const toml::table& root, const char* name, const std::string& origin,
              std::map<std::string, std::string>& where, bool positions)
      : origin_(origin), name_(name), where_(where), positions_(positions) {
    if (const toml::node* n = root.get(name)) {
      if (!n->is_table()) fail(*n, origin, std::string("[") + name + "] must be a table");
      table_ = n->as_table();
    }
  }
  ~TableReader() noexcept(false) {
    if (!table_ || std::uncaught_exceptions()) return;
    for (const auto& [key, node] : *table_) {
      if (!used_.count(std::string(key.str())))
        fail_at(key.source(), origin_, "unknown key '" + std::string(key.str()) + "' in [" + name_ + "]");
    }
  }
  // TOML's inf and nan are numbers, but no key means anything by them (a noise
  // of inf passed the ">= 0" check and made every sample NaN).
  void number(const char* key, double& out) {
    if (const toml::node* n = get(key)) {
      auto v = n->value<double>();
      if (!v || !n->is_number()) fail(*n, origin_, key_name(key) + " must be a number" + string_hint(*n));
      if (!std::isfinite(*v)) fail(*n, origin_, key_name(key) + " must be a finite number, not inf or nan");
      out = *v;
    }
  }
  void integer(const char* key, int& out) {
    if (const toml::node* n = get(key)) {
      auto v = n->value<int64_t>();
      if (!v || !n->is_integer()) fail(*n, origin_, key_name(key) + " must be an integer");
      // Cast unchecked, 4294967296 became 0 and passed delay_samples' "0 or 1".
      if (*v < INT32_MIN || *v > INT32_MAX) fail(*n, origin_, key_name(key) + " is out of range (" + std::to_string(*v) + ")");
      out = static_cast<int>(*v);
    }
  }
  void unsigned_integer(const char* key, uint64_t& out) {
    if (const toml::node* n = get(key)) {
      auto v = n->value<int64_t>();
      if (!v || !n->is_integer() || *v < 0) fail(*n, origin_, key_name(key) + " must be a non-negative integer");
      out = static_cast<uint64_t>(*v);
    }
  }
  void boolean(const char* key, bool& out) {
    if (const toml::node* n = get(key)) {
      if (auto v = n->value<bool>(); v && n->is_boolean()) out = *v;
      else fail(*n, origin_, key_name(key) + " must be true or false");
    }
  }
  void string(const char* key, std::string& out, std::initializer_list<const char*> allowed = {}) {
    if (const toml::node* n = get(key)) {
      auto v = n->value<std::string>();
      if (!v || !n->is_string()) fail(*n, origin_, key_name(key) + " must be a string" + quote_hint(*n, key));
      check_allowed(*n, key, *v, allowed);
      out = *v;
    }
  }
  void strings(const char* key, std::vector<std::string>& out, std::initializer_list<const char*> allowed) {
    if (const toml::node* n = get(key)) {
      const toml::array* a = n->as_array();
      if (!a) fail(*n, origin_, key_name(key) + " must be an array of strings");
      out.clear();
      for (const toml::node& e : *a) {
        auto v = e.value<std::string>();
        if (!v || !e.is_string()) fail(e, origin_, key_name(key) + " must be an array of strings");
        check_allowed(e, key, *v, allowed);
        out.push_back(*v);
      }
    }
  }
  void numbers4(const char* key, std::array<double, 4>& out) {
    if (const toml::node* n = get(key)) {
      const toml::array* a = n->as_array();
      if (!a || a->size() != 4) fail(*n, origin_, key_name(key) + " must be an array of 4 numbers (joints 1-4)");
      for (size_t i = 0; i < 4; ++i) {
        auto v = (*a)[i].value<double>();
        if (!v || !(*a)[i].is_number()) fail((*a)[i], origin_, key_name(key) + " must be an array of 4 numbers (joints 1-4)");
        if (!std::isfinite(*v)) fail((*a)[i], origin_, key_name(key) + " must hold finite numbers, not inf or nan");
        out[i] = *v;
      }
    }
  }

 private:
  const toml::node* get(const char* key) {
    used_.insert(key);
    const toml::node* n = table_ ? table_->get(key) : nullptr;
    if (n) {
      const auto& src = n->source();
      where_[key_name(key)] = positions_ ? origin_ + ":" + std::to_string(src.begin.line) + ":" +
                                               std::to_string(src.begin.column)
                                         : origin_;
    }
    return n;
  }
  std::string key_name(const char* key) const { return name_ + "." + key; }
  // A --set value that reads as a TOML number or boolean is one; a string key
  // given one says how to make it a string.
  std::string quote_hint(const toml::node& n, const char* key) const {
    if (positions_ || !(n.is_number() || n.is_boolean())) return "";
    return " (a number or true/false after --set is TOML; quote it for a string: --set '" + key_name(key) +
           "=\"...\"')";
  }
  // A number key given a word: say which number forms a --set takes.
  std::string string_hint(const toml::node& n) const {
    if (positions_ || !n.is_string()) return "";
    return " (TOML: 10, -2.5, 1e-3, 1_000, 0x10, 0o17, 0b101)";
  }
  void check_allowed(const toml::node& n, const char* key, const std::string& v,
                     std::initializer_list<const char*> allowed) {
    if (allowed.size() == 0) return;
    std::string list;
    for (const char* a : allowed) {
      if (v == a) return;
      list += std::string(list.empty() ? "" : ", ") + a;
    }
    fail(n, origin_, key_name(key) + " = \"" + v + "\": expected one of " + list);
  }

  std::string origin_;
  std::string name_;
  std::map<std::string, std::string>& where_;
  bool positions_;
  const toml::table* table_ = nullptr;
  std::set<std::string> used_;
};

void read(const toml::table& root, const std::string& origin, ExperimentConfig& c,
          std::map<std::string, std::string>& where, bool positions) {
  static const std::set<std::string> kSections{"experiment", "plant", "sensor", "loop", "dsp", "report", "adaptive", "pid"};
  for (const auto& [key, node] : root)
    if (!kSections.count(std::string(key.str())))
      fail_at(key.source(), origin, "unknown section or key '" + std::string(key.str()) +
                             "' (expected [experiment], [plant], [sensor], [loop], [dsp], [report], [adaptive] or [pid])");
  {
    TableReader t(root, "experiment", origin, where, positions);
    t.string("name", c.name);
    t.string("trajectory", c.trajectory, {"A", "B", "C", "D"});
    t.number("duration", c.duration);
    t.strings("controllers", c.controllers, {"adaptive", "pid"});
  }
  {
    TableReader t(root, "plant", origin, where, positions);
    t.number("payload", c.payload);
    t.number("link_scale", c.link_scale);
    t.string("drive", c.drive, {"current", "voltage"});
  }
  {
    TableReader t(root, "sensor", origin, where, positions);
    t.string("quantisation", c.quantisation, {"none", "floor", "nearest"});
    t.number("pulses_per_rev", c.pulses_per_rev);
    t.string("velocity", c.velocity, {"exact", "backward_difference"});
    t.numbers4("position_noise", c.position_noise);
    t.numbers4("velocity_noise", c.velocity_noise);
    t.unsigned_integer("seed", c.seed);
  }
  {
    TableReader t(root, "loop", origin, where, positions);
    t.number("sample_period", c.sample_period);
    t.number("substep", c.substep);
    t.integer("delay_samples", c.delay_samples);
  }
  {
    TableReader t(root, "dsp", origin, where, positions);
    t.string("link", c.link, {"emulator", "native"});
    t.string("mode", c.mode, {"cycle", "functional"});
    t.number("clkin_hz", c.clkin_hz);
    t.string("firmware", c.firmware);
    t.number("budget_limit", c.budget_limit);
  }
  {
    TableReader t(root, "report", origin, where, positions);
    t.boolean("plots", c.plots);
    t.boolean("profile", c.profile);
    t.integer("chrome_trace_samples", c.chrome_trace_samples);
    t.boolean("capture", c.capture);
  }
  {
    TableReader t(root, "adaptive", origin, where, positions);
    t.string("preset", c.adaptive.preset, {"rec2", "han1996_literal"});
    t.string("form", c.adaptive.form, {"decentral", "central"});
    t.strings("freeze", c.adaptive.freeze, {"p", "v", "c", "b", "a", "f"});
  }
  {
    TableReader t(root, "pid", origin, where, positions);
    t.number("bandwidth", c.pid.bandwidth);
    t.number("clamp", c.pid.clamp);
  }
}

toml::table parse_table(const std::string& text, const std::string& origin) {
  try {
    return toml::parse(text, origin);
  } catch (const toml::parse_error& e) {
    fail_at(e.source(), origin, std::string(e.description()));
  }
}

// The shortest text that reads back as v (8096.7, not 8096.6999999999998).
std::string number_text(double v) {
  char text[32];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, v);
    if (std::strtod(text, nullptr) == v) break;
  }
  return text;
}

// Checks every range; an error names the value's place when it is known.
void check_ranges(const ExperimentConfig& c) {
  const std::map<std::string, std::string>& where = c.origins;
  auto need = [&](bool ok, const std::string& key, const std::string& requirement) {
    if (ok) return;
    const auto it = where.find(key);
    throw std::runtime_error((it != where.end() ? it->second + ": " : std::string("invalid experiment: ")) + key +
                             " " + requirement);
  };
  // The name is the default run folder runs/<name>: one folder inside runs/.
  need(!c.name.empty(), "experiment.name", "must not be empty (it names the run folder runs/<name>)");
  need(c.name.find_first_of("/\\") == std::string::npos && c.name != "." && c.name != "..", "experiment.name",
       "= \"" + c.name + "\": must be one folder name inside runs/ (no '/' or '\\', not '.' or '..')");
  need(c.duration > 0 && c.duration <= 3600, "experiment.duration", "must be in (0, 3600] s");
  need(!c.controllers.empty(), "experiment.controllers", "must name at least one controller");
  for (size_t i = 0; i < c.controllers.size(); ++i) {
    for (size_t k = 0; k < i; ++k) {  // each controller writes its own folder of the run
      need(c.controllers[k] != c.controllers[i], "experiment.controllers", "names '" + c.controllers[i] + "' twice");
    }
  }
  const auto& laws = c.adaptive.freeze;
  for (size_t i = 0; i < laws.size(); ++i) {
    for (size_t k = 0; k < i; ++k) {  // a law named twice is a typo for another one, as with controllers
      need(laws[k] != laws[i], "adaptive.freeze", "names '" + laws[i] + "' twice");
    }
  }
  need(c.payload >= 0 && c.payload <= 50, "plant.payload", "must be in [0, 50] kg");
  need(c.link_scale >= 0.5 && c.link_scale <= 2.0, "plant.link_scale", "must be in [0.5, 2]");
  // A count of encoder lines: whole, and at most 1e9 (beyond any encoder, even
  // interpolated), where 1e20 would quantise to nothing and 1.5 means nothing.
  need(c.pulses_per_rev >= 1 && c.pulses_per_rev <= 1e9 && c.pulses_per_rev == std::floor(c.pulses_per_rev),
       "sensor.pulses_per_rev", "must be a whole number from 1 to 1e9 (" + number_text(c.pulses_per_rev) + ")");
  for (int j = 0; j < 4; ++j) {
    need(c.position_noise[j] >= 0, "sensor.position_noise", "must be >= 0");
    need(c.velocity_noise[j] >= 0, "sensor.velocity_noise", "must be >= 0");
  }
  need(c.sample_period >= 1e-5 && c.sample_period <= 0.1, "loop.sample_period", "must be in [10 us, 100 ms]");
  // Name the key the file set (the other may be a default), with both values.
  const bool blame_substep = where.count("loop.substep") || !where.count("loop.sample_period");
  char values[96];
  std::snprintf(values, sizeof values, " (%g s and %g s)", c.substep, c.sample_period);
  // 1 us is 1/100 of the default sub-step and 1/10 of the shortest sample: below it the
  // count of sub-steps a sample would grow without use (and past an int's range).
  need(c.substep >= 1e-6, "loop.substep", "must be at least 1 us (" + number_text(c.substep) + " s)");
  if (blame_substep) {
    need(c.substep <= c.sample_period, "loop.substep", "must be in [1 us, loop.sample_period]" + std::string(values));
  } else {
    need(c.substep <= c.sample_period, "loop.sample_period",
         "must be at least loop.substep" + std::string(values) + "; set loop.substep too");
  }
  const double ratio = c.sample_period / c.substep;
  need(std::fabs(ratio - std::round(ratio)) <= 1e-9 * ratio, blame_substep ? "loop.substep" : "loop.sample_period",
       std::string(blame_substep ? "must divide loop.sample_period" : "must be a whole number of loop.substep") + values);
  // Rounded to samples, a duration under a period is 0 or 1 sample, and a run of
  // none would write empty summaries that pass for a clean run.
  char span[96];
  std::snprintf(span, sizeof span, " (%g s < %g s)", c.duration, c.sample_period);
  need(c.duration >= c.sample_period * (1 - 1e-9), "experiment.duration",
       std::string("must be at least one loop.sample_period") + span);
  // A run keeps its samples in memory for its summaries and plots (~0.4 KB each): an hour at 1 ms.
  const double samples = std::round(c.duration / c.sample_period);
  need(samples <= kMaxSamples, where.count("loop.sample_period") ? "loop.sample_period" : "experiment.duration",
       "must give at most " + number_text(kMaxSamples) + " samples a run (experiment.duration / loop.sample_period = " +
           number_text(samples) + ")");
  need(c.delay_samples == 0 || c.delay_samples == 1, "loop.delay_samples", "must be 0 or 1");
  need(c.clkin_hz >= 1e6 && c.clkin_hz <= 100e6, "dsp.clkin_hz", "must be in [1, 100] MHz");
  if (c.link == "emulator") {
    // A sample is a whole number of instruction cycles (2 CLKIN periods), as
    // DspLink requires: said here with the key's origin, not when the DSP starts.
    const double cycles = c.sample_period * c.clkin_hz / 2.0;
    char got[96];
    std::snprintf(got, sizeof got, " (%.12g cycles per %g s sample)", cycles, c.sample_period);
    need(cycles >= 1 && std::fabs(cycles - std::round(cycles)) <= 1e-12 * cycles,
         where.count("dsp.clkin_hz") || !where.count("loop.sample_period") ? "dsp.clkin_hz" : "loop.sample_period",
         std::string("must make loop.sample_period a whole number of instruction cycles (2 CLKIN periods each)") + got);
  }
  need(c.budget_limit > 0 && c.budget_limit <= 1, "dsp.budget_limit", "must be in (0, 1]");
  need(c.chrome_trace_samples >= 0, "report.chrome_trace_samples", "must be >= 0");
  need(c.pid.bandwidth > 0, "pid.bandwidth", "must be > 0");
  need(c.pid.clamp >= 0, "pid.clamp", "must be >= 0");
}

// Whether an override's word is a TOML number (any form TOML has: 1_000,
// 0x10, 0o17, 0b101, 1e-3, inf, nan) or boolean, taken as written. Anything
// else, "E", "1e" and dates included, is a bare word (a string), so the key's
// own check says what it expects (trajectory "E": one of A, B, C, D).
bool is_toml_scalar(const std::string& word) {
  try {
    const toml::table t = toml::parse("x = " + word);
    const toml::node* x = t.get("x");
    return x && (x->is_number() || x->is_boolean());
  } catch (const toml::parse_error&) {
    return false;
  }
}

// "[adaptive, pid]" -> "[\"adaptive\", \"pid\"]": bare words inside an
// override's array are strings too.
std::string quote_bare_words(const std::string& array) {
  std::string out;
  std::string word;
  auto flush = [&] {
    if (word.empty()) return;
    out += is_toml_scalar(word) ? word : "\"" + word + "\"";
    word.clear();
  };
  bool in_string = false;
  for (char ch : array) {
    if (in_string) {
      out += ch;
      if (ch == '"') in_string = false;
    } else if (ch == '"') {
      flush();
      out += ch;
      in_string = true;
    } else if (std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '.' || ch == '+' || ch == '-') {
      word += ch;
    } else {
      flush();
      out += ch;
    }
  }
  flush();
  return out;
}

toml::array array_of(const std::vector<std::string>& v) {
  toml::array a;
  for (const auto& s : v) a.push_back(s);
  return a;
}
toml::array array_of(const std::array<double, 4>& v) {
  toml::array a;
  for (double x : v) a.push_back(x);
  return a;
}

}  // namespace

ExperimentConfig parse_config(const std::string& text, const std::string& origin) {
  ExperimentConfig c;
  read(parse_table(text, origin), origin, c, c.origins, true);
  check_ranges(c);
  return c;
}

ExperimentConfig load_config(const std::string& path) {
  // An ifstream opens a directory without complaint on Linux and reads it as
  // empty, which would pass for the default experiment: say what it is.
  if (path.empty()) throw std::runtime_error("the experiment file name is empty (omit it for the defaults)");
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (status.type() == std::filesystem::file_type::not_found) throw std::runtime_error(path + ": no such experiment file");
  if (ec) throw std::runtime_error(path + ": cannot read the experiment file: " + ec.message());
  if (std::filesystem::is_directory(status))
    throw std::runtime_error(path + ": is a directory, not an experiment file (TOML)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read the experiment file: " + std::strerror(errno));
  std::ostringstream s;
  s << in.rdbuf();
  return parse_config(s.str(), path);
}

void apply_override(ExperimentConfig& config, const std::string& assignment) {
  const auto eq = assignment.find('=');
  const auto dot = assignment.find('.');
  if (eq == std::string::npos || dot == std::string::npos || dot > eq)
    throw std::runtime_error("--set " + assignment + ": expected section.key=value (e.g. plant.payload=10)");
  const std::string section = assignment.substr(0, dot);
  const std::string key = assignment.substr(dot + 1, eq - dot - 1);
  std::string value = assignment.substr(eq + 1);
  // A bare word (pid, C, voltage) is a string; numbers, booleans, arrays and
  // quoted strings are TOML as written.
  auto is_toml_literal = [](const std::string& v) {
    if (v.empty()) return false;
    if (v.front() == '[' || v.front() == '"' || v.front() == '\'') return true;
    return is_toml_scalar(v);
  };
  if (!is_toml_literal(value)) value = "\"" + value + "\"";
  else if (value.front() == '[') value = quote_bare_words(value);
  const std::string text = "[" + section + "]\n" + key + " = " + value + "\n";
  const toml::table t = parse_table(text, "--set " + assignment);
  // The key's origin becomes this --set, so a range error found by validate() names it.
  read(t, "--set " + assignment, config, config.origins, false);
}

void validate(const ExperimentConfig& c) { check_ranges(c); }

uint32_t sample_count(const ExperimentConfig& c) {
  return static_cast<uint32_t>(std::llround(c.duration / c.sample_period));
}

std::string setup_text(const ExperimentConfig& c) {
  const ExperimentConfig d;
  std::string s = "trajectory " + c.trajectory + ", payload " + number_text(c.payload) + " kg, link scale " +
                  number_text(c.link_scale);
  auto add = [&](const std::string& part) { s += ", " + part; };
  if (c.adaptive.preset != d.adaptive.preset) add("preset " + c.adaptive.preset);
  if (c.adaptive.form != d.adaptive.form) add(c.adaptive.form + " form");
  if (!c.adaptive.freeze.empty()) {
    std::string laws;
    for (const std::string& law : c.adaptive.freeze) laws += (laws.empty() ? "" : " ") + law;
    add("frozen laws " + laws);
  }
  if (c.pid.bandwidth != d.pid.bandwidth) add("PID bandwidth " + number_text(c.pid.bandwidth) + " rad/s");
  if (c.pid.clamp != d.pid.clamp) add("PID clamp " + number_text(c.pid.clamp));
  if (c.drive != d.drive) add(c.drive + " drive");
  if (c.quantisation != d.quantisation) {
    add(c.quantisation + " quantisation at " + number_text(c.pulses_per_rev) + " pulses/rev");
  }
  if (c.velocity != d.velocity) add("velocity by " + c.velocity);
  if (c.position_noise != d.position_noise) add("position noise");
  if (c.velocity_noise != d.velocity_noise) add("velocity noise");
  if (c.delay_samples != d.delay_samples) add(std::to_string(c.delay_samples) + "-sample delay");
  if (c.sample_period != d.sample_period) add("sample period " + number_text(c.sample_period * 1e3) + " ms");
  if (c.substep != d.substep) add("sub-step " + number_text(c.substep * 1e3) + " ms");
  if (c.link != d.link) add(c.link + " link");
  if (c.mode != d.mode && c.link == "emulator") add(c.mode + " mode");
  if (c.clkin_hz != d.clkin_hz && c.link == "emulator") add("CLKIN " + number_text(c.clkin_hz / 1e6) + " MHz");
  return s;
}

namespace {

// The shortest text that reads back to the same double (0.1, not toml++'s
// 0.10000000000000001: the Debian library is built without float
// std::to_chars), with ".0" so that TOML reads it as a float.
std::string float_text(double v) {
  char buf[400];  // fixed notation of a double is at most ~330 characters
  const double a = std::fabs(v);
  const bool fixed = a == 0.0 || (a >= 1e-5 && a < 1e16);  // 40000000.0 and 0.0001, not 4e+07 and 1e-04
  const auto end = std::to_chars(buf, buf + sizeof buf, v, fixed ? std::chars_format::fixed : std::chars_format::general).ptr;
  std::string s(buf, end);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // (n: inf, nan)
  return s;
}

void write_value(std::ostream& out, const toml::node& n) {
  if (const auto* d = n.as_floating_point()) {
    out << float_text(d->get());
  } else if (const auto* a = n.as_array()) {
    out << '[';
    for (size_t k = 0; k < a->size(); ++k) {
      out << (k == 0 ? " " : ", ");
      write_value(out, *a->get(k));
    }
    out << (a->empty() ? "]" : " ]");
  } else {
    n.visit([&](const auto& v) { out << v; });  // strings quoted and escaped by toml++
  }
}

// [section] tables of key = value lines, as toml++ prints them, floats shortest.
void write_tables(std::ostream& out, const toml::table& root) {
  bool first = true;
  for (const auto& [name, section] : root) {
    out << (first ? "" : "\n") << '[' << name.str() << "]\n";
    first = false;
    for (const auto& [key, value] : *section.as_table()) {
      out << key.str() << " = ";
      write_value(out, value);
      out << '\n';
    }
  }
}

}  // namespace

std::string to_toml(const ExperimentConfig& c) {
  toml::table root{
      {"experiment", toml::table{{"name", c.name}, {"trajectory", c.trajectory}, {"duration", c.duration},
                                 {"controllers", array_of(c.controllers)}}},
      {"plant", toml::table{{"payload", c.payload}, {"link_scale", c.link_scale}, {"drive", c.drive}}},
      {"sensor", toml::table{{"quantisation", c.quantisation}, {"pulses_per_rev", static_cast<int64_t>(c.pulses_per_rev)},  // a whole number (validated)
                             {"velocity", c.velocity}, {"position_noise", array_of(c.position_noise)},
                             {"velocity_noise", array_of(c.velocity_noise)},
                             {"seed", static_cast<int64_t>(c.seed)}}},
      {"loop", toml::table{{"sample_period", c.sample_period}, {"substep", c.substep},
                           {"delay_samples", c.delay_samples}}},
      {"dsp", toml::table{{"link", c.link}, {"mode", c.mode}, {"clkin_hz", c.clkin_hz}, {"firmware", c.firmware},
                          {"budget_limit", c.budget_limit}}},
      {"report", toml::table{{"plots", c.plots}, {"profile", c.profile},
                             {"chrome_trace_samples", c.chrome_trace_samples}, {"capture", c.capture}}},
      {"adaptive", toml::table{{"preset", c.adaptive.preset}, {"form", c.adaptive.form},
                               {"freeze", array_of(c.adaptive.freeze)}}},
      {"pid", toml::table{{"bandwidth", c.pid.bandwidth}, {"clamp", c.pid.clamp}}},
  };
  std::ostringstream out;
  out << "# c30lab experiment, resolved (every key, defaults included)\n";
  write_tables(out, root);
  return out.str();
}

}  // namespace c30::lab
