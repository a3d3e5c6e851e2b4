#include "coupling/GrainSamples.hpp"

#include <algorithm>
#include <array>
#include <cstring>

namespace bedshear {

namespace {

bool same_bytes(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  // Bytes, not values: -0 and +0 (or NaN) sample to different bits.
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0);
}

// N fields in one pass; each accumulator takes w_e f[c_e] in entry order, as sample() does.
template <std::size_t N>
void pass(const GrainWeights& w, const std::array<const Vec3*, N>& f,
          const std::array<Vec3*, N>& out) {
  const std::size_t grains = w.grains();
  const GrainWeights::CellIndex* cell = w.cell.data();
  const double* weight = w.weight.data();
  for (std::size_t i = 0; i < grains; ++i) {
    std::array<Vec3, N> s{};
    for (std::size_t e = w.start[i]; e < w.start[i + 1]; ++e) {
      const double we = weight[e];
      const GrainWeights::CellIndex c = cell[e];
      for (std::size_t k = 0; k < N; ++k) s[k] += we * f[k][c];
    }
    for (std::size_t k = 0; k < N; ++k) out[k][i] = s[k];
  }
}

template <std::size_t N>
void pass_from(const GrainWeights& w, const std::vector<const std::vector<Vec3>*>& fields,
               std::vector<std::vector<Vec3>>& out, std::size_t first) {
  std::array<const Vec3*, N> f{};
  std::array<Vec3*, N> o{};
  for (std::size_t k = 0; k < N; ++k) {
    f[k] = fields[first + k]->data();
    o[k] = out[first + k].data();
  }
  pass<N>(w, f, o);
}

}  // namespace

void GrainSamples::sample_each(const GrainWeights& w,
                               const std::vector<const std::vector<Vec3>*>& fields,
                               std::vector<std::vector<Vec3>>& out) {
  out.resize(fields.size());
  for (std::size_t k = 0; k < fields.size(); ++k) {
    out[k].assign(w.grains(), {});
    for (std::size_t i = 0; i < w.grains(); ++i) out[k][i] = w.sample(i, *fields[k]);
  }
}

void GrainSamples::sample_fused(const GrainWeights& w,
                                const std::vector<const std::vector<Vec3>*>& fields,
                                std::vector<std::vector<Vec3>>& out) {
  out.resize(fields.size());
  for (auto& o : out) o.resize(w.grains());  // every value is written
  // Four Vec3 accumulators fill the registers that are not holding the weight and the cell.
  std::size_t k = 0;
  for (; k + 4 <= fields.size(); k += 4) pass_from<4>(w, fields, out, k);
  switch (fields.size() - k) {
    case 3:
      pass_from<3>(w, fields, out, k);
      break;
    case 2:
      pass_from<2>(w, fields, out, k);
      break;
    case 1:
      pass_from<1>(w, fields, out, k);
      break;
    default:
      break;
  }
}

const std::vector<Vec3>& GrainSamples::at(const GrainWeights& w, std::uint64_t weights_version,
                                          const FluidField& fluid, Field field) {
  const auto k =
      static_cast<std::size_t>(std::find(fields_.begin(), fields_.end(), field) - fields_.begin());
  if (k == fields_.size()) {
    fields_.push_back(field);
    sources_.emplace_back();
    valid_ = false;
  }
  if (valid_ && version_ == weights_version && values_[k].size() == w.grains() &&
      same_bytes(sources_[k], fluid.*field))
    return values_[k];
  std::vector<const std::vector<Vec3>*> fields;
  for (Field f : fields_) fields.push_back(&(fluid.*f));
  sample_fused(w, fields, values_);
  for (std::size_t m = 0; m < fields_.size(); ++m) sources_[m] = fluid.*fields_[m];
  version_ = weights_version;
  valid_ = true;
  return values_[k];
}

}  // namespace bedshear
