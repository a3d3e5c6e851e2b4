# render: off-screen pictures of beds and contact networks (OSMesa, no display needed).
# Takes plain Snapshot data from core/io/Snapshot.hpp; never reads a run's file itself.
find_package(Freetype REQUIRED)
find_package(Fontconfig REQUIRED)

add_library(bedshear_render
  RenderOptions.cpp ColourMap.cpp ColourMapData.cpp Image.cpp Png.cpp Camera.cpp Marks.cpp DrawList.cpp
  OsMesaContext.cpp ImpostorShaders.cpp ImpostorPass.cpp AmbientOcclusion.cpp Text.cpp Overlay.cpp
  Renderer.cpp AngleRose.cpp
  Frames.cpp)
add_library(bedshear::render ALIAS bedshear_render)
target_include_directories(bedshear_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bedshear_render
  PUBLIC bedshear::common
  PRIVATE PkgConfig::OSMesa PNG::PNG Freetype::Freetype Fontconfig::Fontconfig fmt::fmt
          bedshear_warnings)
