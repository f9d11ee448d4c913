// c30lab._emu: the emulated C30 (sim::Machine), its mailbox host API and the
// SCARA experiment runner, for Python. Thin: every rule lives in the C++
// libraries; this file only converts. The Python face is c30lab.emu and
// c30lab.lab (host/python/c30lab), documented in docs/python.md.
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/tuple.h>
#include <nanobind/stl/vector.h>

#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "arith/formats.hpp"
#include "coff/coff.hpp"
#include "host/lab/config.hpp"
#include "host/lab/runner.hpp"
#include "host/lab/summary.hpp"
#include "isa/registers.hpp"
#include "sim/machine.hpp"

namespace nb = nanobind;
using namespace nb::literals;

namespace {

using c30::sim::Machine;
using c30::sim::RunEnd;

const char* run_end_key(RunEnd e) {
  switch (e) {
    case RunEnd::kHalted: return "halted";
    case RunEnd::kCycleLimit: return "cycle_limit";
    case RunEnd::kIllegal: return "illegal";
    case RunEnd::kBusFault: return "bus_fault";
    case RunEnd::kSoftwareBreak: return "software_break";
    case RunEnd::kBreakpoint: return "breakpoint";
  }
  return "unknown";
}

// Register names in the order of their numbers (c30::isa::reg); PC apart.
constexpr std::array<std::string_view, c30::isa::reg::kCount> kRegisterNames = {
    "R0",  "R1",  "R2",  "R3",  "R4",  "R5",  "R6",  "R7",  "AR0", "AR1", "AR2", "AR3", "AR4", "AR5",
    "AR6", "AR7", "DP",  "IR0", "IR1", "BK",  "SP",  "ST",  "IE",  "IF",  "IOF", "RS",  "RE",  "RC"};

int register_number(std::string_view name) {
  std::string upper(name);
  for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (upper == "PC") return -1;
  for (size_t i = 0; i < kRegisterNames.size(); ++i)
    if (kRegisterNames[i] == upper) return static_cast<int>(i);
  throw nb::key_error(("no C30 register named '" + std::string(name) + "'").c_str());
}

// ---- range checks: the chip's sizes, said in a ValueError instead of a silent wrap ----

constexpr int64_t kAddressSpace = int64_t{1} << 24;  // 24-bit word addresses (c30-facts.md §0)
constexpr int64_t kWordLimit = int64_t{1} << 32;
// CLKIN, the range c30run --clock and c30lab's dsp.clkin_hz allow.
constexpr double kMinClkinHz = 1e6, kMaxClkinHz = 100e6;

// A Python integer (or anything with __index__) and its hex spelling for messages;
// values beyond int64 keep their sign and fail every range check below.
struct PyInt {
  int64_t value;
  std::string hex;
};

PyInt python_int(nb::handle h, const char* what) {
  nb::object i = nb::steal(PyNumber_Index(h.ptr()));
  if (!i.is_valid()) {
    PyErr_Clear();
    throw nb::type_error((std::string(what) + " must be an integer, not " +
                          nb::type_name(h.type()).c_str()).c_str());
  }
  int overflow = 0;
  const long long v = PyLong_AsLongLongAndOverflow(i.ptr(), &overflow);
  nb::object hex = nb::steal(PyNumber_ToBase(i.ptr(), 16));
  const int64_t value = overflow > 0 ? INT64_MAX : overflow < 0 ? INT64_MIN : static_cast<int64_t>(v);
  return {value, nb::cast<std::string>(hex)};
}

std::string hex(int64_t v, int digits) {
  std::ostringstream s;
  s << "0x" << std::hex << std::setw(digits) << std::setfill('0') << v;
  return s.str();
}

// A word address: 0 to 0xffffff.
uint32_t checked_address(nb::handle h) {
  const PyInt a = python_int(h, "address");
  if (a.value < 0 || a.value >= kAddressSpace)
    throw nb::value_error(("address " + a.hex + " is outside the 24-bit address space (0x000000-0xffffff)").c_str());
  return static_cast<uint32_t>(a.value);
}

// `count` words from `address` must end within the address space: no wrap to 0.
void check_span(uint32_t address, int64_t count, const char* what) {
  if (count < 0) throw nb::value_error((std::string(what) + " must be 0 or more, got " + std::to_string(count)).c_str());
  if (address + count > kAddressSpace)
    throw nb::value_error((std::to_string(count) + " words from address " + hex(address, 6) +
                           " run past the end of the 24-bit address space (its last address is 0xffffff); only " +
                           std::to_string(kAddressSpace - address) + " fit from there")
                              .c_str());
}

// A value for register `name`: PC is 24 bits, every other register 32.
uint32_t checked_register_value(const std::string& name, bool is_pc, nb::handle h) {
  const PyInt v = python_int(h, "value");
  const int64_t limit = is_pc ? kAddressSpace : kWordLimit;
  if (v.value < 0 || v.value >= limit)
    throw nb::value_error((name + " holds " + (is_pc ? "a 24-bit address, 0x000000-0xffffff" : "a 32-bit word, 0x00000000-0xffffffff") +
                           "; got " + v.hex + (v.value < 0 ? " (write a negative as its two's complement, v & 0xffffffff)" : ""))
                              .c_str());
  return static_cast<uint32_t>(v.value);
}

// A 32-bit word (a mailbox message's type or word): 0-0xffffffff, else ValueError.
uint32_t checked_word(nb::handle h, const char* what) {
  const PyInt v = python_int(h, what);
  if (v.value < 0 || v.value >= kWordLimit)
    throw nb::value_error((std::string(what) + " is a 32-bit word, 0x00000000-0xffffffff; got " + v.hex +
                           (v.value < 0 ? " (write a negative as its two's complement, v & 0xffffffff)" : ""))
                              .c_str());
  return static_cast<uint32_t>(v.value);
}

// A cycle count: 0 or more, else ValueError.
uint64_t checked_cycle(nb::handle h, const char* what) {
  const PyInt v = python_int(h, what);
  if (v.value < 0) throw nb::value_error((std::string(what) + " must be 0 or more; got " + std::to_string(v.value)).c_str());
  return static_cast<uint64_t>(v.value);
}

void check_clkin(double hz) {
  if (!(hz >= kMinClkinHz && hz <= kMaxClkinHz)) {
    std::ostringstream s;
    s << "clkin_hz " << hz << ": CLKIN must be from 1 MHz to 100 MHz (1e6 to 100e6 Hz)";
    throw nb::value_error(s.str().c_str());
  }
}

unsigned extended_index(int n) {
  if (n < 0 || n > 7) throw nb::index_error("extended registers are R0-R7");
  return static_cast<unsigned>(n);
}

template <class T>
nb::object owned_array(std::vector<T>&& values, std::initializer_list<size_t> shape) {
  auto* held = new std::vector<T>(std::move(values));
  nb::capsule owner(held, [](void* p) noexcept { delete static_cast<std::vector<T>*>(p); });
  return nb::ndarray<nb::numpy, T>(held->data(), shape, owner).cast();
}

struct Reply {
  uint32_t type = 0;
  std::vector<uint32_t> words;
  uint64_t cycle = 0;
  uint32_t sequence = 0;
};

// A Machine plus what the loader knew (symbols), owned by Python.
class PyMachine {
 public:
  PyMachine(const std::string& mode, double clkin_hz, size_t inbound_depth, size_t outbound_depth,
            unsigned interrupt_pin) {
    c30::sim::MachineConfig c;
    if (mode == "cycle") c.mode = c30::sim::Mode::kCycle;
    else if (mode == "functional") c.mode = c30::sim::Mode::kFunctional;
    else throw nb::value_error("mode must be 'cycle' or 'functional'");
    check_clkin(clkin_hz);
    if (inbound_depth < 1 || outbound_depth < 1) throw nb::value_error("mailbox depths must be at least 1");
    if (interrupt_pin > 3) throw nb::value_error("interrupt_pin is 0-3 (INT0-INT3)");
    c.clkin_hz = clkin_hz;
    c.mailbox.inbound_depth = inbound_depth;
    c.mailbox.outbound_depth = outbound_depth;
    c.mailbox.interrupt_pin = interrupt_pin;
    machine_ = std::make_unique<Machine>(c);
  }

