# Every dependency comes from a Debian 12 package; scripts/setup.sh installs them.
find_package(glm REQUIRED)

if(PACE_BUILD_RENDERER)
# The renderer and the tools need these; anim needs none of them.
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)
find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(OpenImageIO REQUIRED)
find_package(ZLIB REQUIRED)  # the review page's inline pass previews (tools/review)
find_package(OpenEXR 3 REQUIRED)  # EXR frames are written through OpenEXR directly
find_package(TinyGLTF REQUIRED)

# Debian's OpenImageIO target names /usr/include/opencv4, which libopenimageio-dev does not install;
# CMake refuses a target whose include directory does not exist. Drop the missing entries.
foreach(oiio_target OpenImageIO::OpenImageIO OpenImageIO::OpenImageIO_Util)
  if(TARGET ${oiio_target})
    foreach(property INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
      get_target_property(dirs ${oiio_target} ${property})
      if(dirs)
        set(kept "")
        foreach(dir IN LISTS dirs)
          if(NOT dir MATCHES "opencv4" OR EXISTS "${dir}")
            list(APPEND kept "${dir}")
          endif()
        endforeach()
        set_target_properties(${oiio_target} PROPERTIES ${property} "${kept}")
      endif()
    endforeach()
  endif()
endforeach()
endif()

if(PACE_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED)
  include(Catch)
endif()
if(PACE_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
