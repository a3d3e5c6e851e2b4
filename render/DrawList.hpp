#pragma once
// What a view puts on screen, as plain data: spheres and capsules in layers (each layer is drawn
// over the previous one), the box to frame, and the force scale of the colour bar. Built on the
// CPU from a Snapshot, so the choices (slab cut, strong/weak contacts, colours) are testable
// without OpenGL.
#include <vector>

#include "io/Snapshot.hpp"
#include "render/Camera.hpp"
#include "render/Marks.hpp"
#include "render/RenderOptions.hpp"

namespace bedshear::render {

struct SphereInstance {
  Vec3 centre;
  double radius = 0;
  Rgb colour{};
  Vec3 occlusion_dir{};  // ambient occlusion terms A and S (AmbientOcclusion.hpp); 0: open
  double occlusion = 0;
};

struct CapsuleInstance {
  Vec3 a, b;
  double radius = 0;
  Rgb colour{};
};

struct DrawLayer {
  std::vector<SphereInstance> spheres;
  std::vector<CapsuleInstance> capsules;
};

// |F_n| statistics over all of the snapshot's contacts.
struct ForceScale {
  double mean = 0;  // the strong/weak threshold
  double top = 1;   // top of the colour bar: options.force_max, or the 98th percentile
  std::size_t count = 0;
};

struct LegendEntry {
  std::string name;
  Rgb colour{};
};

struct DrawList {
  std::vector<DrawLayer> layers;
  Box3 bounds;  // what the camera frames
  ForceScale force;
  bool shows_contacts = false;
  double mean_radius = 0;
  std::vector<LegendEntry> legend;  // species that appear, in species order
};

// Colour of each species: options.species_colours if given, else the built-in palette handed out
// by decreasing mean radius (so large grains are red and small ones blue, as in the paper).
std::vector<Rgb> species_palette(const Snapshot& s, const RenderOptions& o);

ForceScale force_scale(const Snapshot& s, const RenderOptions& o);

// Width and colour of a contact of normal force f: weak ones (f <= mean) thin and faded towards
// the background, strong ones wider with the force and in full colour.
CapsuleInstance contact_style(double f, const ForceScale& fs, double mean_radius,
                              const RenderOptions& o);

// Marked grains (slab and network views) are drawn in their group colour in a layer of their own
// over the faded slab, wherever they lie in y; in the other views they only take that colour.
DrawList build_draw_list(const Snapshot& s, const RenderOptions& o,
                         const std::vector<MarkGroup>& marks = {});

// y range of the slab of a view (the highlight view centres it on the highlighted grains).
struct SlabRange {
  double lo, hi;
};
SlabRange slab_range(const Snapshot& s, const RenderOptions& o);

}  // namespace bedshear::render
