// Parser: tokens -> AST. Names are resolved here (block scopes, typedef names,
// enum constants, struct tags); types of expressions are the checker's job.
// The grammar of each construct is written above the function parsing it.
#include <functional>

#include "cc/cc.hpp"

namespace c30::cc {
namespace {

struct ScopeEntry {
  VarP var;
  FuncP fn;
  TypeP typedef_type;
  bool is_enum_const = false;
  int64_t enum_value = 0;
};

struct DeclSpec {
  TypeP type;
  bool is_typedef = false, is_static = false, is_extern = false, is_interrupt = false;
  bool is_register = false;  // no effect on code; & of such a variable is an error (C11 6.5.3.2p1)
  int vector = -1;
};

class Parser {
 public:
  Parser(Context& ctx, const std::vector<Token>& toks) : ctx_(ctx), t_(toks) {
    scopes_.emplace_back();
    tags_.emplace_back();
  }

  // program = (function-definition | declaration)*
  Program run() {
    while (!at_eof()) {
      const size_t before = p_;
      external_declaration();
      if (p_ == before) ++p_;  // guarantee progress
    }
    if (!nesting_reported_) bound_tree_depth();
    return std::move(prog_);
  }

 private:
  // ------------------------------------------------------------ token helpers
  const Token& tok(size_t k = 0) const { return t_[std::min(p_ + k, t_.size() - 1)]; }
  bool at_eof() const { return tok().kind == Tok::kEof; }
  bool is(const char* s, size_t k = 0) const {
    const Token& t = tok(k);
    return (t.kind == Tok::kPunct || t.kind == Tok::kKeyword) && t.text == s;
  }
  void too_large(const Loc& at, int64_t words) {
    ctx_.error(at, "object too large: " + std::to_string(words) + " words (at most 0xFFFFFF: the C30 addresses 16M words)");
  }
  bool consume(const char* s) {
    if (is(s)) { ++p_; return true; }
    return false;
  }
  void expect(const char* s) {
    if (consume(s)) return;
    error_here(std::string("expected '") + s + "' before " + describe(tok()));
  }
  std::string describe(const Token& t) const {
    if (t.kind == Tok::kEof) return "end of input";
    if (t.kind == Tok::kString) return "string literal";
    return "'" + t.text + "'";
  }
  void error_here(const std::string& msg) {
    // one error per token position: avoid cascades
    if (last_error_pos_ == p_) return;
    last_error_pos_ = p_;
    // At the end of input, point just past the last token, not at a line of its own.
    ctx_.error(at_eof() && p_ > 0 ? end_of_previous() : tok().loc, msg);
  }
  // A missing terminator belongs where it was due: right after the previous
  // token (`x = 1` at the end of line 2, not the next line's first token).
  void error_after_previous(const std::string& msg) {
    if (last_error_pos_ == p_) return;
    last_error_pos_ = p_;
    ctx_.error(p_ > 0 ? end_of_previous() : tok().loc, msg);
  }
  Loc end_of_previous() const {
    const Token& t = t_[std::min(p_, t_.size()) - 1];
    Loc at = t.loc;
    const size_t spelled = t.kind == Tok::kString ? t.text.size() + 2 : t.text.size();
    at.col += static_cast<uint32_t>(std::max<size_t>(spelled, 1));
    return at;
  }
  // Skips to the end of the statement/declaration after an error.
  // Inside an initializer list: past its closing '}' (nested lists included),
  // or up to a ';' if the list is never closed.
  void skip_past_list_end() {
    int depth = 0;
    while (!at_eof()) {
      if (is(";") && depth == 0) return;
      if (is("{")) ++depth;
      if (is("}") && depth-- == 0) {
        ++p_;
        return;
      }
      ++p_;
    }
  }
  void recover() {
    int depth = 0;
    while (!at_eof()) {
      if (is("{")) ++depth;
      if (is("}")) {
        if (depth == 0) return;
        --depth;
        if (depth == 0) { ++p_; return; }
      }
      if (is(";") && depth == 0) { ++p_; return; }
      ++p_;
    }
  }

  // ------------------------------------------------------------ scopes
  void enter() { scopes_.emplace_back(); tags_.emplace_back(); }
  void leave() { scopes_.pop_back(); tags_.pop_back(); }
  ScopeEntry* find(const std::string& name) {
    for (auto it = scopes_.rbegin(); it != scopes_.rend(); ++it) {
      auto f = it->find(name);
      if (f != it->end()) return &f->second;
    }
    return nullptr;
  }
  ScopeEntry& declare(const std::string& name) { return scopes_.back()[name]; }
  bool is_typedef_name(const Token& t) {
    if (t.kind != Tok::kIdent) return false;
    ScopeEntry* e = find(t.text);
    return e && e->typedef_type;
  }
  bool is_typename(size_t k = 0) {
    static const char* kw[] = {"void", "char", "short", "int", "long", "float", "double", "signed", "unsigned",
                               "struct", "union", "enum", "const", "volatile", "static", "extern", "typedef",
                               "register", "auto", "inline", "__interrupt", "_Bool", "_Complex", "restrict"};
    const Token& t = tok(k);
    if (t.kind == Tok::kKeyword) {
      for (const char* w : kw) if (t.text == w) return true;
      return false;
    }
    return is_typedef_name(t);
  }

