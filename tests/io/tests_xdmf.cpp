// The XDMF sidecar read as an XDMF reader does: every DataItem names an HDF5 dataset that
// exists with as many values as its Dimensions say; the liquid is a 3DRectMesh whose Dimensions
// (z, y, x) match its VX, VY, VZ edge arrays; the stored z edges are the stretched grid's.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "io/Hdf5.hpp"
#include "io/Snapshot.hpp"
#include "tests/io/RunScene.hpp"

using namespace bedshear;
namespace fs = std::filesystem;

namespace {

const std::string kScene = R"(
[domain]
size = [0.012, 0.009, 0.01]
lid_velocity = [[0.0, 0.01]]
[[materials]]
name = "glass"
[[grains]]
species = "s"
material = "glass"
positions = [[0.006, 0.004, 0.002], [0.003, 0.004, 0.006]]
diameters = [2e-3]
[effects.gravity]
[effects.walls]
[effects.fluid]
cells = [4, 3, 5]
z_stretch = 3.0
[effects.void_fraction]
[effects.drag]
[run]
dt = 1e-6
coupling_interval = 50
end_time = 2e-4
[output]
snapshot_interval = 1e-4
)";

std::vector<std::size_t> dims(const std::string& text) {
  std::vector<std::size_t> d;
  std::istringstream in(text);
  for (std::size_t v; in >> v;) d.push_back(v);
  return d;
}

}  // namespace

TEST(Xdmf, EveryDataItemResolvesAndTheLiquidIsARectilinearGrid) {
  const test::FinishedRun r = test::run_scene(kScene, "bedshear_test_xdmf");
  const fs::path& dir = r.dir;
  std::ifstream x(dir / "run.xmf");
  std::stringstream ss;
  ss << x.rdbuf();
  const std::string xmf = ss.str();

  const std::regex item(
      "<DataItem Dimensions=\"([^\"]+)\" NumberType=\"(\\w+)\"[^>]*>([^:<]+):/([^<]+)</DataItem>");
  std::size_t items = 0;
  for (std::sregex_iterator m(xmf.begin(), xmf.end(), item), end; m != end; ++m, ++items) {
    const auto d = dims((*m)[1].str());
    std::size_t count = 1;
    for (auto v : d) count *= v;
    const h5::File f = h5::File::open((dir / (*m)[3].str()).string());
    const std::string set = (*m)[4].str();
    ASSERT_TRUE(f.exists(set)) << set;
    const std::size_t n = (*m)[2].str() == "Int" ? f.read_int(set).size() : f.read_real(set).size();
    EXPECT_EQ(n, count) << set;
  }
  EXPECT_GT(items, 20u);

  std::set<std::string> names;
  const std::regex attr("<Attribute Name=\"([^\"]+)\"");
  for (std::sregex_iterator m(xmf.begin(), xmf.end(), attr), end; m != end; ++m)
    names.insert((*m)[1].str());
  for (const char* n :
       {"radius", "velocity", "species", "velocity_at_centres", "alpha", "pressure"})
    EXPECT_TRUE(names.count(n)) << n;

  // 3DRectMesh Dimensions are the point counts (z, y, x): the edge arrays' lengths.
  const std::regex rect("TopologyType=\"3DRectMesh\" Dimensions=\"(\\d+) (\\d+) (\\d+)\"");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(xmf, m, rect));
  EXPECT_EQ(m[1].str() + " " + m[2].str() + " " + m[3].str(), "6 4 5");
  const auto snaps = list_snapshots(dir.string());
  ASSERT_EQ(snaps.size(), 3u);
  std::size_t liquid = 0;
  for (std::size_t p = 0; (p = xmf.find("Name=\"liquid_t", p)) != std::string::npos; ++p) ++liquid;
  EXPECT_EQ(liquid, snaps.size());

  // The stored edges: x uniform, z geometric with top cell / bottom cell = z_stretch.
  const h5::File f = h5::File::open(snaps.back());
  const auto ex = f.read_real("fluid/grid/x"), ez = f.read_real("fluid/grid/z");
  ASSERT_EQ(ex.size(), 5u);
  ASSERT_EQ(ez.size(), 6u);
  for (int i = 0; i <= 4; ++i) EXPECT_NEAR(ex[i], 0.003 * i, 1e-15);
  EXPECT_EQ(ez.front(), 0.0);
  EXPECT_EQ(ez.back(), 0.01);
  EXPECT_NEAR((ez[5] - ez[4]) / (ez[1] - ez[0]), 3.0, 1e-12);
  const double ratio = std::pow(3.0, 0.25);
  for (int k = 1; k < 4; ++k) EXPECT_NEAR((ez[k + 1] - ez[k]) / (ez[k] - ez[k - 1]), ratio, 1e-12);
  EXPECT_EQ(f.attribute_int("fluid", "nx"), 4);
  EXPECT_EQ(f.attribute_int("fluid", "nz"), 5);
  fs::remove_all(dir);
}
