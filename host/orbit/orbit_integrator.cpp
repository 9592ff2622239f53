#include "orbit/orbit_integrator.h"

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <stdexcept>
#include <string>

namespace gcstream::orbit {
namespace {

using State = std::array<double, 6>;  // x, y, z, vx, vy, vz

// DOP853 tableau (Hairer's dop853.f, as in SciPy): 12 stages, 8th-order solution,
// 5th- and 3rd-order embedded error estimates.
constexpr int kStages = 12;
constexpr double A[kStages][kStages] = {
    {},
    {5.26001519587677318785587544488e-2},
    {1.97250569845378994544595329183e-2, 5.91751709536136983633785987549e-2},
    {2.95875854768068491816892993775e-2, 0, 8.87627564304205475450678981324e-2},
    {2.41365134159266685502369798665e-1, 0, -8.84549479328286085344864962717e-1,
     9.24834003261792003115737966543e-1},
    {3.7037037037037037037037037037e-2, 0, 0, 1.70828608729473871279604482173e-1,
     1.25467687566822425016691814123e-1},
    {3.7109375e-2, 0, 0, 1.70252211019544039314978060272e-1, 6.02165389804559606850219397283e-2,
     -1.7578125e-2},
    {3.70920001185047927108779319836e-2, 0, 0, 1.70383925712239993810214054705e-1,
     1.07262030446373284651809199168e-1, -1.53194377486244017527936158236e-2,
     8.27378916381402288758473766002e-3},
    {6.24110958716075717114429577812e-1, 0, 0, -3.36089262944694129406857109825,
     -8.68219346841726006818189891453e-1, 2.75920996994467083049415600797e1,
     2.01540675504778934086186788979e1, -4.34898841810699588477366255144e1},
    {4.77662536438264365890433908527e-1, 0, 0, -2.48811461997166764192642586468,
     -5.90290826836842996371446475743e-1, 2.12300514481811942347288949897e1,
     1.52792336328824235832596922938e1, -3.32882109689848629194453265587e1,
     -2.03312017085086261358222928593e-2},
    {-9.3714243008598732571704021658e-1, 0, 0, 5.18637242884406370830023853209,
     1.09143734899672957818500254654, -8.14978701074692612513997267357,
     -1.85200656599969598641566180701e1, 2.27394870993505042818970056734e1,
     2.49360555267965238987089396762, -3.0467644718982195003823669022},
    {2.27331014751653820792359768449, 0, 0, -1.05344954667372501984066689879e1,
     -2.00087205822486249909675718444, -1.79589318631187989172765950534e1,
     2.79488845294199600508499808837e1, -2.85899827713502369474065508674,
     -8.87285693353062954433549289258, 1.23605671757943030647266201528e1,
     6.43392746015763530355970484046e-1},
};
constexpr double B[kStages] = {
    5.42937341165687622380535766363e-2, 0, 0, 0, 0, 4.45031289275240888144113950566,
    1.89151789931450038304281599044, -5.8012039600105847814672114227,
    3.1116436695781989440891606237e-1, -1.52160949662516078556178806805e-1,
    2.01365400804030348374776537501e-1, 4.47106157277725905176885569043e-2};
constexpr double E5[kStages] = {
    0.1312004499419488073250102996e-1, 0, 0, 0, 0, -0.1225156446376204440720569753e1,
    -0.4957589496572501915214079952, 0.1664377182454986536961530415e1,
    -0.3503288487499736816886487290, 0.3341791187130174790297318841,
    0.8192320648511571246570742613e-1, -0.2235530786388629525884427845e-1};
// The 3rd-order estimate: B minus the weights bhh1, bhh2, bhh3 of stages 1, 9, 12.
constexpr double E3[kStages] = {B[0] - 0.244094488188976377952755905512, 0, 0, 0, 0, B[5], B[6], B[7],
                                B[8] - 0.733846688281611857341361741547, B[9], B[10],
                                B[11] - 0.220588235294117647058823529412e-1};

// Step-size control as in SciPy's DOP853: err^(-1/8), bounded growth and shrinkage.
constexpr double kSafety = 0.9, kMinFactor = 0.2, kMaxFactor = 10.0;

State to_state(const PhaseSpace& w) { return {w.x.x, w.x.y, w.x.z, w.v.x, w.v.y, w.v.z}; }
PhaseSpace to_phase(const State& y) { return {{y[0], y[1], y[2]}, {y[3], y[4], y[5]}}; }
double norm3(const State& y, int o) { return std::sqrt(y[o] * y[o] + y[o + 1] * y[o + 1] + y[o + 2] * y[o + 2]); }

class Dop853 {
 public:
  Dop853(const potential::Potential& pot, const OrbitOptions& opts) : pot_(pot), opts_(opts) {
    if (!(opts.rtol > 0) || !std::isfinite(opts.rtol)) throw std::invalid_argument("orbit: rtol must be finite and > 0");
    if (!(opts.atol >= 0) || !std::isfinite(opts.atol)) throw std::invalid_argument("orbit: atol must be finite and >= 0");
    if (!(opts.max_step > 0)) throw std::invalid_argument("orbit: max_step must be > 0");
    if (opts.max_steps == 0) throw std::invalid_argument("orbit: max_steps must be > 0");
  }

