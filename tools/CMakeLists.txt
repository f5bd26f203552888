# tools: the `pace` command line. The subcommands are the pace_cli library (cli/); the executable
# is main() alone.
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
