#pragma once
// Who may write a directory: a run directory (held by `gcstream run` for its whole life)
// or a suite directory (held by `gcstream suite run`). Two records, because flock alone
// is unreliable across hosts on cluster file systems (Lustre, BeeGFS):
//   DIR/.gcstream.lock   an flock(2), exclusive; authoritative on one host
//   DIR/lease.json       host, boot id, pid (and its start time), Slurm job and task, a
//                        heartbeat rewritten every kHeartbeatSeconds: any host can judge it
// A holder is refused when either says another writer lives. The lease is removed when
// the holder ends normally; after a SIGKILL it stays, and is judged by the pid on its own
// host and boot, by its heartbeat's age elsewhere.
//
// Hand-over from an executor to its child (`gcstream suite run` spawning `gcstream run`):
// the executor takes the flock, re-checks the run, and the child inherits the descriptor
// (named in GCSTREAM_LOCK_FD); the child adopts it, so it never blocks on its parent, and
// the parent closes its copy. The flock belongs to the open file, so it lives as long as
// the child does.
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

namespace gcstream::io {

constexpr const char* kLockFileName = ".gcstream.lock";
constexpr const char* kLeaseFileName = "lease.json";
// The lease's heartbeat period, and the age after which a lease with no process that
// this host can see is stale.
constexpr double kHeartbeatSeconds = 60;
constexpr double kLeaseStaleSeconds = 600;
// The environment variable that hands an flock descriptor to a child.
constexpr const char* kLockFdVariable = "GCSTREAM_LOCK_FD";

// Another writer holds the directory: one line naming it. Its own exit status
// (kExitLocked) so that executors log a refusal, never an attempt.
class DirectoryLocked : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
constexpr int kExitLocked = 73;  // sysexits' EX_CANTCREAT

struct Lease {
  std::string holder;  // "gcstream run", "gcstream suite run"
  std::string host, boot_id;
  long pid = 0;
  unsigned long long pid_start = 0;  // the process's start time (clock ticks since boot)
  std::string slurm_job;             // "1234" or "1234_5" (array job and task); "" outside Slurm
  std::string started_utc;
  double heartbeat_unix = 0;  // seconds since 1970 (UTC)
};

enum class LeaseVerdict {
  ended,  // its process is gone (seen on its own host and boot)
  live,   // its process runs, or a foreign host's heartbeat is recent
  stale   // a foreign host's heartbeat is old: its process cannot be seen and has stopped beating
};

// DIR/lease.json, or nothing when missing or unreadable.
std::optional<Lease> read_lease(const std::string& dir);
LeaseVerdict judge_lease(const Lease& lease, double now_unix, double stale_after_s = kLeaseStaleSeconds);
// "gcstream run (pid 12, host h, Slurm job 7_1, heartbeat 5 s ago)".
std::string describe_lease(const Lease& lease, double now_unix);
// Whether a lease was written on this host since its last boot (then its pid is the
// authority, not its heartbeat).
bool lease_of_this_boot(const Lease& lease);
// This process's lease (heartbeat now).
Lease this_process_lease(const std::string& holder);
double unix_now();

class DirectoryLock {
 public:
  // Takes DIR's lock (DIR must exist), or adopts one inherited through GCSTREAM_LOCK_FD
  // for the same file. Throws DirectoryLocked naming the holder when another writer has
  // it: a live lease, or the flock. A lease of the same Slurm job and task (a requeue:
  // Slurm never runs a task twice at once) or of an ended process is taken over.
  // heartbeat: a thread rewrites the lease every kHeartbeatSeconds.
  static std::unique_ptr<DirectoryLock> acquire(const std::string& dir, const std::string& holder, bool heartbeat);
  // The flock alone, for an executor's check before a hand-over: nothing when it is held
  // (the lease is not written: the child writes its own).
  static std::unique_ptr<DirectoryLock> try_flock(const std::string& dir);
  ~DirectoryLock();  // removes the lease (if ours), then releases the flock
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;

  int fd() const { return fd_; }
  // Clears close-on-exec so that a child inherits the flock (the executor's hand-over).
  void make_inheritable() const;

 private:
  DirectoryLock(std::string dir, int fd);
  void write_lease();
  void start_heartbeat();
  struct Heartbeat;
  std::string dir_;
  int fd_ = -1;
  std::optional<Lease> lease_;
  std::unique_ptr<Heartbeat> heartbeat_;
};

// Whether a file name is one of the lock's own (a run directory holding only these is
// empty for a new run).
bool is_lock_file(const std::string& name);

}  // namespace gcstream::io
