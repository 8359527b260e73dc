# ompl_deform_add_module(<name> DEPS <targets...> [SOURCES <files...>] [PCH <headers...>]
#                        [INTERNAL <headers...>])
# Builds src/ompl_deform/<name>/*.cpp into library ompl_deform_<name> with alias
# ompl_deform::<name> (shared unless BUILD_SHARED_LIBS is off), installs it and its headers
# except the INTERNAL ones (used only by the module's own sources), and exports it as the
# package component <name> (file ompl_deform_<name>Targets.cmake). PCH: heavy headers the
# module's sources share, precompiled when OMPL_DEFORM_PCH is on.
function(ompl_deform_add_module name)
  cmake_parse_arguments(ARG "" "" "DEPS;SOURCES;PCH;INTERNAL" ${ARGN})
  if(ARG_SOURCES)
    set(srcs ${ARG_SOURCES})
  else()
    file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  endif()
  set(target ompl_deform_${name})
  add_library(${target} ${srcs})
  add_library(ompl_deform::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name}
    VERSION ${PROJECT_VERSION}
    SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
    $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/src>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${target} PUBLIC ${ARG_DEPS})
  # Programs linking a sanitized library need the sanitizer runtime too.
  if(OMPL_DEFORM_SANITIZE)
    target_link_options(${target} INTERFACE -fsanitize=address,undefined)
  elseif(OMPL_DEFORM_TSAN)
    target_link_options(${target} INTERFACE -fsanitize=thread)
  endif()
  if(OMPL_DEFORM_PCH AND ARG_PCH)
    target_precompile_headers(${target} PRIVATE ${ARG_PCH})
  endif()
  install(TARGETS ${target} EXPORT ompl_deform_${name}Targets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(EXPORT ompl_deform_${name}Targets NAMESPACE ompl_deform::
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ompl_deform)
  get_filename_component(dir ${CMAKE_CURRENT_SOURCE_DIR} NAME)
  file(GLOB hdrs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
  foreach(internal ${ARG_INTERNAL})
    if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${internal})
      message(FATAL_ERROR "ompl_deform_add_module(${name}): INTERNAL header ${internal} "
        "does not exist")
    endif()
    list(REMOVE_ITEM hdrs ${CMAKE_CURRENT_SOURCE_DIR}/${internal})
  endforeach()
  install(FILES ${hdrs} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ompl_deform/${dir})
  set_property(GLOBAL APPEND PROPERTY OMPL_DEFORM_MODULES ${name})
endfunction()
