# tools: the capability libraries that the `pace` command line (and anything else: a server, a
# binding) builds on, then the command line itself. Each library uses only those above it.
#   pace_measure   how evenly things move: speed samples and reports for scene paths and glTF nodes
#   pace_compare   frames and sequences compared with idiff's semantics, and the report
#   pace_pictures  pictures of motion and sequences: canvas, speed plot, strobe, contact sheet, GIF, movie
#   pace_review    the review page, its folder, its speed panel, and the live session `pace serve` runs
#   pace_farm      a sequence on a cluster: chunks, the job, the scheduler interface and Slurm
#   pace_cli_core  the command line's machinery and exit codes, render and export
#   pace_cli       the other subcommands: option binding, nothing else
# The `pace` executable links pace_cli_core; pace_cli is the module pace_tools.so it loads on demand
# (docs/executables.md). The module sits where an install puts it, relative to the executable:
# <bin>/../<libdir>/pace/ (the build tree mirrors it: build/tools/pace, build/<libdir>/pace/).
include(GNUInstallDirs)
file(RELATIVE_PATH PACE_TOOL_MODULE_FROM_BINDIR ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_FULL_LIBDIR}/pace/pace_tools.so)
add_subdirectory(measure)
add_subdirectory(compare)
add_subdirectory(pictures)
add_subdirectory(review)
add_subdirectory(farm)
add_subdirectory(cli)

add_executable(pace pace/main.cpp)
target_link_libraries(pace PRIVATE pace_cli_core pace_warnings)
add_library(pace_tools MODULE pace/tool_module.cpp)
target_link_libraries(pace_tools PRIVATE pace_cli pace_warnings)
get_filename_component(tool_module_directory ${CMAKE_CURRENT_BINARY_DIR}/${PACE_TOOL_MODULE_FROM_BINDIR} DIRECTORY)
set_target_properties(pace_tools PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${tool_module_directory})
# Whatever builds or runs pace (the tests, scripts) gets the module with it.
add_dependencies(pace pace_tools)

# The build tree mirrors an installed tree, so that build/tools/pace finds the default scene in
# build/share/pace/scenes exactly as <prefix>/bin/pace finds <prefix>/share/pace/scenes.
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/share/pace)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/scenes ${PROJECT_BINARY_DIR}/share/pace/scenes SYMBOLIC)

install(TARGETS pace RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS pace_tools LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/pace)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/pace/scenes)
