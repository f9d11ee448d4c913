// The controller C of firmware/controllers compiled by the host compiler
// (IEEE single precision, no FMA contraction): the reference run of the
// host-native cross-check (docs/experiments.md §5). One instance at a time:
// the C keeps its state in file-scope statics, as the firmware does.
#pragma once

#include "host/link/controller_link.hpp"

namespace c30::link {

class NativeLink : public ControllerLink {
 public:
  NativeLink();
  ~NativeLink() override;
  NativeLink(const NativeLink&) = delete;
  NativeLink& operator=(const NativeLink&) = delete;

  void configure(const ControllerParameters& parameters) override;
  SampleReply exchange(const SampleInput& input) override;
  std::string name() const override { return "native"; }
};

}  // namespace c30::link
