#include "analysis/statistics.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <numeric>
#include <stdexcept>

#include "analysis/stream_frame.h"

namespace gcstream::analysis {
namespace {

Estimate mean_and_spread(const std::vector<double>& v) {
  Estimate e;
  if (v.empty()) return e;
  const double mean = std::accumulate(v.begin(), v.end(), 0.0) / v.size();
  double ss = 0;
  for (double x : v) ss += (x - mean) * (x - mean);
  e.value = mean;
  e.err = v.size() > 1 ? std::sqrt(ss / (v.size() - 1)) : 0.0;
  return e;
}

std::string label(double length, const char* unit) {
  char s[32];
  std::snprintf(s, sizeof s, "%g %s", length, unit);
  return s;
}

// The residuals of one segment about its lines, kept for the stacked decomposition.
struct Residuals {
  std::vector<double> offset_pc, lz, vlos;
};

SegmentStatistics measure(const StreamSample& s, const std::vector<std::size_t>& members, double lo, double hi,
                          const StatisticsOptions& o, Residuals& stack) {
  std::vector<double> t, dphi2, lz, vlos;
  double distance = 0;
  for (std::size_t i : members) {
    t.push_back(s.phi1_deg[i]);
    dphi2.push_back(s.dphi2_deg[i] / deg_per_rad);
    lz.push_back(s.lz[i]);
    vlos.push_back(s.vlos[i]);
    distance += s.distance_kpc[i];
  }
  SegmentStatistics seg;
  seg.phi1_lo = lo, seg.phi1_hi = hi, seg.n = members.size();
  seg.distance_kpc = distance / members.size();
  const double pc_per_rad = seg.distance_kpc * 1000.0;
  seg.w_pc = detrended_dispersion(t, dphi2, o.clip_sigma) * pc_per_rad;
  seg.sigma_lz = detrended_dispersion(t, lz, o.clip_sigma);
  seg.sigma_vlos = detrended_dispersion(t, vlos, o.clip_sigma);
  Residuals r{line_residuals(t, dphi2), line_residuals(t, lz), line_residuals(t, vlos)};
  for (auto& x : r.offset_pc) x *= pc_per_rad;
  DecompositionOptions per_segment = o.decomposition;
  per_segment.max_stars = o.segment_profile_max_stars;
  seg.profile = decompose_profile(r.offset_pc, r.lz, r.vlos, per_segment);
  if (std::isfinite(seg.w_pc) && std::isfinite(seg.sigma_lz) && std::isfinite(seg.sigma_vlos)) {
    stack.offset_pc.insert(stack.offset_pc.end(), r.offset_pc.begin(), r.offset_pc.end());
    stack.lz.insert(stack.lz.end(), r.lz.begin(), r.lz.end());
    stack.vlos.insert(stack.vlos.end(), r.vlos.begin(), r.vlos.end());
  }
  return seg;
}

StreamStatistics summarise(StreamStatistics st, const Residuals& stack, const StatisticsOptions& o) {
  std::vector<double> w, lz, v;
  for (const auto& seg : st.segments)
    if (std::isfinite(seg.w_pc) && std::isfinite(seg.sigma_lz) && std::isfinite(seg.sigma_vlos))
      w.push_back(seg.w_pc), lz.push_back(seg.sigma_lz), v.push_back(seg.sigma_vlos);
  if (w.size() >= std::max<std::size_t>(o.min_segments, 1)) {
    st.w_pc = mean_and_spread(w);
    st.sigma_lz = mean_and_spread(lz);
    st.sigma_vlos = mean_and_spread(v);
    st.stacked = decompose_profile(stack.offset_pc, stack.lz, stack.vlos, o.decomposition);
  }
  for (const auto& seg : st.segments) {
    st.n_segments_fitted += seg.profile.valid();
    st.n_segments_two_components += seg.profile.n_components == 2;
  }
  return st;
}

// Segments of `length` in coordinate u (phi1 in deg, or path length in kpc), edges at
// multiples of the length from u = 0 (the remnant), so segments do not shift with
// the extent of the tails.
StreamStatistics fixed_length_segments(const StreamSample& s, const std::vector<double>& u, double length,
                                       bool along, const StatisticsOptions& o) {
  StreamStatistics st;
  st.definition = statistic_definition(o.clip_sigma);
  (along ? st.segment_kpc : st.segment_deg) = length;
  st.segmentation = label(length, along ? "kpc" : "deg");
  std::map<long, std::vector<std::size_t>> bins;
  for (std::size_t i = 0; i < s.size(); ++i) bins[static_cast<long>(std::floor(u[i] / length))].push_back(i);
  Residuals stack;
  for (auto& [k, members] : bins) {
    if (members.size() < o.min_stars_per_segment) continue;
    std::sort(members.begin(), members.end(), [&](std::size_t a, std::size_t b) { return s.phi1_deg[a] < s.phi1_deg[b]; });
    if (!along) {
      st.segments.push_back(measure(s, members, k * length, (k + 1) * length, o, stack));
      continue;
    }
    st.segments.push_back(measure(s, members, s.phi1_deg[members.front()], s.phi1_deg[members.back()], o, stack));
    st.segments.back().along_lo_kpc = k * length, st.segments.back().along_hi_kpc = (k + 1) * length;
  }
  return summarise(std::move(st), stack, o);
}

}  // namespace

std::string statistic_definition(double clip_sigma) {
  return clip_sigma > 0 ? label(clip_sigma, "sigma").insert(0, "clipped ") : "plain";
}

std::vector<std::string> segmentation_labels(const StatisticsOptions& o) {
  if (o.stars_per_segment > 0) return {std::to_string(o.stars_per_segment) + " stars"};
  std::vector<std::string> out;
  if (!o.segment_kpc.empty())
    for (double l : o.segment_kpc) out.push_back(label(l, "kpc"));
  else
    for (double l : o.segment_deg) out.push_back(label(l, "deg"));
  return out;
}

std::vector<double> line_residuals(const std::vector<double>& t, const std::vector<double>& q) {
  const std::size_t n = t.size();
  if (n < 2) return q;
  const double tm = std::accumulate(t.begin(), t.end(), 0.0) / n, qm = std::accumulate(q.begin(), q.end(), 0.0) / n;
  double stt = 0, stq = 0;
  for (std::size_t i = 0; i < n; ++i) stt += (t[i] - tm) * (t[i] - tm), stq += (t[i] - tm) * (q[i] - qm);
  const double slope = stt > 0 ? stq / stt : 0.0;
  std::vector<double> r(n);
  for (std::size_t i = 0; i < n; ++i) r[i] = q[i] - qm - slope * (t[i] - tm);
  return r;
}

double detrended_dispersion(const std::vector<double>& t, const std::vector<double>& q, double clip) {
  const std::size_t n = t.size();
  if (n < 3) return std::numeric_limits<double>::quiet_NaN();
  std::vector<char> keep(n, 1);
  double sigma = std::numeric_limits<double>::quiet_NaN();
  for (int iteration = 0; iteration < 20; ++iteration) {
    double st = 0, sq = 0, m = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (keep[i]) st += t[i], sq += q[i], ++m;
    if (m < 3) break;
    const double tm = st / m, qm = sq / m;
    double stt = 0, stq = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (keep[i]) stt += (t[i] - tm) * (t[i] - tm), stq += (t[i] - tm) * (q[i] - qm);
    const double slope = stt > 0 ? stq / stt : 0.0;
    double ss = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (keep[i]) {
        const double r = q[i] - qm - slope * (t[i] - tm);
        ss += r * r;
      }
    sigma = std::sqrt(ss / (m - 2));
    if (!(clip > 0) || sigma == 0) break;
    std::size_t changed = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const char now = std::fabs(q[i] - qm - slope * (t[i] - tm)) <= clip * sigma;
      changed += now != keep[i];
      keep[i] = now;
    }
    if (changed == 0) break;
  }
  return sigma;
}

