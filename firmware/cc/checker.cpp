// Checker: the type of every expression, the implicit conversions C requires
// (inserted as explicit kCast nodes so that lowering never guesses), lvalue and
// const rules, call and return checks, initialiser checks. Reports C errors
// like a host compiler ("file:line:col: error: ..."), as many as it finds.
#include <cstdio>
#include <map>

#include "arith/formats.hpp"
#include "cc/cc.hpp"

namespace c30::cc {

bool eval_const_int(const Node& n, int64_t& out) {
  auto wrap = [](int64_t v) { return static_cast<int64_t>(static_cast<int32_t>(static_cast<uint32_t>(v & 0xFFFFFFFF))); };
  int64_t a = 0, b = 0;
  switch (n.kind) {
    case NK::kNum: out = wrap(n.ival); return true;
    case NK::kSizeofType: out = size_words(*n.type); return true;
    case NK::kCast:
      if (!n.type || !is_integer(*n.type) || !n.lhs || !eval_const_int(*n.lhs, a)) return false;
      out = a;
      return true;
    case NK::kNeg: if (!eval_const_int(*n.lhs, a)) return false; out = wrap(-a); return true;
    case NK::kPlus: return eval_const_int(*n.lhs, out);
    case NK::kNot: if (!eval_const_int(*n.lhs, a)) return false; out = !a; return true;
    case NK::kBitNot: if (!eval_const_int(*n.lhs, a)) return false; out = wrap(~a); return true;
    case NK::kLogAnd:
      if (!eval_const_int(*n.lhs, a) || !eval_const_int(*n.rhs, b)) return false;
      out = a && b;
      return true;
    case NK::kLogOr:
      if (!eval_const_int(*n.lhs, a) || !eval_const_int(*n.rhs, b)) return false;
      out = a || b;
      return true;
    case NK::kCond:
      if (!eval_const_int(*n.cond, a)) return false;
      return eval_const_int(a ? *n.then : *n.els, out);
    case NK::kBinary: {
      if (!eval_const_int(*n.lhs, a) || !eval_const_int(*n.rhs, b)) return false;
      const std::string& o = n.op;
      if (o == "+") out = a + b;
      else if (o == "-") out = a - b;
      else if (o == "*") out = a * b;
      else if (o == "/" || o == "%") {
        if (b == 0) return false;
        out = o == "/" ? a / b : a % b;
      } else if (o == "&") out = a & b;
      else if (o == "|") out = a | b;
      else if (o == "^") out = a ^ b;
      // Counts outside 0..31 (undefined in C; warned) as LSH/ASH give them at
      // run time (c30_shift). (The constant is an int here: >> is ASH.)
      else if (o == "<<") out = static_cast<int64_t>(c30_shift(static_cast<uint32_t>(a), b, false));
      else if (o == ">>") out = static_cast<int32_t>(c30_shift(static_cast<uint32_t>(a), -b, true));
      else if (o == "<") out = a < b;
      else if (o == "<=") out = a <= b;
      else if (o == ">") out = a > b;
      else if (o == ">=") out = a >= b;
      else if (o == "==") out = a == b;
      else if (o == "!=") out = a != b;
      else return false;
      out = wrap(out);
      return true;
    }
    default: return false;
  }
}

namespace {

// ---------------------------------------------------------------- flow
// Whether control can run off the end of `s` (for "control reaches the end
// of a non-void function"). Conservative the safe way: when unsure it says
// yes, so a warning may be given where every path in fact returns, never
// the other way round.
bool always_true(const NodeP& cond) {
  int64_t v = 0;
  return !cond || (eval_const_int(*cond, v) && v != 0);  // `for (;;)` has no condition
}

// A `break` (or `continue`) that leaves `s` itself, not an inner loop or switch.
bool jumps_out(const NodeP& s, NK jump) {
  if (!s) return false;
  switch (s->kind) {
    case NK::kBreak: case NK::kContinue: return s->kind == jump;
    case NK::kWhile: case NK::kDoWhile: case NK::kFor: return false;  // its own breaks and continues
    case NK::kSwitch: return jump == NK::kContinue && jumps_out(s->body, jump);  // break ends the switch
    case NK::kBlock:
      for (const NodeP& c : s->list) if (jumps_out(c, jump)) return true;
      return false;
    case NK::kIf: return jumps_out(s->then, jump) || jumps_out(s->els, jump);
    case NK::kCase: case NK::kDefault: return jumps_out(s->body, jump);
    default: return false;
  }
}

bool has_default(const NodeP& s) {
  if (!s) return false;
  if (s->kind == NK::kDefault) return true;
  if (s->kind == NK::kCase) return has_default(s->body);
  if (s->kind == NK::kBlock) {
    for (const NodeP& c : s->list) if (has_default(c)) return true;
  }
  return false;  // nested switches keep their own default
}

bool may_complete(const NodeP& s) {
  if (!s) return true;
  switch (s->kind) {
    case NK::kReturn: return false;
    case NK::kBlock: {
      bool reachable = true;  // can control be here, after the statements so far?
      for (const NodeP& c : s->list) {
        if (c->kind == NK::kCase || c->kind == NK::kDefault) reachable = true;  // the switch jumps to a label
        if (reachable) reachable = may_complete(c);
      }
      return reachable;
    }
    case NK::kIf: return !s->els || may_complete(s->then) || may_complete(s->els);
    case NK::kWhile: case NK::kFor: return !always_true(s->cond) || jumps_out(s->body, NK::kBreak);
    case NK::kDoWhile:
      if (jumps_out(s->body, NK::kBreak)) return true;
      return !always_true(s->cond) && (may_complete(s->body) || jumps_out(s->body, NK::kContinue));
    case NK::kSwitch: return !has_default(s->body) || jumps_out(s->body, NK::kBreak) || may_complete(s->body);
    case NK::kCase: case NK::kDefault: return may_complete(s->body);
    default: return true;
  }
}

class Checker {
 public:
  Checker(Context& ctx, Program& prog) : ctx_(ctx), prog_(prog) {}

