#include <catch2/catch.hpp>

#include <cstdio>
#include <random>

#include "analysis/decomposition.h"
#include "analysis/stream_analysis.h"
#include "synthetic_stream.h"

using namespace gcstream;
using namespace gcstream::analysis;

namespace {

std::vector<double> gaussian_mixture(std::size_t n, double s_narrow, double s_cocoon, double f, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0, 1);
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) x[i] = (i < f * n ? s_cocoon : s_narrow) * g(rng);
  return x;
}

}  // namespace

TEST_CASE("decompose_profile recovers a narrow Gaussian plus a cocoon and calls a Gaussian one component",
          "[analysis][decomposition]") {
  const auto two = decompose_profile(gaussian_mixture(20000, 40, 280, 0.25, 3), {}, {});
  REQUIRE(two.n_components == 2);
  CHECK(two.narrow.width == Approx(40).epsilon(0.03));
  CHECK(two.cocoon.width == Approx(280).epsilon(0.03));
  CHECK(two.cocoon.fraction == Approx(0.25).margin(0.01));
  CHECK(two.delta_bic > 1000);
  const auto one = decompose_profile(gaussian_mixture(20000, 40, 40, 0, 4), {}, {});
  CHECK(one.n_components == 1);
  CHECK(one.delta_bic < 0);
  CHECK(one.narrow.width == Approx(40).epsilon(0.02));
  CHECK(std::isnan(one.cocoon.width));
  CHECK(one.cocoon.fraction == 0);
  // A stack of segments of somewhat different widths is not Gaussian either, and BIC
  // says so with this many stars; the width-ratio guard keeps it one component.
  const auto stack = decompose_profile(gaussian_mixture(40000, 40, 64, 0.5, 5), {}, {});
  CHECK(stack.delta_bic > 10);
  CHECK(stack.n_components == 1);
  CHECK(decompose_profile(gaussian_mixture(100, 40, 280, 0.25, 6), {}, {}).n_components == 0);  // too few stars
}

TEST_CASE("membership-weighted velocity dispersions of the narrow component and the cocoon",
          "[analysis][decomposition]") {
  std::mt19937_64 rng(8);
  std::normal_distribution<double> g(0, 1);
  std::vector<double> x, v;
  for (int i = 0; i < 30000; ++i) {
    const bool cocoon = i < 9000;
    x.push_back((cocoon ? 300 : 40) * g(rng));
    v.push_back((cocoon ? 4.0 : 1.0) * g(rng));
  }
  // All 30000 stars: the narrow component's dispersion is the noisier one, since
  // ~2000 cocoon stars with 16x its variance share its core and are subtracted.
  DecompositionOptions o;
  o.max_stars = 0;
  const auto d = decompose_profile(x, v, v, o);
  REQUIRE(d.n_components == 2);
  CHECK(d.n_used == 30000);
  CHECK(d.narrow.sigma_vlos == Approx(1.0).epsilon(0.05));
  CHECK(d.cocoon.sigma_vlos == Approx(4.0).epsilon(0.05));
  // The plain membership-weighted dispersion would mix in the cocoon's core stars.
  double sw = 0, swv = 0;
  std::vector<double> r(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double za = x[i] / d.narrow.width, zb = x[i] / d.cocoon.width;
    const double a = d.narrow.fraction / d.narrow.width * std::exp(-0.5 * za * za);
    const double b = d.cocoon.fraction / d.cocoon.width * std::exp(-0.5 * zb * zb);
    sw += a / (a + b), swv += a / (a + b) * v[i] * v[i];
  }
  CHECK(std::sqrt(swv / sw) > 1.3);
  // Beyond max_stars the fit uses every k-th star.
  o.max_stars = 10000;
  const auto sub = decompose_profile(x, v, v, o);
  CHECK(sub.n == 30000);
  CHECK(sub.n_used == 10000);
  CHECK(sub.narrow.width == Approx(40).epsilon(0.05));
  CHECK(d.narrow.sigma_lz == d.narrow.sigma_vlos);
}

