// The work behind each c30float subcommand, writing results to `out` and one-line
// errors to `err`. Every function returns the process exit status (0 or 2).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "arith/number_text.hpp"

namespace c30::tools {

class Calculator {
 public:
  Calculator(std::ostream& out, std::ostream& err) : out_(out), err_(err) {}

  int encode(const std::vector<std::string>& values, FloatFormat format);
  int decode(const std::vector<std::string>& words, FloatFormat format, bool exact);
  // args = {OP, A[, B]} or {"-"} to read such lines from `in`.
  int eval(const std::vector<std::string>& args, const std::string& st_text, std::istream& in);

 private:
  // Evaluates one operation; on bad input returns false with `error` set. Operands
  // encode saturated or zeroed are reported in `warnings` (the operation still runs).
  bool eval_one(const std::vector<std::string>& args, uint32_t st, std::string& line,
                std::string& error, std::vector<std::string>& warnings) const;

  std::ostream& out_;
  std::ostream& err_;
};

}  // namespace c30::tools
