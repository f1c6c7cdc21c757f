# hashire links no OpenImageIO: its start maps a few dozen libraries, not OIIO's 250, which load with
# libhashire_images.so on the first image (renderer/image_library.h). Asks the dynamic loader what
# it would map, as ldd does, without running hashire.
execute_process(COMMAND ${CMAKE_COMMAND} -E env LD_TRACE_LOADED_OBJECTS=1 ${HASHIRE} OUTPUT_VARIABLE libraries RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "the loader could not list hashire's libraries (${status}): ${libraries}")
endif()
if(libraries MATCHES "libOpenImageIO")
  message(FATAL_ERROR "hashire maps OpenImageIO at start; only libhashire_images.so may link it:\n${libraries}")
endif()
