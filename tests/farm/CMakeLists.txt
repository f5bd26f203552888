# farm_tests: pace_farm in process — chunks, the job file, status from the files on disk, and the
# Slurm queue against a fake scheduler's recorded commands.
add_executable(farm_tests test_farm_chunks.cpp test_farm_job.cpp test_farm_status.cpp test_slurm_queue.cpp)
target_link_libraries(farm_tests PRIVATE pace_farm pace_test_support fmt::fmt)
pace_test_cases(farm_tests TEST_PREFIX "farm: ")