  // ------------------------------------------------------------ declarations
  // declspec = ( "void" | "char" | "short" | "int" | "long" | "float" | "double"
  //            | "signed" | "unsigned" | "const" | "volatile" | "static" | "extern"
  //            | "typedef" | "register" | "auto" | "inline"
  //            | "__interrupt" ("(" number ")")?
  //            | struct-specifier | enum-specifier | typedef-name )+
  DeclSpec declspec() {
    DeclSpec ds;
    int n_void = 0, n_char = 0, n_short = 0, n_int = 0, n_long = 0, n_float = 0, n_double = 0;
    bool is_signed = false, is_unsigned = false, is_const = false, is_volatile = false;
    TypeP other;
    const Loc start = tok().loc;
    while (true) {
      const Token& t = tok();
      if (t.kind == Tok::kIdent) {
        if (other || n_void + n_char + n_short + n_int + n_long + n_float + n_double || is_signed || is_unsigned) break;
        if (!is_typedef_name(t)) break;
        other = find(t.text)->typedef_type;
        ++p_;
        continue;
      }
      if (t.kind != Tok::kKeyword) break;
      const std::string& w = t.text;
      if (w == "void") ++n_void;
      else if (w == "char") ++n_char;
      else if (w == "short") ++n_short;
      else if (w == "int") ++n_int;
      else if (w == "long") ++n_long;
      else if (w == "float") ++n_float;
      else if (w == "double") ++n_double;
      else if (w == "signed") is_signed = true;
      else if (w == "unsigned") is_unsigned = true;
      else if (w == "const") is_const = true;
      else if (w == "volatile") is_volatile = true;
      else if (w == "register") ds.is_register = true;
      else if (w == "restrict" || w == "auto" || w == "inline") {}
      else if (w == "static") ds.is_static = true;
      else if (w == "extern") ds.is_extern = true;
      else if (w == "typedef") ds.is_typedef = true;
      else if (w == "__interrupt") {
        ds.is_interrupt = true;
        ++p_;
        if (consume("(")) {
          if (tok().kind == Tok::kInt) {  // (a huge N stays out of range: the checker says so)
            ds.vector = static_cast<int>(std::min<int64_t>(tok().ival, 1'000'000));
            ++p_;
          }
          else error_here("expected a vector number in __interrupt(N)");
          expect(")");
        }
        continue;
      } else if (w == "struct") { ++p_; other = struct_specifier(); continue; }
      else if (w == "union") { ctx_.unsupported(t.loc, "union"); ++p_; other = struct_specifier(); continue; }
      else if (w == "enum") { ++p_; other = enum_specifier(); continue; }
      else if (w == "_Bool") { ctx_.unsupported(t.loc, "_Bool"); ++n_int; }
      else if (w == "_Complex") { ctx_.unsupported(t.loc, "_Complex"); }
      else break;
      ++p_;
    }
    TypeP ty;
    if (other) ty = other;
    else if (n_void) ty = make_type(TK::kVoid);
    else if (n_float) ty = make_type(TK::kFloat);
    else if (n_double) {
      if (n_long) ctx_.unsupported(start, "long double");
      ty = make_type(TK::kDouble);
    } else if (n_char) ty = make_type(TK::kChar, is_unsigned);
    else if (n_short) ty = make_type(TK::kShort, is_unsigned);
    else if (n_long >= 2) { ctx_.unsupported(start, "long long"); ty = make_type(TK::kLong, is_unsigned); }
    else if (n_long) ty = make_type(TK::kLong, is_unsigned);
    else if (n_int || is_signed || is_unsigned) ty = make_type(TK::kInt, is_unsigned);
    else {
      error_here("expected a type specifier before " + describe(tok()));
      ty = make_type(TK::kInt);
    }
    ds.type = qualified(ty, is_const, is_volatile);
    return ds;
  }

  // struct-specifier = "struct" ident? ("{" (declspec declarator ("," declarator)* ";")* "}")?
  TypeP struct_specifier() {
    std::string tag;
    const Loc at = tok().loc;
    if (tok().kind == Tok::kIdent) { tag = tok().text; ++p_; }
    std::shared_ptr<StructDef> def;
    if (!is("{")) {
      if (tag.empty()) { error_here("expected a struct tag or '{'"); return make_type(TK::kInt); }
      for (auto it = tags_.rbegin(); it != tags_.rend() && !def; ++it) {
        auto f = it->find(tag);
        if (f != it->end()) def = f->second;
      }
      if (!def) {
        def = prog_.structs.make();
        def->tag = tag;
        tags_.back()[tag] = def;
      }
    } else {
      ++p_;
      auto f = tag.empty() ? tags_.back().end() : tags_.back().find(tag);
      if (f != tags_.back().end() && !f->second->complete) def = f->second;
      else {
        if (f != tags_.back().end()) ctx_.error(at, "redefinition of 'struct " + tag + "'");
        def = prog_.structs.make();
        def->tag = tag;
        if (!tag.empty()) tags_.back()[tag] = def;
      }
      int offset = 0;
      while (!at_eof() && !is("}")) {
        // A member must start with a type: anything else (`struct S { 1 };`,
        // a stray `{`) is one error and skipped, as the loop would not advance.
        if (!is_typename()) {
          error_here("expected a member declaration (a type, then a name)");
          const size_t before = p_;
          recover();
          if (p_ == before) ++p_;
          consume(";");  // a stray block's `};` is part of the same mistake
          continue;
        }
        DeclSpec ds = declspec();
        do {
          std::string name;
          Loc nloc = tok().loc;
          TypeP mt = declarator(ds.type, name, nloc);
          if (is(":")) { ctx_.unsupported(tok().loc, "bit-field"); ++p_; assign(); }
          if (has_incomplete_struct(*mt)) ctx_.error(nloc, "field '" + name + "' has incomplete type");
          // `int d[];` as the last member (C99's flexible array member): it has
          // no storage here, so an initialiser's entries for it were dropped.
          if (mt->kind == TK::kArray && mt->len < 0) {
            ctx_.error(nloc, "flexible array member '" + name + "[]' is not supported by c30cc: give the array a size");
          }
          if (def->find(name)) ctx_.error(nloc, "duplicate member '" + name + "'");
          def->members.push_back({name, mt, offset, nloc});
          if (int64_t{offset} + size_words(*mt) > kMaxObjectWords) {
            too_large(nloc, int64_t{offset} + size_words(*mt));
          } else {
            offset += size_words(*mt);
          }
        } while (consume(","));
        expect(";");
      }
      expect("}");
      def->size = offset;
      def->complete = true;
    }
    auto t = make_type(TK::kStruct);
    t->sdef = def;
    return t;
  }

