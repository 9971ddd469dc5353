// Test support for the lights tests (included only by *_test.cpp): the parameter builders of
// core/test_params.h and Pearson's chi-square test of sampled directions against a solid-angle
// pdf.
#pragma once

#include <boost/math/special_functions/gamma.hpp>

#include <algorithm>
#include <numeric>
#include <optional>
#include <vector>

#include "core/math.h"
#include "core/rng.h"
#include "core/test_params.h"

namespace entropic::test {

struct DirectionTest {
  double p_value = 0;       // chance of a chi-square this large if the samples follow the pdf
  double pdf_integral = 0;  // the pdf integrated over the sphere (by quadrature)
  int lost = 0;             // samples that produced no direction
};

// Draws `count` directions from `sample(Point2 u) -> std::optional<Vec3>` and compares their
// histogram over n_theta x n_phi bins of equal solid angle (in cos(theta) and phi, in the
// frame `frame`) with the counts that `pdf(Vec3) -> float` predicts, integrated by the
// midpoint rule on `quadrature`^2 points per bin. Bins expecting fewer than 5 samples are
// pooled.
template <typename SampleFn, typename PdfFn>
DirectionTest direction_chi_square(SampleFn&& sample, PdfFn&& pdf, int count,
                                   const Frame& frame = Frame(), int n_theta = 32,
                                   int n_phi = 64, int quadrature = 8) {
  int bins = n_theta * n_phi;
  auto bin_of = [&](const Vec3& w_world) {
    Vec3 w = frame.to_local(normalize(w_world));
    int iz = std::clamp(int((w.z + 1) / 2 * n_theta), 0, n_theta - 1);
    int ip = std::clamp(int(spherical_phi(w) * kInv2Pi * n_phi), 0, n_phi - 1);
    return iz * n_phi + ip;
  };

  DirectionTest result;
  std::vector<double> observed(bins, 0), expected(bins, 0);
  PCG32 rng(7, 11);
  for (int i = 0; i < count; ++i) {
    float u0 = rng.uniform(), u1 = rng.uniform();
    std::optional<Vec3> w = sample(Point2(u0, u1));
    if (w)
      observed[bin_of(*w)] += 1;
    else
      ++result.lost;
  }

  double dz = 2.0 / n_theta, dphi = 2 * kPi / n_phi;
  for (int iz = 0; iz < n_theta; ++iz) {
    for (int ip = 0; ip < n_phi; ++ip) {
      double sum = 0;
      for (int a = 0; a < quadrature; ++a) {
        for (int b = 0; b < quadrature; ++b) {
          float z = float(-1 + (iz + (a + 0.5) / quadrature) * dz);
          float phi = float((ip + (b + 0.5) / quadrature) * dphi);
          sum += pdf(frame.from_local(spherical_direction(safe_sqrt(1 - z * z), z, phi)));
        }
      }
      expected[iz * n_phi + ip] = sum * dz * dphi / sqr(quadrature);
    }
  }
  result.pdf_integral = std::accumulate(expected.begin(), expected.end(), 0.0);
  for (double& e : expected) e *= count;

  // Pool the smallest expectations until each cell expects at least 5; a remainder joins the
  // last cell.
  std::vector<int> order(bins);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return expected[a] < expected[b]; });
  std::vector<std::pair<double, double>> cells;  // (expected, observed)
  double pool_e = 0, pool_o = 0;
  for (int i : order) {
    pool_e += expected[i];
    pool_o += observed[i];
    if (pool_e >= 5) {
      cells.emplace_back(pool_e, pool_o);
      pool_e = pool_o = 0;
    }
  }
  if (cells.empty()) return result;  // p_value 0: nothing to test
  cells.back().first += pool_e;
  cells.back().second += pool_o;

  double chi2 = 0;
  for (auto [e, o] : cells) chi2 += sqr(o - e) / e;
  int dof = int(cells.size()) - 1;
  result.p_value = dof > 0 ? boost::math::gamma_q(dof / 2.0, chi2 / 2) : 1.0;
  return result;
}

}  // namespace entropic::test
