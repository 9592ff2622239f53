#include "suite/run_state.h"

#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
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

// "key=value" out of an attempts.log line ("" when absent); log= is the last field.
std::string field(const std::string& line, const std::string& key) {
  const auto p = line.find(" " + key + "=");
  if (p == std::string::npos) return "";
  const auto b = p + key.size() + 2;
  if (key == "log") return line.substr(b);
  return line.substr(b, line.find(' ', b) - b);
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
  out << stamp << " executor=" << executor << " exit=" << exit_status << " log=" << log << "\n";
}

RunState read_run_state(const std::string& run_dir) {
  RunState s;
  std::error_code ec;
  const io::RunDirectory rd(run_dir);
  s.restartable = rd.has_checkpoint();

  // The executors' record of finished attempts.
  std::string last;
  {
    std::ifstream in((fs::path(run_dir) / "attempts.log").string());
    for (std::string line; std::getline(in, line);)
      if (!line.empty()) last = line, ++s.attempts;
  }
  if (!last.empty()) {
    s.last_exit = std::atoi(field(last, "exit").c_str());
    s.last_log = field(last, "log");
  }

  // gcstream run's own status.
  bool have_status = false;
  std::ifstream in(rd.status());
  if (in) {
    try {
      const auto j = nlohmann::json::parse(in);
      s.state = j.value("state", "pending");
      s.t_gyr = j.value("t_gyr", -1.0);
      s.t_end_gyr = j.value("t_end_gyr", -1.0);
      s.wall_s = j.value("wall_s", -1.0);
      s.error = j.value("error", "");
      s.reason = j.value("reason", "");
      s.hostname = j.value("hostname", "");
      s.pid = j.value("pid", 0L);
      if (j.contains("restartable") && j["restartable"].is_boolean()) s.restartable = s.restartable || j["restartable"].get<bool>();
      have_status = true;
    } catch (const nlohmann::json::exception&) {
      // half-written by a foreign tool: fall back to the attempts
    }
  }
  const bool ended = s.last_exit >= 0 && fs::exists(fs::path(run_dir) / "attempts.log", ec) &&
                     (!have_status || fs::last_write_time(fs::path(run_dir) / "attempts.log", ec) >=
                                          fs::last_write_time(rd.status(), ec));
  // Killed by SIGINT, SIGTERM or SIGKILL (a stop before gcstream held signals, a time
  // limit's KILL): nothing is lost; it continues from its checkpoint, or starts again.
  const bool stopped = ended && (s.last_exit == 130 || s.last_exit == 143 || s.last_exit == 137);
  if (stopped && (!have_status || s.state == "running")) {
    s.state = s.restartable ? "interrupted" : "pending";
    s.reason = "killed by signal " + std::to_string(s.last_exit - 128);
  } else if (have_status && s.state == "running") {
    // A run that ended without its final status (killed): interrupted when it can restart.
    const bool gone = ended || (s.hostname == this_host() && !alive(s.pid));
    if (gone) {
      s.state = s.restartable ? "interrupted" : "failed";
      if (s.state == "failed" && s.error.empty()) s.error = "the run ended without a final status";
      if (s.state == "interrupted" && s.reason.empty()) s.reason = "killed";
    }
  } else if (!have_status && ended) {
    s.state = s.last_exit == 0 ? "done" : s.last_exit == kExitInterrupted && s.restartable ? "interrupted" : "failed";
  } else if (have_status && ended && s.last_exit != 0 && s.last_exit != kExitInterrupted && s.state != "failed") {
    // gcstream stopped before it could write a final status (a bad config, a crash).
    s.state = s.state == "done" ? "done" : "failed";
  }
  if (s.state == "running") s.t_gyr = std::max(s.t_gyr, last_diagnostics_time(rd.diagnostics()));
  if (s.state == "failed" && s.error.empty() && !s.last_log.empty()) s.error = last_line(s.last_log);
  if (s.state == "failed" && s.error.empty()) s.error = "exit status " + std::to_string(s.last_exit);
  return s;
}

}  // namespace gcstream::suite
