// gcstream._gcstream: the C++ libraries behind the Python package (python/src/gcstream).
// Large data (particles) cross as numpy arrays without a copy where the layout allows;
// documents (reports, records, options) cross as JSON text, which the Python side turns
// into dicts. Every C++ exception reaches Python with its message (nanobind's
// translation: std::invalid_argument -> ValueError, other std::exception ->
// RuntimeError); bad arguments are refused here before they reach the engine.
#include <cmath>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/pair.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>
#include <nlohmann/json.hpp>

#include "analysis/analyze_report.h"
#include "analysis/classify_report.h"
#include "analysis/population_report.h"
#include "analysis/suite_results.h"
#include "config/run_config.h"
#include "io/snapshot.h"
#include "potential/factory.h"
#include "units.h"

namespace nb = nanobind;
using nlohmann::json;
using namespace gcstream;

namespace {

static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 must be three packed doubles to be a numpy (N, 3) array");

using Rows3 = nb::ndarray<const double, nb::shape<-1, 3>, nb::c_contig, nb::device::cpu>;
using Column = nb::ndarray<const double, nb::shape<-1>, nb::c_contig, nb::device::cpu>;

// A numpy array that owns `v` (moved onto the heap; freed with the array).
template <class T, class Elem = T>
nb::object owned(std::vector<T>&& v, std::initializer_list<std::size_t> shape) {
  auto* held = new std::vector<T>(std::move(v));
  nb::capsule owner(held, [](void* p) noexcept { delete static_cast<std::vector<T>*>(p); });
  return nb::cast(nb::ndarray<nb::numpy, Elem>(reinterpret_cast<Elem*>(held->data()), shape, owner));
}

io::SnapshotUnits parse_units(const std::string& units) {
  if (units.empty() || units == "from_file") return io::SnapshotUnits::from_file;
  if (units == "gadget") return io::SnapshotUnits::gadget;
  if (units == "msun") return io::SnapshotUnits::msun;
  throw std::invalid_argument("units must be 'gadget' or 'msun' (or None: the file's own), not '" + units + "'");
}

nb::dict snapshot_dict(io::Snapshot&& s) {
  const std::size_t n = s.particles.size();
  nb::dict d;
  d["time"] = s.time;
  d["time_gyr"] = s.time * units::time_unit_gyr;
  d["positions"] = owned<Vec3, double>(std::move(s.particles.pos), {n, 3});
  d["velocities"] = owned<Vec3, double>(std::move(s.particles.vel), {n, 3});
  d["masses"] = owned<double>(std::move(s.particles.mass), {n});
  d["softenings"] = owned<double>(std::move(s.particles.softening), {n});
  d["ids"] = owned<std::uint64_t>(std::move(s.ids), {n});
  std::vector<std::uint8_t> comp(n);
  for (std::size_t i = 0; i < n; ++i) comp[i] = static_cast<std::uint8_t>(s.components[i]);
  d["components"] = owned<std::uint8_t>(std::move(comp), {n});
  d["parameters"] = nb::cast(s.parameters);
  d["notes"] = nb::cast(s.notes);
  return d;
}

nb::dict read_snapshot(const std::string& path, const std::string& units) {
  return snapshot_dict(io::read_snapshot(path, parse_units(units)));
}

// `gcstream analyze`'s options from a JSON object of the same names, checked as the
// CLI's flags check them (so that no value it refuses reaches the analysis).
analysis::AnalyzeOptions analyze_options(const std::string& text) {
  const json j = json::parse(text);
  analysis::AnalyzeOptions o;
  auto bad = [](const std::string& what) { throw std::invalid_argument(what); };
  for (const auto& [key, v] : j.items()) {
    if (key == "input") o.input = v.get<std::string>();
    else if (key == "species") o.species = v.get<std::string>();
    else if (key == "segment_deg") o.segment_deg = v.get<std::vector<double>>();
    else if (key == "segment_kpc") o.segment_kpc = v.get<std::vector<double>>();
    else if (key == "stars_per_segment") o.stars_per_segment = v.get<std::size_t>();
    else if (key == "clip_sigma") o.clip_sigma = v.get<double>();
    else if (key == "wrap_window_sigma") o.wrap_window_sigma = v.get<double>();
    else if (key == "min_stars_per_segment") o.min_stars_per_segment = v.get<std::size_t>();
    else if (key == "min_stream_stars") o.min_stream_stars = v.get<std::size_t>();
    else if (key == "track_degree") o.track_degree = v.get<int>();
    else if (key == "mask_radius_kpc") o.mask_radius_kpc = v.get<double>();
    else if (key == "observer") o.observer = v.get<std::string>();
    else if (key == "from_gyr") o.from_gyr = v.get<double>();
    else if (key == "linalg") o.linalg = v.get<std::string>();
    else if (key == "device") o.device = v.get<std::string>();
    else if (key == "units") o.units = parse_units(v.get<std::string>());
    else bad("unknown analysis option '" + key + "'");
  }
  if (o.species != "stars" && o.species != "dm" && o.species != "all") bad("species must be stars, dm or all, not '" + o.species + "'");
  if (o.segment_deg.empty()) bad("segment_deg: give at least one segment length");
  for (double d : o.segment_deg)
    if (!(d > 0) || !std::isfinite(d)) bad("segment_deg: segment lengths must be positive");
  for (double d : o.segment_kpc)
    if (!(d > 0) || !std::isfinite(d)) bad("segment_kpc: segment lengths must be positive");
  if (!(o.clip_sigma >= 0)) bad("clip_sigma must be >= 0");
  if (!(o.wrap_window_sigma >= 0)) bad("wrap_window_sigma must be >= 0");
  if (o.track_degree < 0 || o.track_degree > 9) bad("track_degree must lie in 0..9");
  if (!(o.mask_radius_kpc >= 0)) bad("mask_radius_kpc must be >= 0");
  if (o.observer != "schoenrich2010" && o.observer != "astropy-v4")
    bad("observer must be schoenrich2010 or astropy-v4, not '" + o.observer + "'");
  if (o.linalg != "cpu" && o.linalg != "clblast") bad("linalg must be cpu or clblast, not '" + o.linalg + "'");
  return o;
}

std::string output_json(const analysis::AnalyzeOutput& out) {
  return json{{"report", out.report}, {"points", out.points}, {"is_run_dir", out.is_run_dir}}.dump();
}

std::string analyze_path(const std::string& options) {
  const auto o = analyze_options(options);
  if (o.input.empty()) throw std::invalid_argument("no input: give a snapshot file or a run directory");
  return output_json(analysis::analyze_report(o));
}

// Particles from arrays (another code's, or a snapshot read here): a snapshot in memory.
std::string analyze_arrays(Rows3 pos, Rows3 vel, Column mass, Column softening,
                           nb::ndarray<const std::uint8_t, nb::shape<-1>, nb::c_contig, nb::device::cpu> components,
                           double time, const std::vector<std::pair<std::string, std::string>>& parameters,
                           const std::string& label, const std::string& options) {
  const std::size_t n = pos.shape(0);
  if (vel.shape(0) != n || mass.shape(0) != n || softening.shape(0) != n || components.shape(0) != n)
    throw std::invalid_argument("positions, velocities, masses, softenings and components must have one row per particle (" +
                                std::to_string(n) + " positions)");
  if (n == 0) throw std::invalid_argument("no particles");
  if (!std::isfinite(time)) throw std::invalid_argument("the time must be finite");
  io::Snapshot s;
  s.particles.resize(n);
  const double* x = pos.data();
  const double* v = vel.data();
  for (std::size_t i = 0; i < n; ++i) {
    s.particles.pos[i] = {x[3 * i], x[3 * i + 1], x[3 * i + 2]};
    s.particles.vel[i] = {v[3 * i], v[3 * i + 1], v[3 * i + 2]};
    s.particles.mass[i] = mass(i);
    s.particles.softening[i] = softening(i);
    for (double c : {x[3 * i], x[3 * i + 1], x[3 * i + 2], v[3 * i], v[3 * i + 1], v[3 * i + 2], mass(i), softening(i)})
      if (!std::isfinite(c)) throw std::invalid_argument("particle " + std::to_string(i) + ": positions, velocities, masses and softenings must be finite");
    if (!(mass(i) > 0)) throw std::invalid_argument("particle " + std::to_string(i) + ": masses must be positive");
    const int c = components(i);
    if (c > 5) throw std::invalid_argument("particle " + std::to_string(i) + ": component " + std::to_string(c) + " is not a GADGET type 0..5");
    s.components.push_back(static_cast<io::Component>(c));
    s.ids.push_back(i + 1);
  }
  s.time = time;
  s.parameters = parameters;
  return output_json(analysis::analyze_report(s, label, analyze_options(options)));
}

analysis::PopulationOptions population_options(const std::string& text) {
  const json j = json::parse(text);
  analysis::PopulationOptions o;
  auto bad = [](const std::string& what) { throw std::invalid_argument(what); };
  for (const auto& [key, v] : j.items()) {
    if (key == "group_by") o.group_by = v.get<std::string>();
    else if (key == "segment_deg") o.segment_deg = v.get<double>();
    else if (key == "statistics") o.statistics = v.get<std::vector<std::string>>();
    else if (key == "prior") o.prior = v.get<std::string>();
    else if (key == "seed_scatter") o.seeds = v.get<std::string>();
    else if (key == "walkers") o.sampler.walkers = v.get<std::size_t>();
    else if (key == "steps") o.sampler.steps = v.get<std::size_t>();
    else if (key == "seed") o.sampler.seed = v.get<std::uint64_t>();
    else if (key == "samples") o.sampler.max_samples = v.get<std::size_t>();
    else if (key == "grid_cells") o.grid_cells = v.get<std::size_t>();
    else bad("unknown population option '" + key + "'");
  }
  // The CLI's ranges (cmd_population.cpp).
  if (o.prior != "flat" && o.prior != "jeffreys") bad("prior must be flat or jeffreys, not '" + o.prior + "'");
  if (o.seeds != "intrinsic" && o.seeds != "separate") bad("seed_scatter must be intrinsic or separate, not '" + o.seeds + "'");
  if (o.sampler.walkers < 4 || o.sampler.walkers > 100000) bad("walkers must lie in 4..100000");
  if (o.sampler.steps < 100 || o.sampler.steps > 100000000) bad("steps must lie in 100..100000000");
  if (o.sampler.max_samples < 1 || o.sampler.max_samples > 1000000) bad("samples must lie in 1..1000000");
  if (o.grid_cells < 20 || o.grid_cells > 4000) bad("grid_cells must lie in 20..4000");
  return o;
}

analysis::CsvTable table_of(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows,
                            const std::string& source) {
  analysis::CsvTable t;
  t.source = source;
  t.header = header;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    if (rows[r].size() != header.size())
      throw std::invalid_argument(source + " row " + std::to_string(r + 1) + ": " + std::to_string(rows[r].size()) +
                                  " cells for " + std::to_string(header.size()) + " columns");
    t.rows.push_back(rows[r]);
    t.line.push_back(r + 2);  // as the CSV file would number it (header on line 1)
  }
  return t;
}