  // enum-specifier = "enum" ident? ("{" ident ("=" const-expr)? ("," ident ("=" const-expr)?)* ","? "}")?
  TypeP enum_specifier() {
    if (tok().kind == Tok::kIdent) ++p_;
    if (consume("{")) {
      int64_t next = 0;
      while (!at_eof() && !is("}")) {
        if (tok().kind != Tok::kIdent) { error_here("expected an enumerator name"); recover(); break; }
        const std::string name = tok().text;
        const Loc at = tok().loc;
        ++p_;
        if (consume("=")) next = const_expr();
        if (scopes_.back().count(name)) ctx_.error(at, "redeclaration of '" + name + "'");
        ScopeEntry& e = declare(name);
        e.is_enum_const = true;
        e.enum_value = next++;
        if (!consume(",")) break;
      }
      expect("}");
    }
    return make_type(TK::kEnum);
  }

  // declarator = "*" ("const" | "volatile" | "restrict")* declarator
  //            | ("(" declarator ")" | ident?) type-suffix
  TypeP declarator(TypeP ty, std::string& name, Loc& name_loc) {
    while (consume("*")) {
      ty = pointer_to(ty);
      bool c = false, v = false;
      while (true) {
        if (consume("const")) c = true;
        else if (consume("volatile")) v = true;
        else if (consume("restrict")) {}
        else break;
      }
      ty = qualified(ty, c, v);
    }
    if (is("(") && !is_typename(1) && !is(")", 1)) {
      // "(" declarator ")": parse the suffix first, then the inner declarator.
      ++p_;
      const size_t inner = p_;
      int depth = 1;
      while (!at_eof() && depth) {
        if (is("(")) ++depth;
        if (is(")")) --depth;
        ++p_;
      }
      ty = type_suffix(ty);
      const size_t after = p_;
      p_ = inner;
      TypeP r = declarator(ty, name, name_loc);
      expect(")");
      p_ = after;
      return r;
    }
    if (tok().kind == Tok::kIdent) {
      name = tok().text;
      name_loc = tok().loc;
      ++p_;
    }
    return type_suffix(ty);
  }

  // type-suffix = "(" params ")" | "[" const-expr? "]" type-suffix | ε
  // params      = "void" | param ("," param)* ("," "...")?
  // param       = declspec declarator
  TypeP type_suffix(TypeP ty) {
    if (consume("(")) {
      auto f = make_type(TK::kFunc);
      f->base = ty;
      last_params_.clear();
      std::vector<VarP> params;
      if (is("void") && is(")", 1)) p_ += 2;
      else if (consume(")")) f->has_proto = false;
      else {
        while (true) {
          if (is("...")) { ctx_.unsupported(tok().loc, "variadic function"); ++p_; break; }
          DeclSpec ds = declspec();
          std::string pname;
          Loc ploc = tok().loc;
          TypeP pt = declarator(ds.type, pname, ploc);
          if (pt->kind == TK::kArray) pt = qualified(pointer_to(pt->base), pt->is_const, pt->is_volatile);
          else if (pt->kind == TK::kFunc) pt = pointer_to(pt);
          auto v = std::make_shared<Var>();
          v->name = pname;
          v->type = pt;
          v->loc = ploc;
          v->is_param = true;
          v->is_register = ds.is_register;
          params.push_back(v);
          f->params.push_back(pt);
          if (!consume(",")) break;
        }
        expect(")");
      }
      last_params_ = params;
      if (ty->kind == TK::kArray) ctx_.error(tok().loc, "function cannot return an array");
      return f;
    }
    if (is("[")) {
      const Loc lbracket = tok().loc;
      ++p_;
      int len = -1;
      if (!is("]")) {
        const Loc at = tok().loc;
        const size_t errors = ctx_.diags.error_count();
        const int64_t n = const_expr("an array size must be an integer constant expression "
                                     "(a variable-length array is not supported by c30cc)");
        if (n <= 0 && ctx_.diags.error_count() == errors) ctx_.error(at, "array size must be positive");
        len = n > kMaxObjectWords ? 1 : static_cast<int>(n);
        if (n > kMaxObjectWords) too_large(at, n);
      }
      expect("]");
      auto std_params = last_params_;
      ty = type_suffix(ty);
      last_params_ = std_params;
      if (len > 0 && int64_t{len} * size_words(*ty) > kMaxObjectWords) {
        too_large(lbracket, int64_t{len} * size_words(*ty));
        len = 1;  // no later pass multiplies the size out
      }
      return array_of(ty, len);
    }
    return ty;
  }

  // abstract-declarator (type names in casts and sizeof) = declarator without a name
  TypeP type_name_() {
    DeclSpec ds = declspec();
    std::string name;
    Loc at = tok().loc;
    TypeP t = declarator(ds.type, name, at);
    if (!name.empty()) ctx_.error(at, "unexpected name '" + name + "' in a type name");
    return t;
  }

  // initializer = assign | "{" (initializer ("," initializer)* ","?)? "}"
  Init initializer() {
    Init in;
    in.loc = tok().loc;
    const Nesting nesting(*this);
    if (too_deep()) return in;
    if (consume("{")) {
      in.is_list = true;
      while (!at_eof() && !is("}")) {
        if (is(".") || is("[")) {
          ctx_.unsupported(tok().loc, "designated initializer");
          skip_past_list_end();  // the declaration goes on after the list: no second error at its '}'
          return in;
        }
        in.list.push_back(initializer());
        if (!consume(",")) break;
      }
      expect("}");
      return in;
    }
    in.expr = assign();
    return in;
  }

  std::string static_name(const std::string& n) {
    return "_" + (current_ ? current_->name + "$" : std::string()) + n + "$" + std::to_string(++static_count_);
  }