  void run() {
    for (auto& g : prog_.globals) global(*g);
    for (auto& f : prog_.funcs) {
      if (!f->body) continue;
      fn_ = f.get();
      const TypeP& ret = f->type->base;
      if (ret->kind == TK::kStruct) ctx_.unsupported(f->loc, "returning a struct by value");
      if (f->is_interrupt && (ret->kind != TK::kVoid || !f->params.empty()))
        ctx_.error(f->loc, "an __interrupt function must be 'void " + f->name + "(void)'");
      // The vector table is the 64 words at 0: 0 is the reset vector (_c_int00's).
      if (f->is_interrupt && f->vector != -1 && (f->vector < 1 || f->vector > 63)) {
        ctx_.error(f->loc, "__interrupt(" + std::to_string(f->vector) + "): the vector number must be 1-63 "
                           "(0 is the reset vector; <c30.h> names them, e.g. C30_VECTOR_INT0 = 1)");
      } else if (f->is_interrupt && f->vector != -1) {
        // (two in one unit: said here, in C terms, not as the assembler's duplicate __c30_vector_N)
        const auto [it, fresh] = vectors_.emplace(f->vector, f.get());
        if (!fresh) {
          ctx_.error(f->loc, "__interrupt(" + std::to_string(f->vector) + "): vector " + std::to_string(f->vector) +
                                 " is already taken by '" + it->second->name + "' (line " +
                                 std::to_string(it->second->loc.line) + ")");
        }
      }
      for (auto& p : f->params)
        if (p->type->kind == TK::kStruct) ctx_.unsupported(p->loc, "passing a struct by value");
      const size_t errors_before = ctx_.diags.error_count();
      stmt(f->body);
      // Only for a function that checked cleanly: after an error its body may not be what was meant.
      if (ret->kind != TK::kVoid && ctx_.diags.error_count() == errors_before && may_complete(f->body)) {
        ctx_.warning(f->body->loc, "control can reach the end of non-void function '" + f->name +
                                       "' (the caller then reads whatever R0 holds)");
      }
      fn_ = nullptr;
    }
  }

 private:
  // ------------------------------------------------------------ helpers
  static TypeP int_type() { return make_type(TK::kInt); }
  static TypeP decay(const TypeP& t) {
    if (t->kind == TK::kArray) return pointer_to(t->base);
    if (t->kind == TK::kFunc) return pointer_to(t);
    return t;
  }
  std::string quote(const TypeP& t) { return "'" + type_name(*t) + "'"; }

  // A step of a pointer (p + i, p - q, p++, p[i]) needs the size of what it points to.
  void check_step(const TypeP& ptr, const Loc& at) {
    if (is_pointer(*ptr) && has_incomplete_struct(*ptr->base))
      ctx_.error(at, "arithmetic on a pointer to an incomplete type " + quote(ptr->base));
  }

