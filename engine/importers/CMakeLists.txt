# Importers of recordings made elsewhere (issue 21, docs/IMPORT.md): HOT3D /
# Project Aria, and any lab's CSV logs through a JSON mapping file.
# assimp reads the HOT3D object meshes' bounds; found GLOBAL so that the
# executables linking this static library (tests, CLI) see its target too.
find_package(assimp REQUIRED GLOBAL)
intentscope_engine_module(importers
  SOURCES import_result.cpp study_folder.cpp units_axes.cpp source_table.cpp aligned_streams.cpp mapped_csv.cpp
          grasp_derivation.cpp mesh_bounds.cpp aria.cpp hot3d.cpp option_text.cpp
  DEPENDS intentscope::study intentscope::scene intentscope::common
  PRIVATE_DEPENDS nlohmann_json::nlohmann_json fmt::fmt assimp::assimp)
