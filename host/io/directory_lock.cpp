#include "io/directory_lock.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <climits>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "io/atomic_file.h"

namespace gcstream::io {
namespace {

namespace fs = std::filesystem;

std::string path_in(const std::string& dir, const char* name) { return (fs::path(dir) / name).string(); }

std::string read_first_line(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  return line;
}

std::string host_name() {
  char buf[HOST_NAME_MAX + 1] = {};
  return ::gethostname(buf, sizeof buf - 1) == 0 ? buf : "";
}

std::string boot_id() { return read_first_line("/proc/sys/kernel/random/boot_id"); }

// Field 22 of /proc/PID/stat (after the command name, which may hold spaces): the
// process's start time, which tells a reused pid from the one a lease names.
unsigned long long process_start(long pid) {
  const std::string stat = read_first_line("/proc/" + std::to_string(pid) + "/stat");
  const auto close = stat.rfind(')');
  if (close == std::string::npos) return 0;
  std::istringstream fields(stat.substr(close + 2));
  std::string f;
  for (int k = 3; k <= 22 && fields >> f; ++k)
    if (k == 22) return std::strtoull(f.c_str(), nullptr, 10);
  return 0;
}

std::string slurm_job() {
  const char* array = std::getenv("SLURM_ARRAY_JOB_ID");
  const char* task = std::getenv("SLURM_ARRAY_TASK_ID");
  if (array && task && *array && *task) return std::string(array) + "_" + task;
  const char* job = std::getenv("SLURM_JOB_ID");
  return job ? job : "";
}

std::string utc_stamp(double unix_s) {
  const std::time_t t = static_cast<std::time_t>(unix_s);
  std::tm tm{};
  ::gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string lease_json(const Lease& l) {
  const nlohmann::ordered_json j = {{"holder", l.holder},       {"host", l.host},
                                    {"boot_id", l.boot_id},     {"pid", l.pid},
                                    {"pid_start", l.pid_start}, {"slurm_job", l.slurm_job},
                                    {"started_utc", l.started_utc}, {"heartbeat_unix", l.heartbeat_unix},
                                    {"heartbeat_utc", utc_stamp(l.heartbeat_unix)}};
  return j.dump(2) + "\n";
}

// A descriptor handed down by an executor, when it is the lock file of `lock_path`.
int inherited_lock(const std::string& lock_path) {
  const char* v = std::getenv(kLockFdVariable);
  if (!v || !*v) return -1;
  char* end = nullptr;
  const long fd = std::strtol(v, &end, 10);
  if (*end != '\0' || fd < 0 || fd > INT_MAX) return -1;
  struct stat a {}, b {};
  if (::fstat(static_cast<int>(fd), &a) != 0 || ::stat(lock_path.c_str(), &b) != 0) return -1;
  if (a.st_dev != b.st_dev || a.st_ino != b.st_ino) return -1;
  ::unsetenv(kLockFdVariable);  // not for this process's own children
  ::fcntl(static_cast<int>(fd), F_SETFD, FD_CLOEXEC);
  return static_cast<int>(fd);
}

int open_lock_file(const std::string& lock_path) {
  const int fd = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("cannot open the lock file " + lock_path + ": " + std::strerror(errno));
  return fd;
}

}  // namespace

double unix_now() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

bool is_lock_file(const std::string& name) { return name == kLockFileName || name == kLeaseFileName; }

std::optional<Lease> read_lease(const std::string& dir) {
  std::ifstream in(path_in(dir, kLeaseFileName));
  if (!in) return std::nullopt;
  try {
    const auto j = nlohmann::json::parse(in);
    Lease l;
    l.holder = j.value("holder", "");
    l.host = j.at("host").get<std::string>();
    l.boot_id = j.value("boot_id", "");
    l.pid = j.at("pid").get<long>();
    l.pid_start = j.value("pid_start", 0ULL);
    l.slurm_job = j.value("slurm_job", "");
    l.started_utc = j.value("started_utc", "");
    l.heartbeat_unix = j.at("heartbeat_unix").get<double>();
    return l;
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;  // half-written by a foreign tool: judged as no lease
  }
}

bool lease_of_this_boot(const Lease& l) { return l.host == host_name() && !l.boot_id.empty() && l.boot_id == boot_id(); }

LeaseVerdict judge_lease(const Lease& l, double now, double stale_after_s) {
  if (lease_of_this_boot(l)) {
    const bool running = l.pid > 0 && (::kill(static_cast<pid_t>(l.pid), 0) == 0 || errno == EPERM);
    return running && (l.pid_start == 0 || process_start(l.pid) == l.pid_start) ? LeaseVerdict::live : LeaseVerdict::ended;
  }
  if (l.host == host_name() && !l.boot_id.empty()) return LeaseVerdict::ended;  // this host, an earlier boot
  return now - l.heartbeat_unix > stale_after_s ? LeaseVerdict::stale : LeaseVerdict::live;
}

std::string describe_lease(const Lease& l, double now) {
  std::string s = (l.holder.empty() ? std::string("a process") : l.holder) + " (pid " + std::to_string(l.pid) + " on " + l.host;
  if (!l.slurm_job.empty()) s += ", Slurm job " + l.slurm_job;
  char beat[64];
  std::snprintf(beat, sizeof beat, ", heartbeat %.0f s ago)", std::max(0.0, now - l.heartbeat_unix));
  return s + beat;
}

Lease this_process_lease(const std::string& holder) {
  Lease l;
  l.holder = holder;
  l.host = host_name();
  l.boot_id = boot_id();
  l.pid = static_cast<long>(::getpid());
  l.pid_start = process_start(l.pid);
  l.slurm_job = slurm_job();
  l.heartbeat_unix = unix_now();
  l.started_utc = utc_stamp(l.heartbeat_unix);
  return l;
}

struct DirectoryLock::Heartbeat {
  std::mutex m;
  std::condition_variable cv;
  bool stop = false;
  std::thread thread;
};

DirectoryLock::DirectoryLock(std::string dir, int fd) : dir_(std::move(dir)), fd_(fd) {}

std::unique_ptr<DirectoryLock> DirectoryLock::try_flock(const std::string& dir) {
  const int fd = open_lock_file(path_in(dir, kLockFileName));
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0 && errno == EWOULDBLOCK) {
    ::close(fd);
    return nullptr;
  }
  return std::unique_ptr<DirectoryLock>(new DirectoryLock(dir, fd));
}

std::unique_ptr<DirectoryLock> DirectoryLock::acquire(const std::string& dir, const std::string& holder, bool heartbeat) {
  const std::string lock_path = path_in(dir, kLockFileName);
  int fd = inherited_lock(lock_path);
  if (fd < 0) fd = open_lock_file(lock_path);
  const double now = unix_now();
  const auto held = read_lease(dir);
  // A file system without flock (ENOLCK, EOPNOTSUPP: some NFS mounts) leaves the lease
  // alone to judge, as on a cluster file system where flock does not cross hosts.
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0 && errno == EWOULDBLOCK) {
    ::close(fd);
    throw DirectoryLocked(dir + " is in use by " + (held ? describe_lease(*held, now) : std::string("another process")) +
                          "; wait for it to end, or stop it (touch " + path_in(dir, "stop") + ")");
  }
  std::unique_ptr<DirectoryLock> lock(new DirectoryLock(dir, fd));  // releases the flock if we refuse below
  const Lease mine = this_process_lease(holder);
  const bool requeue = held && !held->slurm_job.empty() && held->slurm_job == mine.slurm_job;
  if (held && !requeue && !(held->host == mine.host && held->pid == mine.pid)) {
    const LeaseVerdict v = judge_lease(*held, now);
    if (v == LeaseVerdict::live)
      throw DirectoryLocked(dir + " is in use by " + describe_lease(*held, now) + "; wait for it to end, or stop it (touch " +
                            path_in(dir, "stop") + ")");
    if (v == LeaseVerdict::stale)
      throw DirectoryLocked(dir + " is held by a stale lease of " + describe_lease(*held, now) +
                            "; once that process is known to be gone: gcstream suite reset SUITE RUN (or remove " +
                            path_in(dir, kLeaseFileName) + ")");
  }
  lock->lease_ = mine;
  lock->write_lease();
  if (heartbeat) lock->start_heartbeat();
  return lock;
}