  void load(const std::string& path) {
    c30::coff::ReadResult r = c30::coff::read_file(path);
    if (!r.file)
      throw std::runtime_error(path + (r.error.in_file ? ": not a valid C30 COFF image: " : ": cannot read it: ") +
                               r.error.describe());
    std::string error;
    if (!machine_->load(*r.file, error)) throw std::runtime_error(path + ": " + error);
    symbols_ = r.file->symbols;
    path_ = path;
  }

  Machine& m() { return *machine_; }

  RunEnd run_until_idle(uint64_t limit) { return machine_->run_until_idle(limit); }
  bool sleeping() const { return machine_->sleeping(); }

  int64_t symbol(const std::string& name) const {
    for (const c30::coff::Symbol& s : symbols_)
      if (s.name == name) return static_cast<uint32_t>(s.value) & 0xFFFFFFu;
    throw nb::key_error(("no symbol '" + name + "' in " + (path_.empty() ? "the loaded image" : path_)).c_str());
  }
  nb::dict symbols() const {
    nb::dict d;
    for (const c30::coff::Symbol& s : symbols_)
      if (!s.name.empty()) d[nb::str(s.name.c_str())] = static_cast<uint32_t>(s.value) & 0xFFFFFFu;
    return d;
  }

 private:
  std::unique_ptr<Machine> machine_;
  std::vector<c30::coff::Symbol> symbols_;
  std::string path_;
};

// ---- the experiment runner ----

nb::dict run_columns(const c30::lab::RunResult& r) {
  const size_t n = r.rows.size();
  nb::dict cols;
  std::vector<double> t(n);
  for (size_t i = 0; i < n; ++i) t[i] = r.rows[i].t;
  cols["t"] = owned_array(std::move(t), {n});
  auto joint = [&](const char* name, auto member) {
    std::vector<double> v(n * 4);
    for (size_t i = 0; i < n; ++i)
      for (size_t j = 0; j < 4; ++j) v[i * 4 + j] = (r.rows[i].*member)[j];
    cols[name] = owned_array(std::move(v), {n, 4});
  };
  using Row = c30::lab::SampleRow;
  joint("q", &Row::q);
  joint("qd", &Row::qd);
  joint("qr", &Row::qr);
  joint("qrd", &Row::qrd);
  joint("qrdd", &Row::qrdd);
  joint("e", &Row::e);
  joint("ed", &Row::ed);
  joint("tau", &Row::tau);
  joint("q_meas", &Row::q_meas);
  joint("qd_meas", &Row::qd_meas);
  std::vector<uint64_t> busy(n), reply(n);
  std::vector<uint8_t> missed(n), overrun(n);
  std::vector<uint32_t> status(n);
  for (size_t i = 0; i < n; ++i) {
    busy[i] = r.rows[i].busy_cycles;
    reply[i] = r.rows[i].reply_cycles;
    missed[i] = r.rows[i].missed;
    overrun[i] = r.rows[i].overrun;
    status[i] = r.rows[i].status;
  }
  cols["busy_cycles"] = owned_array(std::move(busy), {n});
  cols["reply_cycles"] = owned_array(std::move(reply), {n});
  cols["missed"] = owned_array(std::move(missed), {n});
  cols["overrun"] = owned_array(std::move(overrun), {n});
  cols["status"] = owned_array(std::move(status), {n});
  return cols;
}

nb::dict run_record(const c30::lab::RunResult& r, const c30::lab::RunSummary& s) {
  nb::dict d;
  d["controller"] = r.controller;
  d["link"] = r.link;
  d["columns"] = run_columns(r);
  nb::list incidents;
  for (const c30::lab::Incident& i : r.incidents)
    incidents.append(nb::make_tuple(i.t, i.sample, i.cycle, i.what));
  d["incidents"] = incidents;
  d["diverged"] = r.diverged;
  d["cycles_per_sample"] = r.cycles_per_sample;
  d["late_replies"] = r.late_replies;
  d["unexpected_replies"] = r.unexpected_replies;
  d["wall_seconds"] = r.wall_seconds;
  d["summary_json"] = c30::lab::to_json(s).dump();
  return d;
}

nb::dict run_experiment(const std::string& text, const std::string& origin, const std::vector<std::string>& overrides,
                        const std::string& out_dir, std::string firmware, const std::string& python,
                        const std::string& fallback_firmware) {
  c30::lab::ExperimentConfig config = c30::lab::parse_config(text, origin);
  for (const std::string& o : overrides) c30::lab::apply_override(config, o);
  c30::lab::validate(config);
  // The firmware: the argument (as dsp.firmware, so the resolved config names
  // it, as c30lab --firmware does), else the config's dsp.firmware, else the
  // fallback (the module has no firmware of its own: c30lab.lab finds the built one).
  if (!firmware.empty()) config.firmware = firmware;
  if (firmware.empty()) firmware = config.firmware.empty() ? fallback_firmware : config.firmware;
  nb::dict out;
  nb::list runs;
  out["config"] = c30::lab::to_toml(config);
  if (!out_dir.empty()) {
    c30::lab::RunnerOptions options;
    options.out_dir = out_dir;
    options.firmware = firmware;
    options.python = python;
    c30::lab::ExperimentOutcome outcome;
    {
      nb::gil_scoped_release unlocked;
      outcome = c30::lab::run_experiment_to_folder(config, options);
    }
    for (const c30::lab::ControllerRun& run : outcome.runs) runs.append(run_record(run.result, run.summary));
    nb::list files;
    for (const std::string& f : outcome.files) files.append(f);
    out["files"] = files;
    out["plots_ok"] = outcome.plots_ok;
    out["plot_error"] = outcome.plot_error;
  } else {
    for (const std::string& controller : config.controllers) {
      c30::lab::RunResult r;
      {
        nb::gil_scoped_release unlocked;
        r = c30::lab::run_controller(config, controller, firmware);
      }
      runs.append(run_record(r, c30::lab::summarise(config, r)));
    }
  }
  out["runs"] = runs;
  return out;
}

}  // namespace

