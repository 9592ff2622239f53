#include "suite/run_state.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <regex>
#include <sstream>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "io/run_directory.h"

namespace gcstream::suite {
namespace {

namespace fs = std::filesystem;

std::string this_host() {
  char buf[256] = "";
  ::gethostname(buf, sizeof buf - 1);
  return buf;
}

bool alive(long pid) { return pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM); }

// One attempts.log line, parsed strictly: a line cut short by a kill or a full disk
// (no exit status, or no log field after it) is damaged, never an exit 0.
struct AttemptLine {
  enum Kind { attempt, refusal, damaged } kind = damaged;
  int exit = -1;
  std::string log;
};

AttemptLine parse_attempt(const std::string& line) {
  static const std::regex attempt(R"(^\S+ executor=\S+( job=\S+)? exit=([0-9]{1,3}) log=(.*)$)");
  static const std::regex refusal(R"(^\S+ executor=\S+( job=\S+)? refused log=(.*)$)");
  std::smatch m;
  AttemptLine a;
  if (std::regex_match(line, m, attempt)) a.kind = AttemptLine::attempt, a.exit = std::stoi(m[2]), a.log = m[3];
  else if (std::regex_match(line, m, refusal)) a.kind = AttemptLine::refusal, a.log = m[2];
  return a;
}

// The time of the last diagnostics row (its first column, Gyr); -1 without one. A run
// writes status.json only at its checkpoints (every Output:checkpoint_interval), its
// diagnostics every few Myr of simulated time.
double last_diagnostics_time(const std::string& path) {
  const std::string row = last_line(path);
  char* end = nullptr;
  const double t = std::strtod(row.c_str(), &end);
  return end != row.c_str() && (*end == ',' || *end == '\0') ? t : -1;
}

// "2026-12-17T10:05:00Z" as seconds since 1970; -1 when it does not parse.
double parse_utc(const std::string& stamp) {
  std::tm tm{};
  std::istringstream in(stamp);
  in >> std::get_time(&tm, "%Y-%m-%dT%H:%M:%SZ");
  return in.fail() ? -1 : static_cast<double>(::timegm(&tm));
}

// Seconds since a file was last written; a huge age when it is missing.
double age_of(const std::string& path, double now) {
  std::error_code ec;
  const auto t = fs::last_write_time(path, ec);
  if (ec) return 1e30;
  const auto sys = std::chrono::time_point_cast<std::chrono::system_clock::duration>(
      t - fs::file_time_type::clock::now() + std::chrono::system_clock::now());
  return now - std::chrono::duration<double>(sys.time_since_epoch()).count();
}

bool killed_by_signal(int exit) { return exit == 130 || exit == 137 || exit == 143; }

const char* kStates[] = {"running", "done", "failed", "interrupted"};

}  // namespace

std::string last_line(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line))
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  // A progress line ends in '\r' updates: keep the last of them.
  if (const auto cr = last.find_last_of('\r'); cr != std::string::npos && cr + 1 < last.size()) last = last.substr(cr + 1);
  while (!last.empty() && (last.back() == '\r' || last.back() == ' ')) last.pop_back();
  return last;
}

void record_attempt(const std::string& run_dir, const std::string& executor, int exit_status, const std::string& log) {
  const std::time_t t = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  std::ofstream out((fs::path(run_dir) / "attempts.log").string(), std::ios::app);
  out << stamp << " executor=" << executor
      << (exit_status == io::kExitLocked ? std::string(" refused") : " exit=" + std::to_string(exit_status))
      << " log=" << log << "\n";
}