  // Advances y by `duration`; h is the step-size hint in and out (0: choose one).
  // Returns the time reached (duration unless the monitor stopped early).
  double run(State& y, double duration, double& h, const StepMonitor& monitor) {
    for (double c : y)
      if (!std::isfinite(c)) throw std::invalid_argument("orbit: non-finite start state");
    if (!std::isfinite(duration)) throw std::invalid_argument("orbit: non-finite duration");
    if (duration == 0) return 0;
    const double dir = duration > 0 ? 1.0 : -1.0, span = std::abs(duration);
    State f = deriv(y);
    if (!(h > 0)) h = initial_step(y, f, dir);
    double t = 0;  // |time| done so far
    bool rejected = false;
    std::size_t attempts = 0;
    while (t < span) {
      double hs = std::min(h, opts_.max_step);
      const bool last = hs >= span - t;
      if (last) hs = span - t;
      if (t + hs == t) throw std::runtime_error("orbit: step size underflow at t = " + std::to_string(dir * t));
      if (++attempts > opts_.max_steps)
        throw std::runtime_error("orbit: more than " + std::to_string(opts_.max_steps) + " steps");
      State y_new, f_new;
      const double err = step(y, f, dir * hs, y_new, f_new);
      if (err <= 1) {
        double factor = err == 0 ? kMaxFactor : std::min(kMaxFactor, kSafety * std::pow(err, -1.0 / 8));
        if (rejected) factor = std::min(1.0, factor);
        // A step clipped to the end time says little about the step size the orbit allows.
        h = last ? std::max(h, hs * factor) : hs * factor;
        t = last ? span : t + hs;
        y = y_new;
        f = f_new;
        rejected = false;
        if (monitor && !monitor(dir * t, to_phase(y))) return dir * t;
      } else {
        // NaN (e.g. a stage landed on a singularity) counts as a failed step.
        const double factor = std::isfinite(err) ? std::max(kMinFactor, kSafety * std::pow(err, -1.0 / 8)) : kMinFactor;
        h = hs * factor;
        rejected = true;
      }
    }
    return duration;
  }

 private:
  State deriv(const State& y) const {
    Vec3 a;
    pot_.eval({y[0], y[1], y[2]}, &a);
    return {y[3], y[4], y[5], a.x, a.y, a.z};
  }

  // Error scales of the position and velocity blocks (DBL_MIN keeps 0/0 out).
  void scales(const State& y0, const State& y1, double& sx, double& sv) const {
    sx = std::max(DBL_MIN, opts_.atol + opts_.rtol * std::max(norm3(y0, 0), norm3(y1, 0)));
    sv = std::max(DBL_MIN, opts_.atol + opts_.rtol * std::max(norm3(y0, 3), norm3(y1, 3)));
  }
  static double rms2(const State& e, double sx, double sv) {  // sum of squared scaled components
    double s = 0;
    for (int i = 0; i < 6; ++i) s += (e[i] / (i < 3 ? sx : sv)) * (e[i] / (i < 3 ? sx : sv));
    return s;
  }