  // external-declaration = declspec (declarator ("=" initializer)? ("," declarator ("=" initializer)?)* ";"
  //                                 | declarator compound-statement)
  void external_declaration() {
    if (consume(";")) return;
    if (!is_typename()) {
      // TI's C compiler spells it `interrupt`; c30cc's keyword is __interrupt
      const bool ti_interrupt = tok().kind == Tok::kIdent && tok().text == "interrupt";
      error_here("expected a declaration before " + describe(tok()) +
                 (ti_interrupt ? " (c30cc writes TI's interrupt keyword as __interrupt or __interrupt(N))" : ""));
      recover();
      return;
    }
    DeclSpec ds = declspec();
    if (consume(";")) return;  // struct/enum declaration only
    bool first = true;
    while (true) {
      std::string name;
      Loc at = tok().loc;
      TypeP ty = declarator(ds.type, name, at);
      if (name.empty()) { error_here("expected an identifier before " + describe(tok())); recover(); return; }
      if (ds.is_typedef) {
        declare(name).typedef_type = ty;
      } else if (ty->kind == TK::kFunc) {
        FuncP fn = declare_function(name, ty, at, ds);
        if (first && is("{")) {
          function_body(fn, at);
          return;
        }
      } else {
        global_variable(name, ty, at, ds);
      }
      first = false;
      if (!consume(",")) break;
    }
    if (!consume(";")) { error_after_previous("expected ';' after declaration, got " + describe(tok())); recover(); }
  }

  FuncP declare_function(const std::string& name, TypeP ty, Loc at, const DeclSpec& ds) {
    ScopeEntry* e = find(name);
    FuncP fn;
    if (e && e->fn) {
      fn = e->fn;
      if (!same_type(*fn->type, *ty)) ctx_.error(at, "conflicting types for '" + name + "'");
      // internal after external linkage (C11 6.2.2p7; the reverse inherits `static`)
      if (ds.is_static && !fn->is_static) ctx_.error(at, "static declaration of '" + name + "' follows non-static declaration");
    } else {
      if (e && e->var && scopes_.size() == 1) ctx_.error(at, "'" + name + "' redeclared as a different kind of symbol");
      fn = std::make_shared<Function>();
      fn->name = name;
      fn->type = ty;
      fn->loc = at;
      fn->is_static = ds.is_static;
      prog_.funcs.push_back(fn);
      scopes_.front()[name].fn = fn;
      if (scopes_.size() > 1) declare(name).fn = fn;
    }
    if (ds.is_interrupt) { fn->is_interrupt = true; fn->vector = ds.vector; }
    fn->params = last_params_;
    return fn;
  }

  void global_variable(const std::string& name, TypeP ty, Loc at, const DeclSpec& ds) {
    ScopeEntry* e = scopes_.front().count(name) ? &scopes_.front()[name] : nullptr;
    VarP v;
    if (e && e->var) {
      v = e->var;
      if (!same_type(*unqualified(v->type), *unqualified(ty))) ctx_.error(at, "conflicting types for '" + name + "'");
      if (ds.is_static && !v->is_static) ctx_.error(at, "static declaration of '" + name + "' follows non-static declaration");
      if (v->type->kind == TK::kArray && v->type->len < 0) v->type = ty;
    } else {
      if (e && (e->fn || e->is_enum_const || e->typedef_type)) ctx_.error(at, "'" + name + "' redeclared as a different kind of symbol");
      v = std::make_shared<Var>();
      v->name = name;
      v->asm_name = ds.is_static ? static_name(name) : "_" + name;
      v->type = ty;
      v->loc = at;
      v->is_global = true;
      v->is_static = ds.is_static;
      prog_.globals.push_back(v);
      scopes_.front()[name].var = v;
    }
    if (!ds.is_extern) v->defined = true;
    else v->is_extern = true;
    if (consume("=")) {
      if (v->has_init) ctx_.error(at, "redefinition of '" + name + "'");
      v->init = initializer();
      v->has_init = true;
      v->defined = true;
      unbrace_string(*v);
      elide_braces(v->init, *v->type);
      fix_array_length(*v);
    }
  }

  // `char s[] = { "ab" }` is `char s[] = "ab"`: a string literal initialising
  // a char array may stand in braces (C11 6.7.9p14).
  static void unbrace_string(Var& v) {
    if (v.type->kind != TK::kArray || v.type->base->kind != TK::kChar || !v.init.is_list || v.init.list.size() != 1) return;
    const Init& only = v.init.list[0];
    if (!only.is_list && only.expr && only.expr->kind == NK::kStr) {
      Init literal = only;
      v.init = std::move(literal);
    }
  }
  static void fix_array_length(Var& v) {
    if (v.type->kind != TK::kArray || v.type->len >= 0) return;
    int n = -1;
    if (v.init.is_list) n = static_cast<int>(v.init.list.size());
    else if (v.init.expr && v.init.expr->kind == NK::kStr) n = static_cast<int>(v.init.expr->str.size() + 1);
    if (n >= 0) v.type = array_of(v.type->base, n);
  }

  // function-definition = declspec declarator compound-statement
  // `at`: this definition's name (a redefinition is reported there, not at the first one).
  void function_body(FuncP fn, Loc at) {
    if (fn->body) ctx_.error(at, "redefinition of '" + fn->name + "'");
    current_ = fn;
    enter();
    int index = 0;
    for (auto& prm : fn->params) {
      if (prm->name.empty()) { ctx_.error(prm->loc, "parameter name omitted"); continue; }
      if (scopes_.back().count(prm->name)) ctx_.error(prm->loc, "redefinition of parameter '" + prm->name + "'");
      prm->index = index++;
      declare(prm->name).var = prm;
    }
    fn->body = compound_statement();
    leave();
    current_ = nullptr;
  }

