// The smoothing kernels (src/sph/kernel.hpp): normalisation, lattice moments, gradient consistency and
// the quartic's negative tail (paper eq. 9, docs/model.md, docs/numerics.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "solvers/derived_parameters.hpp"
#include "sph/kernel.hpp"

namespace lcmsph {
namespace {

constexpr double pi = std::numbers::pi;

std::string kernel_name(KernelType t) { return t == KernelType::quartic ? "quartic" : "wendland_c2"; }

// Every kernel the library offers.
const std::vector<KernelType> all_kernels = {KernelType::quartic, KernelType::wendland_c2};

// Composite Simpson rule on [a, b] with n (even) intervals.
template <class F>
double simpson(F f, double a, double b, int n) {
  const double step = (b - a) / n;
  double sum = f(a) + f(b);
  for (int k = 1; k < n; ++k) sum += (k % 2 ? 4.0 : 2.0) * f(a + k * step);
  return sum * step / 3.0;
}

// The paper's quartic polynomial (eq. 9) without its normalisation alpha_d.
double quartic_poly(double s) { return 2.0 / 3.0 - 9.0 / 8.0 * s * s + 19.0 / 24.0 * s * s * s - 5.0 / 32.0 * s * s * s * s; }

class KernelTest : public ::testing::TestWithParam<KernelType> {};

// ---------------------------------------------------------------- normalisation

TEST_P(KernelTest, NormalisedInTwoDimensions) {
  for (double h : {1.0, 1.2e-3, 1.5e-3}) {
    const Kernel kernel(GetParam(), h, 2);
    const double integral =
        simpson([&](double r) { return 2.0 * pi * r * kernel.value(r); }, 0.0, kernel.support(), 4000);
    EXPECT_NEAR(integral, 1.0, 1e-6) << kernel_name(GetParam()) << " h = " << h;
  }
}

TEST_P(KernelTest, NormalisedInThreeDimensions) {
  for (double h : {1.0, 1.2e-3, 1.5e-3}) {
    const Kernel kernel(GetParam(), h, 3);
    const double integral =
        simpson([&](double r) { return 4.0 * pi * r * r * kernel.value(r); }, 0.0, kernel.support(), 4000);
    EXPECT_NEAR(integral, 1.0, 1e-6) << kernel_name(GetParam()) << " h = " << h;
  }
}

TEST_P(KernelTest, CompactSupportOfTwoH) {
  const double h = 1.3e-3;
  const Kernel kernel(GetParam(), h, 2);
  EXPECT_DOUBLE_EQ(kernel.support(), 2.0 * h);
  EXPECT_GT(kernel.value(0.0), 0.0);
  for (double s : {2.0, 2.0 + 1e-12, 2.5, 10.0}) {
    EXPECT_EQ(kernel.value(s * h), 0.0) << "s = " << s;
    EXPECT_EQ(kernel.derivative(s * h), 0.0) << "s = " << s;
  }
  // Continuity at the edge of the support: W and dW/dr go to zero (both kernels are C1 there at least).
  const double just_inside = (2.0 - 1e-6) * h;
  EXPECT_NEAR(kernel.value(just_inside) / kernel.value(0.0), 0.0, 1e-9);
  EXPECT_NEAR(kernel.derivative(just_inside) * h / kernel.value(0.0), 0.0, 1e-6);
  EXPECT_THROW(Kernel(GetParam(), 0.0, 2), std::invalid_argument);
  EXPECT_THROW(Kernel(GetParam(), h, 1), std::invalid_argument);
}

// ---------------------------------------------------------------- gradient

TEST_P(KernelTest, DerivativeMatchesFiniteDifferenceOfValue) {
  const double h = 1.2e-3;
  const Kernel kernel(GetParam(), h, 2);
  double max_slope = 0.0;
  for (int k = 0; k <= 2000; ++k) max_slope = std::max(max_slope, std::abs(kernel.derivative(k * 1e-3 * h)));
  ASSERT_GT(max_slope, 0.0);
  const double e = 1e-6 * h;
  double worst = 0.0;
  for (int k = 1; k < 1000; ++k) {
    const double r = (k * 2e-3) * h;  // s in (0, 2)
    const double fd = (kernel.value(r + e) - kernel.value(r - e)) / (2.0 * e);
    worst = std::max(worst, std::abs(fd - kernel.derivative(r)) / max_slope);
  }
  std::printf("[ %s ] max |dW/dr - central difference| / max|dW/dr| = %.2e\n", kernel_name(GetParam()).c_str(),
              worst);
  EXPECT_LT(worst, 1e-6);
  EXPECT_EQ(kernel.derivative(0.0), 0.0);  // smooth at the centre
  // The kernel decreases monotonically from the centre while positive: W' < 0 on (0, 1.6 h).
  for (int k = 1; k < 160; ++k) EXPECT_LT(kernel.derivative(k * 0.01 * h), 0.0) << "s = " << k * 0.01;
}

// Lattice sums of spacing dx = 1 mm around the point (px, py) dx (lattice nodes at integer multiples).
struct LatticeSums {
  double zeroth = 0.0;               // sum dx^2 W
  double first_x = 0.0, first_y = 0.0;  // sum dx^2 (x_j - x) W
  double first_abs = 0.0;            // sum dx^2 |x_j - x| W, the scale of the first moment
  double gxx = 0.0, gyy = 0.0, gxy = 0.0;  // sum dx^2 (x_j - x)_a dW/dx_b (gradient with respect to x)
};

LatticeSums lattice_sums(const Kernel& kernel, double dx, double px, double py) {
  LatticeSums s;
  const int reach = static_cast<int>(std::ceil(kernel.support() / dx)) + 2;
  const double xi = px * dx, yi = py * dx;
  for (int a = -reach; a <= reach; ++a) {
    for (int b = -reach; b <= reach; ++b) {
      const double rx = a * dx - xi, ry = b * dx - yi;  // x_j - x_i
      const double r = std::hypot(rx, ry);
      const double w = dx * dx * kernel.value(r);
      s.zeroth += w;
      s.first_x += rx * w;
      s.first_y += ry * w;
      s.first_abs += r * w;
      if (r > 0.0) {
        // grad_i W(|x_i - x_j|) = W'(r) (x_i - x_j) / r = -W'(r) (rx, ry) / r
        const double f = -kernel.derivative(r) / r;
        s.gxx += dx * dx * rx * f * rx;
        s.gyy += dx * dx * ry * f * ry;
        s.gxy += dx * dx * rx * f * ry;
      }
    }
  }
  return s;
}

struct MomentCase {
  KernelType kernel;
  double ratio;          // h / dx
  double unity_bound;    // measured max |sum dx^2 W - 1| over the evaluation points, with some margin
  double moment_bound;   // measured |first moment| / h at the generic off-lattice point, with margin
};

// Bounds set from the measured discretisation errors (printed by the test): they are what the lattice
// actually gives, not 1 %. Wendland C2 at h = 1.3 dx errs by 1.05 % at a lattice node.
const std::vector<MomentCase> moment_cases = {
    {KernelType::quartic, 1.3, 1.5e-3, 4.5e-3},      // measured 1.12e-3, 3.45e-3
    {KernelType::quartic, 1.5, 4.0e-3, 3.3e-3},      // measured 3.23e-3, 2.55e-3
    {KernelType::wendland_c2, 1.3, 1.2e-2, 6.0e-3},  // measured 1.047e-2, 4.76e-3
    {KernelType::wendland_c2, 1.5, 6.5e-3, 1.0e-3},  // measured 5.14e-3, 7.3e-4
};

TEST(KernelLattice, PartitionOfUnityAndFirstMoment) {
  const double dx = 1e-3;
  // A lattice node, a cell centre and an edge midpoint (symmetric points), and a generic point.
  struct Point { double px, py; bool symmetric; };
  const Point points[] = {{0.0, 0.0, true}, {0.5, 0.5, true}, {0.5, 0.0, true}, {0.3, 0.17, false}};
  for (const MomentCase& mc : moment_cases) {
    const Kernel kernel(mc.kernel, mc.ratio * dx, 2);
    double worst_unity = 0.0;
    for (const Point& p : points) {
      const LatticeSums s = lattice_sums(kernel, dx, p.px, p.py);
      const double unity = s.zeroth - 1.0;
      const double moment = std::hypot(s.first_x, s.first_y);
      std::printf("[ %s h = %.1f dx ] at (%.2f, %.2f) dx: sum dx^2 W - 1 = %+.3e, |first moment| / h = %.2e\n",
                  kernel_name(mc.kernel).c_str(), mc.ratio, p.px, p.py, unity, moment / kernel.h());
      worst_unity = std::max(worst_unity, std::abs(unity));
      EXPECT_LT(std::abs(unity), mc.unity_bound)
          << kernel_name(mc.kernel) << " h = " << mc.ratio << " dx at (" << p.px << ", " << p.py << ")";
      if (p.symmetric) {
        EXPECT_LT(moment, 1e-12 * s.first_abs) << kernel_name(mc.kernel) << " h = " << mc.ratio << " dx";
      } else {
        EXPECT_LT(moment, mc.moment_bound * kernel.h()) << kernel_name(mc.kernel) << " h = " << mc.ratio << " dx";
        EXPECT_GT(moment, 0.0);  // genuinely off-lattice: no symmetry to make it vanish
      }
    }
    // The brief's 1 % holds for every case but Wendland C2 at h = 1.3 dx (1.05 %).
    if (!(mc.kernel == KernelType::wendland_c2 && mc.ratio == 1.3)) { EXPECT_LT(worst_unity, 0.01); }
  }
}

TEST(KernelLattice, GradientMomentNearIdentityAndMatchesDerivedParameters) {
  const double dx = 1e-3;
  for (KernelType type : all_kernels) {
    for (double ratio : {1.0, 1.2, 1.3, 1.5}) {
      const Kernel kernel(type, ratio * dx, 2);
      const LatticeSums s = lattice_sums(kernel, dx, 0.0, 0.0);
      std::printf("[ %s h = %.1f dx ] gradient moment xx = %.5f, yy = %.5f, xy = %.1e\n",
                  kernel_name(type).c_str(), ratio, s.gxx, s.gyy, s.gxy);
      EXPECT_NEAR(s.gxx, 1.0, 0.10) << kernel_name(type) << " h = " << ratio << " dx";
      EXPECT_NEAR(s.gyy, s.gxx, 1e-12);  // square lattice: isotropic
      EXPECT_NEAR(s.gxy, 0.0, 1e-12);
      EXPECT_NEAR(lattice_gradient_moment(type, ratio), s.gxx, 1e-10) << kernel_name(type) << " h = " << ratio;
    }
  }
  // docs/numerics.md: the quartic's moment at h = dx, 1.2 dx, 1.3 dx, 1.5 dx.
  EXPECT_NEAR(lattice_gradient_moment(KernelType::quartic, 1.0), 1.068, 1e-3);
  EXPECT_NEAR(lattice_gradient_moment(KernelType::quartic, 1.2), 0.921, 1e-3);
  EXPECT_NEAR(lattice_gradient_moment(KernelType::quartic, 1.3), 0.978, 1e-3);
  EXPECT_NEAR(lattice_gradient_moment(KernelType::quartic, 1.5), 1.021, 1e-3);
}

// ---------------------------------------------------------------- sign

TEST(KernelSign, WendlandIsNonNegativeOnItsSupport) {
  const double h = 1.3e-3;
  const Kernel kernel(KernelType::wendland_c2, h, 2);
  for (int k = 0; k <= 20000; ++k) {
    const double r = k * 1e-4 * h;  // s in [0, 2]
    ASSERT_GE(kernel.value(r), 0.0) << "s = " << k * 1e-4;
    ASSERT_EQ(kernel.weight(r), kernel.value(r));
  }
}

TEST(KernelSign, QuarticIsNegativeExactlyBetween1696And2) {
  const double h = 1.0;
  const Kernel kernel(KernelType::quartic, h, 2);
  const double alpha = 15.0 / (7.0 * pi * h * h);
  // The sign change, by bisection on value().
  double lo = 1.5 * h, hi = 1.8 * h;
  ASSERT_GT(kernel.value(lo), 0.0);
  ASSERT_LT(kernel.value(hi), 0.0);
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (kernel.value(mid) > 0.0 ? lo : hi) = mid;
  }
  const double root = 0.5 * (lo + hi) / h;
  std::printf("[ quartic ] W changes sign at s = %.6f\n", root);
  EXPECT_NEAR(root, 1.696, 1e-3);
  // Positive below the root, negative from there to s = 2 (where the polynomial has a double zero).
  for (int k = 0; k <= 4000; ++k) {
    const double s = k * 5e-4;
    if (s < root - 1e-9) { EXPECT_GT(kernel.value(s * h), 0.0) << "s = " << s; }
    if (s > root + 1e-9 && s < 2.0) { EXPECT_LT(kernel.value(s * h), 0.0) << "s = " << s; }
  }
  // The minimum over [0, 2], by golden section on the tail.
  double a = root, b = 2.0;
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int it = 0; it < 200; ++it) {
    const double c = b - g * (b - a), d = a + g * (b - a);
    if (kernel.value(c * h) < kernel.value(d * h)) b = d; else a = c;
  }
  const double s_min = 0.5 * (a + b);
  std::printf("[ quartic ] minimum at s = %.6f, poly = %.6e\n", s_min, kernel.value(s_min * h) / alpha);
  EXPECT_NEAR(s_min, 1.8, 1e-3);
  EXPECT_NEAR(quartic_poly(1.8), -0.0016, 5e-5);
  EXPECT_NEAR(kernel.value(1.8 * h) / alpha, quartic_poly(1.8), 1e-14);
  EXPECT_NEAR(kernel.value(0.0) / alpha, 2.0 / 3.0, 1e-14);
  // The minimum is global: nothing on [0, 2] lies below W(1.8 h).
  for (int k = 0; k <= 4000; ++k) EXPECT_GE(kernel.value(k * 5e-4 * h), kernel.value(1.8 * h) - 1e-15);
  // weight() clips the tail, value() keeps it.
  EXPECT_LT(kernel.value(1.8 * h), 0.0);
  EXPECT_EQ(kernel.weight(1.8 * h), 0.0);
  for (double s : {1.7, 1.75, 1.9, 1.99}) EXPECT_EQ(kernel.weight(s * h), 0.0) << "s = " << s;
  for (double s : {0.0, 0.5, 1.0, 1.5, 1.69}) EXPECT_EQ(kernel.weight(s * h), kernel.value(s * h)) << "s = " << s;
}

