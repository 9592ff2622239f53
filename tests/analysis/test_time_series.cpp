#include <catch2/catch.hpp>

#include "analysis/time_series.h"

using namespace gcstream::analysis;

TEST_CASE("time series: a linear fit with the change in per cent per Gyr", "[analysis]") {
  const std::vector<double> t{1, 2, 3, 4, 5};
  std::vector<StreamStatistics> s(5);
  for (int k = 0; k < 5; ++k) {
    s[k].segmentation = "5 deg";
    s[k].w_pc = {100.0 + 5.0 * (t[k] - 3), 3};  // 5 pc/Gyr about a mean of 100 pc: 5% per Gyr
    s[k].sigma_lz = {10, 1};
    s[k].sigma_vlos = {1.0 - 0.02 * (t[k] - 3), 0.1};
  }
  s[0].w_pc = {};  // a snapshot without a stream yet is listed but not fitted
  const auto ts = time_series(t, s);
  CHECK(ts.w_fit.n == 4);
  CHECK(ts.w_fit.slope == Approx(5));
  CHECK(ts.w_fit.percent_per_gyr == Approx(100.0 * 5 / 102.5));
  CHECK(ts.sigma_lz_fit.percent_per_gyr == Approx(0).margin(1e-12));
  CHECK(ts.sigma_vlos_fit.percent_per_gyr == Approx(-2.0 / 0.99).epsilon(1e-9));
  CHECK(time_series(t, s, 3.5).w_fit.n == 2);
}
