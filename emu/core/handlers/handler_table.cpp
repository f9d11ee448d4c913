// Semantics key -> handler: the only place execution attaches to the
// instruction table. tests/unit/core checks that every key has exactly one.
#include <array>

#include "core/handlers/alu_forms.hpp"
#include "core/handlers/handlers.hpp"

namespace c30::core {

namespace {

using S = isa::Semantics;
using namespace alu;
namespace h = handlers;

struct Binding {
  S key;
  Handler handler;
};

constexpr Binding kBindings[] = {
    // general two-operand (§4.4)
    {S::kAbsF, float_unary<absf>},      {S::kAbsI, int_unary<absi>},       {S::kAddC, int_binary<addc>},
    {S::kAddF, float_binary<addf>},     {S::kAddI, int_binary<addi>},      {S::kAnd, int_binary<and_>},
    {S::kAndN, int_binary<andn>},       {S::kAsh, int_binary<ash>},        {S::kCmpF, h::cmpf},
    {S::kCmpI, h::cmpi},                {S::kFix, h::fix},                 {S::kFloat, h::float_op},
    {S::kIdle, h::idle},                {S::kIdle2, h::idle},              {S::kLdE, h::lde},
    {S::kLdF, h::ldf},                  {S::kLdFI, h::ldfi},               {S::kLdI, h::ldi},
    {S::kLdII, h::ldii},                {S::kLdM, h::ldm},                 {S::kLsh, int_binary<lsh>},
    {S::kMpyF, float_binary<mpyf>},     {S::kMpyI, int_binary<mpyi>},      {S::kNegB, int_unary<negb>},
    {S::kNegF, float_unary<negf>},      {S::kNegI, int_unary<negi>},       {S::kNop, h::nop},
    {S::kNorm, float_unary<norm>},      {S::kNot, int_unary<not_>},        {S::kPop, h::pop},
    {S::kPopF, h::popf},                {S::kPush, h::push},               {S::kPushF, h::pushf},
    {S::kOr, int_binary<or_>},          {S::kMaxSpeed, h::maxspeed},       {S::kLoPower, h::lopower},
    {S::kRnd, float_unary<rnd>},        {S::kRol, h::rotate_rol},          {S::kRolC, h::rotate_rolc},
    {S::kRor, h::rotate_ror},           {S::kRorC, h::rotate_rorc},        {S::kRptS, h::rpts},
    {S::kStF, h::stf},                  {S::kStFI, h::stfi},               {S::kStI, h::sti},
    {S::kStII, h::stii},                {S::kSigI, h::sigi},               {S::kSubB, int_binary<subb>},
    {S::kSubC, h::subc},                {S::kSubF, float_binary<subf>},    {S::kSubI, int_binary<subi>},
    {S::kSubRB, int_binary<subrb>},     {S::kSubRF, float_binary<subrf>},  {S::kSubRI, int_binary<subri>},
    {S::kTstB, h::tstb},                {S::kXor, int_binary<xor_>},       {S::kIack, h::iack},
    // three-operand (§4.5)
    {S::kAddC3, int_binary<addc>},      {S::kAddF3, float_binary<addf>},   {S::kAddI3, int_binary<addi>},
    {S::kAnd3, int_binary<and_>},       {S::kAndN3, int_binary<andn>},     {S::kAsh3, int_binary<ash>},
    {S::kCmpF3, h::cmpf},               {S::kCmpI3, h::cmpi},              {S::kLsh3, int_binary<lsh>},
    {S::kMpyF3, float_binary<mpyf>},    {S::kMpyI3, int_binary<mpyi>},     {S::kOr3, int_binary<or_>},
    {S::kSubB3, int_binary<subb>},      {S::kSubF3, float_binary<subf>},   {S::kSubI3, int_binary<subi>},
    {S::kTstB3, h::tstb},               {S::kXor3, int_binary<xor_>},
    // parallel (§4.6)
    {S::kMpyF3AddF3, h::mpyf_addf},     {S::kMpyF3SubF3, h::mpyf_subf},    {S::kMpyI3AddI3, h::mpyi_addi},
    {S::kMpyI3SubI3, h::mpyi_subi},     {S::kStFStF, h::stf_stf},          {S::kStIStI, h::sti_sti},
    {S::kLdFLdF, h::ldf_ldf},           {S::kLdILdI, h::ldi_ldi},          {S::kAbsFStF, h::op_store},
    {S::kAbsIStI, h::op_store},         {S::kAddF3StF, h::op_store},       {S::kAddI3StI, h::op_store},
    {S::kAnd3StI, h::op_store},         {S::kAsh3StI, h::op_store},        {S::kFixStI, h::op_store},
    {S::kFloatStF, h::op_store},        {S::kLdFStF, h::op_store},         {S::kLdIStI, h::op_store},
    {S::kLsh3StI, h::op_store},         {S::kMpyF3StF, h::op_store},       {S::kMpyI3StI, h::op_store},
    {S::kNegFStF, h::op_store},         {S::kNegIStI, h::op_store},        {S::kNotStI, h::op_store},
    {S::kOr3StI, h::op_store},          {S::kSubF3StF, h::op_store},       {S::kSubI3StI, h::op_store},
    {S::kXor3StI, h::op_store},
    // conditional loads (§4.1)
    {S::kLdFCond, h::ldf_cond},         {S::kLdICond, h::ldi_cond},
    // program control (§4.7, §4.8)
    {S::kBr, h::br},                    {S::kBrD, h::brd},                 {S::kCall, h::call},
    {S::kRptB, h::rptb},                {S::kSwi, h::swi},                 {S::kBCondReg, h::bcond},
    {S::kBCondRel, h::bcond},           {S::kBCondDReg, h::bcond_delayed}, {S::kBCondDRel, h::bcond_delayed},
    {S::kDbCondReg, h::dbcond},         {S::kDbCondRel, h::dbcond},        {S::kDbCondDReg, h::dbcond_delayed},
    {S::kDbCondDRel, h::dbcond_delayed}, {S::kCallCondReg, h::callcond},   {S::kCallCondRel, h::callcond},
    {S::kTrapCond, h::trapcond},        {S::kRetICond, h::reticond},       {S::kRetSCond, h::retscond},
};

constexpr std::array<Handler, isa::kSemanticsCount> build() {
  std::array<Handler, isa::kSemanticsCount> table{};
  for (const Binding& b : kBindings) table[static_cast<size_t>(b.key)] = b.handler;
  return table;
}

constexpr auto kHandlers = build();

}  // namespace

Handler handler_for(isa::Semantics key) { return kHandlers[static_cast<size_t>(key)]; }

size_t handler_binding_count(isa::Semantics key) {
  size_t n = 0;
  for (const Binding& b : kBindings) n += b.key == key;
  return n;
}

}  // namespace c30::core
