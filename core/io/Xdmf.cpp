#include "io/Xdmf.hpp"

#include "io/AtomicWrite.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>

namespace bedshear {

namespace {

std::string item(const std::string& dims, const char* type, int precision, const std::string& file,
                 const std::string& set) {
  return fmt::format(
      "   <DataItem Dimensions=\"{}\" NumberType=\"{}\" Precision=\"{}\" "
      "Format=\"HDF\">{}:/{}</DataItem>\n",
      dims, type, precision, file, set);
}

std::string attribute(const std::string& name, const char* type, const char* centre,
                      const std::string& data) {
  return fmt::format(
      "  <Attribute Name=\"{}\" AttributeType=\"{}\" Center=\"{}\">\n{}"
      "  </Attribute>\n",
      name, type, centre, data);
}

std::string grains(const XdmfSnapshot& s, const std::string& file) {
  const std::string n = std::to_string(s.grains), n3 = n + " 3";
  return fmt::format(
             " <Grid Name=\"grains_t{}\" GridType=\"Uniform\">\n  <Time Value=\"{:.17g}\"/>\n",
             s.index, s.time) +
         fmt::format("  <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"{}\"/>\n", n) +
         "  <Geometry GeometryType=\"XYZ\">\n" + item(n3, "Float", 8, file, "grains/position") +
         "  </Geometry>\n" +
         attribute("radius", "Scalar", "Node", item(n, "Float", 8, file, "grains/radius")) +
         attribute("velocity", "Vector", "Node", item(n3, "Float", 8, file, "grains/velocity")) +
         attribute("species", "Scalar", "Node", item(n, "Int", 4, file, "grains/species")) +
         " </Grid>\n";
}

// The grid's Dimensions are its point counts (z, y, x). The fields are stored one row per cell,
// c = i + nx (j + ny k), x fastest as XDMF orders a rectilinear grid's cells, so each DataItem
// states the dataset's own shape (rows, or rows x 3) and the rows map onto the cells in order.
std::string liquid(const XdmfSnapshot& s, const std::string& file, const Grid& g) {
  const std::string cells = std::to_string(g.cells());
  return fmt::format(
             " <Grid Name=\"liquid_t{}\" GridType=\"Uniform\">\n  <Time Value=\"{:.17g}\"/>\n",
             s.index, s.time) +
         fmt::format("  <Topology TopologyType=\"3DRectMesh\" Dimensions=\"{} {} {}\"/>\n",
                     g.nz + 1, g.ny + 1, g.nx + 1) +
         "  <Geometry GeometryType=\"VXVYVZ\">\n" +
         item(std::to_string(g.nx + 1), "Float", 8, file, "fluid/grid/x") +
         item(std::to_string(g.ny + 1), "Float", 8, file, "fluid/grid/y") +
         item(std::to_string(g.nz + 1), "Float", 8, file, "fluid/grid/z") + "  </Geometry>\n" +
         attribute("velocity_at_centres", "Vector", "Cell",
                   item(cells + " 3", "Float", 8, file, "fluid/velocity")) +
         attribute("alpha", "Scalar", "Cell", item(cells, "Float", 8, file, "fluid/alpha")) +
         attribute("pressure", "Scalar", "Cell", item(cells, "Float", 8, file, "fluid/pressure")) +
         " </Grid>\n";
}

std::string collection(const std::string& name, const std::string& grids) {
  return "<Grid Name=\"" + name + "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n" +
         grids + "</Grid>\n";
}

}  // namespace

void write_xdmf_file(const std::string& path, const std::vector<XdmfSnapshot>& snapshots,
                     const Grid* grid) {
  std::string points, cells;
  for (const auto& s : snapshots) {
    const std::string file = fmt::format("snapshots/{:06d}.h5", s.index);
    if (s.grains > 0) points += grains(s, file);  // a liquid-only run has no points
    if (grid) cells += liquid(s, file, *grid);
  }
  std::string x = "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n<Domain>\n";
  if (!points.empty()) x += collection("grains", points);
  if (grid) x += collection("liquid", cells);
  x += "</Domain>\n</Xdmf>\n";
  write_atomically(path, x);
}

}  // namespace bedshear
