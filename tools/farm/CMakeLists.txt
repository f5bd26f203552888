# pace_farm: a sequence rendered on a cluster — frames split into chunks, the job folder and its
# job.json, the scheduler interface (FarmQueue) with its Slurm implementation, status and submission.
pace_add_library(pace_farm
  SOURCES src/farm_chunks.cpp src/farm_job.cpp src/farm_queue.cpp src/farm_status.cpp src/farm_submit.cpp
          src/process.cpp src/slurm_queue.cpp
  PUBLIC pace_sequence pace_image nlohmann_json::nlohmann_json
  PRIVATE pace_pictures fmt::fmt)
