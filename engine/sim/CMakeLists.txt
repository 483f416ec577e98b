intentscope_engine_module(sim
  SOURCES layout.cpp minimum_jerk.cpp participant_model.cpp trial_simulator.cpp trial_hands.cpp
          trial_gaze.cpp simulate.cpp
          demo_study.cpp
  DEPENDS intentscope::study intentscope::scene intentscope::common
  PRIVATE_DEPENDS fmt::fmt)
# Where DefaultScenePath() looks for resources/scenes/pick-place-12.json.
include(GNUInstallDirs)
target_compile_definitions(intentscope_sim PRIVATE
  INTENTSCOPE_SIM_SOURCE_RESOURCE_DIR="${PROJECT_SOURCE_DIR}/resources"
  INTENTSCOPE_SIM_INSTALL_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/intentscope")
