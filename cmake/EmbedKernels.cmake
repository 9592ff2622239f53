# Turns kernels/*.cl into one C++ file that maps a file name to its source text,
# so the binary carries its kernels and needs no install path at run time.
# The .cl files stay plain OpenCL C (they compile on their own with default -D values).

function(gcstream_embed_kernels output)
  set(sources ${ARGN})
  add_custom_command(
    OUTPUT ${output}
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${output} "-DSOURCES=${sources}"
            -P ${CMAKE_SOURCE_DIR}/cmake/EmbedKernelsScript.cmake
    DEPENDS ${sources} ${CMAKE_SOURCE_DIR}/cmake/EmbedKernelsScript.cmake
    COMMENT "Embedding OpenCL kernels"
    VERBATIM)
  set_source_files_properties(${output} PROPERTIES GENERATED TRUE)
endfunction()