  // ------------------------------------------------------------ statements
  // compound-statement = "{" (declaration | statement)* "}"
  NodeP compound_statement() {
    NodeP blk = new_node(NK::kBlock, tok().loc);
    expect("{");
    enter();
    while (!at_eof() && !is("}")) {
      const size_t before = p_;
      if (is_typename() && !(tok().kind == Tok::kIdent && is(":", 1))) local_declaration(blk->list);
      else blk->list.push_back(statement());
      if (p_ == before) ++p_;
    }
    leave();
    expect("}");
    return blk;
  }

  // declaration = declspec (declarator ("=" initializer)? ("," ...)*)? ";"
  void local_declaration(std::vector<NodeP>& out) {
    DeclSpec ds = declspec();
    if (consume(";")) return;
    while (true) {
      std::string name;
      Loc at = tok().loc;
      TypeP ty = declarator(ds.type, name, at);
      if (name.empty()) { error_here("expected an identifier before " + describe(tok())); recover(); return; }
      if (scopes_.back().count(name)) ctx_.error(at, "redeclaration of '" + name + "'");
      if (ds.is_typedef) {
        declare(name).typedef_type = ty;
      } else if (ty->kind == TK::kFunc) {
        declare_function(name, ty, at, ds);
      } else if (ds.is_extern) {
        global_variable(name, ty, at, ds);
        declare(name).var = scopes_.front()[name].var;
      } else {
        auto v = std::make_shared<Var>();
        v->name = name;
        v->type = ty;
        v->loc = at;
        v->is_static = ds.is_static;
        v->is_register = ds.is_register;
        if (ds.is_static) {
          v->is_global = true;
          v->asm_name = static_name(name);
          v->defined = true;
          prog_.globals.push_back(v);
        } else {
          v->index = static_cast<int>(current_->locals.size());
          current_->locals.push_back(v);
        }
        // In scope from the end of its declarator, so its own initializer sees
        // it (`static struct L head = { &head };`, C11 6.2.1p7).
        declare(name).var = v;
        if (consume("=")) {
          v->init = initializer();
          v->has_init = true;
          unbrace_string(*v);
          elide_braces(v->init, *v->type);
          fix_array_length(*v);
        }
        NodeP d = new_node(NK::kDecl, at);
        d->var = v;
        if (!ds.is_static) out.push_back(d);
        else if (v->has_init) {
          // checked with the globals
        }
      }
      if (!consume(",")) break;
    }
    if (!consume(";")) { error_after_previous("expected ';' after declaration, got " + describe(tok())); recover(); }
  }

  // statement = "return" expr? ";"
  //           | "if" "(" expr ")" statement ("else" statement)?
  //           | "switch" "(" expr ")" statement
  //           | "case" const-expr ":" statement | "default" ":" statement
  //           | "for" "(" (declaration | expr? ";") expr? ";" expr? ")" statement
  //           | "while" "(" expr ")" statement | "do" statement "while" "(" expr ")" ";"
  //           | "break" ";" | "continue" ";" | "__asm" "(" string ")" ";"
  //           | compound-statement | expr? ";"
  NodeP statement() {
    const Nesting nesting(*this);
    if (too_deep()) return new_node(NK::kError, tok().loc);
    const Token& t = tok();
    const Loc at = t.loc;
    if (consume("return")) {
      NodeP n = new_node(NK::kReturn, at);
      if (!is(";")) n->lhs = expr();
      expect(";");
      return n;
    }
    if (consume("if")) {
      NodeP n = new_node(NK::kIf, at);
      expect("(");
      n->cond = expr();
      expect(")");
      n->then = statement();
      if (consume("else")) n->els = statement();
      return n;
    }
    if (consume("switch")) {
      NodeP n = new_node(NK::kSwitch, at);
      expect("(");
      n->cond = expr();
      expect(")");
      switches_.push_back(n);
      n->body = statement();
      switches_.pop_back();
      return n;
    }
    if (consume("case")) {
      NodeP n = new_node(NK::kCase, at);
      n->ival = const_expr();
      expect(":");
      if (switches_.empty()) ctx_.error(at, "'case' label not within a switch statement");
      else {
        for (auto& c : switches_.back()->cases)
          if (c->kind == NK::kCase && c->ival == n->ival) ctx_.error(at, "duplicate case value '" + std::to_string(n->ival) + "'");
        switches_.back()->cases.push_back(n);
      }
      n->body = is("}") ? new_node(NK::kEmpty, at) : statement();
      return n;
    }
    if (consume("default")) {
      NodeP n = new_node(NK::kDefault, at);
      expect(":");
      if (switches_.empty()) ctx_.error(at, "'default' label not within a switch statement");
      else {
        for (auto& c : switches_.back()->cases)
          if (c->kind == NK::kDefault) ctx_.error(at, "multiple default labels in one switch");
        switches_.back()->cases.push_back(n);
      }
      n->body = is("}") ? new_node(NK::kEmpty, at) : statement();
      return n;
    }
    if (consume("for")) {
      NodeP n = new_node(NK::kFor, at);
      expect("(");
      enter();
      NodeP blk = new_node(NK::kBlock, at);
      if (is_typename()) {
        local_declaration(blk->list);
        n->init = blk;
      } else if (!consume(";")) {
        NodeP e = new_node(NK::kExprStmt, tok().loc);
        e->lhs = expr();
        n->init = e;
        expect(";");
      }
      if (!is(";")) n->cond = expr();
      expect(";");
      if (!is(")")) n->inc = expr();
      expect(")");
      ++loops_;
      n->body = statement();
      --loops_;
      leave();
      return n;
    }
    if (consume("while")) {
      NodeP n = new_node(NK::kWhile, at);
      expect("(");
      n->cond = expr();
      expect(")");
      ++loops_;
      n->body = statement();
      --loops_;
      return n;
    }
    if (consume("do")) {
      NodeP n = new_node(NK::kDoWhile, at);
      ++loops_;
      n->body = statement();
      --loops_;
      expect("while");
      expect("(");
      n->cond = expr();
      expect(")");
      expect(";");
      return n;
    }
    if (consume("break")) {
      if (loops_ == 0 && switches_.empty()) ctx_.error(at, "'break' statement not in loop or switch statement");
      expect(";");
      return new_node(NK::kBreak, at);
    }
    if (consume("continue")) {
      if (loops_ == 0) ctx_.error(at, "'continue' statement not in a loop");
      expect(";");
      return new_node(NK::kContinue, at);
    }
    if (is("goto")) {
      ctx_.unsupported(at, "goto");
      recover();
      return new_node(NK::kEmpty, at);
    }
    if (is("__asm") || is("asm")) {
      ++p_;
      NodeP n = new_node(NK::kAsm, at);
      while (consume("volatile")) {}
      expect("(");
      if (tok().kind == Tok::kString) {
        n->str = tok().text;
        // The line goes out verbatim, and in column 1 the assembler reads a
        // word as a label (TI syntax): "NOP" would define NOP, emit nothing.
        const std::string& s = n->str;
        const size_t word_end = s.find_first_of(" \t:;");
        if (!s.empty() && s[0] != ' ' && s[0] != '\t' && s[0] != ';' && (word_end == std::string::npos || s[word_end] != ':')) {
          ctx_.warning(tok().loc, "__asm(\"" + s + "\") starts in column 1, where the assembler reads '" +
                                      s.substr(0, word_end) + "' as a label: begin the text with a tab for an "
                                      "instruction (\"\\t" + s + "\"), or end a label with ':'");
        }
        ++p_;
      } else {
        error_here("expected a string literal in __asm");
      }
      if (is(":")) {  // one error, not one per token of the operand lists
        ctx_.unsupported(tok().loc, "extended asm (operands after a colon)");
        for (int depth = 0; !at_eof() && !(depth == 0 && is(")")); ++p_) {
          if (is("(")) ++depth;
          else if (is(")")) --depth;
        }
      }
      expect(")");
      expect(";");
      return n;
    }
    if (t.kind == Tok::kIdent && is(":", 1)) {
      ctx_.unsupported(at, "label");
      p_ += 2;
      return statement();
    }
    if (is("{")) return compound_statement();
    if (consume(";")) return new_node(NK::kEmpty, at);
    NodeP n = new_node(NK::kExprStmt, at);
    n->lhs = expr();
    if (!consume(";")) { error_after_previous("expected ';' after expression, got " + describe(tok())); recover(); }
    return n;
  }

