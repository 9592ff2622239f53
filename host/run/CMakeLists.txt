# The run driver: scenario set-up from a config, the integration loop, diagnostics,
# checkpoints and the run directory. The top of the engine: it also uses analysis/.
gcstream_folder_library(run DEPENDS gcstream_analysis gcstream_cl gcstream_config gcstream_ic gcstream_io gcstream_potential gcstream_sim nlohmann_json::nlohmann_json
                        gcstream_util)
