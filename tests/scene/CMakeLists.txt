bedshear_test(scene tests_scene_errors.cpp tests_only_named_effects.cpp tests_from_snapshot.cpp
  tests_grain_motion.cpp)
