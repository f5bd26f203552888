# The installed pace package, as another project uses it: `cmake --install` of this build into a
# temporary prefix, then a consumer project (consumer/: no C++ standard of its own,
# find_package(pace), pace::anim) configured, built and run against it. Also in the anim-alone
# build (PACE_BUILD_RENDERER=OFF), where the install holds anim alone; with the renderer it must
# also hold the pace executable and its scenes.
pace_add_end_to_end_test("install: find_package(pace) and pace::anim in a consumer that sets no C++ standard"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer_test.sh ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR}
          ${CMAKE_CURRENT_SOURCE_DIR}/consumer ${CMAKE_CXX_COMPILER} ${PACE_BUILD_RENDERER})
