#include "suite/local_executor.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <deque>
#include <map>

#include "suite/manifest.h"
#include "suite/run_command.h"
#include "suite/run_state.h"
#include "suite/suite_error.h"

namespace gcstream::suite {
namespace {

volatile std::sig_atomic_t g_stop = 0;
extern "C" void on_stop_signal(int) { g_stop = 1; }

void install_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: waitpid returns EINTR so the stop is seen at once
  sigaction(SIGTERM, &sa, nullptr);
  sigaction(SIGINT, &sa, nullptr);
}

struct Child {
  std::string name, run_dir;
  int slot = 0;
  std::chrono::steady_clock::time_point start;
};

pid_t spawn(const std::vector<std::string>& args, const std::string& run_dir) {
  const pid_t pid = ::fork();
  if (pid < 0) throw SuiteError(std::string("cannot start gcstream run: ") + std::strerror(errno));
  if (pid > 0) return pid;
  // The child: its output to the run's own log files, the default signal dispositions.
  signal(SIGTERM, SIG_DFL);
  signal(SIGINT, SIG_DFL);
  const int out = ::open((run_dir + "/run.out").c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  const int err = ::open((run_dir + "/run.err").c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  if (out >= 0) ::dup2(out, 1);
  if (err >= 0) ::dup2(err, 2);
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  ::execv(argv[0], argv.data());
  std::fprintf(stderr, "gcstream suite run: cannot execute %s: %s\n", argv[0], std::strerror(errno));
  ::_exit(127);
}

}  // namespace

LocalResult run_local(const LocalOptions& o) {
  if (o.jobs < 1) throw SuiteError("--jobs must be at least 1");
  const auto manifest = read_manifest(o.dir);
  const std::string exe = self_executable();
  LocalResult result;
  std::deque<std::pair<std::string, std::string>> queue;  // name, run dir
  for (const auto& r : manifest["runs"]) {
    const std::string name = r.at("name"), rd = run_directory(o.dir, r);
    const RunState s = read_run_state(rd);
    if (s.state == "done") {
      ++result.skipped_done;
      continue;
    }
    if (s.state == "running") {
      std::fprintf(o.log, "%s: running elsewhere (pid %ld on %s), left alone\n", name.c_str(), s.pid, s.hostname.c_str());
      continue;
    }
    queue.push_back({name, rd});
  }
  std::fprintf(o.log, "suite %s: %zu runs to do, %d done already; %d at a time\n", o.dir.c_str(), queue.size(),
               result.skipped_done, o.jobs);
  std::fflush(o.log);

  g_stop = 0;
  install_handlers();
  std::map<pid_t, Child> children;
  std::vector<bool> slot_busy(static_cast<std::size_t>(o.jobs), false);
  bool forwarded = false;
  while (!queue.empty() || !children.empty()) {
    while (!g_stop && !queue.empty() && static_cast<int>(children.size()) < o.jobs) {
      Child c;
      c.name = queue.front().first, c.run_dir = queue.front().second;
      queue.pop_front();
      while (slot_busy[static_cast<std::size_t>(c.slot)]) ++c.slot;
      slot_busy[static_cast<std::size_t>(c.slot)] = true;
      const RunState s = read_run_state(c.run_dir);
      const std::string device = o.devices.empty() ? "" : o.devices[static_cast<std::size_t>(c.slot) % o.devices.size()];
      const pid_t pid = spawn(run_arguments(exe, c.run_dir, s.restartable, device), c.run_dir);
      c.start = std::chrono::steady_clock::now();
      std::fprintf(o.log, "%s: %s (pid %d%s%s)\n", c.name.c_str(), s.restartable ? "restarting from its checkpoint" : "starting",
                   static_cast<int>(pid), device.empty() ? "" : ", device ", device.c_str());
      std::fflush(o.log);
      children[pid] = c;
      ++result.started;
    }
    if (g_stop && !forwarded) {
      std::fprintf(o.log, "stopping: %zu runs checkpoint and stop; call gcstream suite run %s again to continue\n",
                   children.size(), o.dir.c_str());
      for (const auto& [pid, c] : children) ::kill(pid, SIGTERM);
      forwarded = true;
      result.stopped = true;
      queue.clear();
    }
    if (children.empty()) break;
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw SuiteError(std::string("waiting for the runs: ") + std::strerror(errno));
    }
    auto it = children.find(pid);
    if (it == children.end()) continue;
    const Child c = it->second;
    children.erase(it);
    slot_busy[static_cast<std::size_t>(c.slot)] = false;
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    record_attempt(c.run_dir, "local", code, c.run_dir + "/run.err");
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - c.start).count();
    const RunState s = read_run_state(c.run_dir);
    if (s.state == "done") ++result.done;
    else if (s.state == "interrupted" || s.state == "pending") ++result.interrupted;  // pending: stopped in its set-up
    else ++result.failed;
    std::fprintf(o.log, "%s: %s after %.1f s (exit %d)%s%s\n", c.name.c_str(), s.state.c_str(), secs, code,
                 s.state == "failed" ? ": " : "", s.state == "failed" ? s.error.c_str() : "");
    std::fflush(o.log);
  }
  signal(SIGTERM, SIG_DFL);
  signal(SIGINT, SIG_DFL);
  return result;
}

}  // namespace gcstream::suite
