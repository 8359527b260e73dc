# ompl_deform_add_module(<name> DEPS <targets...> [SOURCES <files...>] [PCH <headers...>])
# Builds src/ompl_deform/<name>/*.cpp into library ompl_deform_<name> with alias
# ompl_deform::<name>, installs it and its headers, and exports it. PCH: heavy headers the
# module's sources share, precompiled when OMPL_DEFORM_PCH is on.
function(ompl_deform_add_module name)
  cmake_parse_arguments(ARG "" "" "DEPS;SOURCES;PCH" ${ARGN})
  if(ARG_SOURCES)
    set(srcs ${ARG_SOURCES})
  else()
    file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  endif()
  set(target ompl_deform_${name})
  add_library(${target} ${srcs})
  add_library(ompl_deform::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${target} PUBLIC ${ARG_DEPS})
  if(OMPL_DEFORM_PCH AND ARG_PCH)
    target_precompile_headers(${target} PRIVATE ${ARG_PCH})
  endif()
  install(TARGETS ${target} EXPORT ompl_deformTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  get_filename_component(dir ${CMAKE_CURRENT_SOURCE_DIR} NAME)
  file(GLOB hdrs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
  install(FILES ${hdrs} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ompl_deform/${dir})
endfunction()
