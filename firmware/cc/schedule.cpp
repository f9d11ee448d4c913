// -O2 post-pass over one function's emitted lines (emit.cpp calls it):
//
// 1. list scheduling per basic block against the register conflict: an
//    instruction that addresses through a register group (AR0-AR7/IR0/IR1/BK
//    for *ARn, DP for @direct, SP for PUSH/POP) waits 2 cycles when the one
//    before wrote that group in its execute stage, 1 cycle when the one before
//    that did (c30-timing.md §1.3, docs/cycle-model.md). Independent
//    instructions are moved between the write and the use.
// 2. parallel pairs: two adjacent LDF (LDI) loads, a load and a store, or two
//    stores of the same type, in the restricted indirect forms (*ARn, *ARn++,
//    *+ARn(1) ...) and registers R0-R7, become LDF||LDF, LDF||STF or STF||STF
//    (one cycle, one word); a store first only to a surely different address.
// 3. delayed branches: up to three instructions before a branch that the
//    branch (and its compare) does not depend on move behind it, into the
//    slots of BcondD or DBD (1 cycle instead of 4); empty slots get NOPs. Only when at
//    least one slot is filled, and never inside a RPTB block (RE may not be in
//    the slots; TI-UG 7-6).
//
// The instructions are the compiler's own: any mnemonic not listed below is a
// barrier nothing moves across.
#include <algorithm>
#include <cctype>
#include <cstdint>
#include <string>
#include <vector>

#include "cc/ir.hpp"

