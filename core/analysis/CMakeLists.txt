add_library(bedshear_analysis Gci.cpp AnalysisOptions.cpp BedAnalysis.cpp BedLevels.cpp
  BlockAverage.cpp ContactAngles.cpp ContactEnds.cpp Rheology.cpp Segregation.cpp
  SpaceProfiles.cpp TrackedGrains.cpp WindowEstimates.cpp AnalysisOutput.cpp AnalysisSummary.cpp)
add_library(bedshear::analysis ALIAS bedshear_analysis)
target_link_libraries(bedshear_analysis PUBLIC bedshear::io PRIVATE fmt::fmt bedshear_warnings)
