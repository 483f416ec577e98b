# The importers: units and axes, the grasp rule, mapped CSV (a Unity-style
# round trip of a small simulated study, a ROS-style log, every bad-input
# case), the worked examples of docs/IMPORT.md and the HOT3D excerpt in
# ../shared (skipped where it is absent); the text forms of the HOT3D options
# the CLI and the desktop tool parse alike.
intentscope_add_test(importers_test
  SOURCES units_axes_test.cpp grasp_derivation_test.cpp mapped_csv_test.cpp hot3d_test.cpp
          worked_examples_test.cpp option_text_test.cpp
  LIBS intentscope::importers intentscope::sim intentscope::features intentscope_test_support
       nlohmann_json::nlohmann_json fmt::fmt)