  NodeP cast_to(NodeP n, const TypeP& to) {
    NodeP c = new_node(NK::kCast, n->loc);
    c->type = unqualified(to);
    c->lhs = std::move(n);
    return c;
  }

  // usual arithmetic conversions (every integer type is 32 bits)
  static TypeP common(const TypeP& a, const TypeP& b) {
    if (is_float(*a) || is_float(*b)) return make_type((a->kind == TK::kDouble || b->kind == TK::kDouble) ? TK::kDouble : TK::kFloat);
    return make_type(TK::kInt, a->is_unsigned || b->is_unsigned);
  }

  static bool is_null_constant(const Node& n) {
    int64_t v = 1;
    return is_integer(*n.type) && eval_const_int(n, v) && v == 0;
  }

  // Converts `n` (already checked) to `to` as by assignment; `what` names the
  // context in messages ("assignment", "argument 2 of 'f'", "return").
  void coerce(NodeP& n, const TypeP& to, const std::string& what) {
    if (n->kind == NK::kError || !n->type) return;
    TypeP from = decay(n->type);
    if (to->kind == TK::kStruct || from->kind == TK::kStruct) {
      if (to->kind == TK::kStruct && from->kind == TK::kStruct && to->sdef == from->sdef) return;
      ctx_.error(n->loc, "incompatible types in " + what + " (" + quote(to) + " from " + quote(from) + ")");
      return;
    }
    if (to->kind == TK::kVoid) { ctx_.error(n->loc, "invalid use of void in " + what); return; }
    if (from->kind == TK::kVoid) { ctx_.error(n->loc, "void value not ignored as it ought to be"); return; }
    if (is_arith(*to) && is_arith(*from)) {
      if (!same_type(*unqualified(to), *unqualified(from))) n = cast_to(n, to);
      return;
    }
    if (is_pointer(*to) && is_pointer(*from)) {
      const Type& tb = *to->base;
      const Type& fb = *from->base;
      if (tb.kind != TK::kVoid && fb.kind != TK::kVoid && !same_type(*unqualified(to->base), *unqualified(from->base)))
        ctx_.warning(n->loc, "incompatible pointer types in " + what + " (" + quote(to) + " from " + quote(from) + ")");
      else if (fb.is_const && !tb.is_const)
        ctx_.warning(n->loc, what + " discards 'const' qualifier from pointer target type");
      n = cast_to(n, to);
      return;
    }
    if (is_pointer(*to) && is_integer(*from)) {
      if (!is_null_constant(*n)) ctx_.warning(n->loc, what + " makes pointer from integer without a cast");
      n = cast_to(n, to);
      return;
    }
    if (is_integer(*to) && is_pointer(*from)) {
      ctx_.warning(n->loc, what + " makes integer from pointer without a cast");
      n = cast_to(n, to);
      return;
    }
    ctx_.error(n->loc, "incompatible types in " + what + " (" + quote(to) + " from " + quote(from) + ")");
  }

  bool is_lvalue(const Node& n) {
    switch (n.kind) {
      case NK::kVar: case NK::kDeref: case NK::kIndex: case NK::kArrow: return true;
      case NK::kMember: return is_lvalue(*n.lhs);
      default: return false;
    }
  }

  // Modifiable lvalue check for `=`, `op=`, `++`, `--`.
  bool check_modifiable(const Node& n, const char* what) {
    if (n.kind == NK::kError) return false;
    if (!is_lvalue(n)) { ctx_.error(n.loc, std::string("lvalue required as ") + what); return false; }
    if (n.type->kind == TK::kArray) { ctx_.error(n.loc, std::string("array is not assignable (") + what + ")"); return false; }
    if (n.type->is_const) {
      if (n.kind == NK::kVar) ctx_.error(n.loc, "assignment of read-only variable '" + n.var->name + "'");
      else ctx_.error(n.loc, "assignment of read-only location");
      return false;
    }
    return true;
  }

  // The `register` variable whose storage `n` is (itself, or a member or
  // element of it), or null.
  static const Node* register_base(const Node& n) {
    if (n.kind == NK::kVar) return n.var->is_register ? &n : nullptr;
    if ((n.kind == NK::kMember || n.kind == NK::kIndex) && n.lhs && n.lhs->type && n.lhs->type->kind != TK::kPtr)
      return register_base(*n.lhs);
    return nullptr;
  }

