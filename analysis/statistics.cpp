#include "analysis/statistics.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <numeric>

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

SegmentStatistics measure(const StreamSample& s, const std::vector<std::size_t>& members, double lo, double hi,
                          double clip) {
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
  seg.w_pc = detrended_dispersion(t, dphi2, clip) * seg.distance_kpc * 1000.0;
  seg.sigma_lz = detrended_dispersion(t, lz, clip);
  seg.sigma_vlos = detrended_dispersion(t, vlos, clip);
  return seg;
}

StreamStatistics summarise(StreamStatistics st, std::size_t min_segments) {
  std::vector<double> w, lz, v;
  for (const auto& seg : st.segments)
    if (std::isfinite(seg.w_pc) && std::isfinite(seg.sigma_lz) && std::isfinite(seg.sigma_vlos))
      w.push_back(seg.w_pc), lz.push_back(seg.sigma_lz), v.push_back(seg.sigma_vlos);
  if (w.size() >= std::max<std::size_t>(min_segments, 1)) {
    st.w_pc = mean_and_spread(w);
    st.sigma_lz = mean_and_spread(lz);
    st.sigma_vlos = mean_and_spread(v);
  }
  return st;
}

}  // namespace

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
  std::vector<std::size_t> order(s.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return s.phi1_deg[a] < s.phi1_deg[b]; });
  if (o.stars_per_segment > 0) {
    StreamStatistics st;
    st.stars_per_segment = o.stars_per_segment;
    st.segmentation = std::to_string(o.stars_per_segment) + " stars";
    for (std::size_t start = 0; start < order.size(); start += o.stars_per_segment) {
      std::size_t end = std::min(order.size(), start + o.stars_per_segment);
      if (order.size() - end < o.stars_per_segment / 2) end = order.size();  // fold a short tail into the last one
      const std::vector<std::size_t> members(order.begin() + start, order.begin() + end);
      if (members.size() >= o.min_stars_per_segment)
        st.segments.push_back(measure(s, members, s.phi1_deg[members.front()], s.phi1_deg[members.back()], o.clip_sigma));
      if (end == order.size()) break;
    }
    out.push_back(summarise(std::move(st), o.min_segments));
    return out;
  }
  for (double length : o.segment_deg) {
    StreamStatistics st;
    st.segment_deg = length;
    char label[32];
    std::snprintf(label, sizeof label, "%g deg", length);
    st.segmentation = label;
    // Edges at multiples of the length from phi1 = 0 (the remnant), so segments do not
    // shift with the extent of the tails.
    std::map<long, std::vector<std::size_t>> bins;
    for (std::size_t i : order) bins[static_cast<long>(std::floor(s.phi1_deg[i] / length))].push_back(i);
    for (const auto& [k, members] : bins)
      if (members.size() >= o.min_stars_per_segment)
        st.segments.push_back(measure(s, members, k * length, (k + 1) * length, o.clip_sigma));
    out.push_back(summarise(std::move(st), o.min_segments));
  }
  return out;
}

}  // namespace gcstream::analysis
