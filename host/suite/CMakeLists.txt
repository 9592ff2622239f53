# Suites: grids of runs, their plan and manifest, the local and Slurm executors, the
# states of their runs. On top of the engine, beside run/ (it drives `gcstream run`
# processes and reads their run directories).
gcstream_folder_library(suite DEPENDS gcstream_config gcstream_io gcstream_potential gcstream_util nlohmann_json::nlohmann_json)
