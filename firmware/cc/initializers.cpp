// Brace elision (C11 6.7.9p20): `int m[2][2] = {1, 2, 3, 4}` is
// `{{1, 2}, {3, 4}}`. The parser reshapes every brace list it reads for an
// aggregate so that each entry stands for one element or member; the checker
// and the lowering then see only fully braced initialisers.
#include "cc/cc.hpp"

namespace c30::cc {

namespace {

bool is_aggregate(const Type& t) { return t.kind == TK::kArray || t.kind == TK::kStruct; }

// An arithmetic expression of literals only (1, -2.5f, 'a', 3 << 2, sizeof x):
// it can only be a scalar, so it may start an elided sub-list.
bool literal_arithmetic(const Node& n) {
  switch (n.kind) {
    case NK::kNum: case NK::kFNum: case NK::kSizeofType: case NK::kSizeofExpr: return true;
    case NK::kNeg: case NK::kPlus: case NK::kBitNot: case NK::kNot: case NK::kCast: return literal_arithmetic(*n.lhs);
    case NK::kBinary: case NK::kLogAnd: case NK::kLogOr: return literal_arithmetic(*n.lhs) && literal_arithmetic(*n.rhs);
    case NK::kCond: return literal_arithmetic(*n.cond) && literal_arithmetic(*n.then) && literal_arithmetic(*n.els);
    default: return false;
  }
}

// Whether an unbraced entry initialises the aggregate sub-object `sub` whole:
// a string literal for a char array, or for a struct any expression that may
// have its type (the parser does not know types yet: only literals elide).
bool initialises_whole(const Init& entry, const Type& sub) {
  if (!entry.expr) return false;
  if (sub.kind == TK::kArray) return sub.base->kind == TK::kChar && entry.expr->kind == NK::kStr;
  return !literal_arithmetic(*entry.expr);
}

void reshape(Init& list, const Type& type);

// The entries of `items` from `pos` that make up the elements (or members) of
// `type`, as many as it has, each an aggregate's own sub-list.
std::vector<Init> take(const Type& type, std::vector<Init>& items, size_t& pos) {
  std::vector<Init> out;
  const size_t count = type.kind == TK::kArray ? (type.len >= 0 ? static_cast<size_t>(type.len) : SIZE_MAX)
                       : type.sdef && type.sdef->complete ? type.sdef->members.size()
                                                          : 0;
  for (size_t k = 0; k < count && pos < items.size(); ++k) {
    const Type& sub = type.kind == TK::kArray ? *type.base : *type.sdef->members[k].type;
    Init& entry = items[pos];
    if (entry.is_list) {
      if (is_aggregate(sub)) reshape(entry, sub);
      out.push_back(std::move(entry));
      ++pos;
    } else if (!is_aggregate(sub) || initialises_whole(entry, sub)) {
      out.push_back(std::move(entry));
      ++pos;
    } else {
      Init group;  // the braces left out around `sub`'s entries
      group.is_list = true;
      group.loc = entry.loc;
      group.list = take(sub, items, pos);
      out.push_back(std::move(group));
    }
  }
  return out;
}

void reshape(Init& list, const Type& type) {
  std::vector<Init> items = std::move(list.list);
  size_t pos = 0;
  list.list = take(type, items, pos);
  // What is left over stays, so that the checker reports the first excess entry.
  for (; pos < items.size(); ++pos) list.list.push_back(std::move(items[pos]));
}

}  // namespace

void elide_braces(Init& init, const Type& type) {
  if (init.is_list && is_aggregate(type)) reshape(init, type);
}

}  // namespace c30::cc
