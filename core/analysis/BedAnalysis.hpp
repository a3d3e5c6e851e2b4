#pragma once
// `bedshear analyze`: the paper's section 3 on a run's snapshots, streamed one at a time (memory
// bounded by one snapshot plus the x-y averaged profiles and the tracked grains' z and N).
// Every time average carries a blocking error bar (BlockAverage.hpp); the quantities derived
// from mean profiles (z_s, z_c, z_f, the rheology, theta) carry the spread of their values over
// `blocks` contiguous blocks of the window, sigma / sqrt(blocks).
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "analysis/AnalysisOptions.hpp"
#include "analysis/Segregation.hpp"
#include "analysis/SpaceProfiles.hpp"
#include "analysis/WindowEstimates.hpp"

namespace bedshear::analysis {

struct Profile {
  std::vector<double> mean, error;
};

struct GroupResult {
  std::string name;     // "all" or the species
  double diameter = 0;  // solid-volume-weighted mean diameter of the group, m
  double weight = 0;    // m g of a grain of that diameter, N
  std::array<Profile, kQuantities> profiles;
  std::vector<double> coordination_map;  // Z(z, t): [snapshot][bin]
};

struct Scalar {
  std::string name, unit, doc;
  double value = 0, error = 0;
};

struct Layer {
  std::string name;
  double z0 = 0, z1 = 0;             // m: starting heights (tracks) and grain heights (angles)
  std::vector<std::size_t> tracked;  // columns of BedAnalysis::track_*
  std::vector<double> angle_counts;  // contacts per angle bin, summed over the window
};

struct BedAnalysis {
  ZBins bins;
  BedConstants constants;
  std::vector<std::string> species;
  int large = -1, small = -1;  // species of C_l and alpha; -1 without two species
  std::vector<double> times;   // s, the snapshots analysed
  std::vector<GroupResult> groups;
  Profile shear_stress;
  WindowEstimates estimates;            // of the whole window
  std::vector<Profile> rheology_error;  // shear_rate, strain, confinement, I_v, eta_eff
  std::vector<Scalar> scalars;
  // Segregation (with two species).
  std::vector<double> concentration_map;  // C_l(z, t): [snapshot][bin]
  // F_cl,z / F_c,z (z, t): the large grains' mean vertical contact force over that of all grains
  // at the same height (the paper's Fig. 11), [snapshot][bin]
  std::vector<double> contact_z_ratio_map;
  std::vector<double> concentration_start;
  Profile concentration_tail;
  double tail_from = 0;  // s
  std::vector<double> z_large, z_small, alpha;
  ExponentialFit alpha_fit;
  // Tracked large grains: z and N per snapshot, [snapshot][grain].
  std::vector<std::int64_t> track_ids;
  std::vector<double> track_z, track_contacts;
  std::vector<double> angle_centres;  // deg
  std::vector<Layer> layers;          // creep, bedload bottom, middle, top
  std::vector<std::string> notes;     // what could not be computed, and why
};

// read(k) gives snapshot k of `count` (in time order); progress(k, count) after each.
BedAnalysis analyze_bed(std::size_t count, const std::function<Snapshot(std::size_t)>& read,
                        const RunPhysics& physics, const AnalysisOptions& options,
                        const std::function<void(std::size_t, std::size_t)>& progress);

}  // namespace bedshear::analysis
