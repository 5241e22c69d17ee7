wetdem_add_catch_test(test_scene LABELS unit SOURCES test_scene_parse.cpp test_scene_random.cpp test_scene_keys.cpp)

# docs/scene-keys.md is rendered from model/scene/keys.hpp; this test fails when it is out of date.
add_executable(scene_keys_doc scene_keys_doc.cpp)
target_link_libraries(scene_keys_doc PRIVATE wetdem::model wetdem_warnings)
add_test(NAME scene-keys-doc COMMAND scene_keys_doc --check ${PROJECT_SOURCE_DIR}/docs/scene-keys.md)
set_tests_properties(scene-keys-doc PROPERTIES LABELS unit)

# [packing] kind = "file" (examples/packing-file.*, tests/scene/data) and the progress reports.
wetdem_add_catch_test(test_scene_files LABELS unit SOURCES test_packing_file.cpp test_progress.cpp)
target_compile_definitions(test_scene_files PRIVATE WETDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME "cli: run progress lines leave the files unchanged"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_progress.sh $<TARGET_FILE:wetdem>
                 ${CMAKE_CURRENT_SOURCE_DIR}/progress-relaxed.toml ${CMAKE_CURRENT_BINARY_DIR}/progress)
set_tests_properties("cli: run progress lines leave the files unchanged" PROPERTIES LABELS unit)