  // ------------------------------------------------------------ expressions
  NodeP binary(const std::string& op, NodeP l, NodeP r, Loc at) {
    NodeP n = new_node(NK::kBinary, at);
    n->op = op;
    n->lhs = std::move(l);
    n->rhs = std::move(r);
    return n;
  }

  int64_t const_expr(const char* not_constant = "expected an integer constant expression") {
    const Loc at = tok().loc;
    NodeP e = conditional();
    int64_t v = 0;
    if (!eval_const_int(*e, v)) ctx_.error(at, not_constant);
    else warn_shift_counts(*e);
    return v;
  }
  // The checker's warning for an out-of-range shift count, for the constant
  // expressions the parser evaluates itself (enum values, array sizes, case labels).
  void warn_shift_counts(const Node& n) {
    int64_t k = 0;
    if (n.kind == NK::kBinary && (n.op == "<<" || n.op == ">>") && n.rhs && eval_const_int(*n.rhs, k) && (k < 0 || k > 31)) {
      ctx_.warning(n.rhs->loc, "shift count " + std::to_string(k) + " is outside 0..31 (undefined in C)");
    }
    for (const NodeP* c : {&n.lhs, &n.rhs, &n.cond, &n.then, &n.els}) {
      if (*c) warn_shift_counts(**c);
    }
  }

  // expr = assign ("," assign)*
  NodeP expr() {
    NodeP n = assign();
    while (is(",")) {
      const Loc at = tok().loc;
      ++p_;
      NodeP c = new_node(NK::kComma, at);
      c->lhs = n;
      c->rhs = assign();
      n = c;
    }
    return n;
  }

  // assign = conditional (("=" | "+=" | "-=" | "*=" | "/=" | "%=" | "&=" | "|=" | "^=" | "<<=" | ">>=") assign)?
  NodeP assign() {
    NodeP l = conditional();
    static const char* ops[] = {"+=", "-=", "*=", "/=", "%=", "&=", "|=", "^=", "<<=", ">>="};
    const Loc at = tok().loc;
    if (consume("=")) {
      NodeP n = new_node(NK::kAssign, at);
      n->lhs = l;
      n->rhs = nested_assign();
      return n;
    }
    for (const char* o : ops) {
      if (consume(o)) {
        NodeP n = new_node(NK::kCompound, at);
        n->op = std::string(o, std::char_traits<char>::length(o) - 1);
        n->lhs = l;
        n->rhs = nested_assign();
        return n;
      }
    }
    return l;
  }
  // The right side of `=` (`x = x = ...` recurses here, not through unary()).
  NodeP nested_assign() {
    const Nesting nesting(*this);
    if (too_deep()) return new_node(NK::kError, tok().loc);
    return assign();
  }

  // conditional = logor ("?" expr ":" conditional)?
  NodeP conditional() {
    NodeP c = logor();
    const Loc at = tok().loc;
    if (!consume("?")) return c;
    const Nesting nesting(*this);  // `c ? x : c ? x : ...` recurses here, not through unary()
    if (too_deep()) return new_node(NK::kError, at);
    NodeP n = new_node(NK::kCond, at);
    n->cond = c;
    n->then = expr();
    expect(":");
    n->els = conditional();
    return n;
  }

