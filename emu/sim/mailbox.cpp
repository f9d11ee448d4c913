#include "sim/mailbox.hpp"

#include <algorithm>

namespace c30::sim {

using namespace mailbox_reg;

Mailbox::Mailbox(MailboxConfig config) : config_(config) { reset(); }

void Mailbox::refresh_in_window() {
  in_window_.fill(0);
  if (!inbound_.empty()) std::copy(inbound_.front().words.begin(), inbound_.front().words.end(), in_window_.begin());
}

void Mailbox::reset() {
  inbound_.clear();
  in_window_.fill(0);
  outbound_.clear();
  out_window_.fill(0);
  out_type_ = 0;
  control_ = config_.interrupt_pin & 0x3u;
  sticky_ = 0;
  in_sequence_ = out_sequence_ = 0;
  posted_ = replied_ = 0;
  pulses_ = 0;
  overruns_.clear();
  bad_doorbells_.clear();
}

uint32_t Mailbox::read(uint32_t address, uint64_t) {
  const MailboxMessage* head = inbound_.empty() ? nullptr : &inbound_.front();
  if (address >= kInWindow && address < kInWindow + kWords) return in_window_[address - kInWindow];
  if (address >= kOutWindow && address < kOutWindow + kWords) return out_window_[address - kOutWindow];
  switch (address) {
    case kStatus:
      return (head ? 0x1u : 0u) | (outbound_.size() >= config_.outbound_depth ? 0x2u : 0u) | sticky_;
    case kInLength: return head ? static_cast<uint32_t>(head->words.size()) : 0;
    case kInType: return head ? head->type : 0;
    case kInSequence: return head ? head->sequence : 0;
    case kControl: return control_;
    default: return 0;
  }
}

void Mailbox::write(uint32_t address, uint32_t value, uint64_t cycle) {
  if (address >= kOutWindow && address < kOutWindow + kWords) {
    out_window_[address - kOutWindow] = value;
    return;
  }
  switch (address) {
    case kInAck:
      if (!inbound_.empty()) inbound_.pop_front();
      refresh_in_window();
      return;
    case kOutType: out_type_ = value; return;
    case kControl: control_ = value & 0xFu; return;
    case kClearFlags: sticky_ &= ~(value & 0xCu); return;
    case kDoorbell: {
      // More words than the window holds, or a type a trace cannot carry (8 bits):
      // refused and recorded, never cut short silently.
      if (value > kWords || out_type_ > kMaxType) {
        bad_doorbells_.push_back({cycle, out_type_, value});
        return;
      }
      MailboxMessage m{out_type_, {out_window_.begin(), out_window_.begin() + value}, cycle, out_sequence_++};
      if (outbound_.size() >= config_.outbound_depth) {
        sticky_ |= 0x8u;
        overruns_.push_back({false, cycle, m.type, m.sequence});
        return;
      }
      outbound_.push_back(std::move(m));
      ++replied_;
      if (on_reply) on_reply(cycle);
      return;
    }
    default: return;
  }
}

Mailbox::PostResult Mailbox::post(uint32_t type, std::span<const uint32_t> words, uint64_t cycle) {
  if (words.size() > kWords) return PostResult::kTooLong;
  MailboxMessage m{type, {words.begin(), words.end()}, cycle, in_sequence_++};
  if (inbound_.size() >= config_.inbound_depth) {
    sticky_ |= 0x4u;
    overruns_.push_back({true, cycle, type, m.sequence});
    return PostResult::kOverrun;
  }
  inbound_.push_back(std::move(m));
  if (inbound_.size() == 1) refresh_in_window();  // a new head
  ++posted_;
  ++pulses_;
  return PostResult::kAccepted;
}

std::vector<MailboxMessage> Mailbox::take_replies() {
  std::vector<MailboxMessage> out(std::make_move_iterator(outbound_.begin()), std::make_move_iterator(outbound_.end()));
  outbound_.clear();
  return out;
}

}  // namespace c30::sim