  void mark_address_taken(Node& n) {
    if (n.kind == NK::kVar) n.var->address_taken = true;
    else if (n.kind == NK::kMember || n.kind == NK::kIndex) {
      if (n.lhs && n.lhs->type && n.lhs->type->kind != TK::kPtr) mark_address_taken(*n.lhs);
    }
  }

  // ------------------------------------------------------------ expressions
  void cond_expr(NodeP& n) {
    expr(n);
    if (n->kind != NK::kError && !is_scalar(*decay(n->type)))
      ctx_.error(n->loc, "used " + quote(n->type) + " where a scalar is required");
  }

  void expr(NodeP& n) {
    if (!n) return;
    Node& e = *n;
    switch (e.kind) {
      case NK::kError: e.type = int_type(); return;
      case NK::kNum: return;
      case NK::kFNum: {
        const Encoded c = encode_single(e.fval);  // what the constant becomes in memory
        char v[32];
        std::snprintf(v, sizeof v, "%g", e.fval);
        if (c.overflow) {
          ctx_.warning(e.loc, std::string("floating constant ") + v +
                                  " is beyond the C30's single-precision range: it saturates to the largest value");
        } else if (c.underflow) {
          ctx_.warning(e.loc, std::string("floating constant ") + v + " is below the C30's smallest single: it becomes 0");
        }
        return;
      }
      case NK::kStr: e.type = array_of(make_type(TK::kChar), static_cast<int>(e.str.size() + 1)); return;
      case NK::kVar:
        e.type = e.var->type;
        return;
      case NK::kFuncRef: e.type = e.fn->type; return;
      case NK::kComma:
        expr(e.lhs);
        expr(e.rhs);
        e.type = decay(e.rhs->type);
        return;
      case NK::kCast: {
        expr(e.lhs);
        if (e.lhs->kind == NK::kError) return;
        TypeP from = decay(e.lhs->type);
        if (e.type->kind == TK::kVoid) return;
        if (!is_scalar(*e.type) || !is_scalar(*from) || (is_float(*e.type) && is_pointer(*from)) ||
            (is_pointer(*e.type) && is_float(*from)))
          ctx_.error(e.loc, "invalid cast from " + quote(from) + " to " + quote(e.type));
        return;
      }
      case NK::kSizeofType: case NK::kSizeofExpr: {
        int64_t size = 0;
        if (e.kind == NK::kSizeofExpr) {
          expr(e.lhs);
          if (e.lhs->kind != NK::kError) {
            if (const std::string why = sizeof_error(*e.lhs->type); !why.empty()) ctx_.error(e.loc, why);
          }
          size = size_words(*e.lhs->type);
        } else {  // sizeof(type): the parser checked the type where it stood
          size = size_words(*e.type);
        }
        n = new_node(NK::kNum, e.loc);
        n->ival = size;
        n->type = make_type(TK::kInt, true);
        return;
      }
      case NK::kAssign: {
        expr(e.lhs);
        expr(e.rhs);
        if (!check_modifiable(*e.lhs, "left operand of assignment")) { e.type = e.lhs->type; return; }
        e.type = unqualified(e.lhs->type);
        coerce(e.rhs, e.type, "assignment");
        return;
      }
      case NK::kCompound: {
        expr(e.lhs);
        expr(e.rhs);
        e.type = unqualified(e.lhs->type);
        if (!check_modifiable(*e.lhs, "left operand of compound assignment")) return;
        // type-check as `lhs op rhs`, then convert back
        TypeP lt = decay(e.lhs->type), rt = decay(e.rhs->type);
        if ((e.op == "+" || e.op == "-") && is_pointer(*lt)) {
          if (!is_integer(*rt)) ctx_.error(e.loc, "invalid operands to binary " + e.op + "= (have " + quote(lt) + " and " + quote(rt) + ")");
          else check_step(lt, e.loc);
          return;
        }
        const bool int_only = e.op == "%" || e.op == "&" || e.op == "|" || e.op == "^" || e.op == "<<" || e.op == ">>";
        if (!is_arith(*lt) || !is_arith(*rt) || (int_only && (!is_integer(*lt) || !is_integer(*rt)))) {
          ctx_.error(e.loc, "invalid operands to binary " + e.op + "= (have " + quote(lt) + " and " + quote(rt) + ")");
          return;
        }
        if (e.op == "<<" || e.op == ">>") { coerce(e.rhs, int_type(), "shift"); return; }
        // the operation type: the common type; lowering converts back
        TypeP ct = common(lt, rt);
        coerce(e.rhs, ct, "compound assignment");
        return;
      }
      case NK::kPreInc: case NK::kPreDec: case NK::kPostInc: case NK::kPostDec: {
        expr(e.lhs);
        e.type = unqualified(e.lhs->type);
        const bool inc = e.kind == NK::kPreInc || e.kind == NK::kPostInc;
        if (!check_modifiable(*e.lhs, inc ? "increment operand" : "decrement operand")) return;
        if (!is_scalar(*e.type)) ctx_.error(e.loc, std::string("wrong type argument to ") + (inc ? "increment" : "decrement"));
        else check_step(e.type, e.loc);
        return;
      }
      case NK::kNeg: case NK::kPlus: case NK::kBitNot: {
        expr(e.lhs);
        TypeP t = decay(e.lhs->type);
        e.type = int_type();
        if (e.lhs->kind == NK::kError) return;
        const bool ok = e.kind == NK::kBitNot ? is_integer(*t) : is_arith(*t);
        if (!ok) {
          ctx_.error(e.loc, std::string("wrong type argument to unary ") + (e.kind == NK::kNeg ? "minus" : e.kind == NK::kPlus ? "plus" : "complement"));
          return;
        }
        e.type = is_float(*t) ? unqualified(t) : make_type(TK::kInt, t->is_unsigned);
        if (!same_type(*e.type, *unqualified(t))) e.lhs = cast_to(e.lhs, e.type);
        return;
      }
      case NK::kNot:
        cond_expr(e.lhs);
        e.type = int_type();
        return;
      case NK::kLogAnd: case NK::kLogOr:
        cond_expr(e.lhs);
        cond_expr(e.rhs);
        e.type = int_type();
        return;
      case NK::kAddr: {
        expr(e.lhs);
        Node& l = *e.lhs;
        if (l.kind == NK::kError) { e.type = pointer_to(int_type()); return; }
        if (l.kind == NK::kFuncRef) { e.type = pointer_to(l.type); return; }
        if (!is_lvalue(l)) { ctx_.error(e.loc, "lvalue required as unary '&' operand"); e.type = pointer_to(int_type()); return; }
        if (const Node* base = register_base(l)) {
          ctx_.error(e.loc, "address of register variable '" + base->var->name + "' requested");
        }
        mark_address_taken(l);
        e.type = pointer_to(l.type);
        return;
      }
      case NK::kDeref: {
        expr(e.lhs);
        e.type = int_type();
        if (e.lhs->kind == NK::kError) return;
        TypeP t = decay(e.lhs->type);
        if (!is_pointer(*t)) { ctx_.error(e.loc, "invalid type argument of unary '*' (have " + quote(t) + ")"); return; }
        if (t->base->kind == TK::kVoid) { ctx_.error(e.loc, "dereferencing 'void *' pointer"); return; }
        if (t->base->kind == TK::kFunc) { n = e.lhs; return; }  // (*fp)(...) == fp(...)
        e.type = t->base;
        return;
      }
      case NK::kIndex: {
        expr(e.lhs);
        expr(e.rhs);
        e.type = int_type();
        if (e.lhs->kind == NK::kError || e.rhs->kind == NK::kError) return;
        TypeP a = decay(e.lhs->type), i = decay(e.rhs->type);
        if (is_integer(*a) && is_pointer(*i)) { std::swap(e.lhs, e.rhs); std::swap(a, i); }
        if (!is_pointer(*a)) { ctx_.error(e.loc, "subscripted value is neither array nor pointer"); return; }
        if (!is_integer(*i)) { ctx_.error(e.rhs->loc, "array subscript is not an integer"); return; }
        if (a->base->kind == TK::kVoid) { ctx_.error(e.loc, "dereferencing 'void *' pointer"); return; }
        check_step(a, e.loc);
        e.type = a->base;
        return;
      }
      case NK::kMember: case NK::kArrow: {
        expr(e.lhs);
        e.type = int_type();
        if (e.lhs->kind == NK::kError) return;
        TypeP t = decay(e.lhs->type);
        if (e.kind == NK::kArrow) {
          if (!is_pointer(*t) || t->base->kind != TK::kStruct) {
            ctx_.error(e.loc, "invalid type argument of '->' (have " + quote(t) + ")");
            return;
          }
          t = t->base;
        } else if (t->kind != TK::kStruct) {
          ctx_.error(e.loc, "request for member '" + e.str + "' in something not a structure");
          return;
        }
        if (!t->sdef || !t->sdef->complete) { ctx_.error(e.loc, "invalid use of incomplete type " + quote(t)); return; }
        const Member* m = t->sdef->find(e.str);
        if (!m) { ctx_.error(e.loc, quote(t) + " has no member named '" + e.str + "'"); return; }
        e.member = m;
        e.type = qualified(m->type, t->is_const, t->is_volatile);
        return;
      }
      case NK::kCond: {
        cond_expr(e.cond);
        expr(e.then);
        expr(e.els);
        TypeP a = decay(e.then->type), b = decay(e.els->type);
        if (is_arith(*a) && is_arith(*b)) {
          e.type = common(a, b);
          coerce(e.then, e.type, "conditional expression");
          coerce(e.els, e.type, "conditional expression");
        } else if (is_pointer(*a) && (is_pointer(*b) || is_null_constant(*e.els))) {
          e.type = a;
          coerce(e.els, a, "conditional expression");
        } else if (is_pointer(*b) && is_null_constant(*e.then)) {
          e.type = b;
          coerce(e.then, b, "conditional expression");
        } else if (a->kind == TK::kVoid && b->kind == TK::kVoid) {
          e.type = a;
        } else if (a->kind == TK::kStruct && b->kind == TK::kStruct && a->sdef == b->sdef) {
          ctx_.unsupported(e.loc, "a struct-valued conditional expression");
          e.type = a;
        } else {
          ctx_.error(e.loc, "type mismatch in conditional expression (" + quote(a) + " and " + quote(b) + ")");
          e.type = a;
        }
        return;
      }
      case NK::kCall: call(n); return;
      case NK::kBinary: binary(n); return;
      default:
        ctx_.error(e.loc, "internal: unexpected expression");
        e.type = int_type();
    }
  }

