#include "potential/galpot_params.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace gcstream::potential {

GalPotParams db98_model1() {
  GalPotParams p;
  p.disks = {{1.6549675e+09, 2, 0.18, 0, 0}, {1.3188356e+08, 4, 0.04, 4, 0}, {1.1828611e+08, 2, 1, 0, 0}};
  p.spheroids = {{7.1095504e+08, 0.8, -2, 2.9591549, 3.830477, 1000}, {4.271185e+08, 0.6, 1.8, 1.8, 1, 1.9}};
  p.source = "built-in DB98 model 1";
  return p;
}

namespace {

bool finite_all(std::initializer_list<double> v) {
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

[[noreturn]] void fail(const std::string& where, const std::string& what) { throw std::invalid_argument(where + ": " + what); }

// Reads the next non-blank, non-comment line; returns false at the end of the text.
bool next_line(std::istringstream& in, std::string& line, int& number) {
  while (std::getline(in, line)) {
    ++number;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    if (line.find_first_not_of(" \t\r") != std::string::npos) return true;
  }
  return false;
}

std::vector<double> numbers(const std::string& line, const std::string& where) {
  std::istringstream in(line);
  std::vector<double> out;
  std::string tok;
  while (in >> tok) {
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(tok, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != tok.size()) fail(where, "'" + tok + "' is not a number");
    out.push_back(v);
  }
  return out;
}

std::size_t count_line(std::istringstream& in, int& number, const std::string& source, const char* what) {
  std::string line;
  if (!next_line(in, line, number)) fail(source, std::string("missing the number of ") + what);
  const std::string where = source + ":" + std::to_string(number);
  const auto v = numbers(line, where);
  if (v.size() != 1 || v[0] < 0 || v[0] != std::floor(v[0]) || v[0] > 100)
    fail(where, std::string("expected the number of ") + what + " (a whole number from 0 to 100)");
  return static_cast<std::size_t>(v[0]);
}

}  // namespace

void validate(const DiskParams& d, const std::string& where) {
  if (!finite_all({d.sigma0, d.r_d, d.z_d, d.r_hole, d.eps})) fail(where, "disk parameters must be finite");
  if (d.sigma0 < 0) fail(where, "disk Sigma0 must be >= 0");
  if (d.r_d <= 0) fail(where, "disk scale length R_d must be > 0");
  if (d.r_hole < 0) fail(where, "disk hole radius R_hole must be >= 0");
  if (std::fabs(d.eps) >= 1) fail(where, "disk eps must satisfy |eps| < 1");
}

void validate(const SpheroidParams& s, const std::string& where) {
  if (!finite_all({s.rho0, s.q, s.gamma, s.beta, s.r0, s.r_cut})) fail(where, "spheroid parameters must be finite");
  if (s.rho0 < 0) fail(where, "spheroid rho0 must be >= 0");
  if (s.q <= 0 || s.q > 1.5) fail(where, "spheroid axis ratio q must be in (0, 1.5]");
  if (s.r0 <= 0) fail(where, "spheroid scale radius r0 must be > 0");
  if (s.r_cut < 0) fail(where, "spheroid cut-off radius r_cut must be >= 0");
  if (s.gamma >= 3) fail(where, "spheroid inner slope gamma must be < 3 (finite central mass)");
  if (s.r_cut == 0 && s.beta <= 3) fail(where, "spheroid outer slope beta must be > 3 without a cut-off (finite mass)");
}

GalPotParams parse_galpot(const std::string& text, const std::string& source) {
  std::istringstream in(text);
  int number = 0;
  GalPotParams p;
  p.source = source;
  std::string line;
  const std::size_t n_disks = count_line(in, number, source, "disks");
  for (std::size_t i = 0; i < n_disks; ++i) {
    if (!next_line(in, line, number)) fail(source, "expected " + std::to_string(n_disks) + " disk lines, found " + std::to_string(i));
    const std::string where = source + ":" + std::to_string(number);
    const auto v = numbers(line, where);
    if (v.size() != 5) fail(where, "a disk line needs 5 numbers (Sigma0 R_d z_d R_hole eps), found " + std::to_string(v.size()));
    DiskParams d{v[0], v[1], v[2], v[3], v[4]};
    validate(d, where);
    p.disks.push_back(d);
  }
  const std::size_t n_spheroids = count_line(in, number, source, "spheroids");
  for (std::size_t i = 0; i < n_spheroids; ++i) {
    if (!next_line(in, line, number))
      fail(source, "expected " + std::to_string(n_spheroids) + " spheroid lines, found " + std::to_string(i));
    const std::string where = source + ":" + std::to_string(number);
    const auto v = numbers(line, where);
    if (v.size() != 6)
      fail(where, "a spheroid line needs 6 numbers (rho0 q gamma beta r0 r_cut), found " + std::to_string(v.size()));
    SpheroidParams s{v[0], v[1], v[2], v[3], v[4], v[5]};
    validate(s, where);
    p.spheroids.push_back(s);
  }
  if (next_line(in, line, number)) fail(source + ":" + std::to_string(number), "unexpected text after the last spheroid");
  if (p.disks.empty() && p.spheroids.empty()) fail(source, "the model has no components");
  return p;
}

GalPotParams read_galpot_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": cannot open the GalPot file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_galpot(ss.str(), path);
}

}  // namespace gcstream::potential
