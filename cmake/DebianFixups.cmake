# Debian 12's OpenImageIO package config lists /usr/include/opencv4 among its include directories even
# though OIIO's headers do not need OpenCV, and CMake refuses a target with a missing include path.
# Keep only the directories that exist rather than install OpenCV for nothing.
function(hashire_drop_missing_include_dirs target)
  get_target_property(dirs ${target} INTERFACE_INCLUDE_DIRECTORIES)
  if(NOT dirs)
    return()
  endif()
  set(kept "")
  foreach(dir IN LISTS dirs)
    if(EXISTS "${dir}" OR dir MATCHES "^\\$<")
      list(APPEND kept "${dir}")
    endif()
  endforeach()
  set_target_properties(${target} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${kept}")
endfunction()
