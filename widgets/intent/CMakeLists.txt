# Training and model files from the desktop tool.
target_sources(intentscope_widgets PRIVATE
  feature_table_memory.h
  model_files.cpp
  model_files.h
  model_trainer.cpp
  model_trainer.h
)