std::string population_of(const analysis::CsvTable& t, const std::string& options) {
  const auto r = analysis::population_report(t, population_options(options));
  return json{{"records", r.records}, {"points", r.points}}.dump();
}

std::string population_table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows,
                             const std::string& source, const std::string& options) {
  return population_of(table_of(header, rows, source), options);
}

std::string population_file(const std::string& input, const std::string& options) {
  return population_of(analysis::read_csv(analysis::population_results_path(input)), options);
}

// streams: {"file": PATH} | {"table": {"header", "rows", "source"}} | {"streams": [{name, values: {stat: [v, e]}}]};
// populations: {"file": PATH} | {"records": [...], "source": NAME}.
std::string classify(const std::string& streams_text, const std::string& populations_text, const std::string& options_text) {
  const json sj = json::parse(streams_text), pj = json::parse(populations_text), oj = json::parse(options_text);
  std::vector<analysis::Observation> streams;
  if (sj.contains("file")) {
    streams = analysis::read_streams(sj["file"].get<std::string>());
  } else if (sj.contains("table")) {
    const json& t = sj["table"];
    streams = analysis::streams_from_table(table_of(t["header"].get<std::vector<std::string>>(),
                                                    t["rows"].get<std::vector<std::vector<std::string>>>(),
                                                    t["source"].get<std::string>()));
  } else {
    for (const auto& s : sj.at("streams")) {
      analysis::Observation obs{s.at("name").get<std::string>(), {}};
      for (const auto& [stat, m] : s.at("values").items()) {
        const double value = m.at(0).get<double>(), err = m.at(1).get<double>();
        if (!std::isfinite(value) || !std::isfinite(err)) throw std::invalid_argument(stat + ": expected finite numbers");
        if (err < 0) throw std::invalid_argument(stat + ": the uncertainty must be positive");
        obs.values[stat] = {value, err};
      }
      if (obs.values.empty()) throw std::invalid_argument("give at least one of w, sigma_lz, sigma_vlos");
      streams.push_back(std::move(obs));
    }
  }
  const auto pops = pj.contains("file") ? analysis::read_populations(pj["file"].get<std::string>())
                                        : analysis::populations_from_json(pj.at("records"), pj.value("source", "populations"));
  analysis::ClassifyOptions o;
  o.far_p = oj.value("far_p", 1e-3);
  if (!(o.far_p > 0 && o.far_p < 1)) throw std::invalid_argument("far_p must lie in (0, 1)");
  const json prior = oj.value("prior", json::object());
  for (const auto& [kind, w] : prior.items()) {
    const std::string k = kind == "in-situ" ? "in_situ" : kind;
    if (k != "in_situ" && k != "cored" && k != "cuspy" && k != "other")
      throw std::invalid_argument("prior '" + kind + "': the kinds are in_situ, cored, cuspy and other");
    const double v = w.get<double>();
    if (!std::isfinite(v) || v < 0) throw std::invalid_argument("prior '" + kind + "': weight must be a number >= 0");
    o.kind_prior[k] = v;
  }
  json out = json::array();
  for (const auto& obs : streams) out.push_back(analysis::classification_record(obs, pops, analysis::classify(obs, pops, o)));
  return out.dump();
}

