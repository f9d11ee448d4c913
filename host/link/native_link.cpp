#include "host/link/native_link.hpp"

#include <stdexcept>
#include <string>
#include <vector>

extern "C" {
#include "firmware/controllers/scara_controller.h"
}

namespace c30::link {

namespace {
bool g_in_use = false;  // the C controller has one global state
}

NativeLink::NativeLink() {
  if (g_in_use) throw std::logic_error("NativeLink: only one native controller may exist at a time");
  g_in_use = true;
}

NativeLink::~NativeLink() { g_in_use = false; }

void NativeLink::configure(const ControllerParameters& parameters) {
  for (int j = 0; j < kJoints; ++j) {
    std::vector<float> block(parameters[j].values.begin(), parameters[j].values.end());
    const unsigned code = scara_configure(static_cast<unsigned>(j), parameters[j].kind, block.data(),
                                          static_cast<unsigned>(block.size()));
    if (code != SCARA_ACK_OK)
      throw std::runtime_error("native controller refused joint " + std::to_string(j + 1) +
                               "'s parameters (code " + std::to_string(code) + ")");
  }
  scara_reset();
}

SampleReply NativeLink::exchange(const SampleInput& input) {
  float in[kJoints * SCARA_SAMPLE_STRIDE];
  for (size_t i = 0; i < input.joints.size(); ++i) in[i] = static_cast<float>(input.joints[i]);
  float tau[kJoints];
  SampleReply reply;
  reply.status = scara_compute(in, tau);
  reply.replied = true;
  for (int j = 0; j < kJoints; ++j) reply.tau[j] = tau[j];
  return reply;
}

}  // namespace c30::link
