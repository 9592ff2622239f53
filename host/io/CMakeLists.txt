# Files: HDF5 snapshots and checkpoints, text snapshots, the run directory's names and
# atomic writes.
gcstream_folder_library(io DEPENDS gcstream_util nlohmann_json::nlohmann_json Threads::Threads ${HDF5_C_LIBRARIES})
target_include_directories(gcstream_io PUBLIC ${HDF5_C_INCLUDE_DIRS} ${CMAKE_BINARY_DIR}/generated)