std::string collect_suite(const std::string& dir, const std::vector<double>& segment_deg) {
  for (double d : segment_deg)
    if (!(d > 0)) throw std::invalid_argument("segment_deg: segment lengths must be positive");
  if (segment_deg.empty()) throw std::invalid_argument("segment_deg: give at least one segment length");
  const auto c = analysis::collect_suite(dir, segment_deg);
  return json{{"results", c.results}, {"seed_scatter", c.seeds.points}, {"unfinished", c.unfinished},
              {"analyzed", c.analyzed}, {"cached", c.cached}, {"streams", c.streams}}
      .dump();
}

// A run config checked by the C++ schema (config/run_config.h): from YAML text (`name`
// stands for the file in messages, which name the key and the file's line) or a file,
// with -P style overrides; back as the full YAML (every value, defaults included) and
// the flat ("Section:key", value) list.
std::pair<std::string, std::vector<std::pair<std::string, std::string>>> config_result(const config::RunConfig& c) {
  return {c.to_yaml(false), c.flat()};
}
std::pair<std::string, std::vector<std::pair<std::string, std::string>>> config_from_yaml(
    const std::string& text, const std::string& name, const std::vector<std::string>& overrides) {
  return config_result(config::RunConfig::from_yaml(text, name, overrides));
}
std::pair<std::string, std::vector<std::pair<std::string, std::string>>> config_load(
    const std::string& path, const std::vector<std::string>& overrides) {
  return config_result(config::RunConfig::load(path, overrides));
}
std::string config_docs(const std::string& text, const std::string& name) {
  return config::RunConfig::from_yaml(text, name).to_yaml(true);
}

