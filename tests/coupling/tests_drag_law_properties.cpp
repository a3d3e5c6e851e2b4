// Every drag law through the same physical checks: the Stokes limit of an isolated sphere in
// creeping flow (alpha = 1, Re -> 0), more drag in denser beds (K non-increasing in alpha) and a
// larger drag force at faster slip (K |u - v| non-decreasing in Re), and a positive, finite K, so
// that the force on the grain, K (u_f - v_p), points along the slip and the liquid receives its
// opposite. (K itself need not grow with Re: Di Felice's voidage exponent chi falls from 3.7
// towards 3.05 as Re rises to ~30, and in a dense bed, alpha = 0.36, that lowers K by ~4 % from
// Re = 0.2 to 2 while the force still grows.)
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <type_traits>

#include "coupling/DragBeetstra2007.hpp"
#include "coupling/DragDiFelice1994.hpp"
#include "coupling/DragGidaspow1994.hpp"
#include "coupling/DragKochHill2001.hpp"
#include "coupling/DragStokes.hpp"

namespace bedshear {
namespace {

constexpr double kMu = 0.651, kRho = 931, kD = 0.003;  // the paper's liquid and large grains

// K / (3 pi mu d) of each law at alpha = 1, Re -> 0: 1, except Di Felice's Cd whose creeping
// limit is 4.8^2 / 24 = 0.96 of Stokes (his Eq. 3).
template <class Law>
constexpr double stokes_ratio() {
  return std::is_same_v<Law, DragDiFelice1994> ? 0.96 : 1.0;
}

template <class Law>
class DragLawProperties : public ::testing::Test {
 protected:
  double K(double alpha, double slip) const {
    return law_.coefficient({kD, alpha, slip, kRho, kMu});
  }
  Law law_;
};

using Laws = ::testing::Types<DragStokes, DragDiFelice1994, DragKochHill2001, DragGidaspow1994,
                              DragBeetstra2007>;
TYPED_TEST_SUITE(DragLawProperties, Laws);

// The grid of the checks: void fractions of packed to empty beds, slips of Re = 1e-6 to 200.
constexpr double kAlphaLo = 0.36, kAlphaStep = 0.02;
constexpr int kAlphas = 33;  // 0.36 ... 1.0
double alpha_at(int i) {
  return i + 1 == kAlphas ? 1.0 : kAlphaLo + kAlphaStep * i;
}
double slip_at(int j) {
  return 1e-6 * kMu / (kRho * kD) * std::pow(10.0, 0.25 * j);
}
constexpr int kSlips = 34;  // Re from 1e-6 to ~1.8e2 at alpha = 1

TYPED_TEST(DragLawProperties, StokesLimitOfAnIsolatedSphere) {
  const double stokes = 3 * std::numbers::pi * kMu * kD;
  // At Re = 1e-10 the slowest inertial correction, Di Felice's 2 (0.63 / 4.8) sqrt(Re), is
  // 2.6e-6 of K; Koch & Hill's phi, clamped at 1e-12, adds 3 sqrt(phi / 2) = 2.1e-6 at alpha = 1.
  // Both are below the 1e-5 asserted.
  const double creeping = 1e-10 * kMu / (kRho * kD);  // slip of Re = 1e-10
  EXPECT_NEAR(this->K(1.0, creeping) / stokes, stokes_ratio<TypeParam>(), 1e-5);
  EXPECT_NEAR(this->K(1.0, 0.0) / stokes, stokes_ratio<TypeParam>(), 1e-5) << "zero slip";
}

TYPED_TEST(DragLawProperties, MoreDragInDenserBeds) {
  for (int j = 0; j < kSlips; j += 3)
    for (int i = 0; i + 1 < kAlphas; ++i)
      EXPECT_GE(this->K(alpha_at(i), slip_at(j)), this->K(alpha_at(i + 1), slip_at(j)))
          << "alpha " << alpha_at(i) << " -> " << alpha_at(i + 1) << ", slip " << slip_at(j);
}

TYPED_TEST(DragLawProperties, MoreDragAtFasterSlip) {
  for (int i = 0; i < kAlphas; i += 4)
    for (int j = 0; j + 1 < kSlips; ++j)
      EXPECT_LE(this->K(alpha_at(i), slip_at(j)) * slip_at(j),
                this->K(alpha_at(i), slip_at(j + 1)) * slip_at(j + 1))
          << "alpha " << alpha_at(i) << ", slip " << slip_at(j) << " -> " << slip_at(j + 1);
}

TYPED_TEST(DragLawProperties, ForceAlongTheSlipAndFinite) {
  for (int i = 0; i < kAlphas; ++i)
    for (int j = 0; j < kSlips; ++j) {
      const double k = this->K(alpha_at(i), slip_at(j));
      EXPECT_TRUE(std::isfinite(k) && k > 0) << k << " at alpha " << alpha_at(i);
    }
}

}  // namespace
}  // namespace bedshear
