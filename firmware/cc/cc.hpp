// c30cc internals: the one small header every phase shares (chibicc style).
// Phases, one file each:
//   lexer.cpp    text (after the host `cpp`) -> tokens, honouring line markers
//   columns.cpp  each token's column in the original line (macro expansions too)
//   parser.cpp   tokens -> AST with names resolved (grammar above each function)
//                (initializers.cpp: the braces an initialiser leaves out, filled in)
//   checker.cpp  types of every expression, implicit conversions, C errors
//   lower.cpp    AST -> IR (ir.hpp): virtual registers, frame objects, labels
//   isel.cpp     IR -> IR legal for the C30 (immediate ranges, constant pool)
//   regalloc.cpp linear-scan allocation of virtual registers (target.hpp)
//   emit.cpp     IR + allocation -> C30 assembly (docs/asm.md syntax)
// Target facts (sizes, registers, calling convention) are data in target.hpp.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "diag/diagnostic.hpp"

namespace c30::cc {

// ---------------------------------------------------------------- locations
struct Loc {
  int file = 0;       // index into Context::files
  uint32_t line = 0;  // 1-based
  uint32_t col = 0;   // 1-based
  bool in_macro = false;  // the token came from a macro expansion; col is the invocation's (columns.cpp)
};

// Diagnostics with locations in the original (pre-cpp) files.
struct Context {
  std::vector<std::string> files;                  // file names as line markers give them
  std::map<std::string, std::vector<std::string>> lines;  // original text, per file (for columns/carets)
  DiagnosticList diags{20};  // as c30as: later errors are mostly cascades
  int file_index(const std::string& name);
  const std::string* line_text(int file, uint32_t line);
  uint32_t line_count(int file);  // lines of the original text kept for `file` (0: none)
  void error(Loc at, std::string message);
  void warning(Loc at, std::string message);
  // "<construct> is not supported by c30cc"
  void unsupported(Loc at, const std::string& construct) { error(at, construct + " is not supported by c30cc"); }
};

// ---------------------------------------------------------------- tokens
enum class Tok : uint8_t { kIdent, kKeyword, kInt, kFloat, kChar, kString, kPunct, kEof };

struct Token {
  Tok kind = Tok::kEof;
  std::string text;       // spelling (string literals: decoded contents)
  int64_t ival = 0;       // kInt, kChar
  double fval = 0;        // kFloat
  bool is_unsigned = false, is_long = false, is_long_long = false, is_float_suffix = false;
  Loc loc;
};

// Lexes preprocessed text ("# line "file"" markers honoured). `name` is the
// file the text starts in. Errors go to ctx.
std::vector<Token> lex(Context& ctx, const std::string& text, const std::string& name);
// Sets each token's column from its original line, macro expansions pointing
// at their invocation (columns.cpp; lex() calls it).
void place_columns(Context& ctx, std::vector<Token>& tokens);

// ---------------------------------------------------------------- types
enum class TK : uint8_t { kVoid, kChar, kShort, kInt, kLong, kFloat, kDouble, kEnum, kPtr, kArray, kStruct, kFunc };

struct Type;
using TypeP = std::shared_ptr<Type>;

struct Member {
  std::string name;
  TypeP type;
  int offset = 0;  // words
  Loc loc;
};

struct StructDef {
  std::string tag;
  std::vector<Member> members;
  int size = 0;  // words
  bool complete = false;
  const Member* find(const std::string& n) const {
    for (const Member& m : members) if (m.name == n) return &m;
    return nullptr;
  }
};

struct Type {
  TK kind = TK::kInt;
  bool is_unsigned = false, is_const = false, is_volatile = false;
  TypeP base;                 // pointer target, array element, function return
  int len = -1;               // array length (-1: incomplete)
  std::shared_ptr<StructDef> sdef;
  std::vector<TypeP> params;  // function parameter types
  bool has_proto = true;
};

TypeP make_type(TK k, bool is_unsigned = false);
TypeP pointer_to(TypeP base);
TypeP array_of(TypeP base, int len);
TypeP unqualified(const TypeP& t);
TypeP qualified(const TypeP& t, bool c, bool v);
bool is_integer(const Type& t);  // char short int long enum
bool is_float(const Type& t);    // float double (both C30 single precision)
inline bool is_arith(const Type& t) { return is_integer(t) || is_float(t); }
inline bool is_pointer(const Type& t) { return t.kind == TK::kPtr; }
inline bool is_scalar(const Type& t) { return is_arith(t) || is_pointer(t); }
bool is_unsigned_int(const Type& t);
int size_words(const Type& t);  // every scalar is one 32-bit word
// No object can be larger than the C30's 24-bit address space: the parser
// refuses bigger arrays and structs, so no size computation overflows.
inline constexpr int64_t kMaxObjectWords = 0xFFFFFF;
// A struct not (yet) defined, or an array of one: it has no size (0 words would be a lie).
bool has_incomplete_struct(const Type& t);
// Why `sizeof` cannot be applied to t (void, a function, an incomplete type), or "" when it can.
std::string sizeof_error(const Type& t);
bool same_type(const Type& a, const Type& b);
std::string type_name(const Type& t);

// ---------------------------------------------------------------- AST
struct Node;
using NodeP = std::shared_ptr<Node>;
struct Var;
using VarP = std::shared_ptr<Var>;
struct Function;
using FuncP = std::shared_ptr<Function>;

struct Init {  // an initialiser: an expression or a brace list
  NodeP expr;
  std::vector<Init> list;
  bool is_list = false;
  Loc loc;
};
// Fills in the braces an aggregate's initialiser may leave out (C11 6.7.9p20;
// initializers.cpp): afterwards each list entry is one element or member.
void elide_braces(Init& init, const Type& type);

struct Var {
  std::string name;
  std::string asm_name;     // globals: _name; statics: _name$n
  TypeP type;
  Loc loc;
  bool is_global = false, is_static = false, is_extern = false, is_param = false;
  bool address_taken = false;
  bool is_register = false; // declared `register`: its address may not be taken
  bool defined = false;     // globals: has a definition in this unit
  bool has_init = false;
  Init init;
  int index = -1;           // locals/params: index within the function
};

struct Function {
  std::string name;
  TypeP type;               // TK::kFunc
  Loc loc;
  std::vector<VarP> params;
  std::vector<VarP> locals; // every block-scope variable (not statics)
  NodeP body;               // null: a declaration only
  bool is_static = false, is_interrupt = false;
  int vector = -1;          // __interrupt(N): vector number
  bool calls_something = false;
};

enum class NK : uint8_t {
  // expressions
  kNum, kFNum, kStr, kVar, kFuncRef, kBinary, kLogAnd, kLogOr, kAssign, kCompound, kNeg, kPlus, kNot, kBitNot,
  kAddr, kDeref, kPreInc, kPreDec, kPostInc, kPostDec, kCond, kComma, kCall, kIndex, kMember, kArrow,
  kCast, kSizeofType, kSizeofExpr, kError,
  // statements
  kBlock, kExprStmt, kIf, kWhile, kDoWhile, kFor, kReturn, kBreak, kContinue, kSwitch, kCase, kDefault,
  kDecl, kEmpty, kAsm,
};

struct Node {
  NK kind = NK::kError;
  Loc loc;
  std::string op;           // kBinary / kCompound: "+", "<<", "==", ...
  NodeP lhs, rhs, cond, then, els, init, inc, body;
  std::vector<NodeP> list;  // call arguments, block statements
  int64_t ival = 0;         // kNum, kCase value
  double fval = 0;          // kFNum
  std::string str;          // kStr contents, kMember name, kAsm text
  std::string sym;          // kStr: the literal's label
  TypeP type;               // expression type (checker), or the named type (cast, sizeof)
  VarP var;                 // kVar, kDecl
  Function* fn = nullptr;   // kFuncRef; not owning: Program::funcs owns every function
                            // (a shared_ptr here would make a cycle for recursive calls)
  const Member* member = nullptr;  // kMember/kArrow (checker)
  std::vector<NodeP> cases; // kSwitch: its case/default nodes
  int label = -1;           // kCase/kDefault: IR label (lowering)
  bool written_cast = false;  // kCast: written in the source, not inserted by the checker
};

NodeP new_node(NK k, Loc at);

struct StringLit {
  std::string label;
  std::string text;
};

// Every struct definition of a unit. A self-referential struct (struct S {
// struct S *next; }) is a cycle of shared_ptrs (its member's pointer type
// holds the definition): the registry breaks it when the unit is done.
class StructRegistry {
 public:
  StructRegistry() = default;
  StructRegistry(StructRegistry&&) = default;
  StructRegistry& operator=(StructRegistry&&) = default;
  ~StructRegistry() {
    for (const auto& d : defs_) d->members.clear();
  }
  std::shared_ptr<StructDef> make() { return defs_.emplace_back(std::make_shared<StructDef>()); }

