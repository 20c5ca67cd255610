# tools/run/: the application layer. Running a sweep study or an optimize study on this process's
# threads or on a run's ranks (the TaskRanks interface, its one-process implementation, the byte
# codec and the task encodings), as library calls that return their summaries.
add_library(theo_run STATIC
  interrupt.cpp optimize_study.cpp optimize_tasks.cpp sweep_study.cpp sweep_tasks.cpp task_ranks.cpp)
target_include_directories(theo_run PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(theo_run PUBLIC theo_results)
