#include "host/trace/scara_fields.hpp"

#include <cstdio>

#include "arith/formats.hpp"
#include "firmware/include/scara_protocol.h"

namespace c30::trace {
namespace {

// Joint fields are named as the DBC and the Python package name them (q0, tau3): one name per
// signal wherever a user meets it (c30replay, c30trace, CAN tools).
std::string joint(const char* name, size_t j) { return std::string(name) + std::to_string(j); }

}  // namespace

std::string message_type_name(Direction d, uint32_t type) {
  if (d == Direction::kHostToDsp) {
    if (type == SCARA_MSG_SAMPLE) return "SAMPLE";
    if (type == SCARA_MSG_CONFIG) return "CONFIG";
    if (type == SCARA_MSG_RESET) return "RESET";
  } else {
    if (type == SCARA_MSG_TORQUE) return "TORQUE";
    if (type == SCARA_MSG_ACK) return "ACK";
  }
  char buf[24];
  std::snprintf(buf, sizeof buf, "type 0x%02X", type);
  return buf;
}

Field message_field(Direction d, uint32_t type, const std::vector<uint32_t>& words, size_t k) {
  const Field unknown{"word " + std::to_string(k), FieldKind::kBits};
  if (d == Direction::kHostToDsp && type == SCARA_MSG_SAMPLE && words.size() == SCARA_SAMPLE_WORDS) {
    if (k == SCARA_SAMPLE_INDEX) return {"index", FieldKind::kUnsigned};
    static const char* kNames[SCARA_SAMPLE_STRIDE] = {"q", "qd", "qr", "qrd", "qrdd"};
    const size_t j = (k - SCARA_SAMPLE_JOINT0) / SCARA_SAMPLE_STRIDE, f = (k - SCARA_SAMPLE_JOINT0) % SCARA_SAMPLE_STRIDE;
    return {joint(kNames[f], j), FieldKind::kFloat};
  }
  if (d == Direction::kHostToDsp && type == SCARA_MSG_CONFIG && words.size() >= SCARA_CONFIG_PARAMS) {
    if (k == SCARA_CONFIG_JOINT) return {"joint", FieldKind::kUnsigned};
    if (k == SCARA_CONFIG_KIND) return {"kind", FieldKind::kUnsigned};
    const size_t p = k - SCARA_CONFIG_PARAMS;
    const uint32_t kind = words[SCARA_CONFIG_KIND];
    if ((kind == SCARA_CTRL_ADAPTIVE || kind == SCARA_CTRL_ADAPTIVE_CENTRAL) && p < SCARA_ADAPTIVE_PARAMS) {
      static const char* kBlocks[] = {"w1", "w2", "k1", "k2T", "P0"};
      static const char* kLaws = "pvcbaf";
      return {std::string(kBlocks[p / SCARA_ADAPTIVE_LAWS]) + "_" + kLaws[p % SCARA_ADAPTIVE_LAWS], FieldKind::kFloat};
    }
    if (kind == SCARA_CTRL_PID && p < SCARA_PID_PARAMS) {
      static const char* kPid[] = {"Kp", "KiT", "Kd", "clamp"};
      return {kPid[p], FieldKind::kFloat};
    }
    return {"param " + std::to_string(p), FieldKind::kBits};
  }
  if (d == Direction::kDspToHost && type == SCARA_MSG_TORQUE && words.size() == SCARA_TORQUE_WORDS) {
    if (k == SCARA_TORQUE_INDEX) return {"index", FieldKind::kUnsigned};
    if (k == SCARA_TORQUE_STATUS) return {"status", FieldKind::kBits};
    return {joint("tau", k - SCARA_TORQUE_TAU0), FieldKind::kFloat};
  }
  if (d == Direction::kDspToHost && type == SCARA_MSG_ACK && words.size() == SCARA_ACK_WORDS) {
    static const char* kAck[] = {"answers", "joint", "code"};
    return {kAck[k], k == 0 ? FieldKind::kBits : FieldKind::kUnsigned};
  }
  return unknown;
}

std::string format_field_value(FieldKind kind, uint32_t word) {
  char buf[64];
  switch (kind) {
    case FieldKind::kUnsigned: std::snprintf(buf, sizeof buf, "%u", word); break;
    case FieldKind::kBits: std::snprintf(buf, sizeof buf, "0x%08X", word); break;
    case FieldKind::kFloat: std::snprintf(buf, sizeof buf, "0x%08X (%.9g)", word, single_to_double(word)); break;
  }
  return buf;
}

}  // namespace c30::trace
