// One writer per run directory, and restarts that write their outputs again exactly: a
// run killed with SIGKILL between checkpoints and restarted has an uninterrupted run's
// diagnostics rows; a second writer is refused before it touches a file. (In the suite
// programs, not test_e2e: they exercise the run directory, not the kernels, and the GPU
// launch profile's pass would run their whole runs 10x slower.)
#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "e2e/suite_support.h"

namespace {

// Everything of a diagnostics.csv but its last column (wall_seconds), line by line.
std::vector<std::string> rows_without_wall_time(const fs::path& dir) {
  std::ifstream in(dir / "diagnostics.csv");
  std::vector<std::string> rows;
  for (std::string line; std::getline(in, line);) rows.push_back(line.substr(0, line.rfind(',')));
  return rows;
}

double last_row_time(const fs::path& dir) {
  std::ifstream in(dir / "diagnostics.csv");
  double t = -1;
  for (std::string line; std::getline(in, line);) {
    double x = 0;
    if (std::sscanf(line.c_str(), "%lf,", &x) == 1) t = x;
  }
  return t;
}

std::size_t diagnostics_rows(const fs::path& dir) {
  std::ifstream in(dir / "diagnostics.csv");
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

// t_gyr of status.json (rewritten at each checkpoint); -1 before the first.
double status_time(const fs::path& dir) {
  const std::string s = read_text(dir / "status.json");
  const auto p = s.find("\"t_gyr\":");
  return fs::exists(dir / "checkpoint.h5") && p != std::string::npos ? std::atof(s.c_str() + p + 8) : -1;
}

}  // namespace

TEST_CASE("kill -9 between checkpoints, then --restart: diagnostics.csv equals an uninterrupted run's, row for row",
          "[e2e][restart]") {
  // Checkpoints every 1.2 s of wall time, rows every 10 Myr: the kill falls after rows that
  // the checkpoint does not cover, which the restart writes again.
  const fs::path base = fresh_dir("kill9");
  fs::create_directories(base);
  const std::string args = "run -P Integration:t_end=1.2 -P Output:checkpoint_interval=0.02 --no-plot --out ";
  const fs::path whole = base / "whole", cut = base / "cut";
  REQUIRE(run_gcstream(args + whole.string()).status == 0);
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    std::freopen((base / "cut.log").c_str(), "w", stdout);
    ::execl("/bin/sh", "sh", "-c", (std::string("exec ") + GCSTREAM_EXE + " " + args + cut.string()).c_str(),
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Killed once two rows past a checkpoint (SIGKILL: no handler, no final write).
  bool past = false;
  for (int k = 0; k < 30000 && !past; ++k) {  // up to 300 s: the GPU launch profile on a CPU is slow
    ::usleep(10000);
    const double tc = status_time(cut);
    past = tc > 0 && last_row_time(cut) >= tc + 0.02 && last_row_time(cut) < 1.1;
  }
  REQUIRE(past);
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  REQUIRE(WIFSIGNALED(status));
  const double killed_at = last_row_time(cut), checkpoint_at = status_time(cut);
  CHECK(fs::exists(cut / "lease.json"));  // left by the killed holder: judged by its pid
  const auto restarted = run_gcstream("run --restart " + cut.string() + " --no-plot");
  INFO(restarted.out << restarted.err);
  REQUIRE(restarted.status == 0);
  std::printf("kill -9 at t = %.3f Gyr, checkpoint at %.3f Gyr: rows after it written again\n", killed_at, checkpoint_at);
  const auto a = rows_without_wall_time(whole), b = rows_without_wall_time(cut);
  CHECK(a.size() == b.size());
  CHECK(a == b);
  CHECK(!fs::exists(cut / "lease.json"));
  fs::remove_all(base);
}

TEST_CASE("a second writer of a run directory is refused (exit 73) and changes nothing in it", "[e2e][restart]") {
  const fs::path base = fresh_dir("second-writer");
  fs::create_directories(base);
  const fs::path run = base / "run";
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    std::freopen((base / "first.log").c_str(), "w", stdout);
    ::execl(GCSTREAM_EXE, GCSTREAM_EXE, "run", "-P", "Integration:t_end=1.5", "--no-plot", "--out", run.c_str(),
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  for (int k = 0; k < 3000 && !fs::exists(run / "snapshot_000.hdf5"); ++k) ::usleep(10000);
  REQUIRE(fs::exists(run / "snapshot_000.hdf5"));
  const std::string status = read_text(run / "status.json"), used = read_text(run / "used_parameters.yaml");
  const auto rows = diagnostics_rows(run);
  // A fresh start over it (overwrite), and a restart: both refused before they touch a file.
  for (const std::string& args : {"run -P Integration:t_end=1.5 -P Output:overwrite=true --no-plot --out " + run.string(),
                                  "run --restart " + run.string() + " --no-plot"}) {
    const auto r = run_gcstream(args);
    INFO(args << ": " << r.out << r.err);
    CHECK(r.status == 73);
    CHECK_THAT(r.err, Catch::Contains("refused") && Catch::Contains("in use by gcstream run (pid " + std::to_string(pid)));
    CHECK(lines(r.err) == 1);
    CHECK(read_text(run / "status.json") == status);
    CHECK(read_text(run / "used_parameters.yaml") == used);
    CHECK(diagnostics_rows(run) >= rows);  // not cut back: the first run's rows go on
  }
  int rc = 0;
  ::waitpid(pid, &rc, 0);
  CHECK(WIFEXITED(rc));
  CHECK(WEXITSTATUS(rc) == 0);
  CHECK(read_text(run / "status.json").find("\"done\"") != std::string::npos);
  fs::remove_all(base);
}
