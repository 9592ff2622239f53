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
#include <filesystem>
#include <map>
#include <vector>

#include "io/directory_lock.h"
#include "suite/manifest.h"
#include "suite/run_command.h"
#include "suite/run_state.h"
#include "suite/scheduler_state.h"
#include "suite/suite_error.h"

extern char** environ;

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

// This process's environment with GCSTREAM_LOCK_FD=fd: built before the fork, since the
// child of a process with threads (the suite lock's heartbeat) may only call
// async-signal-safe functions.
std::vector<std::string> child_environment(int lock_fd) {
  std::vector<std::string> env;
  const std::string key = std::string(io::kLockFdVariable) + "=";
  for (char** e = environ; *e; ++e)
    if (std::strncmp(*e, key.c_str(), key.size()) != 0) env.push_back(*e);
  env.push_back(key + std::to_string(lock_fd));
  return env;
}

pid_t spawn(const std::vector<std::string>& args, const std::string& run_dir, int lock_fd) {
  const std::vector<std::string> env = child_environment(lock_fd);
  std::vector<char*> argv, envp;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  for (const auto& e : env) envp.push_back(const_cast<char*>(e.c_str()));
  envp.push_back(nullptr);
  const std::string out_path = run_dir + "/run.out", err_path = run_dir + "/run.err";
  const pid_t pid = ::fork();
  if (pid < 0) throw SuiteError(std::string("cannot start gcstream run: ") + std::strerror(errno));
  if (pid > 0) return pid;
  // The child: its output to the run's own log files, the default signal dispositions.
  signal(SIGTERM, SIG_DFL);
  signal(SIGINT, SIG_DFL);
  const int out = ::open(out_path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  const int err = ::open(err_path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  if (out >= 0) ::dup2(out, 1);
  if (err >= 0) ::dup2(err, 2);
  ::execve(argv[0], argv.data(), envp.data());
  const char msg[] = "gcstream suite run: cannot execute gcstream\n";
  if (::write(2, msg, sizeof msg - 1) < 0) ::_exit(127);
  ::_exit(127);
}

// Why a run is not to be started now ("" when it is): done, held by a live writer (this
// host's or another's lease, or the scheduler's task) or stale.
std::string not_to_start(const RunState& s, const SchedulerView& view, const std::string& name) {
  if (s.state == "done") return "done";
  if (scheduler_holds(view, name)) return "held by Slurm task " + view.task(name)->job_id + " (" + view.task(name)->state + "), left to it";
  if (s.state == "running")
    return "running elsewhere (" + (s.lease ? io::describe_lease(*s.lease, io::unix_now()) : "pid " + std::to_string(s.pid) + " on " + s.hostname) + "), left alone";
  if (s.state == "stale") return "stale (" + s.reason + "); gcstream suite reset to continue it";
  return "";
}

}  // namespace

LocalResult run_local(const LocalOptions& o) {
  if (o.jobs < 1) throw SuiteError("--jobs must be at least 1");
  const auto manifest = read_manifest(o.dir);
  // One executor per suite: a second is refused with one line naming the first.
  const auto suite_lock = io::DirectoryLock::acquire(o.dir, "gcstream suite run", true);
  const std::string exe = self_executable();
  LocalResult result;
  std::deque<std::pair<std::string, std::string>> queue;  // name, run dir
  const SchedulerView view = read_scheduler(o.dir, manifest);
  for (const auto& r : named_runs(manifest, o.dir, o.runs)) {
    const std::string name = r.at("name"), rd = run_directory(o.dir, r);
    const RunState s = judged_run_state(rd, name, view);
    const std::string why = not_to_start(s, view, name);
    if (why == "done") ++result.skipped_done;
    else if (!why.empty()) std::fprintf(o.log, "%s: %s\n", name.c_str(), why.c_str()), ++result.skipped_held;
    else queue.push_back({name, rd});
  }
  const std::string named = o.runs.empty() ? "" : " of the " + std::to_string(o.runs.size()) + " named";
  std::fprintf(o.log, "suite %s: %zu runs%s to do, %d done already; %d at a time\n", o.dir.c_str(), queue.size(),
               named.c_str(), result.skipped_done, o.jobs);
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
      // Checked again under the run's lock, just before the start: another writer (a hand-
      // started run, a Slurm task) may have taken it since the queue was made.
      const auto lock = io::DirectoryLock::try_flock(c.run_dir);
      if (!lock) {
        const auto lease = io::read_lease(c.run_dir);
        std::fprintf(o.log, "%s: in use by %s, left alone\n", c.name.c_str(),
                     lease ? io::describe_lease(*lease, io::unix_now()).c_str() : "another process");
        ++result.skipped_held;
        continue;
      }
      const SchedulerView now = read_scheduler(o.dir, manifest);
      const RunState s = judged_run_state(c.run_dir, c.name, now);
      if (const std::string why = not_to_start(s, now, c.name); !why.empty()) {
        std::fprintf(o.log, "%s: %s\n", c.name.c_str(), why.c_str());
        ++(why == "done" ? result.skipped_done : result.skipped_held);
        continue;
      }
      // A lease left by a holder judged gone (killed on this host, or its Slurm task ended).
      if (s.lease) {
        std::error_code ec;
        std::filesystem::remove(std::filesystem::path(c.run_dir) / io::kLeaseFileName, ec);
      }
      while (slot_busy[static_cast<std::size_t>(c.slot)]) ++c.slot;
      slot_busy[static_cast<std::size_t>(c.slot)] = true;
      const std::string device = o.devices.empty() ? "" : o.devices[static_cast<std::size_t>(c.slot) % o.devices.size()];
      // The child inherits the run's flock (and adopts it); this process closes its copy.
      lock->make_inheritable();
      const pid_t pid = spawn(run_arguments(exe, c.run_dir, s.restartable, device), c.run_dir, lock->fd());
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
    if (code == io::kExitLocked) ++result.refused;  // another writer took it first: not an attempt
    else if (s.state == "done") ++result.done;
    else if (s.state == "interrupted" || s.state == "pending") ++result.interrupted;  // pending: stopped in its set-up
    else ++result.failed;
    std::fprintf(o.log, "%s: %s after %.1f s (exit %d)%s%s\n", c.name.c_str(),
                 code == io::kExitLocked ? "refused, in use by another writer" : s.state.c_str(), secs, code,
                 s.state == "failed" ? ": " : "", s.state == "failed" ? s.error.c_str() : "");
    std::fflush(o.log);
  }
  signal(SIGTERM, SIG_DFL);
  signal(SIGINT, SIG_DFL);
  return result;
}

}  // namespace gcstream::suite