// The host galaxy (potential::make_host_galaxy, as a run builds it).
class HostGalaxy {
 public:
  HostGalaxy(const std::string& model, const std::string& galpot_file) {
    potential::HostGalaxySpec spec;
    spec.model = model;
    spec.galpot_file = galpot_file;
    if (model == "galpot" && galpot_file.empty()) throw std::invalid_argument("a galpot host needs its GalPot file");
    label_ = spec.label();
    pot_ = potential::make_host_galaxy(spec);
    if (!pot_) throw std::invalid_argument("host galaxy '" + model + "' is no potential (an isolated run's)");
  }
  const std::string& label() const { return label_; }

  nb::object potential(Rows3 x) const {
    std::vector<double> phi(x.shape(0));
    for (std::size_t i = 0; i < phi.size(); ++i) phi[i] = pot_->potential(point(x, i));
    return owned<double>(std::move(phi), {x.shape(0)});
  }
  nb::object acceleration(Rows3 x) const {
    std::vector<Vec3> a(x.shape(0));
    for (std::size_t i = 0; i < a.size(); ++i) a[i] = pot_->acceleration(point(x, i));
    return owned<Vec3, double>(std::move(a), {x.shape(0), 3});
  }
  nb::object circular_speed(Column R) const {
    std::vector<double> v(R.shape(0));
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (!(R(i) >= 0) || !std::isfinite(R(i))) throw std::invalid_argument("radii must be finite and >= 0");
      v[i] = pot_->circular_speed(R(i));
    }
    return owned<double>(std::move(v), {R.shape(0)});
  }

 private:
  static Vec3 point(const Rows3& x, std::size_t i) {
    const Vec3 p{x(i, 0), x(i, 1), x(i, 2)};
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw std::invalid_argument("point " + std::to_string(i) + " is not finite");
    return p;
  }
  std::string label_;
  potential::PotentialPtr pot_;
};

}  // namespace