 private:
  std::vector<std::shared_ptr<StructDef>> defs_;
};

struct Program {
  std::vector<VarP> globals;     // in declaration order (statics included)
  std::vector<FuncP> funcs;
  std::vector<StringLit> strings;
  StructRegistry structs;  // last: destroyed first, while the rest still holds the definitions
};

Program parse(Context& ctx, const std::vector<Token>& tokens);
void check(Context& ctx, Program& prog);

// Integer constant expression (array sizes, case labels, enum values).
bool eval_const_int(const Node& n, int64_t& out);

// A shift count as LSH/ASH take it: its 7 LSBs, sign-extended (-64..63;
// c30-facts.md §2.5). C leaves counts outside 0..31 undefined; c30cc gives
// what the instruction gives, folded or at run time alike.
inline int c30_shift_count(int64_t count) { return static_cast<int>(((count & 0x7F) ^ 0x40) - 0x40); }
// x shifted by LSH (arithmetic = false) or ASH: left for a positive count,
// right for a negative one; 32 places or more leave 0 (or the sign, ASH right).
inline uint32_t c30_shift(uint32_t x, int64_t count, bool arithmetic) {
  const int c = c30_shift_count(count);
  if (c >= 0) return c >= 32 ? 0u : x << c;
  const int r = -c;
  if (arithmetic) return r >= 32 ? (static_cast<int32_t>(x) < 0 ? ~0u : 0u) : static_cast<uint32_t>(static_cast<int32_t>(x) >> r);
  return r >= 32 ? 0u : x >> r;
}

}  // namespace c30::cc
