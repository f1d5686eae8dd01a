# Defines ritstar::ompl_library, an imported target for OMPL 1.5 (Debian 12's libompl-dev), from
# the variables of OMPL's own package configuration (find_package(ompl) before this). Included by
# the build and by the installed ritstarConfig.cmake, so that both link OMPL the same way.
#
# Link libompl alone: Debian 12's OMPL_LIBRARIES also names Boost development symlinks
# (libboost_serialization.so, libboost_filesystem.so, libboost_system.so) that only the
# libboost-*-dev packages install, and libompl-dev does not depend on them; libompl.so carries its
# own Boost and ODE dependencies (DT_NEEDED), and neither we nor RITstar's users call them through
# our headers. So a consumer links on a machine with libompl-dev alone.
if(NOT TARGET ritstar::ompl_library)
  find_library(RITSTAR_OMPL_LIBRARY NAMES ompl PATHS ${OMPL_LIBRARY_DIRS} NO_DEFAULT_PATH)
  if(NOT RITSTAR_OMPL_LIBRARY)
    message(FATAL_ERROR "libompl.so not found in OMPL_LIBRARY_DIRS (${OMPL_LIBRARY_DIRS}): install libompl-dev")
  endif()
  add_library(ritstar::ompl_library UNKNOWN IMPORTED)
  # OMPL's include directories (with Boost's and Eigen's) as system headers of the consumer, so
  # OMPL's own warnings stay out of ours.
  set_target_properties(ritstar::ompl_library PROPERTIES
    IMPORTED_LOCATION "${RITSTAR_OMPL_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}")
endif()