  void call(NodeP& n) {
    Node& e = *n;
    expr(e.lhs);
    for (auto& a : e.list) expr(a);
    e.type = int_type();
    if (e.lhs->kind == NK::kError) return;
    TypeP ft = decay(e.lhs->type);
    if (!is_pointer(*ft) || ft->base->kind != TK::kFunc) {
      ctx_.error(e.loc, "called object is not a function or function pointer");
      return;
    }
    ft = ft->base;
    e.type = ft->base;
    const std::string name = e.lhs->kind == NK::kFuncRef ? "'" + e.lhs->fn->name + "'" : "pointer";
    if (e.lhs->kind == NK::kFuncRef && e.lhs->fn->is_interrupt)
      ctx_.error(e.loc, "an __interrupt function cannot be called");
    if (ft->has_proto) {
      if (e.list.size() > ft->params.size()) ctx_.error(e.list[ft->params.size()]->loc, "too many arguments to function " + name);
      else if (e.list.size() < ft->params.size()) ctx_.error(e.loc, "too few arguments to function " + name);
    }
    for (size_t i = 0; i < e.list.size(); ++i) {
      NodeP& a = e.list[i];
      if (a->kind == NK::kError) continue;
      if (decay(a->type)->kind == TK::kStruct) {
        // a struct where the prototype wants something else is a type error first
        const bool wants_struct = !ft->has_proto || i >= ft->params.size() || ft->params[i]->kind == TK::kStruct;
        if (wants_struct) ctx_.unsupported(a->loc, "passing a struct by value");
        else ctx_.error(a->loc, "incompatible type for argument " + std::to_string(i + 1) + " of " + name + " (have " +
                                    quote(decay(a->type)) + ", expected " + quote(ft->params[i]) + ")");
        continue;
      }
      if (ft->has_proto && i < ft->params.size()) coerce(a, ft->params[i], "argument " + std::to_string(i + 1) + " of " + name);
      else if (is_float(*a->type)) coerce(a, make_type(TK::kDouble), "argument");
      else if (is_arith(*a->type)) coerce(a, make_type(TK::kInt, a->type->is_unsigned), "argument");
    }
  }