RunState read_run_state(const std::string& run_dir) {
  RunState s;
  std::error_code ec;
  const io::RunDirectory rd(run_dir);
  const double now = io::unix_now();
  s.restartable = rd.has_checkpoint();

  // The executors' record of finished attempts.
  {
    std::ifstream in((fs::path(run_dir) / "attempts.log").string());
    for (std::string line; std::getline(in, line);) {
      if (line.empty()) continue;
      const AttemptLine a = parse_attempt(line);
      if (a.kind == AttemptLine::refusal) ++s.refusals;
      else if (a.kind == AttemptLine::damaged) ++s.damaged_lines;
      else ++s.attempts, s.last_exit = a.exit, s.last_log = a.log;
    }
  }

  // gcstream run's own status: a file that exists but does not parse (cut by a foreign
  // tool or a full disk) never reads as done.
  bool have_status = false, status_damaged = false;
  double updated = -1;
  if (std::ifstream in(rd.status()); in) {
    try {
      const auto j = nlohmann::json::parse(in);
      const std::string state = j.at("state").get<std::string>();
      if (std::find(std::begin(kStates), std::end(kStates), state) == std::end(kStates)) throw std::runtime_error(state);
      s.state = state;
      s.t_gyr = j.value("t_gyr", -1.0);
      s.t_end_gyr = j.value("t_end_gyr", -1.0);
      s.wall_s = j.value("wall_s", -1.0);
      s.error = j.value("error", "");
      s.reason = j.value("reason", "");
      s.hostname = j.value("hostname", "");
      s.pid = j.value("pid", 0L);
      updated = parse_utc(j.value("updated_utc", ""));
      if (j.contains("restartable") && j["restartable"].is_boolean()) s.restartable = s.restartable || j["restartable"].get<bool>();
      have_status = true;
    } catch (const std::exception&) {
      status_damaged = true;
    }
  }
  const bool status_running = have_status && s.state == "running";
  s.lease = io::read_lease(run_dir);
  if (s.lease) s.lease_verdict = io::judge_lease(*s.lease, now);

  const bool ended = s.last_exit >= 0 && (!have_status || fs::last_write_time(fs::path(run_dir) / "attempts.log", ec) >=
                                                              fs::last_write_time(rd.status(), ec));
  if (s.held()) {
    // A writer holds the run now (perhaps still in its set-up, before its first status).
    s.state = "running";
    s.hostname = s.lease->host, s.pid = s.lease->pid;
  } else if (have_status && s.state == "done") {
    // gcstream run's last word: t_end reached (suite collect verifies the snapshot).
  } else if (!have_status) {
    if (ended && s.last_exit != 0 && s.last_exit != kExitInterrupted && !killed_by_signal(s.last_exit)) s.state = "failed";
    else s.state = s.restartable ? "interrupted" : "pending";
    if (status_damaged) s.reason = "status.json unreadable";
    else if (ended && killed_by_signal(s.last_exit)) s.reason = "killed by signal " + std::to_string(s.last_exit - 128);
  } else if (ended && killed_by_signal(s.last_exit)) {
    // Killed by SIGINT, SIGTERM or SIGKILL (a stop before gcstream held signals, a time
    // limit's KILL; also a restart killed in its set-up): it continues from its
    // checkpoint, or starts again.
    s.state = s.restartable ? "interrupted" : "pending";
    s.reason = "killed by signal " + std::to_string(s.last_exit - 128);
  } else if (s.state == "running") {
    const bool lease_gone = s.lease && s.lease_verdict == io::LeaseVerdict::ended;
    const bool gone = ended || lease_gone || (!s.lease && s.hostname == this_host() && !alive(s.pid));
    // A holder on another host that left no lease (an older gcstream): judged by its outputs' age.
    const bool silent = !s.lease && s.hostname != this_host() &&
                        std::min(age_of(rd.diagnostics(), now), age_of(rd.status(), now)) > io::kLeaseStaleSeconds;
    if (gone) {
      s.state = s.restartable ? "interrupted" : "failed";
      if (s.state == "failed" && s.error.empty()) s.error = "the run ended without a final status";
      if (s.state == "interrupted" && s.reason.empty()) s.reason = "killed";
    } else if ((s.lease && s.lease_verdict == io::LeaseVerdict::stale) || silent) {
      s.state = "stale";
      s.reason = s.lease ? "no heartbeat from " + io::describe_lease(*s.lease, now)
                         : "no output for over " + std::to_string(static_cast<int>(io::kLeaseStaleSeconds)) +
                               " s from pid " + std::to_string(s.pid) + " on " + s.hostname;
    }
  } else if (ended && s.last_exit != 0 && s.last_exit != kExitInterrupted && s.state != "failed") {
    // gcstream stopped before it could write a final status (a bad config, a crash).
    s.state = "failed";
  }
  if (s.state == "running") {
    s.t_gyr = std::max(s.t_gyr, last_diagnostics_time(rd.diagnostics()));
    // status.json's wall_s is as of its last write: count on to now.
    if (status_running && s.wall_s >= 0 && updated > 0) s.wall_s += std::max(0.0, now - updated);
  }
  if (s.state == "failed" && s.error.empty() && !s.last_log.empty()) s.error = last_line(s.last_log);
  if (s.state == "failed" && s.error.empty()) s.error = "exit status " + std::to_string(s.last_exit);
  return s;
}

}  // namespace gcstream::suite
