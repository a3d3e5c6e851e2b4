#pragma once
// How each grain is spread over the cells: grain i owns the entries [start[i], start[i+1]) of
// (cell, weight), with the weights of a grain summing to 1. The void fraction, the drag exchange
// and the sampling of fluid fields at the grains all use these same weights, so that what a
// grain takes from the liquid is exactly what the liquid gives (see docs/coupling.md).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/DefaultInit.hpp"
#include "common/Error.hpp"
#include "common/Vec3.hpp"

namespace bedshear {

struct GrainWeights {
  std::vector<std::size_t> start{0};  // size grains + 1
  // A cell index in 4 bytes: every sample and spread streams the entries, 12 bytes each instead
  // of 16. grain_weights() refuses grids of 2^32 cells or more.
  using CellIndex = std::uint32_t;
  // Sized and then written in full each fluid step: no zero-filling on resize (DefaultInit).
  template <class T>
  using Array = std::vector<T, DefaultInit<T>>;
  Array<CellIndex> cell;
  Array<double> weight;
  std::vector<double> inverse_volume;  // per cell: 1 / its volume, see set_inverse_volumes

  std::size_t grains() const { return start.size() - 1; }
  void clear() {
    start.assign(1, 0);
    cell.clear();
    weight.clear();
    inverse_volume.clear();
  }
  // Appends one grain's entries (cells may repeat; they are merged).
  void append(const std::vector<std::size_t>& cells, const std::vector<double>& weights);

  // Kernel average of a cell field at grain i: sum_c w_ic f_c.
  template <class T>
  T sample(std::size_t i, const std::vector<T>& f) const {
    T s{};
    for (std::size_t e = start[i]; e < start[i + 1]; ++e) s += weight[e] * f[cell[e]];
    return s;
  }
  // Two kernel averages at grain i in one pass: each takes the same additions in the same order
  // as sample() alone.
  template <class A, class B>
  void sample(std::size_t i, const std::vector<A>& fa, A& sa, const std::vector<B>& fb,
              B& sb) const {
    A a{};
    B b{};
    for (std::size_t e = start[i]; e < start[i + 1]; ++e) {
      a += weight[e] * fa[cell[e]];
      b += weight[e] * fb[cell[e]];
    }
    sa = a;
    sb = b;
  }
  // The cells' 1 / volume for the spreads of these weights: each spread multiplies by it, within
  // three roundings of the quotient (a division per entry was the spreads' whole cost). The
  // product w_ic (1 / V_c) is formed in each spread, not stored: the same bits as a stored one,
  // without a pass over every entry each fluid step (docs/cases.md, "The contacts' forces written
  // when read").
  void set_inverse_volumes(const std::vector<double>& inverse_cell_volume) {
    inverse_volume = inverse_cell_volume;
  }
  void check_volumes() const {
    if (inverse_volume.empty() && !weight.empty())
      throw Error("coupling: weights spread before set_inverse_volumes");
  }
  // w_ic / volume_c of entry e, as the spreads take it.
  double weight_over_volume(std::size_t e) const { return weight[e] * inverse_volume[cell[e]]; }
  // Adds q * w_ic / volume_c to cell c of `f` for every entry of grain i (after
  // set_inverse_volumes with the weights as they are now).
  template <class T>
  void spread(std::size_t i, const T& q, std::vector<T>& f) const {
    check_volumes();
    for (std::size_t e = start[i]; e < start[i + 1]; ++e) f[cell[e]] += weight_over_volume(e) * q;
  }
  // The spread of a vector with only its component `axis` nonzero, q along it: that component
  // alone takes the additions (the others would add zeros).
  void spread_component(std::size_t i, double q, std::vector<Vec3>& f, int axis) const {
    check_volumes();
    for (std::size_t e = start[i]; e < start[i + 1]; ++e)
      (&f[cell[e]].x)[axis] += weight_over_volume(e) * q;
  }
  // Three spreads of grain i in one pass: each field takes the same additions in the same order.
  template <class A, class B, class C>
  void spread(std::size_t i, const A& qa, std::vector<A>& fa, const B& qb, std::vector<B>& fb,
              const C& qc, std::vector<C>& fc) const {
    check_volumes();
    for (std::size_t e = start[i]; e < start[i + 1]; ++e) {
      const double w = weight_over_volume(e);
      fa[cell[e]] += w * qa;
      fb[cell[e]] += w * qb;
      fc[cell[e]] += w * qc;
    }
  }
};

}  // namespace bedshear