  void binary(NodeP& n) {
    Node& e = *n;
    expr(e.lhs);
    expr(e.rhs);
    e.type = int_type();
    if (e.lhs->kind == NK::kError || e.rhs->kind == NK::kError) return;
    TypeP a = decay(e.lhs->type), b = decay(e.rhs->type);
    const std::string& o = e.op;
    auto bad = [&] { ctx_.error(e.loc, "invalid operands to binary " + o + " (have " + quote(a) + " and " + quote(b) + ")"); };
    const bool cmp = o == "==" || o == "!=" || o == "<" || o == "<=" || o == ">" || o == ">=";
    if (cmp) {
      if (is_arith(*a) && is_arith(*b)) {
        TypeP c = common(a, b);
        coerce(e.lhs, c, "comparison");
        coerce(e.rhs, c, "comparison");
      } else if (is_pointer(*a) && is_pointer(*b)) {
        if (a->base->kind != TK::kVoid && b->base->kind != TK::kVoid && !same_type(*unqualified(a->base), *unqualified(b->base)))
          ctx_.warning(e.loc, "comparison of distinct pointer types (" + quote(a) + " and " + quote(b) + ")");
      } else if (is_pointer(*a) && is_null_constant(*e.rhs)) {
        coerce(e.rhs, a, "comparison");
      } else if (is_pointer(*b) && is_null_constant(*e.lhs)) {
        coerce(e.lhs, b, "comparison");
      } else {
        bad();
      }
      return;
    }
    if (o == "+" || o == "-") {
      if (is_pointer(*a) && is_integer(*b)) { check_step(a, e.loc); e.type = a; coerce(e.rhs, int_type(), "pointer arithmetic"); return; }
      if (o == "+" && is_integer(*a) && is_pointer(*b)) { check_step(b, e.loc); std::swap(e.lhs, e.rhs); e.type = b; coerce(e.rhs, int_type(), "pointer arithmetic"); return; }
      if (o == "-" && is_pointer(*a) && is_pointer(*b)) {
        if (!same_type(*unqualified(a->base), *unqualified(b->base))) bad();
        else check_step(a, e.loc);
        e.type = int_type();
        return;
      }
    }
    const bool int_only = o == "%" || o == "&" || o == "|" || o == "^" || o == "<<" || o == ">>";
    if (!is_arith(*a) || !is_arith(*b) || (int_only && (!is_integer(*a) || !is_integer(*b)))) { bad(); return; }
    int64_t k = 0;
    if ((o == "/" || o == "%") && is_integer(*b) && eval_const_int(*e.rhs, k) && k == 0) {
      ctx_.warning(e.loc, "division by zero (undefined in C; the C30 runtime's quotient is not a number you want)");
    }
    if ((o == "<<" || o == ">>") && eval_const_int(*e.rhs, k) && (k < 0 || k > 31)) {
      ctx_.warning(e.rhs->loc, "shift count " + std::to_string(k) + " is outside 0..31 (undefined in C)");
    }
    if (o == "<<" || o == ">>") {
      e.type = make_type(TK::kInt, a->is_unsigned);
      coerce(e.lhs, e.type, "shift");
      coerce(e.rhs, int_type(), "shift");
      return;
    }
    e.type = common(a, b);
    coerce(e.lhs, e.type, "arithmetic");
    coerce(e.rhs, e.type, "arithmetic");
  }