std::vector<StreamStatistics> stream_statistics(const StreamSample& s, const StatisticsOptions& o) {
  std::vector<StreamStatistics> out;
  if (o.stars_per_segment > 0) {
    std::vector<std::size_t> order(s.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return s.phi1_deg[a] < s.phi1_deg[b]; });
    StreamStatistics st;
    st.definition = statistic_definition(o.clip_sigma);
    st.stars_per_segment = o.stars_per_segment;
    st.segmentation = segmentation_labels(o).front();
    Residuals stack;
    for (std::size_t start = 0; start < order.size(); start += o.stars_per_segment) {
      std::size_t end = std::min(order.size(), start + o.stars_per_segment);
      if (order.size() - end < o.stars_per_segment / 2) end = order.size();  // fold a short tail into the last one
      const std::vector<std::size_t> members(order.begin() + start, order.begin() + end);
      if (members.size() >= o.min_stars_per_segment)
        st.segments.push_back(measure(s, members, s.phi1_deg[members.front()], s.phi1_deg[members.back()], o, stack));
      if (end == order.size()) break;
    }
    out.push_back(summarise(std::move(st), stack, o));
    return out;
  }
  if (!o.segment_kpc.empty()) {
    if (s.along_kpc.size() != s.size())
      throw std::invalid_argument("stream_statistics: segment_kpc needs the stars' path length along the stream");
    for (double length : o.segment_kpc) out.push_back(fixed_length_segments(s, s.along_kpc, length, true, o));
    return out;
  }
  for (double length : o.segment_deg) out.push_back(fixed_length_segments(s, s.phi1_deg, length, false, o));
  return out;
}

}  // namespace gcstream::analysis
