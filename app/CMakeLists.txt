add_executable(bedshear main.cpp Run.cpp Verify.cpp Info.cpp Render.cpp Analyze.cpp Import.cpp
  ExportLiggghts.cpp Estimate.cpp Gci.cpp CostReport.cpp SceneOptions.cpp RenderFigures.cpp)
target_include_directories(bedshear PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bedshear PRIVATE bedshear::verification bedshear::scene bedshear::io bedshear::render bedshear::analysis bedshear::interop
                      CLI11::CLI11 fmt::fmt bedshear_warnings)
target_compile_definitions(bedshear PRIVATE BEDSHEAR_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts")
