#include "cc_test.hpp"

using namespace c30::cc;

static Program parse_text(Context& ctx, const std::string& src) {
  ctx.lines["t.c"] = {src};
  return parse(ctx, lex(ctx, src, "t.c"));
}

TEST_CASE("parser: declarations, typedefs, structs, enums", "[parser]") {
  Context ctx;
  Program p = parse_text(ctx,
      "typedef struct pt { int x; float y[3]; } Pt; enum { A, B = 5, C }; Pt g; int m[C][2];"
      "int f(int a, Pt *q) { return a + q->x + B; }");
  REQUIRE_FALSE(ctx.diags.has_errors());
  REQUIRE(p.globals.size() == 2);
  CHECK(size_words(*p.globals[0]->type) == 4);
  CHECK(size_words(*p.globals[1]->type) == 12);
  REQUIRE(p.funcs.size() == 1);
  CHECK(p.funcs[0]->params.size() == 2);
  REQUIRE(p.funcs[0]->body);
}

TEST_CASE("parser: precedence and statements build the expected tree", "[parser]") {
  Context ctx;
  Program p = parse_text(ctx, "int f(int a, int b) { for (int i = 0; i < 3; i++) a = a + b * 2 << 1; return a; }");
  REQUIRE_FALSE(ctx.diags.has_errors());
  const NodeP& body = p.funcs[0]->body;
  REQUIRE(body->list.size() == 2);
  const NodeP& loop = body->list[0];
  CHECK(loop->kind == NK::kFor);
  const NodeP& asg = loop->body->lhs;
  CHECK(asg->kind == NK::kAssign);
  CHECK(asg->rhs->op == "<<");
  CHECK(asg->rhs->lhs->op == "+");
  CHECK(asg->rhs->lhs->rhs->op == "*");
}

TEST_CASE("parser: function pointer declarators", "[parser]") {
  Context ctx;
  Program p = parse_text(ctx, "int (*fp)(int); int *ap[4]; int (*pa)[4];");
  REQUIRE_FALSE(ctx.diags.has_errors());
  CHECK(p.globals[0]->type->kind == TK::kPtr);
  CHECK(p.globals[0]->type->base->kind == TK::kFunc);
  CHECK(p.globals[1]->type->kind == TK::kArray);
  CHECK(p.globals[1]->type->base->kind == TK::kPtr);
  CHECK(p.globals[2]->type->kind == TK::kPtr);
  CHECK(p.globals[2]->type->base->kind == TK::kArray);
}
