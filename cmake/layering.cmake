# The layering rules of docs/architecture.md, checked at configure time so that a change that
# breaks one fails the build instead of eroding it:
#   - engine/ knows no city: polis_engine links neither polis_city, polis_importers,
#     polis_records nor polis_grammar (nor anything that does), and no engine source includes
#     their headers;
#   - importers/ does not link the grammar compiler (only the facade vocabulary);
#   - city/, importers/, grammar/, traffic/ and support/ know no Vulkan: nothing they link
#     brings Vulkan, and no source of theirs includes a Vulkan header; traffic/ links no city.

# Every target `target` links, directly or through others, into `out`.
function(polis_link_closure target out)
  set(seen "")
  set(queue ${target})
  while(queue)
    list(POP_FRONT queue current)
    if(NOT TARGET ${current} OR current IN_LIST seen)
      continue()
    endif()
    list(APPEND seen ${current})
    get_target_property(type ${current} TYPE)
    set(links "")
    if(NOT type STREQUAL "INTERFACE_LIBRARY")
      get_target_property(direct ${current} LINK_LIBRARIES)
      if(direct)
        list(APPEND links ${direct})
      endif()
    endif()
    get_target_property(interface ${current} INTERFACE_LINK_LIBRARIES)
    if(interface)
      list(APPEND links ${interface})
    endif()
    foreach(link ${links})
      # $<LINK_ONLY:x> from static libraries' private links
      string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" link "${link}")
      list(APPEND queue ${link})
    endforeach()
  endwhile()
  list(REMOVE_ITEM seen ${target})
  set(${out} ${seen} PARENT_SCOPE)
endfunction()

function(polis_forbid_links target)
  if(NOT TARGET ${target})
    return()
  endif()
  polis_link_closure(${target} closure)
  foreach(forbidden ${ARGN})
    if(forbidden IN_LIST closure)
      message(FATAL_ERROR "layering: ${target} must not link ${forbidden} (cmake/layering.cmake)")
    endif()
  endforeach()
endfunction()

# No source under `folder` includes a header matching `pattern` (an #include line regex).
function(polis_forbid_includes folder pattern why)
  file(GLOB_RECURSE sources ${PROJECT_SOURCE_DIR}/${folder}/*.cpp ${PROJECT_SOURCE_DIR}/${folder}/*.hpp
       ${PROJECT_SOURCE_DIR}/${folder}/*.h)
  foreach(source ${sources})
    file(STRINGS ${source} hits REGEX "^[ \t]*#[ \t]*include[ \t]*${pattern}")
    if(hits)
      list(GET hits 0 hit)
      file(RELATIVE_PATH relative ${PROJECT_SOURCE_DIR} ${source})
      message(FATAL_ERROR "layering: ${relative}: ${hit}: ${why} (cmake/layering.cmake)")
    endif()
  endforeach()
endfunction()

function(polis_check_layering)
  polis_forbid_links(polis_engine polis_city polis_importers polis_records polis_grammar)
  polis_forbid_includes(engine "[<\"](city|importers|grammar|scene|apps)/" "the engine knows no city")
  polis_forbid_links(polis_importers polis_grammar)
  foreach(target polis_records polis_importers polis_city polis_grammar polis_facade_vocabulary
                 polis_traffic polis_support)
    polis_forbid_links(${target} Vulkan::Vulkan polis_engine polis_shaders)
  endforeach()
  # The simulation knows no city model either: streets reach it as an OSM file.
  polis_forbid_links(polis_traffic polis_city polis_grammar)
  foreach(folder city importers grammar traffic support)
    polis_forbid_includes(${folder} "[<\"](vulkan/|engine/)" "${folder}/ knows no Vulkan")
  endforeach()
  polis_forbid_includes(scene "[<\"]apps/" "scene/ is below the commands")
endfunction()