  // ------------------------------------------------------------ statements
  void stmt(const NodeP& s) {
    if (!s) return;
    switch (s->kind) {
      case NK::kBlock: for (auto& c : s->list) stmt(c); return;
      case NK::kExprStmt: expr(s->lhs); return;
      case NK::kIf: cond_expr(s->cond); stmt(s->then); stmt(s->els); return;
      case NK::kWhile: case NK::kDoWhile: cond_expr(s->cond); stmt(s->body); return;
      case NK::kFor:
        stmt(s->init);
        if (s->cond) cond_expr(s->cond);
        if (s->inc) expr(s->inc);
        stmt(s->body);
        return;
      case NK::kSwitch:
        expr(s->cond);
        if (s->cond->kind != NK::kError && !is_integer(*s->cond->type)) ctx_.error(s->cond->loc, "switch quantity not an integer");
        stmt(s->body);
        return;
      case NK::kCase: case NK::kDefault: stmt(s->body); return;
      case NK::kReturn: {
        const TypeP& ret = fn_->type->base;
        if (s->lhs) {
          expr(s->lhs);
          if (ret->kind == TK::kVoid) ctx_.error(s->loc, "'return' with a value, in function returning void");
          else coerce(s->lhs, ret, "return");
        } else if (ret->kind != TK::kVoid) {
          ctx_.error(s->loc, "'return' with no value, in function returning non-void");
        }
        return;
      }
      case NK::kDecl: local(*s->var); return;
      default: return;
    }
  }