  // One DOP853 step of signed size h from y (f = f(y)); returns the scaled error norm.
  double step(const State& y, const State& f, double h, State& y_new, State& f_new) const {
    std::array<State, kStages> k;
    k[0] = f;
    for (int i = 1; i < kStages; ++i) {
      State yi = y;
      for (int j = 0; j < i; ++j)
        if (A[i][j] != 0)
          for (int c = 0; c < 6; ++c) yi[c] += h * A[i][j] * k[j][c];
      k[i] = deriv(yi);
    }
    State e5{}, e3{};
    y_new = y;
    for (int j = 0; j < kStages; ++j)
      for (int c = 0; c < 6; ++c) {
        y_new[c] += h * B[j] * k[j][c];
        e5[c] += E5[j] * k[j][c];
        e3[c] += E3[j] * k[j][c];
      }
    f_new = deriv(y_new);
    double sx, sv;
    scales(y, y_new, sx, sv);
    const double err5 = rms2(e5, sx, sv), err3 = rms2(e3, sx, sv);
    if (err5 == 0 && err3 == 0) return 0;
    // Hairer's blend of the 5th- and 3rd-order estimates, RMS over the 6 components.
    return std::abs(h) * err5 / std::sqrt((err5 + 0.01 * err3) * 6);
  }

  // Hairer's starting-step heuristic (II.4), for an 8th-order method.
  double initial_step(const State& y, const State& f, double dir) const {
    double sx, sv;
    scales(y, y, sx, sv);
    const double d0 = std::sqrt(rms2(y, sx, sv) / 6), d1 = std::sqrt(rms2(f, sx, sv) / 6);
    const double h0 = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
    State y1 = y;
    for (int c = 0; c < 6; ++c) y1[c] += dir * h0 * f[c];
    const State f1 = deriv(y1);
    State df;
    for (int c = 0; c < 6; ++c) df[c] = f1[c] - f[c];
    const double d2 = std::sqrt(rms2(df, sx, sv) / 6) / h0;
    const double h1 = (d1 <= 1e-15 && d2 <= 1e-15) ? std::max(1e-6, h0 * 1e-3)
                                                   : std::pow(0.01 / std::max(d1, d2), 1.0 / 8);
    return std::min(100 * h0, h1);
  }

  const potential::Potential& pot_;
  OrbitOptions opts_;
};

}  // namespace

PhaseSpace integrate_until(const potential::Potential& pot, const PhaseSpace& start, double duration,
                           const StepMonitor& monitor, const OrbitOptions& opts, double* t_stop) {
  Dop853 integrator(pot, opts);
  State y = to_state(start);
  double h = 0;
  if (monitor && !monitor(0.0, start)) {
    if (t_stop) *t_stop = 0;
    return start;
  }
  const double t = integrator.run(y, duration, h, monitor);
  if (t_stop) *t_stop = t;
  return to_phase(y);
}

PhaseSpace integrate(const potential::Potential& pot, const PhaseSpace& start, double duration,
                     const OrbitOptions& opts, const Observer& observer) {
  StepMonitor monitor;
  if (observer) monitor = [&observer](double t, const PhaseSpace& w) { observer(t, w); return true; };
  return integrate_until(pot, start, duration, monitor, opts);
}

std::vector<OrbitSample> sample_orbit(const potential::Potential& pot, const PhaseSpace& start, double duration,
                                      std::size_t n, const OrbitOptions& opts) {
  if (n == 0) throw std::invalid_argument("sample_orbit: need at least one sample");
  Dop853 integrator(pot, opts);
  std::vector<OrbitSample> out{{0.0, start}};
  out.reserve(n);
  State y = to_state(start);
  double h = 0;
  for (std::size_t k = 1; k < n; ++k) {
    // Times from k, not by accumulation, so the last one is exactly `duration`.
    const double t = duration * static_cast<double>(k) / static_cast<double>(n - 1);
    integrator.run(y, t - out.back().t, h, {});
    out.push_back({t, to_phase(y)});
  }
  return out;
}

double energy(const potential::Potential& pot, const PhaseSpace& w) {
  return 0.5 * dot(w.v, w.v) + pot.potential(w.x);
}

}  // namespace gcstream::orbit
