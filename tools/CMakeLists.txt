# tools: the capability libraries that the `pace` command line (and anything else: a server, a
# binding) builds on, then the command line itself. Each library uses only those above it.
#   pace_measure   how evenly things move: speed samples and reports for scene paths and glTF nodes
#   pace_compare   frames and sequences compared with idiff's semantics, and the report
#   pace_pictures  pictures of motion and sequences: canvas, speed plot, strobe, contact sheet, GIF, movie
#   pace_review    the review page, its folder, its speed panel, and the live session `pace serve` runs
#   pace_farm      a sequence on a cluster: chunks, the job, the scheduler interface and Slurm
#   pace_cli       the subcommands: option binding and exit codes, nothing else
add_subdirectory(measure)
add_subdirectory(compare)
add_subdirectory(pictures)
add_subdirectory(review)
add_subdirectory(farm)
add_subdirectory(cli)

add_executable(pace pace/main.cpp)
target_link_libraries(pace PRIVATE pace_cli pace_warnings)

# The build tree mirrors an installed tree, so that build/tools/pace finds the default scene in
# build/share/pace/scenes exactly as <prefix>/bin/pace finds <prefix>/share/pace/scenes.
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/share/pace)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/scenes ${PROJECT_BINARY_DIR}/share/pace/scenes SYMBOLIC)

include(GNUInstallDirs)
install(TARGETS pace RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/pace/scenes)
