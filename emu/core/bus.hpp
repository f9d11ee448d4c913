// The C30's address space (c30-facts.md §3.1) as the CPU and DMA see it:
// internal RAM blocks 0 and 1, the optional internal ROM, the primary and
// expansion external buses with their wait states (§3.3), and memory-mapped
// devices (peripherals, the host mailbox) attached to address ranges.
//
// Every access reports which memory resource served it and how many wait
// states it cost, so the cycle model can apply TI's conflict rules. Accesses
// to reserved or unpopulated addresses are recorded as faults for the CPU to
// report with its PC and cycle (policy: warn once per address, or stop).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace c30::core {

// The memory resources TI's conflict rules distinguish (TI-UG 8-x, c30-facts §5.4).
enum class Resource : uint8_t { kRam0, kRam1, kRom, kPrimaryBus, kExpansionBus, kPeripheralBus, kNone };

const char* resource_name(Resource r);

struct Access {
  Resource resource = Resource::kNone;
  uint8_t wait_states = 0;
  bool device = false;  // read()/write() served it from an attached Device
  // The device said the access may make something happen outside the CPU
  // (Device::synchronises): the run loop must look before the next instruction.
  bool synchronise = false;
};

struct AddressRange {
  uint32_t first = 0;
  uint32_t last = 0;
  bool contains(uint32_t a) const { return a >= first && a <= last; }
};

// A memory-mapped device: peripherals and the mailbox. `cycle` is the CPU
// cycle of the access, so a device can catch up its own state first.
class Device {
 public:
  virtual ~Device() = default;
  virtual uint32_t read(uint32_t address, uint64_t cycle) = 0;
  virtual void write(uint32_t address, uint32_t value, uint64_t cycle) = 0;
  // Extra wait states beyond the bus's own (e.g. a slow host port); 0
  // default. Constant for the device's lifetime (the bus caches its timing).
  virtual uint8_t ready_wait_states() const { return 0; }
  // Whether an access may change something the run loop or the host must see
  // before the CPU goes on (start a transfer, call the host, raise a pin).
  // The CPU ends a batch after such an access. Default: every access.
  virtual bool synchronises(uint32_t /*address*/, bool /*write*/) const { return true; }
  // Registers that read as plain storage: reading them changes nothing and
  // synchronises nothing, and the words at the returned pointer are at any
  // time what read() gives for `range` (the device keeps them current). The
  // CPU then reads them as it reads memory (the mailbox's IN window). Default: none.
  virtual const uint32_t* plain_words(AddressRange& /*range*/) const { return nullptr; }
};

struct BusConfig {
  bool microcomputer_mode = false;  // MC/MP pin: true = internal ROM at 0x000000-0x000FFF
  // External memory that exists (responds) on each bus; anything else on that
  // bus is unmapped. Default: all of the primary and MSTRB address ranges.
  std::vector<AddressRange> primary_memory = {{0x000000, 0x7FFFFF}, {0x80A000, 0xFFFFFF}};
  std::vector<AddressRange> expansion_memory = {{0x800000, 0x801FFF}};
  // Wait states an external memory's own RDY adds (0 = zero-wait SRAM).
  uint8_t primary_ready_wait_states = 0;
  uint8_t expansion_ready_wait_states = 0;
};

enum class FaultKind : uint8_t { kReserved, kUnmapped };

struct BusFault {
  FaultKind kind = FaultKind::kUnmapped;
  uint32_t address = 0;
  bool write = false;
  uint32_t value = 0;  // written value
};

class Bus {
 public:
  static constexpr uint32_t kRam0 = 0x809800;
  static constexpr uint32_t kRam1 = 0x809C00;
  static constexpr uint32_t kRamWords = 0x400;
  static constexpr uint32_t kPrimaryBusControl = 0x808064;
  static constexpr uint32_t kExpansionBusControl = 0x808060;
  static constexpr uint32_t kPrimaryControlReset = 0x000010F8;  // SWW = 11, WTCNT = 7, BNKCMP = 16
  static constexpr uint32_t kExpansionControlReset = 0x000000F8;

  explicit Bus(BusConfig config = {});

  void reset();  // bus-control registers to their reset values (memory is kept)

  uint32_t read(uint32_t address, uint64_t cycle, Access* access = nullptr);
  void write(uint32_t address, uint32_t value, uint64_t cycle, Access* access = nullptr);

  // Loader / debugger access: no wait states, no faults, no device side effects
  // for memory; devices are not touched (peek returns 0 for them).
  uint32_t peek(uint32_t address) const;
  // A peripheral or device register (a timer, the DMA, a serial port, the
  // mailbox): peek cannot show its state (its reads may have side effects).
  bool is_device_register(uint32_t address) const {
    address &= 0xFFFFFFu;
    return device_at(address) != nullptr && address != kPrimaryBusControl && address != kExpansionBusControl;
  }
  bool poke(uint32_t address, uint32_t value);  // false if the address holds no memory

  // The word of internal RAM at `address` (24-bit), or nullptr: the CPU's
  // fast path for the two RAM blocks, which have no wait states or devices.
  uint32_t* internal_ram(uint32_t address) {
    const uint32_t off = address - kRam0;
    return off < 2 * kRamWords ? &ram_[off] : nullptr;
  }
  static Resource ram_block(uint32_t address) {
    return address - kRam0 < kRamWords ? Resource::kRam0 : Resource::kRam1;
  }

