#include "analysis/classify_report.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>

namespace gcstream::analysis {
namespace {

using nlohmann::json;

// A JSON array of numbers; null (how a NaN is written) reads as NaN, for check_population.
std::vector<double> numbers(const json& a, const std::string& where) {
  if (!a.is_array()) throw std::runtime_error(where + ": samples must be arrays of numbers");
  std::vector<double> out;
  for (const auto& v : a) {
    if (!v.is_null() && !v.is_number()) throw std::runtime_error(where + ": samples must be arrays of numbers");
    out.push_back(v.is_null() ? std::nan("") : v.get<double>());
  }
  return out;
}

}  // namespace

std::vector<Population> populations_from_json(const json& doc, const std::string& path) {
  const json& records = doc.is_object() && doc.contains("records") ? doc["records"] : doc;
  if (!records.is_array() || records.empty()) throw std::runtime_error(path + ": expected a non-empty array of population records");
  std::vector<Population> pops;
  for (std::size_t i = 0; i < records.size(); ++i) {
    const json& r = records[i];
    const std::string where = path + ": record " + std::to_string(i + 1);
    if (r.is_object() && r.value("skipped", false)) continue;  // a group gcstream population left out
    for (const char* key : {"group", "statistic", "mean_median", "dispersion_median"})
      if (!r.is_object() || !r.contains(key) || r[key].is_null()) throw std::runtime_error(where + " lacks '" + key + "'");
    if (!r["group"].is_string() || !r["statistic"].is_string() || !r["mean_median"].is_number() || !r["dispersion_median"].is_number())
      throw std::runtime_error(where + ": group and statistic must be strings, mean_median and dispersion_median numbers");
    PopulationStatistic s;
    s.mean = r["mean_median"].get<double>(), s.dispersion = r["dispersion_median"].get<double>();
    if (r.contains("samples")) {
      s.mean_samples = numbers(r["samples"].value("mean", json()), where);
      s.dispersion_samples = numbers(r["samples"].value("dispersion", json()), where);
      if (s.mean_samples.size() != s.dispersion_samples.size())
        throw std::runtime_error(where + ": samples of the mean and the dispersion differ in number");
    }
    const std::string group = r["group"];
    auto it = std::find_if(pops.begin(), pops.end(), [&](const Population& p) { return p.name == group; });
    if (it == pops.end())
      it = pops.insert(pops.end(), Population{group, r.contains("kind") ? r["kind"].get<std::string>() : population_kind(group), {}});
    it->statistics[r["statistic"].get<std::string>()] = std::move(s);
  }
  if (pops.empty()) throw std::runtime_error(path + ": every record is a group left out (skipped); no population to compare with");
  // Refused here, with the file, rather than as every population's zero weight later.
  for (const auto& p : pops) {
    try {
      check_population(p);
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(path + ": " + e.what());
    }
  }
  return pops;
}

std::vector<Population> read_populations(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the populations file");
  json doc;
  try {
    doc = json::parse(in);
  } catch (const json::exception& e) {
    throw std::runtime_error(path + ": not JSON (" + std::string(e.what()) + ")");
  }
  return populations_from_json(doc, path);
}

std::vector<Observation> streams_from_table(const CsvTable& t) {
  const std::string& path = t.source;
  const int name = t.column("name");
  if (name < 0) throw std::runtime_error(path + ": no 'name' column");
  std::vector<Observation> out;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    Observation obs{t.rows[r][name], {}};
    for (const auto& stat : population_statistics()) {
      const int v = t.column(stat), e = t.column(stat + "_err");
      if (v < 0 || t.rows[r][v].empty()) continue;
      Measurement m{cell_number(t, r, v), 0.0};
      if (e >= 0 && !t.rows[r][e].empty()) {
        m.err = cell_number(t, r, e);
        if (m.err <= 0)
          throw std::runtime_error(path + " line " + std::to_string(t.line[r]) + ": " + stat + "_err must be positive");
      }
      obs.values[stat] = m;
    }
    if (obs.values.empty())
      throw std::runtime_error(path + " line " + std::to_string(t.line[r]) + ": stream '" + obs.name + "' has no w_pc, sigma_lz or sigma_vlos");
    out.push_back(std::move(obs));
  }
  if (out.empty()) throw std::runtime_error(path + ": no streams");
  return out;
}

std::vector<Observation> read_streams(const std::string& path) { return streams_from_table(read_csv(path)); }

json classification_record(const Observation& obs, const std::vector<Population>& pops, const Classification& c) {
  json r = {{"name", obs.name}, {"statistics_used", c.statistics_used}};
  for (const auto& [stat, m] : obs.values) r["values"][stat] = {{"value", m.value}, {"err", m.err}};
  for (const auto& [kind, p] : c.kind_probability) r["p_" + kind] = p;
  for (const char* g : {"SCu", "SCo", "LCu", "LCo"}) r[std::string("p_") + g] = nullptr;  // null: not among the populations
  for (std::size_t k = 0; k < pops.size(); ++k) {
    if (!c.kind_probability.count(pops[k].name)) r["p_" + pops[k].name] = c.probability[k];  // a kind's key holds its sum
    r["log_likelihood"][pops[k].name] = c.log_likelihood[k];
    r["tail_probability"][pops[k].name] = c.tail_probability[k];
  }
  r["most_probable"] = pops[c.best].name;
  r["far_from_all"] = c.far_from_all;
  return r;
}

}  // namespace gcstream::analysis
