add_library(bedshear_interop LiggghtsDump.cpp LiggghtsFrame.cpp LiggghtsImport.cpp
  LiggghtsMapping.cpp LiggghtsDeck.cpp)
add_library(bedshear::interop ALIAS bedshear_interop)
target_link_libraries(bedshear_interop PUBLIC bedshear::scene bedshear::io PRIVATE fmt::fmt bedshear_warnings)
