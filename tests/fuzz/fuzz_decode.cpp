// Fuzz target: the instruction decoder, disassembler and encoder (emu/isa/),
// driven by instruction words.
//
// The input is read as little-endian 32-bit words (a short tail is padded with
// zero bytes). For every word w:
//   * decode(w) must not crash or trip a sanitizer, for both silicon options;
//   * if w is legal: encode(*row, operands) must succeed and give w again;
//     disassemble() must be non-empty, must not be ".word ...", must be the same
//     through the word overload and DisassembledParts::joined(), and must have
//     a second half exactly for parallel rows; describe_illegal() is empty;
//     it must also disassemble (non-empty) at another address, with a symbol
//     lookup and with the exact float style;
//   * if w is illegal: there is a reason, describe_illegal() says something,
//     and the disassembly is ".word 0x........";
//   * silicon: a word legal for any C30 is legal, as the same row, on rev 7
//     silicon; a word legal only on rev 7 is illegal for kAnyC30 with reason
//     kLaterSilicon.
// A violated property aborts (FUZZ_CHECK), which libFuzzer reports as a crash.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include "fuzz_check.hpp"
#include "isa/decoder.hpp"
#include "isa/disassembler.hpp"
#include "isa/encoder.hpp"
#include "isa/foreign_encodings.hpp"

using namespace c30::isa;
using c30::fuzz::hex32;

namespace {

void check_word(uint32_t w) {
  const DecodedInstruction d = decode(w);
  const DecodedInstruction d_any = decode(w, DecodeOptions{Silicon::kAnyC30});
  (void)foreign_form(w);
  FUZZ_CHECK(d.word == w, "decode() did not keep the word " + hex32(w));

  if (!d.legal()) {
    FUZZ_CHECK(d.illegal != IllegalReason::kNone, "illegal word without a reason: " + hex32(w));
    FUZZ_CHECK(!describe_illegal(d).empty(), "illegal word with an empty explanation: " + hex32(w));
    const std::string text = disassemble(d);
    FUZZ_CHECK(text.rfind(".word ", 0) == 0, "illegal word " + hex32(w) + " disassembles as '" + text + "'");
    FUZZ_CHECK(!d_any.legal(), "word " + hex32(w) + " legal for kAnyC30 but not for kRev7");
    return;
  }

  FUZZ_CHECK(d.illegal == IllegalReason::kNone, "legal word with an illegal reason: " + hex32(w));
  FUZZ_CHECK(describe_illegal(d).empty(), "legal word " + hex32(w) + " explained as illegal: " + describe_illegal(d));
  FUZZ_CHECK(d.row->matches(w), "decoded row does not match its own word " + hex32(w));

  const EncodeResult e = encode(*d.row, d.operands);
  FUZZ_CHECK(e.ok(), "encode(decode(w)) failed for w = " + hex32(w) + " (" + std::string(d.row->mnemonic) +
                         "): " + describe_error(e));
  FUZZ_CHECK(e.word == w, "encode(decode(w)) = " + hex32(e.word) + " != w = " + hex32(w) + " (" +
                              std::string(d.row->mnemonic) + ")");

  const std::string text = disassemble(d);
  FUZZ_CHECK(!text.empty(), "empty disassembly of legal word " + hex32(w));
  FUZZ_CHECK(text.rfind(".word", 0) != 0, "legal word " + hex32(w) + " disassembles as '" + text + "'");
  FUZZ_CHECK(disassemble(w) == text, "disassemble(word) != disassemble(decode(word)) for " + hex32(w));
  const DisassembledParts parts = disassemble_parts(d);
  FUZZ_CHECK(parts.joined() == text, "disassemble_parts().joined() != disassemble() for " + hex32(w));
  FUZZ_CHECK(parts.second.empty() != d.row->is_parallel(),
             "parallel row and second half disagree for " + hex32(w) + ": '" + text + "'");

  DisassemblyOptions options;
  options.address = (w * 2654435761u) & 0xFFFFFFu;
  options.floats = FloatStyle::kExact;
  options.symbols = [w](uint32_t address) { return (address ^ w) & 1u ? std::string("label_") + std::to_string(address) : std::string(); };
  FUZZ_CHECK(!disassemble(d, options).empty(), "empty disassembly (address/symbols/exact floats) of " + hex32(w));

  if (d_any.legal()) {
    FUZZ_CHECK(d_any.row == d.row, "silicon option changes the row of " + hex32(w));
    FUZZ_CHECK(d_any.operands == d.operands, "silicon option changes the operands of " + hex32(w));
  } else {
    FUZZ_CHECK(d.row->silicon == Silicon::kRev7 && d_any.illegal == IllegalReason::kLaterSilicon,
               "word " + hex32(w) + " legal on rev 7 is illegal for kAnyC30 for another reason: " + describe_illegal(d_any));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  for (size_t i = 0; i < size; i += 4) {
    uint8_t b[4] = {0, 0, 0, 0};
    std::memcpy(b, data + i, size - i < 4 ? size - i : 4);
    check_word(static_cast<uint32_t>(b[0]) | static_cast<uint32_t>(b[1]) << 8 | static_cast<uint32_t>(b[2]) << 16 |
               static_cast<uint32_t>(b[3]) << 24);
  }
  return 0;
}
