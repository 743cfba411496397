# MuJoCo 2.2.2 from Debian 12 (libmujoco-dev), for the dynamics cross-check and the
# speed comparison. Its exported target lists /usr/include/libqhull_r/ as an include
# directory although nothing of MuJoCo's public headers needs it and the package does not
# depend on libqhull-dev; CMake refuses a missing imported include directory, so keep only
# the directories that exist.
find_package(mujoco REQUIRED)
get_target_property(_mujoco_includes mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
set(_mujoco_existing_includes "")
foreach(_dir IN LISTS _mujoco_includes)
  if(EXISTS "${_dir}")
    list(APPEND _mujoco_existing_includes "${_dir}")
  endif()
endforeach()
set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_mujoco_existing_includes}")