TEST_CASE("narrow stream plus cocoon: the default statistic gives the total dispersion, the decomposition each part",
          "[analysis][decomposition]") {
  struct Case {
    double narrow_pc, f_cocoon, ratio;
  };
  for (const Case c : {Case{20, 0.10, 10}, Case{40, 0.25, 7}, Case{60, 0.40, 5}}) {
    const std::size_t n = 30000, n_cocoon = static_cast<std::size_t>(c.f_cocoon * n);
    test::ArcSpec narrow;
    narrow.transverse_kpc = c.narrow_pc / 1000, narrow.sigma_v = 1, narrow.n = n - n_cocoon;
    narrow.seed = static_cast<unsigned>(c.narrow_pc);
    test::ArcSpec cocoon = narrow;
    cocoon.transverse_kpc = c.ratio * c.narrow_pc / 1000, cocoon.sigma_v = 4, cocoon.n = n_cocoon;
    cocoon.seed = narrow.seed + 100;
    const auto snap = test::make_arc_stream(cocoon, test::make_arc_stream(narrow));
    const double total = std::sqrt((1 - c.f_cocoon) * c.narrow_pc * c.narrow_pc +
                                   c.f_cocoon * std::pow(c.ratio * c.narrow_pc, 2));
    auto o = test::default_analysis();
    const auto a = analyze_snapshot(snap, o, cpu_linalg());
    REQUIRE(a.enough_stream_stars);
    const auto& st = a.statistics[0];
    CHECK(st.definition == "plain");
    CHECK(a.wraps.n_other == 0);  // the cocoon is not taken for another wrap
    o.statistics.clip_sigma = 4;
    const auto clipped = analyze_snapshot(snap, o, cpu_linalg()).statistics[0];
    CHECK(clipped.definition == "clipped 4 sigma");
    const auto& d = st.stacked;
    std::printf("narrow %2.0f pc + cocoon %3.0f pc (f %.2f): total %6.1f pc; plain w = %6.1f (%+.1f%%), clipped w = %6.1f "
                "(%+.1f%%); decomposition %5.1f pc (%+.1f%%) + %6.1f pc (%+.1f%%), f = %.3f, sigma_vlos %.2f / %.2f, "
                "dBIC %.0f\n",
                c.narrow_pc, c.ratio * c.narrow_pc, c.f_cocoon, total, st.w_pc.value, 100 * (st.w_pc.value / total - 1),
                clipped.w_pc.value, 100 * (clipped.w_pc.value / total - 1), d.narrow.width,
                100 * (d.narrow.width / c.narrow_pc - 1), d.cocoon.width,
                100 * (d.cocoon.width / (c.ratio * c.narrow_pc) - 1), d.cocoon.fraction, d.narrow.sigma_vlos,
                d.cocoon.sigma_vlos, d.delta_bic);
    CHECK(st.w_pc.value == Approx(total).epsilon(0.05));
    CHECK(clipped.w_pc.value < st.w_pc.value);
    REQUIRE(d.n_components == 2);
    CHECK(d.narrow.width == Approx(c.narrow_pc).epsilon(0.10));
    CHECK(d.cocoon.width == Approx(c.ratio * c.narrow_pc).epsilon(0.10));
    CHECK(d.cocoon.fraction == Approx(c.f_cocoon).margin(0.05));
    CHECK(d.narrow.sigma_vlos == Approx(1.0).epsilon(0.15));
    CHECK(d.cocoon.sigma_vlos == Approx(4.0).epsilon(0.15));
    // Each segment's own fit says the same, with fewer stars.
    CHECK(st.n_segments_fitted == st.segments.size());
    CHECK(st.n_segments_two_components >= st.segments.size() - 1);
  }
}

TEST_CASE("a single-Gaussian stream (in-situ like) and a broad DM-like stream are one component",
          "[analysis][decomposition]") {
  for (double s : {0.05, 1.0}) {
    test::ArcSpec arc;
    arc.transverse_kpc = s, arc.sigma_v = 1, arc.n = 20000, arc.seed = static_cast<unsigned>(70 + 100 * s);
    const auto a = analyze_snapshot(test::make_arc_stream(arc), test::default_analysis(), cpu_linalg());
    REQUIRE(a.enough_stream_stars);
    const auto& d = a.statistics[0].stacked;
    INFO("s = " << s * 1000 << " pc: Delta BIC " << d.delta_bic << ", two-Gaussian fit " << d.fit_narrow_width
                << " + " << d.fit_cocoon_width << " pc, f " << d.fit_cocoon_fraction);
    CHECK(d.n_components == 1);
    CHECK(d.narrow.width == Approx(s * 1000).epsilon(0.03));
    CHECK(d.cocoon.fraction == 0);
    CHECK(a.statistics[0].n_segments_fitted == a.statistics[0].segments.size());
    CHECK(a.statistics[0].n_segments_two_components == 0);
  }
}
