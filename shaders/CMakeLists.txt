# GLSL compiled to SPIR-V at build time and embedded into polis_shaders as uint32_t arrays:
# no .spv files on disk at run time, no paths relative to the working directory.
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

# Entry points are *.vert/*.frag/*.comp here; *.glsl and *.h under shared/ are headers, tracked
# through glslang's depfile so that editing a header rebuilds exactly the shaders including it.
file(GLOB shader_sources CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.vert
  ${CMAKE_CURRENT_SOURCE_DIR}/*.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/*.comp)

set(spirv_headers)
set(spirv_includes "")
set(spirv_table "")
foreach(source ${shader_sources})
  get_filename_component(file_name ${source} NAME)
  string(MAKE_C_IDENTIFIER "kSpirv_${file_name}" symbol)
  set(header ${CMAKE_CURRENT_BINARY_DIR}/spirv/${file_name}.h)
  add_custom_command(
    OUTPUT ${header}
    COMMAND ${GLSLANG_VALIDATOR} -V --target-env vulkan1.2 --quiet
            -I${CMAKE_CURRENT_SOURCE_DIR}
            --vn ${symbol} --depfile ${header}.d -o ${header} ${source}
    DEPENDS ${source}
    DEPFILE ${header}.d
    COMMENT "GLSL -> SPIR-V ${file_name}"
    VERBATIM)
  list(APPEND spirv_headers ${header})
  string(APPEND spirv_includes "#include \"spirv/${file_name}.h\"\n")
  string(APPEND spirv_table "    {\"${file_name}\", ${symbol}, sizeof(${symbol})},\n")
endforeach()

configure_file(embedded_shaders.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp @ONLY)

# GLSL text for shaders composed at run time (facade grammars): the shared headers and runtime/.
file(GLOB_RECURSE text_sources CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
  ${CMAKE_CURRENT_SOURCE_DIR}/shared/*.glsl ${CMAKE_CURRENT_SOURCE_DIR}/shared/*.h
  ${CMAKE_CURRENT_SOURCE_DIR}/runtime/*.glsl ${CMAKE_CURRENT_SOURCE_DIR}/runtime/*.frag)
set(text_inputs)
foreach(relative ${text_sources})
  list(APPEND text_inputs ${CMAKE_CURRENT_SOURCE_DIR}/${relative})
endforeach()
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/embedded_sources.cpp
  COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR} "-DFILES=${text_sources}"
          -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/embedded_sources.cpp
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  DEPENDS ${text_inputs} ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  COMMENT "Embedding GLSL sources for run-time composition"
  VERBATIM)

add_library(polis_shaders STATIC ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_sources.cpp ${spirv_headers})
target_include_directories(polis_shaders
  PUBLIC ${PROJECT_SOURCE_DIR}
  PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
