// scara_dynamics: evaluates the host's SCARA model (host/plant/scara.hpp) at
// given states and prints M, C q', g as plain numbers, so Python tests and
// scripts can check it without bindings (e.g. against Pinocchio).

#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "host/plant/scara.hpp"

namespace {

constexpr int kExitUsage = 2;

constexpr const char* kFooter = R"(Input: with --q and --qd one state is evaluated. Otherwise one state per stdin
line: 8 numbers "q1 q2 d3 q4 qd1 qd2 qd3 qd4" (rad, m for d3; rad/s, m/s), or
12 numbers with q'' appended (then tau is printed too). Blank lines and lines
starting with # are skipped.

Output per state, one record per line, 17 significant digits, then a blank line:
  M m11 m12 m13 m14 m21 ... m44      (row-major, with N^2 J_m unless --no-rotor)
  C c11 ... c44                      (only with --matrix: Christoffel C(q,q'))
  Cqd c1 c2 c3 c4                    (C(q,q') q')
  g g1 g2 g3 g4                      (generalised gravity, N*m / N)
  tau t1 t2 t3 t4                    (only with q'': M q'' + C q' + g + F)
Exit status: 0 ok, 2 bad usage or bad input line.)";

void print_row(const char* name, const double* values, int count) {
  std::printf("%s", name);
  for (int k = 0; k < count; ++k) std::printf(" %.17g", values[k]);
  std::printf("\n");
}

void evaluate(const c30::plant::ScaraModel& model, const std::vector<double>& v, bool matrix) {
  using c30::plant::Matrix4d;
  using c30::plant::Vector4d;
  const Vector4d q(v[0], v[1], v[2], v[3]);
  const Vector4d qd(v[4], v[5], v[6], v[7]);
  // Row-major copies (Eigen's default storage is column-major).
  const Eigen::Matrix<double, 4, 4, Eigen::RowMajor> M = c30::plant::mass_matrix(model, q);
  print_row("M", M.data(), 16);
  if (matrix) {
    const Eigen::Matrix<double, 4, 4, Eigen::RowMajor> C = c30::plant::coriolis_matrix(model, q, qd);
    print_row("C", C.data(), 16);
  }
  const Vector4d cqd = c30::plant::coriolis(model, q, qd);
  print_row("Cqd", cqd.data(), 4);
  const Vector4d g = c30::plant::gravity(model, q);
  print_row("g", g.data(), 4);
  if (v.size() == 12) {
    const Vector4d qdd(v[8], v[9], v[10], v[11]);
    const Vector4d tau = c30::plant::inverse_dynamics(model, q, qd, qdd);
    print_row("tau", tau.data(), 4);
  }
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"scara_dynamics: M(q), C(q,q')q', g(q) of the host's SCARA model (Han 1996)"};
  double payload = 0.0, link_scale = 1.0;
  bool include_i3 = false, no_rotor = false, no_friction = false, exact_sign = false, matrix = false;
  std::vector<double> q, qd, qdd;
  // The ranges c30lab's experiment files allow (host/lab/config.cpp).
  app.add_option("--payload", payload, "payload point mass on the joint-4 axis [kg], 0 to 50 (default 0)")
      ->check(CLI::Range(0.0, 50.0));
  app.add_option("--link-scale", link_scale,
                 "scale link masses and inertias m1..m4, I1..I4 (e.g. 1.05, 1.10), 0.5 to 2")
      ->check(CLI::Range(0.5, 2.0));
  app.add_flag("--include-i3", include_i3, "add I3 to N11, N12, N22 (default: Han's form, no I3)");
  app.add_flag("--no-rotor", no_rotor, "leave out the reflected rotor inertia N^2 J_m");
  app.add_flag("--no-friction", no_friction, "zero viscous and Coulomb friction (affects tau only)");
  app.add_flag("--exact-sign", exact_sign, "Coulomb term with sgn() instead of tanh(v/1e-3)");
  app.add_flag("--matrix", matrix, "also print the Coriolis matrix C(q,q')");
  app.add_option("--q", q, "joint positions q1 q2 d3 q4 (one state instead of stdin)")->expected(4);
  app.add_option("--qd", qd, "joint velocities (with --q)")->expected(4);
  app.add_option("--qdd", qdd, "joint accelerations (with --q; prints tau)")->expected(4);
  app.footer(kFooter);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << "scara_dynamics: error: " << e.what() << " (see scara_dynamics --help)\n";
    return kExitUsage;
  }

  c30::plant::ScaraModel model = c30::plant::with_link_scale(
      c30::plant::with_payload(c30::plant::ScaraModel{}, payload), link_scale);
  model.include_i3 = include_i3;
  model.include_rotor_inertia = !no_rotor;
  if (no_friction) {
    model.viscous.setZero();
    model.coulomb.setZero();
  }
  if (exact_sign) model.friction_sign = c30::plant::FrictionSign::kExact;

  if (!q.empty() || !qd.empty() || !qdd.empty()) {
    if (q.size() != 4 || qd.size() != 4) {
      std::cerr << "scara_dynamics: error: --q and --qd must both be given (4 values each)\n";
      return kExitUsage;
    }
    std::vector<double> v = q;
    v.insert(v.end(), qd.begin(), qd.end());
    v.insert(v.end(), qdd.begin(), qdd.end());
    evaluate(model, v, matrix);
    return 0;
  }

  std::string line;
  int line_no = 0;
  while (std::getline(std::cin, line)) {
    ++line_no;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream in(line);
    std::vector<double> v;
    std::string token;
    bool bad = false;
    while (in >> token) {
      try {
        std::size_t used = 0;
        v.push_back(std::stod(token, &used));
        if (used != token.size()) bad = true;
      } catch (const std::exception&) {
        bad = true;
      }
    }
    if (bad || (v.size() != 8 && v.size() != 12)) {
      std::cerr << "scara_dynamics: error: line " << line_no
                << ": expected 8 or 12 numbers (q, q'[, q''])\n";
      return kExitUsage;
    }
    evaluate(model, v, matrix);
  }
  return 0;
}
