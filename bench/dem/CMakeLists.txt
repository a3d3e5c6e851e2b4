# DEM cost per grain per step on LIGGGHTS's own beds (run_peer.sh runs both side by side).
add_executable(bench_dem_peer BedFromDump.cpp bench_dem_peer.cpp)
target_include_directories(bench_dem_peer PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bench_dem_peer PRIVATE bedshear::dem bedshear::grains bedshear_warnings)

# Google Benchmark of one DEM step on the same beds (dump file from BEDSHEAR_BENCH_DUMP).
add_executable(bench_dem BedFromDump.cpp bench_dem.cpp)
target_include_directories(bench_dem PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bench_dem PRIVATE bedshear::dem benchmark::benchmark bedshear_warnings)

# DEM cost per grain-step from 1 000 to 100 000 grains: generated order, spatial order, separate
# tiles (scaling.sh).
add_executable(bench_dem_scaling BedFromDump.cpp TiledBed.cpp bench_dem_scaling.cpp)
target_include_directories(bench_dem_scaling PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bench_dem_scaling PRIVATE bedshear::dem bedshear::grains bedshear_warnings)