namespace c30::cc {
namespace {

// register bits: R0-R7 0-7, AR0-AR7 8-15, IR0 16, IR1 17, BK 18, SP 19, DP 20, ST (flags) 21, RC 22, RS 23, RE 24
constexpr int kFlags = 21;
constexpr uint32_t kGroup1 = 0x0007FF00u;  // AR0-AR7, IR0, IR1, BK
constexpr uint32_t kGroupDP = 1u << 20;
constexpr uint32_t kGroupSP = 1u << 19;

int reg_bit(const std::string& s) {
  static const char* const names[] = {"R0", "R1", "R2", "R3", "R4", "R5", "R6", "R7", "AR0", "AR1", "AR2", "AR3", "AR4",
                                      "AR5", "AR6", "AR7", "IR0", "IR1", "BK", "SP", "DP", "ST", "RC", "RS", "RE"};
  for (int i = 0; i < 25; ++i) if (s == names[i]) return i;
  return -1;
}

struct Ins {
  std::vector<std::string> lines;  // comments first, then the instruction (and its || half)
  std::string mn;                  // first mnemonic
  std::vector<std::string> ops;    // its operands
  bool parallel = false;           // a || half follows
  uint32_t reads = 0, writes = 0;  // register bits (flags included)
  bool mem_read = false, mem_write = false;
  uint32_t addr_uses = 0;          // register groups read in decode for addresses
  uint32_t exec_writes = 0;        // register groups written in execute
  bool barrier = true;             // nothing moves across it
  bool is_branch = false;          // B / Bcond to a label: a candidate for the delayed form
};

std::vector<std::string> split_ops(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == ',') { out.push_back(cur); cur.clear(); }
    else if (!std::isspace(static_cast<unsigned char>(c))) cur += c;
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

bool starts(const std::string& s, const char* p) { return s.rfind(p, 0) == 0; }

// An operand: registers read for its value or address, registers it modifies, memory.
void operand(Ins& in, const std::string& o, bool is_dst, bool read_dst) {
  if (o.empty()) return;
  if (o[0] == '*') {
    for (const char* r : {"AR0", "AR1", "AR2", "AR3", "AR4", "AR5", "AR6", "AR7", "IR0", "IR1"})
      if (o.find(r) != std::string::npos) in.reads |= 1u << reg_bit(r);
    in.addr_uses |= kGroup1;
    if (o.find("++") != std::string::npos || o.find("--") != std::string::npos || o.find('%') != std::string::npos) {
      const size_t p = o.find("AR");
      if (p != std::string::npos) in.writes |= 1u << reg_bit(o.substr(p, 3));
    }
    (is_dst ? in.mem_write : in.mem_read) = true;
    return;
  }
  if (o[0] == '@') {
    in.addr_uses |= kGroupDP;
    in.reads |= 1u << 20;
    (is_dst ? in.mem_write : in.mem_read) = true;
    return;
  }
  const int r = reg_bit(o);
  if (r < 0) return;  // an immediate
  if (!is_dst || read_dst) in.reads |= 1u << r;
  if (is_dst) {
    in.writes |= 1u << r;
    if ((1u << r) & (kGroup1 | kGroupDP | kGroupSP)) in.exec_writes |= (1u << r) & kGroup1 ? kGroup1 : (1u << r);
    if (r <= 7) in.writes |= 1u << kFlags;  // R0-R7 destinations set the flags
  }
}

bool is_cond_load(const std::string& mn) {
  return (starts(mn, "LDI") || starts(mn, "LDF")) && mn.size() > 3 && mn != "LDIU" && mn != "LDFU" && mn != "LDF" &&
         mn != "LDI";
}

// Fills in the effects of one half; false if the mnemonic is not one this pass knows.
bool effects(Ins& in, const std::string& mn, const std::vector<std::string>& ops) {
  static const char* const two_op[] = {"ADDI", "SUBI", "SUBRI", "MPYI", "AND", "OR", "XOR", "ANDN", "LSH", "ASH",
                                       "ADDF", "SUBF", "SUBRF", "MPYF", "ADDC", "SUBB"};
  static const char* const unary[] = {"LDI", "LDF", "LDIU", "LDFU", "NOT", "NEGI", "NEGF", "ABSI", "ABSF", "FIX", "FLOAT",
                                      "NORM", "RND", "LDE", "LDM"};
  static const char* const three[] = {"ADDI3", "SUBI3", "MPYI3", "AND3", "OR3", "XOR3", "LSH3", "ASH3", "ADDF3", "SUBF3",
                                      "MPYF3", "ANDN3"};
  auto in_list = [&](const auto& list) {
    for (const char* m : list) if (mn == m) return true;
    return false;
  };
  if (mn == "NOP") return ops.empty();
  if (mn == "CMPI" || mn == "CMPF" || mn == "TSTB") {
    if (ops.size() != 2) return false;
    operand(in, ops[0], false, false);
    operand(in, ops[1], false, false);
    in.writes |= 1u << kFlags;
    return true;
  }
  if (mn == "STI" || mn == "STF") {
    if (ops.size() != 2) return false;
    operand(in, ops[0], false, false);
    operand(in, ops[1], true, false);
    return true;
  }
  const bool cond_load = is_cond_load(mn);
  if (in_list(two_op) || in_list(unary) || cond_load) {
    if (ops.size() != 2) return false;
    operand(in, ops[0], false, false);
    operand(in, ops[1], true, in_list(two_op) || cond_load);
    if (mn == "ADDC" || mn == "SUBB" || cond_load) in.reads |= 1u << kFlags;
    if (cond_load || mn == "LDIU" || mn == "LDFU") in.writes &= ~(1u << kFlags);  // LDIcond (U too) keeps the flags
    return true;
  }
  if (in_list(three)) {
    if (ops.size() != 3) return false;
    operand(in, ops[0], false, false);
    operand(in, ops[1], false, false);
    operand(in, ops[2], true, false);
    return true;
  }
  return false;
}

Ins parse(const std::string& line, const std::string* second) {
  Ins in;
  in.lines.push_back(line);
  if (second) in.lines.push_back(*second);
  auto half = [](const std::string& l, std::string& mn, std::vector<std::string>& ops) {
    const size_t t = l.find('\t');
    const std::string body = l.substr(t + 1);
    const size_t sep = body.find('\t');
    mn = body.substr(0, sep);
    ops = sep == std::string::npos ? std::vector<std::string>{} : split_ops(body.substr(sep + 1));
  };
  half(line, in.mn, in.ops);
  bool known = effects(in, in.mn, in.ops);
  if (second) {
    std::string mn2;
    std::vector<std::string> ops2;
    half(*second, mn2, ops2);
    known = known && effects(in, mn2, ops2);
    in.parallel = true;
  }
  in.barrier = !known;
  // DB ARn,label (DBU): reads and decrements ARn, reads no flags
  const bool db = !second && in.mn == "DB" && in.ops.size() == 2 && in.ops[1].size() > 1 && in.ops[1][0] == 'L' &&
                  reg_bit(in.ops[0]) >= 8 && reg_bit(in.ops[0]) <= 15;
  if (db) {
    in.reads |= 1u << reg_bit(in.ops[0]);
    in.writes |= 1u << reg_bit(in.ops[0]);
    in.exec_writes |= kGroup1;
  }
  if (in.barrier) {  // which barriers read the flags (conditional branches, calls, returns; unknown ones)
    const std::string& m = in.mn;
    const bool plain = m == "B" || m == "BR" || m == "BD" || m == "BRD" || m == "BU" || m == "BUD" || m == "CALL" ||
                       m == "RETS" || m == "RETI" || m == "PUSH" || m == "POP" || m == "PUSHF" || m == "POPF" ||
                       m == "RPTS" || m == "RPTB" || m == "LDP" || m == "NOP" || db;
    if (!plain) in.reads |= 1u << kFlags;
  }
  in.is_branch = !second && in.ops.size() == 1 && in.ops[0].size() > 1 && in.ops[0][0] == 'L' && in.mn.size() <= 3 &&
                 in.mn[0] == 'B' && in.mn != "BR";
  if (db) in.is_branch = true;
  return in;
}

bool conflict(const Ins& a, const Ins& b) {
  const uint32_t fl = 1u << kFlags;
  if ((a.writes & ~fl) & (b.reads | b.writes)) return true;
  if ((a.reads & ~fl) & b.writes) return true;
  if (a.mem_write && (b.mem_read || b.mem_write)) return true;
  if (a.mem_read && b.mem_write) return true;
  return false;
}

// Stall cycles of `x` after `p1` (just before) and `p2` (the one before that).
int stalls(const Ins& x, const Ins* p1, const Ins* p2) {
  if (p1 && (p1->exec_writes & x.addr_uses)) return 2;
  if (p2 && (p2->exec_writes & x.addr_uses)) return 1;
  return 0;
}

constexpr size_t kScheduleWindow = 256;

// Reorders block [b, e) of `v` (no barrier inside) to cut the stalls.
void schedule_block(std::vector<Ins>& v, size_t b, size_t e, const Ins* h1, const Ins* h2) {
  const size_t n = e - b;
  // the flags live out only into a conditional branch (or an unknown barrier) right after
  const bool flags_out = e < v.size() && (v[e].reads & (1u << kFlags));
  if (n < 2) return;
  const uint32_t fl = 1u << kFlags;
  std::vector<std::vector<bool>> before(n, std::vector<bool>(n, false));  // before[j][k]: j must precede k
  for (size_t k = 0; k < n; ++k)
    for (size_t j = 0; j < k; ++j) if (conflict(v[b + j], v[b + k])) before[j][k] = true;
  // flags: a reader keeps its last writer; earlier writers stay before that one; later writers
  // stay after the reader; the block's last writer stays last if a branch reads it
  auto writes_fl = [&](size_t k) { return (v[b + k].writes & fl) != 0; };
  auto reads_fl = [&](size_t k) { return (v[b + k].reads & fl) != 0; };
  for (size_t k = 0; k <= n; ++k) {
    if (k < n ? !reads_fl(k) : !flags_out) continue;
    size_t w = SIZE_MAX;
    for (size_t j = 0; j < k; ++j) if (writes_fl(j)) w = j;
    if (w == SIZE_MAX) continue;
    if (k < n) before[w][k] = true;
    for (size_t j = 0; j < w; ++j) if (writes_fl(j)) before[j][w] = true;
    for (size_t j = k + 1; j < n && k < n; ++j) if (writes_fl(j)) before[k][j] = true;
  }
  // An instruction is ready when every one it must follow is placed: count
  // them once, so each step is a scan of the block, not of the whole matrix
  // (which made a block of a few thousand instructions take minutes).
  std::vector<size_t> waiting_for(n, 0);
  std::vector<std::vector<size_t>> followers(n);
  for (size_t j = 0; j < n; ++j)
    for (size_t k = j + 1; k < n; ++k)
      if (before[j][k]) {
        ++waiting_for[k];
        followers[j].push_back(k);
      }
  std::vector<bool> done(n, false);
  std::vector<Ins> out;
  out.reserve(n);
  const Ins* p1 = h1;
  const Ins* p2 = h2;
  for (size_t step = 0; step < n; ++step) {
    size_t best = SIZE_MAX;
    int best_cost = 99;
    for (size_t k = 0; k < n; ++k) {
      if (done[k] || waiting_for[k] != 0) continue;
      // fewest stalls; among equals an address-register write first (its users come later)
      const int c = 2 * stalls(v[b + k], p1, p2) + (v[b + k].exec_writes ? 0 : 1);
      if (c < best_cost) { best_cost = c; best = k; }
    }
    done[best] = true;
    for (size_t k : followers[best]) --waiting_for[k];
    out.push_back(v[b + best]);
    p2 = p1;
    p1 = &out.back();
    if (out.size() >= 2) p2 = &out[out.size() - 2];
  }
  for (size_t k = 0; k < n; ++k) v[b + k] = std::move(out[k]);
}

// The restricted indirect forms of the parallel instructions (displacement 0 or 1).
bool parallel_mem(const std::string& o) {
  if (o.size() < 4 || o[0] != '*') return false;
  std::string s = o;
  for (const std::string suffix : {"(1)", "(IR0)", "(IR1)"})
    if (s.size() > suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0) s.resize(s.size() - suffix.size());
  const size_t p = s.find("AR");
  if (p == std::string::npos || p + 3 > s.size() || s[p + 2] < '0' || s[p + 2] > '7') return false;
  const std::string pre = s.substr(1, p - 1), post = s.substr(p + 3);
  if (pre.empty()) return post.empty() || post == "++" || post == "--";
  return (pre == "+" || pre == "-" || pre == "++" || pre == "--") && post.empty() && o.find('(') != std::string::npos;
}
bool low_reg(const std::string& r) { return r.size() == 2 && r[0] == 'R' && r[1] >= '0' && r[1] <= '7'; }
std::string ar_of(const std::string& o) { return o.substr(o.find("AR"), 3); }
bool modifies(const std::string& o) { return o.find("++") != std::string::npos || o.find("--") != std::string::npos; }

// *ARn, *+ARn(1), *-ARn(1) of the same ARn name different words; anything else may not.
bool distinct(const std::string& x, const std::string& y) {
  auto offset = [](const std::string& o, int& k) {
    if (modifies(o) || o.find("IR") != std::string::npos) return false;
    k = o[1] == '+' ? 1 : o[1] == '-' ? -1 : 0;
    return true;
  };
  int kx = 0, ky = 0;
  return ar_of(x) == ar_of(y) && offset(x, kx) && offset(y, ky) && kx != ky;
}

// Can a and b (adjacent, a first) be one parallel instruction? The written form goes to `text`.
bool pair(const Ins& a, const Ins& b, std::string& text) {
  if (a.barrier || b.barrier || a.parallel || b.parallel || a.ops.size() != 2 || b.ops.size() != 2) return false;
  const bool fa = a.mn == "LDF" || a.mn == "STF", fb = b.mn == "LDF" || b.mn == "STF";
  const bool ia = a.mn == "LDI" || a.mn == "STI", ib = b.mn == "LDI" || b.mn == "STI";
  if (!((fa && fb) || (ia && ib))) return false;
  const bool la = a.mn[0] == 'L', lb = b.mn[0] == 'L';
  const std::string& ma = la ? a.ops[0] : a.ops[1];
  const std::string& mb = lb ? b.ops[0] : b.ops[1];
  const std::string& ra = la ? a.ops[1] : a.ops[0];
  const std::string& rb = lb ? b.ops[1] : b.ops[0];
  if (!parallel_mem(ma) || !parallel_mem(mb) || !low_reg(ra) || !low_reg(rb) || ra == rb) return false;
  if (ar_of(ma) == ar_of(mb) && (modifies(ma) || modifies(mb))) return false;
  if (la && lb) {  // both read memory: no order between them
    text = "\t" + a.mn + "\t" + ma + "," + ra + "\n||\t" + b.mn + "\t" + mb + "," + rb;
    return true;
  }
  if (la && !lb) {  // the load reads before the store writes, as in the sequence
    text = "\t" + a.mn + "\t" + ma + "," + ra + "\n||\t" + b.mn + "\t" + rb + "," + mb;
    return true;
  }
  // a store first: only where the two addresses differ for sure (same AR, different offsets)
  if (!distinct(ma, mb)) return false;
  if (!la && !lb) {
    text = "\t" + a.mn + "\t" + ra + "," + ma + "\n||\t" + b.mn + "\t" + rb + "," + mb;
    return true;
  }
  text = "\t" + b.mn + "\t" + mb + "," + rb + "\n||\t" + a.mn + "\t" + ra + "," + ma;  // written load first
  return true;
}

// Labels nothing names (a loop's `continue` point, the block labels of lowering) go:
// they would end the basic blocks for nothing.
void drop_unused_labels(std::vector<std::string>& lines) {
  std::vector<std::string> named;
  for (const auto& l : lines)
    if (!l.empty() && (l[0] == '\t' || l[0] == '|')) named.push_back(l);
  auto is_word = [](const std::string& n, size_t p, size_t len) {
    const bool left = p == 0 || !std::isalnum(static_cast<unsigned char>(n[p - 1]));
    const bool right = p + len == n.size() || !std::isalnum(static_cast<unsigned char>(n[p + len]));
    return left && right;
  };
  std::vector<std::string> out;
  for (auto& l : lines) {
    bool local = l.size() > 2 && l[0] == 'L' && l.back() == ':';
    for (size_t i = 1; local && i + 1 < l.size(); ++i) local = std::isdigit(static_cast<unsigned char>(l[i])) != 0;
    if (local) {
      const std::string name = l.substr(0, l.size() - 1);
      bool used = false;
      for (const auto& n : named)
        for (size_t p = n.find(name); p != std::string::npos && !used; p = n.find(name, p + 1)) used = is_word(n, p, name.size());
      if (!used) continue;
    }
    out.push_back(std::move(l));
  }
  lines = std::move(out);
}

}  // namespace

void schedule(std::vector<std::string>& lines) {
  drop_unused_labels(lines);
  // ---- parse: labels and directives stay lines of their own (barriers)
  std::vector<Ins> v;
  std::vector<std::string> pending;  // comments attached to the next instruction
  std::string file_directive;        // -g: the .file line, if the function has one
  std::vector<std::string> rptb_ends;
  bool after_end = false, after_rpts = false;
  std::vector<bool> in_block;  // per Ins: inside a RPTB block
  int open_blocks = 0;
  for (size_t k = 0; k < lines.size(); ++k) {
    const std::string& l = lines[k];
    // Comments and -g's .line directives travel with the instruction they
    // precede, so -g changes no instruction (tests/py/test_source_lines.py);
    // the function's one .file goes back before the first .line at the end.
    if (starts(l, "\t.file")) {
      file_directive = l;
      continue;
    }
    if (!l.empty() && (l[0] == ';' || starts(l, "\t.line"))) {
      pending.push_back(l);
      continue;
    }
    Ins in;
    if (l.size() > 1 && l[0] == '\t' && l[1] != '.') {
      const bool par = k + 1 < lines.size() && starts(lines[k + 1], "||");
      in = parse(l, par ? &lines[k + 1] : nullptr);
      if (par) ++k;
      if (after_end || after_rpts) in.barrier = true;  // RE's instruction / the repeated one stay put
      if (after_end) --open_blocks;
      after_end = after_rpts = false;
      if (in.mn == "RPTS") after_rpts = true;
      if (in.mn == "RPTB" && in.ops.size() == 1) {
        rptb_ends.push_back(in.ops[0] + ":");
        ++open_blocks;
      }
    } else {
      in.lines.push_back(l);
      for (const auto& e : rptb_ends) if (l == e) after_end = true;
    }
    in.lines.insert(in.lines.begin(), pending.begin(), pending.end());
    pending.clear();
    in_block.push_back(open_blocks > 0 || after_end);
    v.push_back(std::move(in));
  }
  // ---- 1. schedule the runs between barriers
  for (size_t b = 0; b < v.size();) {
    if (v[b].barrier) { ++b; continue; }
    size_t e = b;
    while (e < v.size() && !v[e].barrier) ++e;
    // A long run is scheduled in windows: stalls look two instructions back,
    // so a window loses next to nothing, and the work stays linear in the
    // run's length (the dependence matrix is quadratic in the window's).
    e = std::min(e, b + kScheduleWindow);
    const Ins* h1 = b > 0 && !v[b - 1].mn.empty() ? &v[b - 1] : nullptr;
    const Ins* h2 = b > 1 && h1 && !v[b - 2].mn.empty() ? &v[b - 2] : nullptr;
    schedule_block(v, b, e, h1, h2);
    b = e;
  }
  // ---- 2. parallel pairs (a pair sets no flags for LDF||LDF: only where none is read next)
  for (size_t k = 0; k + 1 < v.size(); ++k) {
    std::string text;
    if (!pair(v[k], v[k + 1], text)) continue;
    if (v[k + 1].mn[0] == 'L' && v[k].mn[0] == 'L') {
      bool read_next = false;
      for (size_t j = k + 2; j < v.size(); ++j) {
        if (v[j].mn.empty()) continue;
        if (v[j].reads & (1u << kFlags)) read_next = true;
        if (read_next || (v[j].writes & (1u << kFlags))) break;
      }
      if (read_next) continue;
    }
    const std::string second = text.substr(text.find('\n') + 1);
    Ins merged = parse(text.substr(0, text.find('\n')), &second);
    // the comments of both halves go first
    std::vector<std::string> notes(v[k].lines.begin(), v[k].lines.end() - 1);
    notes.insert(notes.end(), v[k + 1].lines.begin(), v[k + 1].lines.end() - 1);
    merged.lines.insert(merged.lines.begin(), notes.begin(), notes.end());
    merged.barrier = false;
    v[k] = std::move(merged);
    v.erase(v.begin() + static_cast<std::ptrdiff_t>(k + 1));
    in_block.erase(in_block.begin() + static_cast<std::ptrdiff_t>(k + 1));
  }
  // ---- 3. delayed branches
  for (size_t k = 0; k < v.size(); ++k) {
    if (!v[k].is_branch || in_block[k]) continue;
    const bool cond = v[k].mn != "B" && v[k].mn != "DB";  // (DB reads no flags)
    std::vector<size_t> stay{k}, moved;
    for (size_t j = k; j-- > 0 && moved.size() < 3;) {
      const Ins& x = v[j];
      if (x.barrier || x.mn.empty()) break;
      bool free = true;
      const uint32_t fl = 1u << kFlags;
      for (size_t s : stay) {
        if (conflict(x, v[s]) || conflict(v[s], x)) free = false;
        if (s != k && (((x.writes & fl) && (v[s].reads & fl)) || ((x.reads & fl) && (v[s].writes & fl)))) free = false;
      }
      // the flags the branch reads: their last writer stays before it
      if (cond && (x.writes & (1u << kFlags))) {
        bool later_writer = false;
        for (size_t s : stay) if (s != k && (v[s].writes & (1u << kFlags))) later_writer = true;
        if (!later_writer) free = false;
      }
      if (free) moved.insert(moved.begin(), j);
      else stay.push_back(j);
    }
    if (moved.empty()) continue;
    std::vector<Ins> slots;
    for (size_t j : moved) slots.push_back(v[j]);
    while (slots.size() < 3) slots.push_back(parse("\tNOP", nullptr));
    for (Ins& x : slots) x.barrier = true;  // the slots belong to this branch now
    std::string ops = v[k].ops[0];
    for (size_t o = 1; o < v[k].ops.size(); ++o) ops += "," + v[k].ops[o];
    v[k].lines.back() = "\t" + v[k].mn + "D\t" + ops;
    v[k].is_branch = false;
    v.insert(v.begin() + static_cast<std::ptrdiff_t>(k + 1), slots.begin(), slots.end());
    in_block.insert(in_block.begin() + static_cast<std::ptrdiff_t>(k + 1), slots.size(), false);
    for (size_t i = moved.size(); i-- > 0;) {
      v.erase(v.begin() + static_cast<std::ptrdiff_t>(moved[i]));
      in_block.erase(in_block.begin() + static_cast<std::ptrdiff_t>(moved[i]));
    }
    k = k - moved.size() + 3;
  }
  std::vector<std::string> out;
  for (const Ins& in : v) out.insert(out.end(), in.lines.begin(), in.lines.end());
  for (const auto& l : pending) out.push_back(l);
  if (!file_directive.empty()) {
    auto first_line = std::find_if(out.begin(), out.end(), [](const std::string& l) { return starts(l, "\t.line"); });
    out.insert(first_line, file_directive);
  }
  lines = std::move(out);
}

}  // namespace c30::cc
