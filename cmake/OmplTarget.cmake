# Defines the imported target ompl::ompl from OMPL's CMake variables when OMPL does not export
# it (OMPL 1.5 sets only OMPL_INCLUDE_DIRS and OMPL_LIBRARIES). Used by the build and by the
# installed package config, so that exported targets name ompl::ompl, not absolute paths.
if(NOT TARGET ompl::ompl)
  # Debian's OMPL_LIBRARIES carries a bare `ode` (no such library is needed): keep real files.
  set(_ompl_deform_ompl_libs)
  foreach(_lib ${OMPL_LIBRARIES})
    if(IS_ABSOLUTE "${_lib}" AND EXISTS "${_lib}")
      list(APPEND _ompl_deform_ompl_libs "${_lib}")
    endif()
  endforeach()
  add_library(ompl::ompl INTERFACE IMPORTED)
  set_target_properties(ompl::ompl PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES "${_ompl_deform_ompl_libs}")
  unset(_ompl_deform_ompl_libs)
endif()
