// Writes the four views of a synthetic 10 000-grain bed to a folder: the pictures of
// docs/render.md. Usage: render_gallery <folder> [width height]
#include <fmt/format.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <vector>

#include "render/Render.hpp"
#include "tests/render/SyntheticBed.hpp"

using namespace bedshear;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: render_gallery <folder> [width height]\n";
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  std::filesystem::create_directories(dir);
  const Snapshot s = render::testing::synthetic_bed({});
  render::RenderOptions o;
  if (argc >= 4) {
    o.width = std::atoi(argv[2]);
    o.height = std::atoi(argv[3]);
  }
  // Highlight the large grain with the most contacts, like the paper's Fig. 8 insets.
  std::vector<int> count(s.grains.id.size(), 0);
  for (std::size_t c = 0; c < s.contacts.i.size(); ++c) {
    ++count[static_cast<std::size_t>(s.contacts.i[c])];
    if (s.contacts.j[c] >= 0) ++count[static_cast<std::size_t>(s.contacts.j[c])];
  }
  std::size_t best = 0;
  for (std::size_t k = 0; k < count.size(); ++k)
    if (s.grains.species[k] == 0 && count[k] > count[best]) best = k;
  o.highlight = {s.grains.id[best]};
  render::Renderer r;
  for (auto v :
       {render::View::Bed, render::View::Slab, render::View::Network, render::View::Highlight}) {
    o.view = v;
    const auto t0 = std::chrono::steady_clock::now();
    const render::Image img = r.render(s, o);
    const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const auto file = dir / fmt::format("{}.png", render::view_name(v));
    render::write_png(img, file.string());
    std::cout << fmt::format("{:<10} {} x {}  {:.2f} s  {}\n", render::view_name(v), o.width,
                             o.height, sec, file.string());
  }
  return 0;
}
