// The host mailbox: c30lab's stand-in for the EVM host port through which the
// 1996 lab's PC and DSP exchanged data. A device on the expansion bus I/O
// strobe (IOSTRB, 0x804000-0x805FFF), so the expansion bus-control wait states
// apply to every access. Register map and protocol: docs/mailbox.md.
//
// Inbound (host -> DSP): the host posts a message (type + up to 64 words); it
// waits in a FIFO; the head is visible in the IN window; the DSP acknowledges
// it (IN_ACK) to move to the next. Each accepted post pulses the configured
// interrupt pin (default INT0) once, setting its IF bit (docs/mailbox.md).
// Outbound (DSP -> host): the DSP writes the OUT window and OUT_TYPE, then
// rings the doorbell with the word count; the message joins a FIFO the host
// drains. (A firmware that wants a second "reply ready" signal drives XF0
// itself through IOF; the mailbox has none of its own.)
// Overruns: posting into a full FIFO (either side) rejects the message; it is
// counted, recorded with its cycle, flagged in STATUS — never dropped silently.
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <functional>
#include <span>
#include <vector>

#include "core/bus.hpp"

namespace c30::sim {

namespace mailbox_reg {
inline constexpr uint32_t kBase = 0x804000;
inline constexpr uint32_t kStatus = kBase + 0x00;     // R: bit 0 IN_READY, 1 OUT_FULL, 2 IN_OVERRUN, 3 OUT_OVERRUN
inline constexpr uint32_t kInLength = kBase + 0x01;   // R: words in the inbound head message
inline constexpr uint32_t kInType = kBase + 0x02;     // R: its type word
inline constexpr uint32_t kInSequence = kBase + 0x03; // R: its sequence number
inline constexpr uint32_t kInAck = kBase + 0x04;      // W: done with the inbound head (any value)
inline constexpr uint32_t kOutType = kBase + 0x05;    // W: type of the reply being written
inline constexpr uint32_t kDoorbell = kBase + 0x06;   // W: reply ready, value = word count (0-64)
inline constexpr uint32_t kControl = kBase + 0x07;    // R/W: bits 1-0 INT pin, bit 2 disable the pin, bit 3 reserved (kept, no effect)
inline constexpr uint32_t kClearFlags = kBase + 0x08; // W: 1 bits clear the sticky STATUS bits 2-3
inline constexpr uint32_t kInWindow = kBase + 0x100;  // R: 64 words of the inbound head message
inline constexpr uint32_t kOutWindow = kBase + 0x200; // R/W: 64 words of the reply being built
inline constexpr uint32_t kWords = 64;
inline constexpr uint32_t kMaxType = 255;  // message types 0-255
inline constexpr uint32_t kLast = kBase + 0x2FF;
}  // namespace mailbox_reg

struct MailboxMessage {
  uint32_t type = 0;
  std::vector<uint32_t> words;
  uint64_t cycle = 0;     // when it was posted (host) or the doorbell rang (DSP)
  uint32_t sequence = 0;  // per direction, from 0
};

struct Overrun {
  bool inbound = true;    // true: host posted into a full inbound FIFO
  uint64_t cycle = 0;
  uint32_t type = 0;
  uint32_t sequence = 0;
};

// A doorbell rung with a word count over 64 (the OUT window's size) or with
// OUT_TYPE over 255 (the message types' range: a trace's 8-bit type field):
// no reply is sent, and this record says when and what was asked.
struct BadDoorbell {
  uint64_t cycle = 0;
  uint32_t type = 0;   // OUT_TYPE then
  uint32_t value = 0;  // the count written
};

struct MailboxConfig {
  unsigned interrupt_pin = 0;   // INT0-INT3
  size_t inbound_depth = 1;     // messages the DSP may have pending
  size_t outbound_depth = 4;    // replies the host may leave untaken
};

class Mailbox : public core::Device {
 public:
  explicit Mailbox(MailboxConfig config = {});

  // ---- the DSP side (bus device) ----
  uint32_t read(uint32_t address, uint64_t cycle) override;
  void write(uint32_t address, uint32_t value, uint64_t cycle) override;
  // Only the doorbell reaches the host (on_reply may post at once); every
  // other access changes only the mailbox, which the host reads between runs.
  bool synchronises(uint32_t address, bool write) const override {
    return write && address == mailbox_reg::kDoorbell;
  }
  // The IN window: the head message's words, zero past its length or with
  // none pending, kept current at every post, IN_ACK and reset.
  const uint32_t* plain_words(core::AddressRange& range) const override {
    range = {mailbox_reg::kInWindow, mailbox_reg::kInWindow + mailbox_reg::kWords - 1};
    return in_window_.data();
  }

  // ---- the host side ----
  enum class PostResult : uint8_t { kAccepted, kOverrun, kTooLong };
  // Posts a message at `cycle`. kOverrun (with an Overrun record and the
  // STATUS flag) if the inbound FIFO is full; kTooLong if over 64 words.
  PostResult post(uint32_t type, std::span<const uint32_t> words, uint64_t cycle);
  std::vector<MailboxMessage> take_replies();
  bool reply_pending() const { return !outbound_.empty(); }
  size_t inbound_pending() const { return inbound_.size(); }
  const std::vector<Overrun>& overruns() const { return overruns_; }
  const std::vector<BadDoorbell>& bad_doorbells() const { return bad_doorbells_; }
  uint64_t posted() const { return posted_; }
  uint64_t replied() const { return replied_; }

  // Interrupt pulses owed to the CPU since the last call (one per accepted
  // post, unless CONTROL bit 2 disables them), and on which pin.
  unsigned take_interrupt_pulses() {
    const unsigned n = pulses_;
    pulses_ = 0;
    return (control_ & 0x4u) ? 0 : n;
  }
  unsigned interrupt_pin() const { return control_ & 0x3u; }
  // Called when the DSP rings the doorbell (e.g. to pulse XF0 or wake the host loop).
  std::function<void(uint64_t cycle)> on_reply;

  void reset();

 private:
  MailboxConfig config_;
  std::deque<MailboxMessage> inbound_;
  std::deque<MailboxMessage> outbound_;
  void refresh_in_window();  // in_window_ from the head message
  std::array<uint32_t, mailbox_reg::kWords> in_window_{};
  std::array<uint32_t, mailbox_reg::kWords> out_window_{};
  uint32_t out_type_ = 0;
  uint32_t control_ = 0;
  uint32_t sticky_ = 0;  // STATUS bits 2-3
  uint32_t in_sequence_ = 0, out_sequence_ = 0;
  uint64_t posted_ = 0, replied_ = 0;
  unsigned pulses_ = 0;
  std::vector<Overrun> overruns_;
  std::vector<BadDoorbell> bad_doorbells_;
};

}  // namespace c30::sim
