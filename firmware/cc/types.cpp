// Types of the c30cc subset. Every scalar (char, short, int, long, float,
// double, pointers, enums) is one 32-bit word: the C30 addresses words only.
#include "cc/cc.hpp"

namespace c30::cc {

TypeP make_type(TK k, bool is_unsigned) {
  auto t = std::make_shared<Type>();
  t->kind = k;
  t->is_unsigned = is_unsigned;
  return t;
}

TypeP pointer_to(TypeP base) {
  auto t = make_type(TK::kPtr);
  t->base = std::move(base);
  return t;
}

TypeP array_of(TypeP base, int len) {
  auto t = make_type(TK::kArray);
  t->base = std::move(base);
  t->len = len;
  return t;
}

TypeP unqualified(const TypeP& t) {
  if (!t->is_const && !t->is_volatile) return t;
  auto u = std::make_shared<Type>(*t);
  u->is_const = u->is_volatile = false;
  return u;
}

TypeP qualified(const TypeP& t, bool c, bool v) {
  if ((!c || t->is_const) && (!v || t->is_volatile)) return t;
  auto u = std::make_shared<Type>(*t);
  u->is_const = u->is_const || c;
  u->is_volatile = u->is_volatile || v;
  return u;
}

bool is_integer(const Type& t) {
  return t.kind == TK::kChar || t.kind == TK::kShort || t.kind == TK::kInt || t.kind == TK::kLong || t.kind == TK::kEnum;
}
bool is_float(const Type& t) { return t.kind == TK::kFloat || t.kind == TK::kDouble; }
bool is_unsigned_int(const Type& t) { return is_integer(t) && t.is_unsigned; }

int size_words(const Type& t) {
  switch (t.kind) {
    case TK::kVoid: case TK::kFunc: return 1;
    case TK::kArray: return t.len < 0 ? 0 : t.len * size_words(*t.base);
    case TK::kStruct: return t.sdef ? t.sdef->size : 0;
    default: return 1;
  }
}

bool has_incomplete_struct(const Type& t) {
  if (t.kind == TK::kArray) return has_incomplete_struct(*t.base);
  return t.kind == TK::kStruct && (!t.sdef || !t.sdef->complete);
}

std::string sizeof_error(const Type& t) {
  if (t.kind == TK::kVoid) return "invalid application of 'sizeof' to a void type";
  if (t.kind == TK::kFunc) return "invalid application of 'sizeof' to a function type";
  if (has_incomplete_struct(t) || (t.kind == TK::kArray && t.len < 0))
    return "invalid application of 'sizeof' to incomplete type '" + type_name(t) + "'";
  return "";
}

bool same_type(const Type& a, const Type& b) {
  if (a.kind != b.kind) {
    return false;
  }
  switch (a.kind) {
    case TK::kPtr: return same_type(*a.base, *b.base);
    case TK::kArray: return (a.len == b.len || a.len < 0 || b.len < 0) && same_type(*a.base, *b.base);
    case TK::kStruct: return a.sdef == b.sdef;
    case TK::kFunc:
      if (!same_type(*a.base, *b.base)) return false;
      if (!a.has_proto || !b.has_proto) return true;
      if (a.params.size() != b.params.size()) return false;
      for (size_t i = 0; i < a.params.size(); ++i) if (!same_type(*unqualified(a.params[i]), *unqualified(b.params[i]))) return false;
      return true;
    default: return a.is_unsigned == b.is_unsigned;
  }
}

std::string type_name(const Type& t) {
  std::string q = std::string(t.is_const ? "const " : "") + (t.is_volatile ? "volatile " : "");
  switch (t.kind) {
    case TK::kVoid: return q + "void";
    case TK::kChar: return q + (t.is_unsigned ? "unsigned char" : "char");
    case TK::kShort: return q + (t.is_unsigned ? "unsigned short" : "short");
    case TK::kInt: return q + (t.is_unsigned ? "unsigned int" : "int");
    case TK::kLong: return q + (t.is_unsigned ? "unsigned long" : "long");
    case TK::kFloat: return q + "float";
    case TK::kDouble: return q + "double";
    case TK::kEnum: return q + "enum";
    case TK::kPtr: {
      if (t.base->kind == TK::kFunc) return type_name(*t.base->base) + " (*)(...)";
      return type_name(*t.base) + " *" + (t.is_const ? "const" : "");
    }
    case TK::kArray: return type_name(*t.base) + "[" + (t.len >= 0 ? std::to_string(t.len) : "") + "]";
    case TK::kStruct: return q + "struct " + (t.sdef && !t.sdef->tag.empty() ? t.sdef->tag : "<anonymous>");
    case TK::kFunc: return type_name(*t.base) + " (...)";
  }
  return "?";
}

NodeP new_node(NK k, Loc at) {
  auto n = std::make_shared<Node>();
  n->kind = k;
  n->loc = at;
  return n;
}

}  // namespace c30::cc