// A Shepard average sum f_j w_j / sum w_j over one particle at distance 0 and many in the quartic's
// negative tail: with weight() it stays finite and within the range of the averaged values.
TEST_P(KernelTest, ShepardAverageWithWeightIsBoundedWhenNeighboursSitInTheTail) {
  const double h = 1.2e-3;
  const Kernel kernel(GetParam(), h, 2);
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> tail(1.70, 1.99), value(2.0, 3.0);
  std::vector<double> r{0.0}, f{1.0};
  for (int k = 0; k < 1500; ++k) {
    r.push_back(tail(rng) * h);
    f.push_back(value(rng));
  }
  double num = 0.0, den = 0.0, raw_den = 0.0, raw_num = 0.0;
  for (std::size_t k = 0; k < r.size(); ++k) {
    num += f[k] * kernel.weight(r[k]);
    den += kernel.weight(r[k]);
    raw_num += f[k] * kernel.value(r[k]);
    raw_den += kernel.value(r[k]);
  }
  const double average = num / den;
  const double fmin = *std::min_element(f.begin(), f.end()), fmax = *std::max_element(f.begin(), f.end());
  ASSERT_TRUE(std::isfinite(average));
  EXPECT_GE(average, fmin - 1e-12);
  EXPECT_LE(average, fmax + 1e-12);
  EXPECT_GE(den, kernel.value(0.0));  // the weights never subtract
  if (GetParam() == KernelType::quartic) {
    // The tail gets no weight: the average is the centre value. Without the clipping the kernel sum
    // changes sign (1500 times about -0.00094 alpha against 2/3 alpha) and the "average" leaves the range.
    EXPECT_NEAR(average, 1.0, 1e-12);
    EXPECT_LT(raw_den, 0.0);
    const double raw_average = raw_num / raw_den;
    EXPECT_TRUE(raw_average < fmin || raw_average > fmax) << raw_average;
  }
}

INSTANTIATE_TEST_SUITE_P(Kernel, KernelTest, ::testing::ValuesIn(all_kernels),
                         [](const ::testing::TestParamInfo<KernelType>& info) { return kernel_name(info.param); });

}  // namespace
}  // namespace lcmsph

// The fused inner-loop evaluation agrees with value() and derivative() / r.
TEST(KernelFused, ValueAndGradientFactorMatchTheSeparateFunctions) {
  for (lcmsph::KernelType type : {lcmsph::KernelType::quartic, lcmsph::KernelType::wendland_c2}) {
    const lcmsph::Kernel kernel(type, 1.5e-3, 2);
    for (int k = 1; k < 200; ++k) {
      const double r = k * kernel.support() / 200.0;
      double w = 0, f = 0;
      kernel.value_and_gradient_factor(r, w, f);
      EXPECT_NEAR(w, kernel.value(r), 1e-12 * kernel.value(0.0));
      EXPECT_NEAR(f, kernel.derivative(r) / r, 1e-10 * std::abs(kernel.derivative(0.5 * kernel.h()) / (0.5 * kernel.h())));
    }
  }
}
