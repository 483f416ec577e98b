intentscope_engine_module(study
  SOURCES study.cpp labels.cpp study_files.cpp stream_alignment.cpp study_load.cpp study_save.cpp labels_io.cpp label_rules.cpp
          csv_cells.cpp json_locate.cpp eaf_io.cpp label_versions.cpp label_edits.cpp
  DEPENDS intentscope::scene intentscope::common
  PRIVATE_DEPENDS nlohmann_json::nlohmann_json fmt::fmt)
