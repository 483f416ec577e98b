# Figure export (issue 20): any chart of the window to PNG/SVG/PDF at a
# chosen size, with its data as CSV beside it, and the dialog that asks.
target_sources(intentscope_widgets PRIVATE
  chart_view_csv.cpp
  chart_view_csv.h
  figure_export.cpp
  figure_export.h
  figure_export_dialog.cpp
  figure_export_dialog.h
)
