# The run driver: scenario set-up from a config, the integration loop, diagnostics,
# checkpoints and the run directory. The top of the engine: it also uses analysis/.
gcstream_folder_library(run DEPENDS gcstream_analysis gcstream_cl gcstream_config gcstream_external gcstream_gravity
                        gcstream_ic gcstream_integrate gcstream_io gcstream_particles gcstream_potential gcstream_util
                        nlohmann_json::nlohmann_json)
