#include "run/run_status.h"

#include <unistd.h>

#include <climits>
#include <ctime>
#include <fstream>
#include <nlohmann/json.hpp>

namespace gcstream::run {

namespace {

std::string hostname() {
  char buf[HOST_NAME_MAX + 1] = {};
  return ::gethostname(buf, sizeof buf - 1) == 0 ? buf : "";
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm {};
  ::gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

}  // namespace

std::string status_json(const RunStatus& s) {
  const nlohmann::ordered_json j = {{"state", s.state},
                                    {"t_gyr", s.t_gyr},
                                    {"t_end_gyr", s.t_end_gyr},
                                    {"wall_s", s.wall_s},
                                    {"step", s.step},
                                    {"pid", static_cast<long>(::getpid())},
                                    {"hostname", hostname()},
                                    {"updated_utc", utc_now()},
                                    {"reason", s.reason},
                                    {"error", s.error},
                                    {"restartable", s.restartable}};
  return j.dump(2) + "\n";
}

void write_status(const io::RunDirectory& dir, const RunStatus& s) { dir.write_text(dir.status(), status_json(s)); }

double previous_wall_seconds(const io::RunDirectory& dir) {
  std::ifstream in(dir.status());
  if (!in) return 0;
  try {
    const auto j = nlohmann::json::parse(in);
    return j.at("wall_s").get<double>();
  } catch (const std::exception&) {
    return 0;
  }
}

std::string recorded_state(const io::RunDirectory& dir) {
  std::ifstream in(dir.status());
  if (!in) return "";
  try {
    return nlohmann::json::parse(in).at("state").get<std::string>();
  } catch (const std::exception&) {
    return "";
  }
}

}  // namespace gcstream::run
