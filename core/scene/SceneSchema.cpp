#include "scene/SceneSchema.hpp"

#include <limits>

namespace bedshear {

SectionSchema domain_schema() {
  return {
      "domain",
      "The box: x streamwise, y spanwise, z vertical; walls on every side that is not "
      "periodic, the top one a lid moving in +x.",
      {
          vector3("origin", "m", "lower corner of the box").def(Vec3{0, 0, 0}),
          vector3("size", "m", "edge lengths (L, W, H)").def(Vec3{0.1, 0.04, 0.03}).above(0),
          boolean("periodic_x", "periodic in x (else walls at x = 0 and x = L)").def(true),
          boolean("periodic_y", "periodic in y (else walls at y = 0 and y = W)").def(false),
          boolean("lid", "the top wall moves in +x with lid_velocity (else it is fixed)").def(true),
          table("lid_velocity", "s, m/s",
                "lid schedule: rows [time, U]; U holds from its time on (see lid_interpolation)")
              .def(Table{{0.0, 0.0}}),
          choice("lid_interpolation", {"step", "linear"},
                 "step: U jumps at each row's time; linear: interpolated between rows")
              .def(std::string("step")),
      },
      {}};
}

SectionSchema material_schema() {
  return {"materials",
          "A grain material ([[materials]], one table each); walls take the grain's material.",
          {
              text("name", "name that [[grains]] refer to"),
              real("density", "kg/m^3", "solid density").def(2500.0).above(0),
              real("youngs_modulus", "Pa", "Young's modulus E").def(0.46e9).above(0),
              real("poisson_ratio", "", "Poisson's ratio").def(0.245).above(-1).below(0.5),
              real("restitution", "", "normal coefficient of restitution e")
                  .def(0.051)
                  .above(0)
                  .at_most(1),
              real("friction", "", "Coulomb sliding friction coefficient").def(0.6).at_least(0),
              real("rolling_friction", "", "rolling resistance coefficient").def(0.0).at_least(0),
          },
          {}};
}

SectionSchema grains_schema() {
  return {
      "grains",
      "A batch of grains of one species ([[grains]], one table each): explicit positions, or "
      "generated with truncated Gaussian diameters at random non-overlapping places in a "
      "region. Set count or solid_volume for generated grains.",
      {
          text("species", "species name (grains of one species share colour and analysis)"),
          text("material", "name of a [[materials]] entry"),
          text("from_snapshot",
               "snapshot file of an earlier run: its grains of this species (e.g. a bed "
               "settled in a taller box); grains above the box are left out")
              .def(std::string("")),
          table("positions", "m", "explicit centres, rows [x, y, z]").def(Table{}),
          real_list("diameters", "m", "diameters of the explicit grains (one, or one per row)")
              .def(std::vector<double>{})
              .above(0),
          table("velocities", "m/s", "velocities of the explicit grains (rows [vx, vy, vz])")
              .def(Table{}),
          table("omegas", "rad/s", "angular velocities of the explicit grains (rows [wx, wy, wz])")
              .def(Table{}),
          boolean("fixed",
                  "every grain of the batch is held in place (frozen beds, roughness layers); "
                  "its velocity is zero and forces do not move it")
              .def(false),
          real_list("fixed_each", "",
                    "per explicit grain, 1: held in place, 0: free (instead of fixed)")
              .def(std::vector<double>{})
              .range(0, 1),
          boolean("prescribed",
                  "every grain of the batch moves at its given velocity and angular velocity, "
                  "held constant whatever the forces (drag checks in a moving liquid)")
              .def(false),
          integer("count", "number of generated grains").def(0LL).at_least(0),
          real("solid_volume", "m^3", "generated grains until their volume sums to this")
              .def(0.0)
              .at_least(0),
          real("diameter", "m", "mean diameter of generated grains").def(0.0).at_least(0),
          real("diameter_std", "m", "standard deviation of the diameter").def(0.0).at_least(0),
          real("diameter_cut", "m", "diameters truncated to mean +- this").def(0.0).at_least(0),
          vector3("region_lo", "m", "lower corner of the generation region").def(Vec3{}),
          vector3("region_hi", "m", "upper corner of the generation region").def(Vec3{}),
          integer("seed",
                  "random seed of this batch (diameters and places; GSL's Mersenne twister "
                  "takes 32 bits)")
              .def(1LL)
              .range(0, 4294967295.0),
      },
      {}};
}

SectionSchema run_schema() {
  return {"run",
          "Run control.",
          {
              real("dt", "s", "DEM time step (checked against the contact model's stability bound)")
                  .def(1e-6)
                  .above(0),
              integer("coupling_interval", "DEM steps per fluid step (fluid step = this x dt)")
                  .def(1LL)
                  .range(1, std::numeric_limits<int>::max()),  // stored as int
              real("end_time", "s", "simulated time at which the run stops").above(0),
              integer("max_steps", "stop after this many fluid steps (0: no limit)")
                  .def(0LL)
                  .at_least(0),
          },
          {}};
}

SectionSchema output_schema() {
  return {
      "output",
      "What is written, and where: one HDF5 file (run.h5) with its XDMF sidecar, and checkpoints.",
      {
          text("folder", "output folder (created; must be writable)").def(std::string("out")),
          real("snapshot_interval", "s", "time between snapshots (0: first and last only)")
              .def(0.0)
              .at_least(0),
          real("timeseries_interval", "s", "time between time-series rows (0: every fluid step)")
              .def(0.0)
              .at_least(0),
          real("checkpoint_interval", "s", "time between checkpoints (0: at the end only)")
              .def(0.0)
              .at_least(0),
          real("progress_interval", "s", "wall time between progress reports").def(2.0).above(0),
      },
      {}};
}

SectionSchema trajectories_schema() {
  return {"trajectories",
          "Chosen grains recorded every `every` fluid steps into one file, trajectories.h5 "
          "(time, step, and per grain position, velocity, omega, force), instead of one snapshot "
          "per sample. Give ids, a region, or both.",
          {
              real_list("ids", "", "ids of the grains to record (grains/id of a snapshot)")
                  .def(std::vector<double>{})
                  .at_least(0),
              vector3("region_lo", "m", "lower corner of a region: the grains inside at the start")
                  .def(Vec3{}),
              vector3("region_hi", "m", "upper corner of the region (region unused when empty)")
                  .def(Vec3{}),
              integer("every",
                      "fluid steps between samples (with coupling_interval = 1, DEM "
                      "steps)")
                  .def(1LL)
                  .at_least(1),
          },
          {}};
}

std::vector<SectionSchema> scene_sections() {
  return {domain_schema(), material_schema(),     grains_schema(),
          run_schema(),    trajectories_schema(), output_schema()};
}

}  // namespace bedshear
