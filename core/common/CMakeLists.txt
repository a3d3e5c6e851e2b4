add_library(bedshear_common Schema.cpp Params.cpp ParamCheck.cpp Suggest.cpp MemoryBudget.cpp)
add_library(bedshear::common ALIAS bedshear_common)
target_include_directories(bedshear_common PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(bedshear_common PUBLIC fmt::fmt PRIVATE bedshear_warnings)