NB_MODULE(_emu, mod) {
  mod.doc() = "The emulated TMS320C30, its host mailbox and the SCARA experiment runner (docs/python.md).";
  mod.attr("version") = C30LAB_VERSION;
  mod.attr("source_dir") = C30LAB_SOURCE_DIR;
  nb::list names;
  for (std::string_view n : kRegisterNames) names.append(nb::str(n.data(), n.size()));
  names.append("PC");
  mod.attr("REGISTER_NAMES") = names;

  nb::class_<Reply>(mod, "Reply", "A DSP->host mailbox message: type, words, doorbell cycle, sequence number.")
      .def_ro("type", &Reply::type)
      .def_ro("words", &Reply::words)
      .def_ro("cycle", &Reply::cycle)
      .def_ro("sequence", &Reply::sequence)
      .def("__repr__", [](const Reply& r) {
        std::ostringstream s;
        s << "Reply(type=0x" << std::hex << r.type << std::dec << ", words=" << r.words.size()
          << ", cycle=" << r.cycle << ", sequence=" << r.sequence << ")";
        return s.str();
      });

  nb::class_<PyMachine>(mod, "Machine", "A whole emulated C30 system (emu/sim/machine.hpp).")
      .def(nb::init<const std::string&, double, size_t, size_t, unsigned>(), "mode"_a = "cycle",
           "clkin_hz"_a = 40e6, "inbound_depth"_a = 1, "outbound_depth"_a = 4, "interrupt_pin"_a = 0)
      .def("load", &PyMachine::load, "path"_a, "Loads a COFF executable and resets; PC = its entry point.")
      .def("reset", [](PyMachine& p) { p.m().reset(); })
      .def("run_until", [](PyMachine& p, nb::handle cycle) { return run_end_key(p.m().run_until(checked_cycle(cycle, "cycle"))); },
           "cycle"_a, nb::sig("def run_until(self, cycle: int) -> str"),
           "Runs until the cycle count reaches `cycle` or the program stops; returns why it ended.")
      .def("step", [](PyMachine& p) {
            p.m().step_over_breakpoint();  // one instruction: also the one a breakpoint sits on
            const RunEnd e = p.m().step();  // kCycleLimit here only means "go on"
            return e == RunEnd::kCycleLimit ? "stepped" : run_end_key(e);
          }, "Executes the instruction at PC (a breakpoint there does not hold it): 'stepped', or why it "
             "stopped ('halted', 'illegal', 'bus_fault', ...).")
      .def("run_until_idle", [](PyMachine& p, nb::handle limit) { return run_end_key(p.run_until_idle(checked_cycle(limit, "limit"))); },
           "limit"_a, nb::sig("def run_until_idle(self, limit: int) -> str"),
           "Runs until the DSP sleeps in IDLE with nothing pending, or cycle `limit`.")
      .def_prop_ro("sleeping", &PyMachine::sleeping)
      .def_prop_ro("idle", [](PyMachine& p) { return p.m().cpu().idle(); })
      .def_prop_ro("cycle", [](PyMachine& p) { return p.m().cycle(); })
      .def_prop_ro("instructions", [](PyMachine& p) { return p.m().cpu().instructions(); })
      .def_prop_ro("cycle_seconds", [](PyMachine& p) { return p.m().cycle_seconds(); })
      .def_prop_ro("clkin_hz", [](PyMachine& p) { return p.m().config().clkin_hz; })
      .def_prop_ro("mode", [](PyMachine& p) {
        return std::string(p.m().config().mode == c30::sim::Mode::kCycle ? "cycle" : "functional");
      })
      .def_prop_ro("fault", [](PyMachine& p) {
        const c30::core::Fault& f = p.m().cpu().fault();
        return std::make_tuple(f.message, f.pc, f.cycle);
      }, "(message, pc, cycle) of the last fault; message empty if none.")
      .def("take_warnings", [](PyMachine& p) { return p.m().cpu().take_warnings(); })
      // registers
      .def_prop_rw("pc", [](PyMachine& p) { return p.m().cpu().state().pc; },
                   [](PyMachine& p, nb::handle v) { p.m().cpu().state().pc = checked_register_value("PC", true, v); })
      .def("get", [](PyMachine& p, const std::string& name) -> uint32_t {
        const int n = register_number(name);
        return n < 0 ? p.m().cpu().state().pc : p.m().cpu().state().get(static_cast<unsigned>(n));
      }, "name"_a, "A register's 32-bit integer view (R0-R7: bits 31-0).")
      .def("set", [](PyMachine& p, const std::string& name, nb::handle value) {
        const int n = register_number(name);
        const std::string shown = n < 0 ? "PC" : std::string(kRegisterNames[static_cast<size_t>(n)]);
        const uint32_t v = checked_register_value(shown, n < 0, value);
        if (n < 0) p.m().cpu().state().pc = v;
        else p.m().cpu().state().set(static_cast<unsigned>(n), v);
      }, "name"_a, "value"_a, nb::sig("def set(self, name: str, value: int) -> None"),
         "Writes a register raw (R0-R7 keep their exponent byte), no side effects. PC takes "
         "0-0xffffff, the others 0-0xffffffff; anything else raises ValueError.")
      .def("registers", [](PyMachine& p) {
        nb::dict d;
        const c30::core::CpuState& s = p.m().cpu().state();
        for (unsigned i = 0; i < kRegisterNames.size(); ++i)
          d[nb::str(kRegisterNames[i].data(), kRegisterNames[i].size())] = s.get(i);
        d["PC"] = s.pc;
        return d;
      }, "Every register's integer view by name.")
      .def("get_float", [](PyMachine& p, int n) { return c30::to_double(p.m().cpu().state().r[extended_index(n)]); },
           "n"_a, "The exact value of Rn as a 40-bit extended float.")
      .def("set_float", [](PyMachine& p, int n, double v) {
        // The C30 has no NaN or infinity (c30float warns for them): refused, not stored as 0 or saturated.
        if (!std::isfinite(v)) throw nb::value_error("the C30's floats have no NaN or infinity: give a finite value");
        p.m().cpu().state().r[extended_index(n)] = c30::encode_extended(v).value;
      }, "n"_a, "value"_a, "Rn = the extended float nearest to value (saturated beyond the largest; NaN and infinity raise ValueError).")
      .def("get_extended", [](PyMachine& p, int n) {
        const c30::Extended x = p.m().cpu().state().r[extended_index(n)];
        return std::make_tuple(static_cast<int>(x.exponent), x.mantissa);
      }, "n"_a, "(exponent, mantissa) of Rn.")
      .def("set_extended", [](PyMachine& p, int n, int exponent, uint32_t mantissa) {
        if (exponent < -128 || exponent > 127) throw nb::value_error("exponent is -128..127");
        p.m().cpu().state().r[extended_index(n)] = c30::Extended{static_cast<int8_t>(exponent), mantissa};
      }, "n"_a, "exponent"_a, "mantissa"_a)
      // memory (the loader's / debugger's view: no wait states, no device side effects)
      .def("read", [](PyMachine& p, nb::handle address, nb::handle count) {
        const uint32_t first = checked_address(address);
        const int64_t n = python_int(count, "count").value;
        check_span(first, n, "count");
        std::vector<uint32_t> w(static_cast<size_t>(n));
        for (size_t i = 0; i < w.size(); ++i) w[i] = p.m().bus().peek(first + static_cast<uint32_t>(i));
        return owned_array(std::move(w), {w.size()});
      }, "address"_a, "count"_a = 1, nb::sig("def read(self, address: int, count: int = 1) -> numpy.ndarray"),
         "`count` words of memory from `address` as a uint32 array (devices read as 0). The words must lie "
         "in the 24-bit address space (address 0-0xffffff, address + count <= 0x1000000), else ValueError.")
      .def("write", [](PyMachine& p, nb::handle address, const std::vector<uint32_t>& words) {
        const uint32_t first = checked_address(address);
        check_span(first, static_cast<int64_t>(words.size()), "the number of words");
        for (size_t i = 0; i < words.size(); ++i) {
          const uint32_t a = first + static_cast<uint32_t>(i);
          if (!p.m().bus().poke(a, words[i])) {
            std::ostringstream s;
            s << "address 0x" << std::hex << a << " holds no memory";
            throw nb::value_error(s.str().c_str());
          }
        }
      }, "address"_a, "words"_a, nb::sig("def write(self, address: int, words: collections.abc.Sequence[int]) -> None"),
         "Writes words of memory (not devices); the words must lie in the 24-bit address space, else ValueError.")
      .def("symbol", &PyMachine::symbol, "name"_a, "A symbol's address in the loaded image.")
      .def("symbols", &PyMachine::symbols)
      .def("add_breakpoint", [](PyMachine& p, nb::handle a) { p.m().add_breakpoint(checked_address(a)); },
           "address"_a, nb::sig("def add_breakpoint(self, address: int) -> None"))
      .def("clear_breakpoints", [](PyMachine& p) { p.m().clear_breakpoints(); })
      // the mailbox host API (docs/mailbox.md)
      .def("post", [](PyMachine& p, nb::handle type, nb::handle message) {
        const uint32_t t = checked_word(type, "type");
        std::vector<uint32_t> words;
        for (nb::handle w : message) words.push_back(checked_word(w, "a message word"));
        switch (p.m().post(t, words)) {
          case c30::sim::Mailbox::PostResult::kAccepted: return "accepted";
          case c30::sim::Mailbox::PostResult::kOverrun: return "overrun";
          case c30::sim::Mailbox::PostResult::kTooLong: return "too_long";
        }
        return "unknown";
      }, "type"_a, "words"_a, nb::sig("def post(self, type: int, words: collections.abc.Sequence[int]) -> str"),
         "Posts a message stamped with the current cycle: 'accepted', 'overrun' or 'too_long'. The type and "
         "each word are 32-bit words (0-0xffffffff), else ValueError.")
      .def("take_replies", [](PyMachine& p) {
        std::vector<Reply> out;
        for (c30::sim::MailboxMessage& r : p.m().take_replies())
          out.push_back(Reply{r.type, std::move(r.words), r.cycle, r.sequence});
        return out;
      }, "The DSP's replies since the last call, in order.")
      .def("overruns", [](PyMachine& p) {
        nb::list l;
        for (const c30::sim::Overrun& o : p.m().mailbox().overruns())
          l.append(nb::make_tuple(o.inbound ? "inbound" : "outbound", o.cycle, o.type, o.sequence));
        return l;
      }, "Every rejected message: (direction 'inbound'/'outbound', cycle, type, sequence).")
      .def_prop_ro("inbound_pending", [](PyMachine& p) { return p.m().mailbox().inbound_pending(); });

  mod.def("run_experiment", &run_experiment, "text"_a, "origin"_a = "<config>",
          "overrides"_a = std::vector<std::string>{}, "out_dir"_a = "", "firmware"_a = "", "python"_a = "", "fallback_firmware"_a = "",
          "Runs an experiment (TOML text); with out_dir, writes the run folder as c30lab run does.");
  mod.def("resolve_config", [](const std::string& text, const std::string& origin,
                               const std::vector<std::string>& overrides) {
    c30::lab::ExperimentConfig c = c30::lab::parse_config(text, origin);
    for (const std::string& o : overrides) c30::lab::apply_override(c, o);
    c30::lab::validate(c);
    return c30::lab::to_toml(c);
  }, "text"_a, "origin"_a = "<config>", "overrides"_a = std::vector<std::string>{},
     "The resolved config as TOML (every key), or an error naming file:line:column.");
}
