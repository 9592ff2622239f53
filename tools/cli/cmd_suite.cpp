// gcstream suite plan|run|submit|status|collect|compare|reset: a grid of runs
// (examples/suites/) on this machine or a Slurm cluster.
#include <cstdio>
#include <fstream>
#include <memory>

#include "cli/commands.h"
#include "cli/suite_commands.h"
#include "suite/local_executor.h"
#include "suite/plan.h"
#include "suite/reset.h"
#include "suite/run_state.h"
#include "suite/slurm.h"

namespace gcstream::cli {
namespace {

struct SuiteOptions {
  std::string suite_file, dir;
  bool overwrite = false;
  suite::LocalOptions local;
  std::string scheduler = "slurm";
  suite::SlurmOptions slurm;
  bool dry_run = false;
  SuiteStatusOptions status;
  SuiteCollectOptions collect;
  SuiteCompareOptions compare;
  std::vector<std::string> reset_runs;
  std::string setup_file;  // submit --setup-file
};

int plan(const SuiteOptions& o) {
  const auto r = suite::plan_suite(o.suite_file, o.dir, o.overwrite);
  if (r.unchanged)
    std::printf("%s already holds this plan (%zu runs): nothing to do\n", o.dir.c_str(), r.runs);
  else
    std::printf("planned %zu runs in %s (suite.yaml, manifest.json, runs/NAME/config.yaml)%s\n", r.runs, o.dir.c_str(),
                r.replaced ? (", " + std::to_string(r.replaced) + " changed run directories moved to replaced/").c_str() : "");
  std::printf("next: gcstream suite run %s --jobs N (this machine) or gcstream suite submit %s --scheduler slurm\n",
              o.dir.c_str(), o.dir.c_str());
  return 0;
}

int run_here(const SuiteOptions& o) {
  auto l = o.local;
  l.dir = o.dir;
  const auto r = suite::run_local(l);
  std::printf("suite run %s: %d started, %d done, %d failed, %d interrupted (%d were done already", o.dir.c_str(), r.started,
              r.done, r.failed, r.interrupted, r.skipped_done);
  if (r.skipped_held + r.refused > 0) std::printf("; %d held by another writer or stale, left alone", r.skipped_held + r.refused);
  std::printf(")\n");
  if (r.stopped) return suite::kExitInterrupted;
  return r.failed > 0 ? 1 : 0;
}

int submit(const SuiteOptions& o) {
  if (o.scheduler != "slurm") throw std::runtime_error("--scheduler must be slurm, not '" + o.scheduler + "'");
  auto slurm = o.slurm;
  if (!o.setup_file.empty()) {
    std::ifstream in(o.setup_file);
    if (!in) throw std::runtime_error("--setup-file " + o.setup_file + ": cannot read it");
    for (std::string line; std::getline(in, line);) slurm.setup.push_back(line);
  }
  const auto r = suite::submit_suite(o.dir, slurm, o.local.runs, o.dry_run, stdout);
  if (r.tasks == 0) {
    std::printf("nothing to submit: %zu runs done, %zu queued or running, %zu stale\n", r.skipped_done, r.skipped_active,
                r.stale.size());
    return 0;
  }
  if (o.dry_run)
    std::printf("wrote %s (%zu array tasks, list %s); not submitted (--dry-run): sbatch %s\n", r.script.c_str(), r.tasks,
                r.task_file.c_str(), r.script.c_str());
  else
    std::printf("job %s: %zu array tasks (%zu done, %zu queued or running left out); gcstream suite status %s\n",
                r.job_id.c_str(), r.tasks, r.skipped_done, r.skipped_active, o.dir.c_str());
  return 0;
}

int reset(const SuiteOptions& o) {
  bool refused = false;
  for (const auto& r : suite::reset_runs(o.dir, o.reset_runs)) {
    std::printf("%s: %s\n", r.run.c_str(), r.message.c_str());
    refused = refused || r.refused;
  }
  return refused ? 1 : 0;
}

}  // namespace

Action add_suite_command(CLI::App& app) {
  auto o = std::make_shared<SuiteOptions>();
  auto* sub = app.add_subcommand("suite", "Suites of runs over a grid (the paper's Table 1): plan, run, submit, status, collect, compare, reset");
  sub->require_subcommand(1);

  auto* p = sub->add_subcommand("plan", "Resolve a suite file into DIR: suite.yaml, runs/NAME/config.yaml, manifest.json");
  p->add_option("suite", o->suite_file, "Suite file (YAML: Suite, Base, Grid)")->required();
  p->add_option("--out", o->dir, "Suite directory")->required();
  p->add_flag("--overwrite", o->overwrite, "Replace a different plan in DIR (changed run directories move to DIR/replaced/)");

  auto* r = sub->add_subcommand("run", "Run the unfinished runs of DIR on this machine, N at a time");
  r->add_option("dir", o->dir, "Suite directory")->required();
  r->add_option("--jobs", o->local.jobs, "Runs at a time (default 1)")->check(CLI::PositiveNumber);
  r->add_option("--devices", o->local.devices, "OpenCL devices, comma-separated, assigned round-robin to the runs")
      ->delimiter(',');
  r->add_option("--runs", o->local.runs,
                "Only these runs (names as suite status lists them, comma-separated), in this order; the others are left alone")
      ->delimiter(',');

  auto* s = sub->add_subcommand("submit", "Submit the unfinished runs of DIR as a Slurm array job");
  s->add_option("dir", o->dir, "Suite directory")->required();
  s->add_option("--scheduler", o->scheduler, "slurm (the only one)");
  s->add_option("--partition", o->slurm.partition, "Slurm partition");
  s->add_option("--time", o->slurm.time, "Time limit per task, HH:MM:SS");
  s->add_option("--gpus-per-task", o->slurm.gpus_per_task, "GPUs per task")->check(CLI::NonNegativeNumber);
  s->add_option("--max-parallel", o->slurm.max_parallel, "At most K tasks at once (the array's %K)")
      ->check(CLI::PositiveNumber);
  s->add_option("--signal-seconds", o->slurm.signal_seconds,
                "TERM this many seconds before the time limit, to checkpoint (default: a quarter of --time, 10-300 s)")
      ->check(CLI::PositiveNumber);
  s->add_option("--sbatch-arg", o->slurm.sbatch_args, "Extra sbatch option, e.g. --account=A (repeatable)")
      ->allow_extra_args(false);
  s->add_option("--setup", o->slurm.setup,
                "A shell line the task runs before gcstream, e.g. 'module load pocl hdf5' (repeatable)")
      ->allow_extra_args(false);
  s->add_option("--setup-file", o->setup_file, "A file of such shell lines (a cluster's environment set-up)")
      ->check(CLI::ExistingFile);
  s->add_option("--runs", o->local.runs,
                "Only these runs (names as suite status lists them, comma-separated), one array task each in this order")
      ->delimiter(',');
  s->add_flag("--dry-run", o->dry_run, "Write DIR/slurm/array.sbatch without submitting");

  auto* st = sub->add_subcommand("status", "One line per run: state, simulated time, wall time; counts and the time left");
  st->add_option("dir", o->status.dir, "Suite directory")->required();
  st->add_option("--json", o->status.json, "Also write one record per run as JSON to FILE ('-' for stdout)");

  auto* c = sub->add_subcommand("collect", "Analyze each finished run's final snapshot into DIR/results.csv and results.json");
  c->add_option("dir", o->collect.dir, "Suite directory")->required();
  c->add_option("--segment-deg", o->collect.segment_deg, "Segment lengths in degrees, comma-separated (default 5)")
      ->delimiter(',')
      ->check(CLI::PositiveNumber);
  c->add_option("--json", o->collect.json, "Also write the results as JSON to FILE ('-' for stdout)");

  auto* rs = sub->add_subcommand("reset",
                                 "Make stale runs (a holder that stopped beating, or whose Slurm task ended or is "
                                 "unknown) restartable from their last checkpoint");
  rs->add_option("dir", o->dir, "Suite directory")->required();
  rs->add_option("runs", o->reset_runs, "Run names (as suite status lists them)")->required();

  auto* cmp = sub->add_subcommand("compare",
                                  "Each collected run against a reference run, differences read against the seed scatter");
  cmp->add_option("dir", o->compare.dir, "Suite directory (collected: results.csv)")->required();
  cmp->add_option("--reference", o->compare.reference, "The reference run's name (e.g. the tightest setting)")->required();
  cmp->add_option("--reference-suite", o->compare.reference_suite,
                  "The collected suite that holds the reference run (default: DIR itself)");
  cmp->add_option("--scatter", o->compare.scatter,
                  "A collected suite of seeds of one grid point (its directory or seed_scatter.json)");
  cmp->add_option("--json", o->compare.json, "Also write the comparison as JSON to FILE ('-' for stdout)");

  return [o, p, r, s, st, c, cmp, rs] {
    if (rs->parsed()) return reset(*o);
    if (p->parsed()) return plan(*o);
    if (r->parsed()) return run_here(*o);
    if (s->parsed()) return submit(*o);
    if (st->parsed()) return run_suite_status(o->status);
    if (c->parsed()) return run_suite_collect(o->collect);
    if (cmp->parsed()) return run_suite_compare(o->compare);
    return 2;
  };
}

}  // namespace gcstream::cli
