#pragma once
// Running the gcstream binary from an end-to-end test: its exit status, stdout and stderr.
#include <catch2/catch.hpp>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace {

struct Result {
  int status = -1;
  std::string out, err;
};

// Runs `gcstream args` with an optional environment prefix; captures stdout and stderr.
Result gcstream(const std::string& args, const std::string& env = "") {
  namespace fs = std::filesystem;
  const fs::path err_file = fs::temp_directory_path() / ("gcstream-e2e-" + std::to_string(::getpid()) + ".err");
  const std::string cmd = env + " " + GCSTREAM_EXE + " " + args + " 2>" + err_file.string();
  Result r;
  FILE* pipe = ::popen(cmd.c_str(), "r");
  REQUIRE(pipe);
  std::array<char, 4096> buf;
  std::size_t got;
  while ((got = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) r.out.append(buf.data(), got);
  const int status = ::pclose(pipe);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(err_file);
  std::stringstream ss;
  ss << in.rdbuf();
  r.err = ss.str();
  fs::remove(err_file);
  return r;
}

int lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

}  // namespace