  // Where an access would go, without doing it (the cycle model's question).
  Access classify(uint32_t address) const { return classify(address, controls()); }
  // The bus-control registers' values, and where an access would go with
  // other values: the cycle model times a fetch the chip started before a
  // write to them with the values it found (docs/cycle-model.md).
  struct Controls {
    uint32_t primary = kPrimaryControlReset, expansion = kExpansionControlReset;
  };
  Controls controls() const { return {primary_control_, expansion_control_}; }
  Access classify(uint32_t address, Controls controls) const;
  // The values before the most recent write to a bus-control register.
  Controls controls_before_write() const { return controls_before_write_; }
  // The CPU's fast path for external memory: the word's storage and how an
  // access to it is timed, when `address` (24-bit) lies in a page of
  // populated external memory with no device in it, so that an access does
  // nothing but read or write the word; else nullptr (use read()/write()).
  // A small page cache, dropped whenever the map or a bus-control register
  // changes (timing_version()).
  uint32_t* plain_external(uint32_t address, Access& where) {
    const uint32_t page = address >> kPageShift;
    const PlainPage& e = plain_pages_[page % plain_pages_.size()];
    if (e.page == page && e.version == timing_version_) {  // a page that is not plain caches nullptr
      where = e.where;
      return e.words ? &e.words[address & kPageMask] : nullptr;
    }
    return plain_external_miss(address, where);
  }
  // A word of a device's plain_words() and how reading it is timed, when the
  // last device reached (the remembered window) has them; else nullptr (use
  // read()). What read() would give, without its call.
  const uint32_t* plain_device_word(uint32_t address, Access& where) const {
    if (window_.version != timing_version_ || !window_.plain_range.contains(address)) return nullptr;
    where = window_.where;
    where.device = true;  // as read() marks a device's access
    return window_.plain + (address - window_.plain_range.first);
  }
  // Changes whenever what an access to some address costs or reaches may
  // have changed: a device attached, a bus-control register written, reset.
  uint32_t timing_version() const { return timing_version_; }

  // The storage of the word at `address` when reading it is a plain memory
  // read (internal RAM, ROM, allocated external memory with no device and no
  // fault), else nullptr. The pointer stays valid for the bus's lifetime:
  // the CPU's predecoded instructions compare against it.
  const uint32_t* word_storage(uint32_t address) const;
  // Changes whenever attach() changes what an address maps to.
  uint32_t map_version() const { return map_version_; }

  void attach(AddressRange range, Device* device);

  // Faults recorded since the last take_faults().
  bool has_faults() const { return !faults_.empty(); }
  std::vector<BusFault> take_faults();

  uint32_t primary_control() const { return primary_control_; }
  uint32_t expansion_control() const { return expansion_control_; }

 private:
  struct Attached {
    AddressRange range;
    Device* device;
  };
  static constexpr uint32_t kPageShift = 12;
  static constexpr uint32_t kPageMask = (1u << kPageShift) - 1;
  using Page = std::array<uint32_t, 1u << kPageShift>;
  struct PlainPage {
    uint32_t page = UINT32_MAX;
    uint32_t version = 0;
    uint32_t* words = nullptr;
    Access where{};
  };
  uint32_t* plain_external_miss(uint32_t address, Access& where);
  // The device reached last and how every access to its range is timed, so
  // that the next access there skips classify() and the device search (a
  // controller reads the mailbox's IN window word by word). Valid while
  // `version` is timing_version(); only for a range that lies in one 4K page,
  // is timed alike at both ends, overlaps no other device and holds no
  // bus-control register.
  struct DeviceWindow {
    AddressRange range{1, 0};
    Device* device = nullptr;
    uint32_t version = 0;
    Access where{};
    AddressRange plain_range{1, 0};  // the device's plain_words(), if any, inside `range`
    const uint32_t* plain = nullptr;
  };
  Device* window_device(uint32_t address, Access* access) {
    if (window_.version != timing_version_ || !window_.range.contains(address)) return nullptr;
    if (access) *access = window_.where;
    return window_.device;
  }
  void remember_window(uint32_t address, const Access& where);
  bool plain_page(uint32_t first) const;

  uint32_t* external_word(uint32_t address, bool allocate);
  const uint32_t* external_word(uint32_t address) const;
  Device* device_at(uint32_t address) const;
  static uint32_t device_read(Device* d, uint32_t address, uint64_t cycle, Access* access);
  static void device_write(Device* d, uint32_t address, uint32_t value, uint64_t cycle, Access* access);
  bool external_populated(const std::vector<AddressRange>& ranges, uint32_t address) const;
  uint8_t wait_states(uint32_t control, uint8_t ready) const;
  void fault(FaultKind kind, uint32_t address, bool write, uint32_t value);

  BusConfig config_;
  std::array<uint32_t, 2 * kRamWords> ram_{};
  std::vector<uint32_t> rom_;
  std::vector<std::unique_ptr<Page>> pages_;  // external memory, allocated on first write
  std::vector<Attached> devices_;
  uint32_t devices_first_ = 0xFFFFFFFF, devices_last_ = 0;  // the span of all attached ranges
  uint32_t map_version_ = 0;
  uint32_t timing_version_ = 1;  // PlainPage entries start stale (version 0)
  std::array<PlainPage, 16> plain_pages_{};
  DeviceWindow window_{};  // by page & 15: code, constants, the mailbox and the peripherals apart
  uint32_t primary_control_ = kPrimaryControlReset;
  uint32_t expansion_control_ = kExpansionControlReset;
  Controls controls_before_write_{};
  std::vector<BusFault> faults_;
};

}  // namespace c30::core
