#include "core/bus.hpp"

#include <algorithm>

namespace c30::core {

namespace {

constexpr uint32_t kAddressMask = 0xFFFFFF;
constexpr uint32_t kPeripheralFirst = 0x808000;
constexpr uint32_t kPeripheralLast = 0x8097FF;
constexpr uint32_t kRomWords = 0x1000;
constexpr uint32_t kPrimaryWritable = 0x1FFE;  // HOLDST (bit 0) is read-only
constexpr uint32_t kExpansionWritable = 0xF8;   // SWW and WTCNT only (c30-facts §3.3)

bool in(uint32_t a, uint32_t first, uint32_t last) { return a >= first && a <= last; }

// The expansion bus's two reserved 8K ranges (c30-facts.md §3.1); the rest is unmapped.
FaultKind expansion_fault(uint32_t a) {
  return in(a, 0x802000, 0x803FFF) || in(a, 0x806000, 0x807FFF) ? FaultKind::kReserved : FaultKind::kUnmapped;
}

}  // namespace

const char* resource_name(Resource r) {
  switch (r) {
    case Resource::kRam0: return "RAM0";
    case Resource::kRam1: return "RAM1";
    case Resource::kRom: return "ROM";
    case Resource::kPrimaryBus: return "primary bus";
    case Resource::kExpansionBus: return "expansion bus";
    case Resource::kPeripheralBus: return "peripheral bus";
    case Resource::kNone: break;
  }
  return "none";
}

Bus::Bus(BusConfig config) : config_(std::move(config)), pages_(1u << (24 - kPageShift)) {
  if (config_.microcomputer_mode) rom_.assign(kRomWords, 0);
}

void Bus::reset() {
  primary_control_ = kPrimaryControlReset;
  expansion_control_ = kExpansionControlReset;
  controls_before_write_ = controls();
  ++timing_version_;
}

uint32_t* Bus::plain_external_miss(uint32_t address, Access& where) {
  address &= kAddressMask;
  const uint32_t first = address & ~kPageMask;
  PlainPage& e = plain_pages_[(first >> kPageShift) % plain_pages_.size()];
  e = {first >> kPageShift, timing_version_, nullptr, Access{}};
  if (plain_page(first)) e.words = external_word(first, true);
  e.where = classify(first);
  where = e.where;
  return e.words ? &e.words[address & kPageMask] : nullptr;
}

// A page qualifies when both its ends classify to the same external bus with
// the same wait states, one populated range holds it whole, and no device
// range touches it: then every word of it is plain memory timed alike.
bool Bus::plain_page(uint32_t first) const {
  const uint32_t last = first + kPageMask;
  const Access a = classify(first), b = classify(last);
  if (a.resource != b.resource || a.wait_states != b.wait_states) return false;
  if (a.resource != Resource::kPrimaryBus && a.resource != Resource::kExpansionBus) return false;
  if (devices_first_ <= last && devices_last_ >= first) {
    for (const Attached& d : devices_) {
      if (d.range.first <= last && d.range.last >= first) return false;
    }
  }
  const auto& ranges = a.resource == Resource::kPrimaryBus ? config_.primary_memory : config_.expansion_memory;
  return std::any_of(ranges.begin(), ranges.end(), [&](const AddressRange& r) { return r.first <= first && r.last >= last; });
}

// SWW (bits 4-3) combines the external RDY with the internal count WTCNT
// (bits 7-5). RDY and the internal ready are active low and are ANDed (10:
// ready when either is) or ORed (11: ready only when both are); at reset
// SWW = 11 and WTCNT = 7, so zero-wait memory still costs 7 wait states
// (c30-facts.md §3.3; docs/fidelity.md W1).
uint8_t Bus::wait_states(uint32_t control, uint8_t ready) const {
  const uint32_t sww = (control >> 3) & 3u;
  const auto wtcnt = static_cast<uint8_t>((control >> 5) & 7u);
  switch (sww) {
    case 0: return ready;
    case 1: return wtcnt;
    case 2: return std::min(ready, wtcnt);
    default: return std::max(ready, wtcnt);
  }
}

Access Bus::classify(uint32_t address, Controls controls) const {
  address &= kAddressMask;
  if (in(address, kRam0, kRam0 + kRamWords - 1)) return {Resource::kRam0, 0};
  if (in(address, kRam1, kRam1 + kRamWords - 1)) return {Resource::kRam1, 0};
  if (address < kRomWords && config_.microcomputer_mode) return {Resource::kRom, 0};
  if (in(address, kPeripheralFirst, kPeripheralLast)) return {Resource::kPeripheralBus, 0};
  if (in(address, 0x800000, 0x807FFF)) {
    uint8_t ready = config_.expansion_ready_wait_states;
    if (const Device* d = device_at(address)) ready = d->ready_wait_states();
    return {Resource::kExpansionBus, wait_states(controls.expansion, ready)};
  }
  uint8_t ready = config_.primary_ready_wait_states;
  if (const Device* d = device_at(address)) ready = d->ready_wait_states();
  return {Resource::kPrimaryBus, wait_states(controls.primary, ready)};
}

Device* Bus::device_at(uint32_t address) const {
  if (address < devices_first_ || address > devices_last_) return nullptr;  // most accesses: no device near
  for (const Attached& a : devices_) {
    if (a.range.contains(address)) return a.device;
  }
  return nullptr;
}

void Bus::attach(AddressRange range, Device* device) {
  devices_.push_back({range, device});
  devices_first_ = std::min(devices_first_, range.first);
  devices_last_ = std::max(devices_last_, range.last);
  ++map_version_;
  ++timing_version_;
}

const uint32_t* Bus::word_storage(uint32_t address) const {
  address &= kAddressMask;
  switch (classify(address).resource) {
    case Resource::kRam0:
    case Resource::kRam1: return &ram_[address - kRam0];
    case Resource::kRom: return &rom_[address];
    case Resource::kExpansionBus:
      if (device_at(address) || !external_populated(config_.expansion_memory, address)) return nullptr;
      return external_word(address);
    case Resource::kPrimaryBus:
      if (device_at(address) || !external_populated(config_.primary_memory, address)) return nullptr;
      return external_word(address);
    case Resource::kPeripheralBus:
    case Resource::kNone: return nullptr;
  }
  return nullptr;
}

bool Bus::external_populated(const std::vector<AddressRange>& ranges, uint32_t address) const {
  return std::any_of(ranges.begin(), ranges.end(), [&](const AddressRange& r) { return r.contains(address); });
}

uint32_t* Bus::external_word(uint32_t address, bool allocate) {
  auto& page = pages_[address >> kPageShift];
  if (!page) {
    if (!allocate) return nullptr;
    page = std::make_unique<Page>();
    page->fill(0);
  }
  return &(*page)[address & ((1u << kPageShift) - 1)];
}

const uint32_t* Bus::external_word(uint32_t address) const {
  const auto& page = pages_[address >> kPageShift];
  return page ? &(*page)[address & ((1u << kPageShift) - 1)] : nullptr;
}

void Bus::fault(FaultKind kind, uint32_t address, bool write, uint32_t value) {
  faults_.push_back({kind, address, write, value});
}

std::vector<BusFault> Bus::take_faults() {
  std::vector<BusFault> out;
  out.swap(faults_);
  return out;
}

uint32_t Bus::device_read(Device* d, uint32_t address, uint64_t cycle, Access* access) {
  if (access) {
    access->device = true;
    access->synchronise = d->synchronises(address, false);
  }
  return d->read(address, cycle);
}

void Bus::device_write(Device* d, uint32_t address, uint32_t value, uint64_t cycle, Access* access) {
  if (access) {
    access->device = true;
    access->synchronise = d->synchronises(address, true);
  }
  d->write(address, value, cycle);
}

void Bus::remember_window(uint32_t address, const Access& where) {
  const Attached* mine = nullptr;  // the range device_at() found
  for (const Attached& a : devices_) {
    if (a.range.contains(address)) {
      mine = &a;
      break;
    }
  }
  if (!mine) return;
  const AddressRange r = mine->range;
  if ((r.first >> kPageShift) != (r.last >> kPageShift)) return;
  if (r.contains(kPrimaryBusControl) || r.contains(kExpansionBusControl)) return;
  for (const Attached& a : devices_) {
    if (&a != mine && a.range.first <= r.last && a.range.last >= r.first) return;
  }
  const Access first = classify(r.first), last = classify(r.last);
  if (first.resource != where.resource || last.resource != where.resource || first.wait_states != where.wait_states ||
      last.wait_states != where.wait_states) {
    return;
  }
  window_ = {r, mine->device, timing_version_, where};
  AddressRange plain{1, 0};
  // (Not on the peripheral bus: every access there ends the CPU's batch.)
  if (const uint32_t* words = mine->device->plain_words(plain);
      words && where.resource != Resource::kPeripheralBus && r.contains(plain.first) && r.contains(plain.last)) {
    window_.plain_range = plain;
    window_.plain = words;
  }
}

uint32_t Bus::read(uint32_t address, uint64_t cycle, Access* access) {
  address &= kAddressMask;
  if (Device* d = window_device(address, access)) return device_read(d, address, cycle, access);
  const Access where = classify(address);
  if (access) *access = where;
  switch (where.resource) {
    case Resource::kRam0:
    case Resource::kRam1: return ram_[address - kRam0];
    case Resource::kRom: return rom_[address];
    case Resource::kPeripheralBus:
      if (address == kPrimaryBusControl) return primary_control_;
      if (address == kExpansionBusControl) return expansion_control_;
      if (Device* d = device_at(address)) {
        remember_window(address, where);
        return device_read(d, address, cycle, access);
      }
      fault(FaultKind::kReserved, address, false, 0);
      return 0;
    case Resource::kExpansionBus:
      if (Device* d = device_at(address)) {
        remember_window(address, where);
        return device_read(d, address, cycle, access);
      }
      if (!external_populated(config_.expansion_memory, address)) {
        fault(expansion_fault(address), address, false, 0);
        return 0;
      }
      break;
    case Resource::kPrimaryBus:
      if (Device* d = device_at(address)) {
        remember_window(address, where);
        return device_read(d, address, cycle, access);
      }
      if (!external_populated(config_.primary_memory, address)) {
        fault(FaultKind::kUnmapped, address, false, 0);
        return 0;
      }
      break;
    case Resource::kNone: return 0;
  }
  const uint32_t* w = external_word(address);
  return w ? *w : 0;
}

void Bus::write(uint32_t address, uint32_t value, uint64_t cycle, Access* access) {
  address &= kAddressMask;
  if (Device* d = window_device(address, access)) return device_write(d, address, value, cycle, access);
  const Access where = classify(address);
  if (access) *access = where;
  switch (where.resource) {
    case Resource::kRam0:
    case Resource::kRam1: ram_[address - kRam0] = value; return;
    case Resource::kRom: return;  // mask ROM: writes have no effect
    case Resource::kPeripheralBus:
      if (address == kPrimaryBusControl) {
        controls_before_write_ = controls();
        primary_control_ = (primary_control_ & ~kPrimaryWritable) | (value & kPrimaryWritable);
        ++timing_version_;
        return;
      }
      if (address == kExpansionBusControl) {
        controls_before_write_ = controls();
        expansion_control_ = (expansion_control_ & ~kExpansionWritable) | (value & kExpansionWritable);
        ++timing_version_;
        return;
      }
      if (Device* d = device_at(address)) {
        remember_window(address, where);
        return device_write(d, address, value, cycle, access);
      }
      fault(FaultKind::kReserved, address, true, value);
      return;
    case Resource::kExpansionBus:
      if (Device* d = device_at(address)) {
        remember_window(address, where);
        return device_write(d, address, value, cycle, access);
      }
      if (!external_populated(config_.expansion_memory, address)) {
        fault(expansion_fault(address), address, true, value);
        return;
      }
      break;
    case Resource::kPrimaryBus:
      if (Device* d = device_at(address)) {
        remember_window(address, where);
        return device_write(d, address, value, cycle, access);
      }
      if (!external_populated(config_.primary_memory, address)) {
        fault(FaultKind::kUnmapped, address, true, value);
        return;
      }
      break;
    case Resource::kNone: return;
  }
  *external_word(address, true) = value;
}

uint32_t Bus::peek(uint32_t address) const {
  address &= kAddressMask;
  switch (classify(address).resource) {
    case Resource::kRam0:
    case Resource::kRam1: return ram_[address - kRam0];
    case Resource::kRom: return rom_[address];
    case Resource::kPeripheralBus:
      if (address == kPrimaryBusControl) return primary_control_;
      if (address == kExpansionBusControl) return expansion_control_;
      return 0;
    default: {
      const uint32_t* w = external_word(address);
      return w ? *w : 0;
    }
  }
}

bool Bus::poke(uint32_t address, uint32_t value) {
  address &= kAddressMask;
  switch (classify(address).resource) {
    case Resource::kRam0:
    case Resource::kRam1: ram_[address - kRam0] = value; return true;
    case Resource::kRom: rom_[address] = value; return true;  // the loader programs the ROM
    case Resource::kPeripheralBus: return false;
    case Resource::kExpansionBus:
      if (device_at(address) || !external_populated(config_.expansion_memory, address)) return false;
      break;
    case Resource::kPrimaryBus:
      if (device_at(address) || !external_populated(config_.primary_memory, address)) return false;
      break;
    case Resource::kNone: return false;
  }
  *external_word(address, true) = value;
  return true;
}

}  // namespace c30::core
