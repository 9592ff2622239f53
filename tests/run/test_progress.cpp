// The progress report of long commands: what a log (not a terminal) receives.
#include <catch2/catch.hpp>

#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

#include "run/progress.h"

using gcstream::run::Progress;

namespace {

// Everything written to a temporary file (not a terminal: the plain-line mode).
struct Capture {
  std::FILE* f = std::tmpfile();
  ~Capture() { std::fclose(f); }
  std::string text() const {
    std::fflush(f);
    std::rewind(f);
    std::string s;
    for (int c; (c = std::fgetc(f)) != EOF;) s += static_cast<char>(c);
    return s;
  }
};

}  // namespace

TEST_CASE("durations read as s, m s and h m", "[run][progress]") {
  CHECK(Progress::duration(0) == "0s");
  CHECK(Progress::duration(42.4) == "42s");
  CHECK(Progress::duration(185) == "3m05s");
  CHECK(Progress::duration(3720) == "1h02m");
  CHECK(Progress::duration(-3) == "0s");
}

TEST_CASE("a log gets plain lines with the percentage from the start, no carriage returns", "[run][progress]") {
  Capture c;
  REQUIRE(c.f);
  Progress p(10, c.f, 5, 0);  // from 5 to 10, a line every update
  p.update(7.5, "t = 7.5");
  p.update(10, "t = 10");
  p.finish();
  const auto s = c.text();
  INFO(s);
  CHECK(s.find(" 50%  t = 7.5  elapsed 0s, ETA --\n") != std::string::npos);  // no ETA within the first second
  CHECK(s.find("100%  t = 10") != std::string::npos);
  CHECK(s.find('\r') == std::string::npos);
  CHECK(s.find('\033') == std::string::npos);
}

TEST_CASE("a log gets a line only every log_every seconds, and the ETA follows the mean rate", "[run][progress]") {
  Capture c;
  Progress quiet(100, c.f, 0, 1000);
  for (int i = 1; i <= 100; ++i) quiet.update(i);
  quiet.finish();
  CHECK(c.text().empty());

  Capture e;
  Progress p(4, e.f, 0, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  p.update(1);  // a quarter in >= 1.1 s: three times that to go
  const auto s = e.text();
  INFO(s);
  long elapsed = -1, eta = -1;
  REQUIRE(std::sscanf(s.c_str(), " 25%% elapsed %lds, ETA %lds", &elapsed, &eta) == 2);
  CHECK(elapsed >= 1);
  CHECK(eta >= 3 * elapsed - 2);
  CHECK(eta <= 3 * elapsed + 2);
}
