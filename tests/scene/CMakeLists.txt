bedshear_test(scene tests_scene_errors.cpp tests_hostile_scenes.cpp tests_scene_fuzz.cpp
  tests_runaway.cpp tests_only_named_effects.cpp tests_from_snapshot.cpp tests_grain_motion.cpp
  tests_make_effect.cpp tests_cases.cpp tests_cost_model.cpp tests_run_fuzz.cpp)
target_compile_definitions(test_scene PRIVATE BEDSHEAR_CASES_DIR="${PROJECT_SOURCE_DIR}/cases")
