# Golden-image tests: one per scene in scenes/, its blessed frames rendered again and compared.
# A scene added without golden frames fails here until scripts/bless_golden.sh is run.
file(GLOB golden_scenes CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenes/*.json)
foreach(scene IN LISTS golden_scenes)
  get_filename_component(scene_name ${scene} NAME_WE)
  pace_add_end_to_end_test("golden: ${scene_name}"
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_golden.sh $<TARGET_FILE:pace> ${scene})
endforeach()
# Golden frames left behind by a scene that was renamed or removed.
pace_add_end_to_end_test("golden: every frame belongs to a scene"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_golden.sh --orphans ${PROJECT_SOURCE_DIR}/scenes)
# The checker itself fails on incomplete or stale golden frames.
pace_add_end_to_end_test("golden: the checker fails on missing or stale frames"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_golden_selftest.sh ${PROJECT_SOURCE_DIR})
