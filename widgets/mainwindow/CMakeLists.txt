# The main window, its settings and languages.
target_sources(intentscope_widgets PRIVATE
  app_settings.cpp
  app_settings.h
  analysis_controller.cpp
  analysis_controller.h
  figure_controller.cpp
  figure_controller.h
  label_controller.cpp
  label_controller.h
  language_menu.cpp
  language_menu.h
  main_window.cpp
  main_window.h
  model_controller.cpp
  model_controller.h
  shortcuts_dialog.cpp
  shortcuts_dialog.h
  translations.cpp
  translations.h
)