  // ------------------------------------------------------------ initialisers
  void local(Var& v) {
    if (v.type->kind == TK::kVoid) ctx_.error(v.loc, "variable '" + v.name + "' declared void");
    if (v.type->kind == TK::kArray && v.type->len < 0) ctx_.error(v.loc, "array size missing in '" + v.name + "'");
    if (has_incomplete_struct(*v.type)) ctx_.error(v.loc, "storage size of '" + v.name + "' isn't known");
    if (v.has_init) init(v.init, v.type, false, v.name);
  }

  void global(Var& v) {
    if (!v.defined) return;
    if (v.type->kind == TK::kVoid) ctx_.error(v.loc, "variable '" + v.name + "' declared void");
    if (v.type->kind == TK::kArray && v.type->len < 0) v.type = array_of(v.type->base, 1);
    if (has_incomplete_struct(*v.type)) ctx_.error(v.loc, "storage size of '" + v.name + "' isn't known");
    if (v.has_init) init(v.init, v.type, true, v.name);
  }

  void init(Init& in, const TypeP& t, bool constant, const std::string& name) {
    if (t->kind == TK::kArray) {
      if (!in.is_list && in.expr && in.expr->kind == NK::kStr && is_integer(*t->base)) {
        if (t->len >= 0 && static_cast<int>(in.expr->str.size()) > t->len)
          ctx_.error(in.loc, "initializer-string for array '" + name + "' is too long");
        return;
      }
      if (!in.is_list) { ctx_.error(in.loc, "invalid initializer for array '" + name + "'"); return; }
      const bool excess = t->len >= 0 && static_cast<int>(in.list.size()) > t->len;
      if (excess) ctx_.error(in.list[static_cast<size_t>(t->len)].loc, "excess elements in array initializer");
      const size_t checked = excess ? static_cast<size_t>(t->len) : in.list.size();  // one error for the excess
      for (size_t i = 0; i < checked; ++i) init(in.list[i], t->base, constant, name);
      return;
    }
    if (t->kind == TK::kStruct) {
      if (!in.is_list) {
        if (constant) { ctx_.error(in.loc, "initializer element is not constant"); return; }
        expr(in.expr);
        coerce(in.expr, t, "initialization");
        return;
      }
      if (!t->sdef) return;
      if (in.list.size() > t->sdef->members.size()) ctx_.error(in.list[t->sdef->members.size()].loc, "excess elements in struct initializer");
      for (size_t i = 0; i < in.list.size() && i < t->sdef->members.size(); ++i) init(in.list[i], t->sdef->members[i].type, constant, name);
      return;
    }
    if (in.is_list) {
      if (in.list.size() != 1 || in.list[0].is_list) { ctx_.error(in.loc, "invalid initializer for scalar '" + name + "'"); return; }
      Init inner = in.list[0];
      in = inner;
    }
    expr(in.expr);
    coerce(in.expr, t, "initialization");
    if (constant && !is_constant(*in.expr)) ctx_.error(in.expr->loc, "initializer element is not constant");
  }

  // an arithmetic constant or an address constant (docs/c-subset.md)
  bool is_constant(const Node& n) {
    switch (n.kind) {
      case NK::kNum: case NK::kFNum: case NK::kStr: case NK::kFuncRef: case NK::kError: return true;
      case NK::kVar: return n.var->is_global && n.type->kind == TK::kArray;
      case NK::kAddr: return addressable_constant(*n.lhs);
      case NK::kCast: return is_constant(*n.lhs);
      case NK::kNeg: case NK::kPlus: case NK::kBitNot: case NK::kNot: return is_constant(*n.lhs);
      case NK::kBinary: return is_constant(*n.lhs) && is_constant(*n.rhs);
      case NK::kCond: return is_constant(*n.cond) && is_constant(*n.then) && is_constant(*n.els);
      default: return false;
    }
  }
  bool addressable_constant(const Node& n) {
    switch (n.kind) {
      case NK::kVar: return n.var->is_global;
      case NK::kFuncRef: return true;
      case NK::kMember: return addressable_constant(*n.lhs);
      case NK::kIndex: {
        int64_t v = 0;
        return n.lhs->kind == NK::kVar && n.lhs->var->is_global && eval_const_int(*n.rhs, v);
      }
      default: return false;
    }
  }

  Context& ctx_;
  Program& prog_;
  Function* fn_ = nullptr;
  std::map<int, const Function*> vectors_;  // __interrupt(N) handlers of this unit
};

}  // namespace

void check(Context& ctx, Program& prog) { Checker(ctx, prog).run(); }

}  // namespace c30::cc
