# The run configuration: the typed parameter schema and RunConfig (YAML parameter
# files, -P overrides), what a restart may change, and the paper's named subhalo models
# and Table 1 that presets resolve from. Below every folder that reads a parameter.
gcstream_folder_library(config DEPENDS yaml-cpp)
