# Editing the labels (issue 19): the undoable label document, saving and
# autosave, and the segment track under the timelines.
target_sources(intentscope_widgets PRIVATE
  label_document.cpp
  label_document.h
  segment_actions.cpp
  segment_actions.h
  segment_track.cpp
  segment_track.h
  label_store.cpp
  label_store.h
)
