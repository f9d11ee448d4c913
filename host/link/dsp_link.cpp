#include "host/link/dsp_link.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "arith/formats.hpp"

namespace c30::link {

uint32_t to_c30_word(double v) { return encode_single(v).word; }
double from_c30_word(uint32_t word) { return single_to_double(word); }

DspLink::DspLink(const coff::File& firmware, DspLinkConfig config, trace::TraceWriter* capture)
    : config_(std::move(config)),
      machine_(std::make_unique<sim::Machine>(config_.machine)),
      capture_(*machine_, capture) {
  const double cycles = config_.sample_period / machine_->cycle_seconds();
  cycles_per_sample_ = static_cast<uint64_t>(std::llround(cycles));
  // Exact up to the rounding of the division (1e-12 relative): 30000001 Hz gives 15000.0005 cycles, refused.
  if (cycles_per_sample_ == 0 || std::fabs(cycles - static_cast<double>(cycles_per_sample_)) > 1e-12 * cycles) {
    std::ostringstream m;
    m << std::setprecision(12) << "the sample period " << config_.sample_period
      << " s is not a whole number of DSP cycles (" << cycles << " cycles at CLKIN " << config_.machine.clkin_hz / 1e6 << " MHz)";
    throw std::runtime_error(m.str());
  }
  std::string error;
  if (!machine_->load(firmware, error)) throw std::runtime_error("cannot load the firmware: " + error);
  check(machine_->run_until_idle(config_.boot_cycle_limit), "boot");
  if (!machine_->sleeping()) {
    std::ostringstream m;
    m << "the firmware did not reach IDLE within " << config_.boot_cycle_limit << " cycles (PC 0x" << std::hex
      << machine_->cpu().state().pc << ")";
    throw std::runtime_error(m.str());
  }
}

void DspLink::check(sim::RunEnd end, const char* during, Phase phase) {
  if (end == sim::RunEnd::kCycleLimit) return;
  const core::Fault& f = machine_->cpu().fault();
  std::ostringstream m;
  m << "the DSP stopped during " << during << ": ";
  if (!f.message.empty()) {  // it names what, where and when itself
    m << f.message;
  } else {
    m << sim::run_end_name(end) << " at PC 0x" << std::hex << std::uppercase << std::setw(6) << std::setfill('0')
      << machine_->cpu().state().pc << std::dec << ", cycle " << machine_->cycle();
  }
  if (phase == Phase::kSamples) throw DspStopped(m.str(), machine_->cycle());
  throw std::runtime_error(m.str());
}

std::vector<sim::MailboxMessage> DspLink::take() { return capture_.take_replies(); }

void DspLink::drain() { take(); }

void DspLink::post(uint32_t type, const std::vector<uint32_t>& words, bool* overrun) {
  if (before_post_) before_post_(machine_->cycle());
  const auto result = capture_.post(type, words);
  if (result == sim::Mailbox::PostResult::kTooLong) throw std::logic_error("DspLink: message over 64 words");
  if (overrun) *overrun = result == sim::Mailbox::PostResult::kOverrun;
}

uint32_t DspLink::request(uint32_t type, const std::vector<uint32_t>& words) {
  bool overrun = false;
  post(type, words, &overrun);
  if (overrun) throw std::runtime_error("the DSP's inbound mailbox was full during configuration");
  const uint64_t limit = machine_->cycle() + config_.config_cycle_limit;
  check(machine_->run_until_idle(limit), "configuration");
  for (const sim::MailboxMessage& r : take()) {
    if (r.type == SCARA_MSG_ACK && r.words.size() == SCARA_ACK_WORDS && r.words[0] == type) return r.words[2];
  }
  std::ostringstream m;
  m << "no acknowledgement of message type 0x" << std::hex << type << std::dec << " within "
    << config_.config_cycle_limit << " cycles (DSP at PC 0x" << std::hex << machine_->cpu().state().pc << ")";
  throw std::runtime_error(m.str());
}

void DspLink::configure(const ControllerParameters& parameters) {
  for (int j = 0; j < kJoints; ++j) {
    std::vector<uint32_t> words{static_cast<uint32_t>(j), parameters[j].kind};
    for (double v : parameters[j].values) words.push_back(to_c30_word(v));
    const uint32_t code = request(SCARA_MSG_CONFIG, words);
    if (code != SCARA_ACK_OK)
      throw std::runtime_error("the firmware refused joint " + std::to_string(j + 1) + "'s parameters (code " +
                               std::to_string(code) + ")");
  }
  if (const uint32_t code = request(SCARA_MSG_RESET, {}); code != SCARA_ACK_OK)
    throw std::runtime_error("the firmware refused RESET (code " + std::to_string(code) + ")");
  // Sample 0 is posted on the next whole sample period of DSP time.
  start_cycle_ = (machine_->cycle() / cycles_per_sample_ + 1) * cycles_per_sample_;
}

SampleReply DspLink::exchange(const SampleInput& input) {
  SampleReply reply;
  const uint64_t post_cycle = start_cycle_ + uint64_t{input.index} * cycles_per_sample_;
  const uint64_t deadline = post_cycle + cycles_per_sample_;
  auto unexpected = [&](const sim::MailboxMessage& r, const std::string& what) {
    reply.unexpected.push_back({r.cycle, what});
  };
  // A TORQUE for an earlier sample comes after that sample's deadline: late.
  auto late = [&](const sim::MailboxMessage& r) {
    SampleReply::Late l;
    l.index = r.words[SCARA_TORQUE_INDEX];
    if (l.index >= input.index) {  // a firmware's bad index
      unexpected(r, "a torque for sample " + std::to_string(l.index) + ", which was not posted yet");
      return;
    }
    ++late_replies_;
    l.cycle = r.cycle;
    l.post = start_cycle_ + uint64_t{l.index} * cycles_per_sample_;
    l.deadline = l.post + cycles_per_sample_;
    l.status = r.words.size() > SCARA_TORQUE_STATUS ? r.words[SCARA_TORQUE_STATUS] : 0;
    reply.late.push_back(l);
  };
  // Finish whatever the DSP still does (an overdue sample), then idle to the post.
  check(machine_->run_until(post_cycle), "the wait for a sample", Phase::kSamples);
  // Anything but a torque of the right size has no place in the protocol.
  auto is_torque = [&](const sim::MailboxMessage& r) {
    if (r.type == SCARA_MSG_TORQUE && r.words.size() == SCARA_TORQUE_WORDS) return true;
    std::ostringstream m;
    m << "a message of type 0x" << std::hex << r.type << std::dec << " with " << r.words.size()
      << " words, where only torques (type 0x" << std::hex << SCARA_MSG_TORQUE << std::dec << ", "
      << SCARA_TORQUE_WORDS << " words) belong";
    unexpected(r, m.str());
    return false;
  };
  for (const sim::MailboxMessage& r : take())
    if (is_torque(r)) late(r);
  std::vector<uint32_t> words(SCARA_SAMPLE_WORDS);
  words[SCARA_SAMPLE_INDEX] = input.index;
  for (size_t i = 0; i < input.joints.size(); ++i) words[SCARA_SAMPLE_JOINT0 + i] = to_c30_word(input.joints[i]);
  reply.post_cycle = post_cycle;
  post(SCARA_MSG_SAMPLE, words, &reply.overrun);
  check(machine_->run_until_idle(deadline), "a sample", Phase::kSamples);
  // Busy until IDLE, timed to the deadline when it missed it (docs/experiments.md):
  // the instruction running at the deadline ends a cycle or two past it.
  reply.busy_cycles = std::min(machine_->cycle() - post_cycle, cycles_per_sample_);
  for (const sim::MailboxMessage& r : take()) {
    if (!is_torque(r)) continue;
    if (r.words[SCARA_TORQUE_INDEX] != input.index) {  // the DSP finished an overdue sample first
      late(r);
      continue;
    }
    if (reply.replied) {  // the first one is applied
      unexpected(r, "a second torque for sample " + std::to_string(input.index));
      continue;
    }
    reply.replied = true;
    reply.reply_cycle = r.cycle;
    reply.status = r.words[SCARA_TORQUE_STATUS];
    for (int j = 0; j < kJoints; ++j) reply.tau[j] = from_c30_word(r.words[SCARA_TORQUE_TAU0 + j]);
  }
  const auto& bad = machine_->mailbox().bad_doorbells();
  for (; bad_doorbells_seen_ < bad.size(); ++bad_doorbells_seen_) {  // (a reply never sent: unexpected, not lost)
    const sim::BadDoorbell& b = bad[bad_doorbells_seen_];
    std::ostringstream s;
    if (b.value > sim::mailbox_reg::kWords) {
      s << "a doorbell for " << b.value << " words (type 0x" << std::hex << b.type << std::dec
        << "), more than the OUT window's 64: no reply was sent";
    } else {
      s << "a doorbell with OUT_TYPE 0x" << std::hex << b.type << std::dec << " (" << b.value
        << " words), over 255: no reply was sent";
    }
    reply.unexpected.push_back({b.cycle, s.str()});
  }
  reply.bus_warnings = machine_->cpu().take_warnings();
  return reply;
}

}  // namespace c30::link
