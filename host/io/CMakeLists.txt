# Files: the YAML config schema, HDF5 snapshots and checkpoints, text snapshots,
# restart settings.
gcstream_folder_library(io DEPENDS gcstream_ic gcstream_sim gcstream_util ${HDF5_C_LIBRARIES} yaml-cpp)
target_include_directories(gcstream_io PUBLIC ${HDF5_C_INCLUDE_DIRS} ${CMAKE_BINARY_DIR}/generated)
