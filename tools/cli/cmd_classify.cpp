// gcstream classify: the posterior probability that an observed stream (w, sigma_Lz,
// sigma_vlos with errors, any subset) comes from each population -- the paper's in situ,
// SCu, SCo, LCu, LCo by default, or the fits of `gcstream population --json`.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "analysis/classify_report.h"
#include "cli/commands.h"
#include "cli/json_output.h"
#include "cli/python_scripts.h"

namespace gcstream::cli {
namespace {

namespace fs = std::filesystem;
using namespace gcstream::analysis;
using nlohmann::json;

struct ClassifyCommand {
  std::string w, sigma_lz, sigma_vlos, name = "stream";
  std::string streams, populations, prior, json_path;
  double far_p = 1e-3;
};

std::string default_populations() {
  if (const char* env = std::getenv("GCSTREAM_POPULATIONS")) return env;
  return source_data_file("analysis/data/paper_populations.json");
}

// "W", "W+-E", "W+/-E" or "W±E".
Measurement parse_measurement(const std::string& option, const std::string& text) {
  std::string value = text, err;
  for (const std::string sep : {"+-", "+/-", "\u00b1"})
    if (const auto at = text.find(sep); at != std::string::npos) {
      value = text.substr(0, at), err = text.substr(at + sep.size());
      break;
    }
  auto number = [&](const std::string& s) {
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || *end != '\0' || !std::isfinite(v))
      throw std::runtime_error(option + " '" + text + "': expected VALUE or VALUE+-ERROR with finite numbers");
    return v;
  };
  Measurement m{number(value), err.empty() ? 0.0 : number(err)};
  if (!err.empty() && m.err <= 0) throw std::runtime_error(option + " '" + text + "': the uncertainty must be positive");
  return m;
}

std::map<std::string, double> parse_prior(const std::string& text) {
  std::map<std::string, double> prior;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    const auto eq = item.find('=');
    std::string key = item.substr(0, eq);
    if (key == "in-situ") key = "in_situ";
    if (eq == std::string::npos || (key != "in_situ" && key != "cored" && key != "cuspy" && key != "other"))
      throw std::runtime_error("--prior '" + item + "': expected in-situ=P, cored=P, cuspy=P or other=P");
    char* end = nullptr;
    const double v = std::strtod(item.c_str() + eq + 1, &end);
    if (*end != '\0' || !std::isfinite(v) || v < 0) throw std::runtime_error("--prior '" + item + "': weight must be a number >= 0");
    prior[key] = v;
  }
  return prior;
}

json run_classify(const ClassifyCommand& c) {
  const bool single = !c.w.empty() || !c.sigma_lz.empty() || !c.sigma_vlos.empty();
  if (single == !c.streams.empty())
    throw std::runtime_error("give either --w/--sigma-lz/--sigma-vlos for one stream or --streams FILE");
  if (!(c.far_p > 0 && c.far_p < 1)) throw std::runtime_error("--far-p must lie in (0, 1)");
  std::vector<Observation> streams;
  if (single) {
    Observation obs{c.name, {}};
    if (!c.w.empty()) obs.values["w_pc"] = parse_measurement("--w", c.w);
    if (!c.sigma_lz.empty()) obs.values["sigma_lz"] = parse_measurement("--sigma-lz", c.sigma_lz);
    if (!c.sigma_vlos.empty()) obs.values["sigma_vlos"] = parse_measurement("--sigma-vlos", c.sigma_vlos);
    streams.push_back(obs);
  } else {
    streams = read_streams(c.streams);
  }
  const std::string pop_file = c.populations.empty() ? default_populations() : c.populations;
  const auto pops = read_populations(pop_file);
  ClassifyOptions o;
  o.kind_prior = parse_prior(c.prior);
  o.far_p = c.far_p;

  std::FILE* table = table_stream(c.json_path);
  std::fprintf(table, "populations: %s\n%-14s %-28s %9s %9s %9s  %-16s %s\n", pop_file.c_str(), "stream", "statistics", "p_in_situ",
               "p_cored", "p_cuspy", "most probable", "note");
  json out = json::array();
  for (const auto& obs : streams) {
    const auto cl = classify(obs, pops, o);
    std::string used;
    for (const auto& s : cl.statistics_used) used += (used.empty() ? "" : ",") + s;
    char best[64], note[96] = "";
    std::snprintf(best, sizeof best, "%s (%.3f)", pops[cl.best].name.c_str(), cl.probability[cl.best]);
    if (cl.far_from_all)
      std::snprintf(note, sizeof note, "far from every population (best tail p %.1e)",
                    *std::max_element(cl.tail_probability.begin(), cl.tail_probability.end()));
    std::fprintf(table, "%-14s %-28s %9.3f %9.3f %9.3f  %-16s %s\n", obs.name.c_str(), used.c_str(), cl.kind_probability.at("in_situ"),
                 cl.kind_probability.at("cored"), cl.kind_probability.at("cuspy"), best, note);
    out.push_back(classification_record(obs, pops, cl));
  }
  return out;
}

}  // namespace

Action add_classify_command(CLI::App& app) {
  const auto [sub, c] = add_subcommand<ClassifyCommand>(app, "classify",
      "Posterior probability that an observed stream comes from each population (in situ, cored or "
      "cuspy subhalo) given its w, sigma_Lz, sigma_vlos");
  sub->add_option("--w", c->w, "Physical width [pc] as W or W+-E");
  sub->add_option("--sigma-lz", c->sigma_lz, "sigma_Lz [kpc km/s] as S or S+-E");
  sub->add_option("--sigma-vlos", c->sigma_vlos, "sigma_vlos [km/s] as V or V+-E");
  sub->add_option("--name", c->name, "Name of the stream given by --w/--sigma-lz/--sigma-vlos (default stream)");
  sub->add_option("--streams", c->streams,
                  "CSV of several streams: name and any of w_pc, w_pc_err, sigma_lz, sigma_lz_err, sigma_vlos, sigma_vlos_err");
  sub->add_option("--populations", c->populations,
                  "Populations: JSON of gcstream population (default: the paper's, analysis/data/paper_populations.json)");
  sub->add_option("--prior", c->prior,
                  "Prior weights of the kinds, e.g. in-situ=1,cored=1,cuspy=1 (default equal; split evenly among a kind's populations)");
  sub->add_option("--far-p", c->far_p, "Flag a stream whose predictive tail probability is below this for every population (default 1e-3)");
  add_json_option(sub, c->json_path,
                  "one record per stream (name, p_in_situ, p_cored, p_cuspy, p_SCu, p_SCo, p_LCu, p_LCo, "
                  "log_likelihood, tail_probability, far_from_all)");
  return reporting(c, &ClassifyCommand::json_path, run_classify);
}

}  // namespace gcstream::cli
