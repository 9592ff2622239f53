// One writer per directory (io/directory_lock.h): the flock, the lease any host can
// judge, and the hand-over of the flock to a child.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "io/directory_lock.h"
#include "io/run_directory.h"
#include "support/temp_dir.h"

using namespace gcstream::io;
namespace fs = std::filesystem;

namespace {

std::string lease_text(const std::string& host, const std::string& boot, long pid, double heartbeat,
                       const std::string& slurm_job = "") {
  return R"({"holder": "gcstream run", "host": ")" + host + R"(", "boot_id": ")" + boot + R"(", "pid": )" +
         std::to_string(pid) + R"(, "slurm_job": ")" + slurm_job + R"(", "heartbeat_unix": )" + std::to_string(heartbeat) + "}";
}

}  // namespace

TEST_CASE("A directory lock refuses a second writer, naming the first, and removes its lease at the end", "[io][lock]") {
  const gcstream::test::TempDir d("lock-twice");
  {
    const auto first = DirectoryLock::acquire(d.path.string(), "gcstream run", false);
    const auto lease = read_lease(d.path.string());
    REQUIRE(lease);
    CHECK(lease->pid == static_cast<long>(::getpid()));
    CHECK(lease->holder == "gcstream run");
    CHECK(judge_lease(*lease, unix_now()) == LeaseVerdict::live);
    // A second open of the lock file conflicts with the first, even in one process.
    try {
      DirectoryLock::acquire(d.path.string(), "gcstream run", false);
      FAIL("a second writer was let in");
    } catch (const DirectoryLocked& e) {
      CHECK_THAT(e.what(), Catch::Contains("in use by gcstream run (pid " + std::to_string(::getpid())));
    }
    CHECK(!DirectoryLock::try_flock(d.path.string()));
  }
  CHECK(!fs::exists(d.path / kLeaseFileName));
  CHECK(DirectoryLock::try_flock(d.path.string()));
  // The lock's own files do not make a directory a run's.
  CHECK(!RunDirectory(d.path.string()).holds_run_files());
  RunDirectory(d.path.string()).prepare_new(false);
}

TEST_CASE("A lease from another host is judged by its heartbeat, one of this host by its pid", "[io][lock]") {
  const gcstream::test::TempDir d("lock-lease");
  const double now = unix_now();
  const Lease me = this_process_lease("test");
  // Another host, beating: refused although the flock is free (flock is unreliable across hosts).
  d.write(kLeaseFileName, lease_text("node-elsewhere", "b", 17, now - 10));
  CHECK_THROWS_WITH(DirectoryLock::acquire(d.path.string(), "gcstream run", false), Catch::Contains("node-elsewhere"));
  // Another host, silent for an hour: stale, refused with the way out.
  d.write(kLeaseFileName, lease_text("node-elsewhere", "b", 17, now - 3600));
  CHECK(judge_lease(*read_lease(d.path.string()), now) == LeaseVerdict::stale);
  CHECK_THROWS_WITH(DirectoryLock::acquire(d.path.string(), "gcstream run", false),
                    Catch::Contains("stale") && Catch::Contains("suite reset"));
  // ... unless it is this very Slurm task, requeued: Slurm never runs it twice at once.
  d.write(kLeaseFileName, lease_text("node-elsewhere", "b", 17, now - 30, "991_4"));
  ::setenv("SLURM_ARRAY_JOB_ID", "991", 1);
  ::setenv("SLURM_ARRAY_TASK_ID", "4", 1);
  CHECK_NOTHROW(DirectoryLock::acquire(d.path.string(), "gcstream run", false));
  ::unsetenv("SLURM_ARRAY_JOB_ID");
  ::unsetenv("SLURM_ARRAY_TASK_ID");
  // This host and boot, a pid that has ended: taken over.
  d.write(kLeaseFileName, lease_text(me.host, me.boot_id, 999999999, now));
  CHECK(judge_lease(*read_lease(d.path.string()), now) == LeaseVerdict::ended);
  CHECK_NOTHROW(DirectoryLock::acquire(d.path.string(), "gcstream run", false));
  // This host, an earlier boot: ended whatever the pid.
  d.write(kLeaseFileName, lease_text(me.host, "an-earlier-boot", static_cast<long>(::getpid()), now));
  CHECK(judge_lease(*read_lease(d.path.string()), now) == LeaseVerdict::ended);
  // A damaged lease is no lease.
  d.write(kLeaseFileName, R"({"host": "node-elsew)");
  CHECK(!read_lease(d.path.string()));
}

TEST_CASE("An flock handed to a child through GCSTREAM_LOCK_FD is adopted, not waited for", "[io][lock]") {
  const gcstream::test::TempDir d("lock-handover");
  auto parent = DirectoryLock::try_flock(d.path.string());
  REQUIRE(parent);
  parent->make_inheritable();
  // (In the executor the child is another process; the descriptor's open file is the same.)
  ::setenv(kLockFdVariable, std::to_string(parent->fd()).c_str(), 1);
  const auto child = DirectoryLock::acquire(d.path.string(), "gcstream run", false);
  CHECK(std::getenv(kLockFdVariable) == nullptr);  // not passed on to its own children
  CHECK(read_lease(d.path.string())->holder == "gcstream run");
  // A descriptor of another file is not taken for this lock: the flock the child holds refuses.
  const gcstream::test::TempDir other("lock-handover-other");
  const auto other_lock = DirectoryLock::try_flock(other.path.string());
  ::setenv(kLockFdVariable, std::to_string(other_lock->fd()).c_str(), 1);
  CHECK_THROWS_AS(DirectoryLock::acquire(d.path.string(), "gcstream run", false), DirectoryLocked);
  ::unsetenv(kLockFdVariable);
}
