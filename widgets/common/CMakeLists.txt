# What several widgets share and no single one owns: the worker-thread job.
target_sources(intentscope_widgets PRIVATE
  background_job.cpp
  background_job.h
)