NB_MODULE(_gcstream, m) {
  m.doc() = "The C++ core of the gcstream package (use the gcstream module).";
  m.attr("time_unit_gyr") = units::time_unit_gyr;
  m.def("read_snapshot", &read_snapshot, nb::arg("path"), nb::arg("units"));
  m.def("analyze_path", &analyze_path, nb::arg("options"));
  m.def("analyze_arrays", &analyze_arrays, nb::arg("positions"), nb::arg("velocities"), nb::arg("masses"),
        nb::arg("softenings"), nb::arg("components"), nb::arg("time"), nb::arg("parameters"), nb::arg("label"),
        nb::arg("options"));
  m.def("population_table", &population_table, nb::arg("header"), nb::arg("rows"), nb::arg("source"), nb::arg("options"));
  m.def("population_file", &population_file, nb::arg("input"), nb::arg("options"));
  m.def("classify", &classify, nb::arg("streams"), nb::arg("populations"), nb::arg("options"));
  m.def("collect_suite", &collect_suite, nb::arg("dir"), nb::arg("segment_deg"));
  m.def("config_from_yaml", &config_from_yaml, nb::arg("text"), nb::arg("name"), nb::arg("overrides"));
  m.def("config_load", &config_load, nb::arg("path"), nb::arg("overrides"));
  m.def("config_docs", &config_docs, nb::arg("text"), nb::arg("name"));
  m.attr("quick_demo_yaml") = std::string(config::RunConfig::quick_demo_yaml());
  nb::class_<HostGalaxy>(m, "HostGalaxy")
      .def(nb::init<const std::string&, const std::string&>(), nb::arg("model"), nb::arg("galpot_file"))
      .def_prop_ro("label", &HostGalaxy::label)
      .def("potential", &HostGalaxy::potential, nb::arg("x"))
      .def("acceleration", &HostGalaxy::acceleration, nb::arg("x"))
      .def("circular_speed", &HostGalaxy::circular_speed, nb::arg("R"));
}