void DirectoryLock::write_lease() { write_text_file(path_in(dir_, kLeaseFileName), lease_json(*lease_)); }

void DirectoryLock::start_heartbeat() {
  heartbeat_ = std::make_unique<Heartbeat>();
  heartbeat_->thread = std::thread([this] {
    std::unique_lock<std::mutex> g(heartbeat_->m);
    while (!heartbeat_->cv.wait_for(g, std::chrono::duration<double>(kHeartbeatSeconds), [this] { return heartbeat_->stop; })) {
      lease_->heartbeat_unix = unix_now();
      try {
        write_lease();
      } catch (const std::exception&) {
        // a full disk: the next beat tries again; the run itself reports its own writes
      }
    }
  });
}

void DirectoryLock::make_inheritable() const { ::fcntl(fd_, F_SETFD, 0); }

DirectoryLock::~DirectoryLock() {
  if (heartbeat_) {
    {
      std::lock_guard<std::mutex> g(heartbeat_->m);
      heartbeat_->stop = true;
    }
    heartbeat_->cv.notify_all();
    heartbeat_->thread.join();
  }
  if (lease_) {
    const auto now_held = read_lease(dir_);
    if (now_held && now_held->pid == lease_->pid && now_held->host == lease_->host) {
      std::error_code ec;
      fs::remove(path_in(dir_, kLeaseFileName), ec);
    }
  }
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace gcstream::io
