#include "skyleaf/sky/hemisphere_integral.h"

#include <algorithm>
#include <array>
#include <vector>

namespace skyleaf {
namespace {

// 8-point Gauss–Legendre on [-1, 1].
constexpr std::array<double, 8> kX = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
                                      -0.1834346424956498, 0.1834346424956498,  0.5255324099163290,
                                      0.7966664774136267,  0.9602898564975363};
constexpr std::array<double, 8> kW = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
                                      0.3626837833783620, 0.3626837833783620, 0.3137066458778873,
                                      0.2223810344533745, 0.1012285362903763};

// Breakpoints of [lo, hi] graded by halving toward `focus` (which may be an end or
// inside), `levels` panels on each side, plus a few uniform ones away from it.
std::vector<double> graded_breaks(double lo, double hi, double focus, int levels, int uniform) {
  std::vector<double> b;
  auto side = [&](double from, double to) {  // from = the focus; `to` on either side
    const double len = to - from;
    if (len == 0.0) return;
    std::vector<double> pts;
    for (int i = 0; i < uniform; ++i) pts.push_back(from + len * (1.0 - double(i) / uniform));
    double d = len / uniform;
    for (int i = 0; i < levels; ++i) {
      pts.push_back(from + d);
      d *= 0.5;
    }
    pts.push_back(from);
    for (double p : pts) b.push_back(p);
  };
  side(focus, hi);
  side(focus, lo);
  std::sort(b.begin(), b.end());
  b.erase(std::unique(b.begin(), b.end()), b.end());
  return b;
}

// The nodes and weights of composite Gauss–Legendre on the panels between `breaks`.
void gauss_nodes(const std::vector<double>& breaks, std::vector<double>& x, std::vector<double>& w) {
  for (std::size_t i = 0; i + 1 < breaks.size(); ++i) {
    const double a = breaks[i], b = breaks[i + 1];
    const double half = 0.5 * (b - a), mid = 0.5 * (a + b);
    for (std::size_t k = 0; k < kX.size(); ++k) {
      x.push_back(mid + half * kX[k]);
      w.push_back(half * kW[k]);
    }
  }
}

}  // namespace

double horizontal_integral(const std::function<double(const Vec3&)>& radiance, const Vec3& sun,
                           int order) {
  const int levels = 14 * order, uniform = 4 * order;
  const double sun_theta = std::clamp(safe_acos(sun.z), 0.0, kHalfPi);
  const double sun_az = azimuth_of(sun);
  // θ rather than cos θ: ω(θ, φ) is smooth in θ at the zenith, where cos θ has a
  // square-root singularity; the only cusp left is the indicatrix at the sun.
  std::vector<double> theta_breaks = graded_breaks(0.0, kHalfPi, sun_theta, levels, uniform);
  // The gradation 1 + a·exp(b / cos θ) is flat but not analytic at the horizon.
  if (sun_theta < kHalfPi) {
    const std::vector<double> horizon = graded_breaks(sun_theta, kHalfPi, kHalfPi, levels, uniform);
    theta_breaks.insert(theta_breaks.end(), horizon.begin(), horizon.end());
    std::sort(theta_breaks.begin(), theta_breaks.end());
    theta_breaks.erase(std::unique(theta_breaks.begin(), theta_breaks.end()), theta_breaks.end());
  }
  // φ' = φ − φ_sun over [0, π], doubled by the symmetry about the sun's vertical plane.
  const std::vector<double> phi_breaks = graded_breaks(0.0, kPi, 0.0, levels, uniform);
  std::vector<double> theta, theta_w, phi, phi_w;
  gauss_nodes(theta_breaks, theta, theta_w);
  gauss_nodes(phi_breaks, phi, phi_w);
  // The azimuth nodes are the same on every ring: their trigonometry is done once.
  std::vector<double> sin_az(phi.size()), cos_az(phi.size());
  for (std::size_t j = 0; j < phi.size(); ++j) {
    sin_az[j] = std::sin(sun_az + phi[j]);
    cos_az[j] = std::cos(sun_az + phi[j]);
  }
  double total = 0.0;
  for (std::size_t i = 0; i < theta.size(); ++i) {
    const double s = std::sin(theta[i]), c = std::cos(theta[i]);
    double ring = 0.0;
    for (std::size_t j = 0; j < phi.size(); ++j) ring += phi_w[j] * radiance(Vec3{s * sin_az[j], s * cos_az[j], c});
    total += theta_w[i] * s * c * ring;
  }
  return 2.0 * total;
}

}  // namespace skyleaf
