# The study browser and its model, study loading off the GUI thread.
target_sources(intentscope_widgets PRIVATE
  import_dialog.cpp
  import_dialog.h
  study_browser.cpp
  study_browser.h
  study_loader.cpp
  study_loader.h
  study_tree_model.cpp
  study_tree_model.h
)