  // logor = logand ("||" logand)*      logand = bitor ("&&" bitor)*
  NodeP logor() {
    NodeP n = logand();
    while (is("||")) {
      const Loc at = tok().loc;
      ++p_;
      NodeP o = new_node(NK::kLogOr, at);
      o->lhs = n;
      o->rhs = logand();
      n = o;
    }
    return n;
  }
  NodeP logand() {
    NodeP n = level(0);
    while (is("&&")) {
      const Loc at = tok().loc;
      ++p_;
      NodeP o = new_node(NK::kLogAnd, at);
      o->lhs = n;
      o->rhs = level(0);
      n = o;
    }
    return n;
  }

  // bitor = bitxor ("|" bitxor)*; bitxor = bitand ("^" bitand)*; bitand = equality ("&" equality)*
  // equality = relational (("==" | "!=") relational)*
  // relational = shift (("<" | "<=" | ">" | ">=") shift)*
  // shift = add (("<<" | ">>") add)*; add = mul (("+" | "-") mul)*; mul = cast (("*" | "/" | "%") cast)*
  NodeP level(int k) {
    static const std::vector<std::vector<const char*>> kLevels = {
        {"|"}, {"^"}, {"&"}, {"==", "!="}, {"<", "<=", ">", ">="}, {"<<", ">>"}, {"+", "-"}, {"*", "/", "%"}};
    if (k == static_cast<int>(kLevels.size())) return cast();
    NodeP n = level(k + 1);
    while (true) {
      bool matched = false;
      for (const char* o : kLevels[static_cast<size_t>(k)]) {
        if (tok().kind == Tok::kPunct && tok().text == o) {
          const Loc at = tok().loc;
          ++p_;
          n = binary(o, n, level(k + 1), at);
          matched = true;
          break;
        }
      }
      if (!matched) return n;
    }
  }

  // cast = "(" type-name ")" cast | unary
  NodeP cast() {
    if (is("(") && is_typename(1)) {
      const Loc at = tok().loc;
      const Nesting nesting(*this);  // `(int)(int)...x` recurses here
      if (too_deep()) return new_node(NK::kError, at);
      ++p_;
      TypeP t = type_name_();
      expect(")");
      if (is("{")) { ctx_.unsupported(at, "compound literal"); recover(); return new_node(NK::kError, at); }
      NodeP n = new_node(NK::kCast, at);
      n->type = t;
      n->written_cast = true;
      n->lhs = cast();
      return n;
    }
    return unary();
  }

  // unary = ("+" | "-" | "!" | "~" | "&" | "*" | "++" | "--") cast
  //       | "sizeof" "(" type-name ")" | "sizeof" unary | postfix
  NodeP unary() {
    const Loc at = tok().loc;
    const Nesting nesting(*this);
    if (too_deep()) return new_node(NK::kError, at);
    struct { const char* s; NK k; } ops[] = {{"+", NK::kPlus}, {"-", NK::kNeg}, {"!", NK::kNot}, {"~", NK::kBitNot},
                                              {"&", NK::kAddr}, {"*", NK::kDeref}, {"++", NK::kPreInc}, {"--", NK::kPreDec}};
    for (auto& o : ops) {
      if (tok().kind == Tok::kPunct && tok().text == o.s) {
        ++p_;
        NodeP n = new_node(o.k, at);
        n->lhs = (o.k == NK::kPreInc || o.k == NK::kPreDec) ? unary() : cast();
        return n;
      }
    }
    if (consume("sizeof")) {
      if (is("(") && is_typename(1)) {
        ++p_;
        NodeP n = new_node(NK::kSizeofType, at);
        n->type = type_name_();
        // here, not in the checker: a struct completed later in the file is still incomplete at this point (C 6.2.5)
        if (const std::string why = sizeof_error(*n->type); !why.empty()) ctx_.error(at, why);
        expect(")");
        return n;
      }
      NodeP n = new_node(NK::kSizeofExpr, at);
      n->lhs = unary();
      return n;
    }
    return postfix();
  }

  // postfix = primary ("[" expr "]" | "(" args? ")" | "." ident | "->" ident | "++" | "--")*
  // args = assign ("," assign)*
  NodeP postfix() {
    NodeP n = primary();
    while (true) {
      const Loc at = tok().loc;
      if (consume("[")) {
        NodeP i = new_node(NK::kIndex, at);
        i->lhs = n;
        i->rhs = expr();
        expect("]");
        n = i;
      } else if (consume("(")) {
        NodeP c = new_node(NK::kCall, at);
        c->lhs = n;
        while (!at_eof() && !is(")")) {
          c->list.push_back(assign());
          if (!consume(",")) break;
        }
        expect(")");
        if (current_) current_->calls_something = true;
        n = c;
      } else if (is(".") || is("->")) {
        const bool arrow = is("->");
        ++p_;
        NodeP m = new_node(arrow ? NK::kArrow : NK::kMember, at);
        m->lhs = n;
        if (tok().kind == Tok::kIdent) { m->str = tok().text; m->loc = tok().loc; ++p_; }
        else error_here("expected a member name after '" + std::string(arrow ? "->" : ".") + "'");
        n = m;
      } else if (consume("++")) {
        NodeP m = new_node(NK::kPostInc, at);
        m->lhs = n;
        n = m;
      } else if (consume("--")) {
        NodeP m = new_node(NK::kPostDec, at);
        m->lhs = n;
        n = m;
      } else {
        return n;
      }
    }
  }

