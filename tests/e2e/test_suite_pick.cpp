// suite run --runs: only the named runs, in the order given; the rest left as they are.
#include <catch2/catch.hpp>

#include "e2e/suite_support.h"

TEST_CASE("suite run --runs starts only the named runs, in their order, and refuses an unknown or repeated name") {
  const fs::path root = fresh_dir("pick"), suite = root / "suite";
  fs::create_directories(root);
  std::ofstream(root / "pick.yaml") << short_runs_suite("pick", "[-11.7, 5.9, 11.7]");
  REQUIRE(run_gcstream("suite plan " + (root / "pick.yaml").string() + " --out " + suite.string()).status == 0);
  std::vector<std::string> names;
  for (const auto& r : status_json(suite)) names.push_back(r.at("name"));
  REQUIRE(names.size() == 3);
  const std::string first = names[0], middle = names[1], last = names[2];

  // Refused before anything starts: one line naming the problem.
  for (const auto& [runs, says] : std::vector<std::pair<std::string, std::string>>{
           {"nope", "--runs: no run nope in suite"}, {first + "," + first, "--runs names " + first + " twice"}}) {
    const auto r = run_gcstream("suite run " + suite.string() + " --runs " + runs);
    INFO(r.err);
    CHECK(r.status != 0);
    CHECK_THAT(r.err, Catch::Contains(says));
    CHECK(lines(r.err) == 1);
  }
  for (const auto& n : names) CHECK(!fs::exists(suite / "runs" / n / "attempts.log"));

  // The last and the first, in that order; the middle one untouched.
  const auto r = run_gcstream("suite run " + suite.string() + " --runs " + last + "," + first);
  INFO(r.out + r.err);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.out, Catch::Contains("2 runs of the 2 named to do, 0 done already"));
  const auto at_last = r.out.find(last + ": starting"), at_first = r.out.find(first + ": starting");
  REQUIRE(at_last != std::string::npos);
  REQUIRE(at_first != std::string::npos);
  CHECK(at_last < at_first);
  auto state = by_name(status_json(suite));
  CHECK(state[first]["state"] == "done");
  CHECK(state[last]["state"] == "done");
  CHECK(state[middle]["state"] == "pending");
  CHECK(!fs::exists(suite / "runs" / middle / "attempts.log"));

  // Named again with the middle one: only it runs.
  const auto again = run_gcstream("suite run " + suite.string() + " --runs " + first + "," + middle);
  REQUIRE(again.status == 0);
  CHECK_THAT(again.out, Catch::Contains("1 runs of the 2 named to do, 1 done already"));
  CHECK(by_name(status_json(suite))[middle]["state"] == "done");
  fs::remove_all(root);
}
