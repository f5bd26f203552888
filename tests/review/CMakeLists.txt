# review_tests: pace_review in process — the page's data and folder, the file watcher, the live session,
# the timing editor and the edit guard.
# test_pass_previews.cpp includes OpenImageIO, whose bundled fmt calls an unqualified compare(): after
# the other files' `using namespace pace` (which names pace::compare) the sanitizer pass's unity build
# cannot parse it, so it compiles alone.
set_source_files_properties(test_pass_previews.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
add_executable(review_tests test_file_watcher.cpp test_live_session.cpp test_pass_previews.cpp test_review_page.cpp
                            test_timing_editor.cpp)
target_compile_definitions(review_tests PRIVATE PACE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(review_tests PRIVATE pace_review pace_test_support OpenImageIO::OpenImageIO fmt::fmt ZLIB::ZLIB)
pace_test_cases(review_tests TEST_PREFIX "review: ")