  // primary = "(" expr ")" | ident | number | char | string
  NodeP primary() {
    const Token& t = tok();
    const Loc at = t.loc;
    if (consume("(")) {
      NodeP n = expr();
      expect(")");
      return n;
    }
    if (t.kind == Tok::kInt || t.kind == Tok::kChar) {
      NodeP n = new_node(NK::kNum, at);
      n->ival = t.ival;
      if (t.is_long_long) ctx_.unsupported(at, "long long");
      n->type = make_type(t.kind == Tok::kChar ? TK::kInt : (t.is_long ? TK::kLong : TK::kInt), t.is_unsigned);
      ++p_;
      return n;
    }
    if (t.kind == Tok::kFloat) {
      NodeP n = new_node(NK::kFNum, at);
      n->fval = t.fval;
      if (t.is_long) ctx_.unsupported(at, "long double");
      n->type = make_type(t.is_float_suffix ? TK::kFloat : TK::kDouble);
      ++p_;
      return n;
    }
    if (t.kind == Tok::kString) {
      NodeP n = new_node(NK::kStr, at);
      n->str = t.text;
      n->sym = "LS" + std::to_string(prog_.strings.size());
      prog_.strings.push_back({n->sym, t.text});
      ++p_;
      return n;
    }
    if (t.kind == Tok::kIdent) {
      ++p_;
      ScopeEntry* e = find(t.text);
      if (e && e->is_enum_const) {
        NodeP n = new_node(NK::kNum, at);
        n->ival = e->enum_value;
        n->type = make_type(TK::kInt);
        return n;
      }
      if (e && e->var) {
        NodeP n = new_node(NK::kVar, at);
        n->var = e->var;
        return n;
      }
      if (e && e->fn) {
        NodeP n = new_node(NK::kFuncRef, at);
        n->fn = e->fn.get();
        return n;
      }
      if (is("(")) ctx_.error(at, "implicit declaration of function '" + t.text + "'");
      else ctx_.error(at, "'" + t.text + "' undeclared");
      // declare it to avoid repeated reports
      auto v = std::make_shared<Var>();
      v->name = t.text;
      v->type = make_type(TK::kInt);
      v->is_global = true;
      v->asm_name = "_" + t.text;
      scopes_.front()[t.text].var = v;
      NodeP n = new_node(NK::kError, at);
      return n;
    }
    error_here("expected an expression before " + describe(t));
    if (!at_eof() && !is(";") && !is(")") && !is("}")) ++p_;
    return new_node(NK::kError, at);
  }

  // Every level of parentheses, operators or statements is a level of
  // recursion here and in the passes after the parser: bounded, so that a
  // pathological input (2000 nested parentheses) is an error, not a stack
  // overflow. C asks for at least 63 levels of parentheses and 127 of blocks.
  static constexpr int kMaxNesting = 256;
  struct Nesting {
    explicit Nesting(Parser& p) : parser(p) { ++parser.depth_; }
    ~Nesting() { --parser.depth_; }
    Nesting(const Nesting&) = delete;
    Nesting& operator=(const Nesting&) = delete;
    Parser& parser;
  };
  // Past the bound: one error where it happened, then the rest of the input is
  // skipped (the position jumps to its end), so every caller unwinds quietly.
  bool too_deep() {
    if (depth_ <= kMaxNesting) return false;
    if (!nesting_reported_) {
      ctx_.error(tok().loc, "nested more than " + std::to_string(kMaxNesting) +
                                " levels deep (parentheses, operators or statements); the rest of the file is not read");
      nesting_reported_ = true;
    }
    p_ = t_.size() - 1;  // the end-of-input token
    last_error_pos_ = p_;
    return true;
  }

  // Left-associative chains (`x + x + ... + x`, `a, b, ...`, `a[0][0]...`) are
  // built by loops, not recursion, yet the checker and the lowering recurse
  // over the tree they make: a tree deeper than this is one error (found by
  // fuzzing: 5000 `+ x` overflowed the stack). Measured without recursion.
  static constexpr size_t kMaxTreeDepth = 512;
  void bound_tree_depth() {
    std::vector<std::pair<const Node*, size_t>> stack;
    std::vector<std::pair<const Init*, size_t>> inits;
    size_t deepest = 0;
    const Node* where = nullptr;
    auto walk_init = [&](const Init& root, size_t d0) {
      inits.push_back({&root, d0});
      while (!inits.empty()) {
        const auto [in, d] = inits.back();
        inits.pop_back();
        if (in->expr) stack.push_back({in->expr.get(), d + 1});
        for (const Init& c : in->list) inits.push_back({&c, d + 1});
      }
    };
    auto walk = [&]() {
      while (!stack.empty()) {
        const auto [n, d] = stack.back();
        stack.pop_back();
        if (d > deepest) {
          deepest = d;
          where = n;
        }
        for (const NodeP* c : {&n->lhs, &n->rhs, &n->cond, &n->then, &n->els, &n->init, &n->inc, &n->body}) {
          if (*c) stack.push_back({c->get(), d + 1});
        }
        for (const NodeP& c : n->list) {
          if (c) stack.push_back({c.get(), d + 1});
        }
        if (n->kind == NK::kDecl && n->var && n->var->has_init) walk_init(n->var->init, d);
      }
    };
    for (const auto& g : prog_.globals) {
      if (g->has_init) walk_init(g->init, 0);
      walk();
    }
    for (const auto& f : prog_.funcs) {
      if (f->body) stack.push_back({f->body.get(), 1});
      walk();
    }
    if (deepest > kMaxTreeDepth) {
      ctx_.error(where->loc, "an expression or statement " + std::to_string(deepest) + " levels deep (at most " +
                                 std::to_string(kMaxTreeDepth) + ": split it, e.g. into partial sums)");
    }
  }

  Context& ctx_;
  const std::vector<Token>& t_;
  size_t p_ = 0;
  int depth_ = 0;
  bool nesting_reported_ = false;
  size_t last_error_pos_ = static_cast<size_t>(-1);
  Program prog_;
  std::vector<std::map<std::string, ScopeEntry>> scopes_;
  std::vector<std::map<std::string, std::shared_ptr<StructDef>>> tags_;
  std::vector<VarP> last_params_;
  FuncP current_;
  std::vector<NodeP> switches_;
  int loops_ = 0;
  int static_count_ = 0;
};

}  // namespace

Program parse(Context& ctx, const std::vector<Token>& tokens) { return Parser(ctx, tokens).run(); }

}  // namespace c30::cc
