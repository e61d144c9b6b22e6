find_package(GTest REQUIRED)
include(GoogleTest)

# hybridcat_add_test_suite(<name> <sources...>): one GoogleTest binary per module, each case
# discovered by CTest.
function(hybridcat_add_test_suite name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE hybridcat::hybridcat GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  hybridcat_set_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(architecture)

hybridcat_add_test_suite(core_tests
  core/content_hash_test.cpp
  core/enum_names_test.cpp
  core/enum_tables_test.cpp
  core/format_test.cpp
  core/provenance_test.cpp
  core/result_test.cpp
  core/rng_test.cpp
  core/schema_test.cpp)

hybridcat_add_test_suite(knowledge_tests
  knowledge/category_test.cpp
  knowledge/interval_test.cpp
  knowledge/learner_allocation_test.cpp
  knowledge/learner_examples_test.cpp
  knowledge/learner_generalization_test.cpp
  knowledge/learner_improvements_test.cpp
  knowledge/learner_joint_fit_test.cpp
  knowledge/learner_decay_test.cpp
  knowledge/learner_grades_test.cpp
  knowledge/learner_lapses_test.cpp
  knowledge/learner_repeated_surprise_test.cpp
  knowledge/learner_doubted_surprise_test.cpp
  knowledge/learner_failed_retry_test.cpp
  knowledge/learner_world_change_test.cpp
  knowledge/learner_input_test.cpp
  knowledge/learner_options_test.cpp
  knowledge/learner_property_test.cpp
  knowledge/learner_state_test.cpp
  knowledge/similarity_test.cpp
  knowledge/task_transfer_test.cpp
  knowledge/weights_test.cpp)

hybridcat_add_test_suite(eval_tests
  eval/records_json_test.cpp
  eval/reward_noise_test.cpp
  eval/stream_run_test.cpp
  eval/sorting/experiment_test.cpp
  eval/sorting/sweep_test.cpp
  eval/perception/feature_neighbours_test.cpp
  eval/baselines/linucb_test.cpp
  eval/membership_test.cpp
  eval/perception/evaluation_json_test.cpp
  eval/perception/evaluation_test.cpp
  eval/perception/scene_evaluation_test.cpp
  eval/perception/training_test.cpp
  eval/sorting/rule_change_test.cpp
  eval/run_record_test.cpp
  eval/sorting/scenario_test.cpp
  eval/sorting/summary_json_test.cpp
  eval/statistics_test.cpp
  eval/sorting/task_family_test.cpp
  eval/sorting/transfer_test.cpp
  eval/wcst/card_test_json_test.cpp
  eval/wcst/card_test_test.cpp)

hybridcat_add_test_suite(vision_tests
  learning/mlp_classifier_test.cpp
  learning/novelty_model_test.cpp
  learning/scaler_test.cpp
  render/color_names_test.cpp
  render/scene_test.cpp
  render/table_scene_test.cpp
  vision/background_model_test.cpp
  vision/feature_extractor_test.cpp
  vision/image_input_test.cpp
  vision/perception_test.cpp
  vision/scene_segmentation_test.cpp
  vision/segmentation_test.cpp)

hybridcat_add_test_suite(session_tests
  session/object_source_test.cpp
  session/session_test.cpp)

hybridcat_add_test_suite(server_tests
  server/event_hub_test.cpp
  server/http_server_test.cpp
  server/supervisor_api_test.cpp)
target_link_libraries(server_tests PRIVATE PkgConfig::CPPHTTPLIB)

hybridcat_add_test_suite(io_tests
  io/knowledge_dot_test.cpp
  io/knowledge_json_test.cpp
  io/knowledge_store_test.cpp
  io/knowledge_store_tasks_test.cpp
  io/knowledge_store_widening_test.cpp
  io/knowledge_tables_test.cpp
  io/stream_csv_test.cpp)
find_package(SQLite3 REQUIRED)
target_link_libraries(io_tests PRIVATE SQLite::SQLite3)

if(HYBRIDCAT_BUILD_TOOLS)
  find_package(nlohmann_json CONFIG REQUIRED)
  hybridcat_add_test_suite(cli_tests tools/bad_input_test.cpp tools/cli_test.cpp
                           tools/exit_codes_test.cpp tools/perception_cli_test.cpp tools/scene_cli_test.cpp
                           tools/session_images_test.cpp
                           tools/session_test.cpp)
  target_link_libraries(cli_tests PRIVATE nlohmann_json::nlohmann_json)
  target_compile_definitions(cli_tests PRIVATE HYBRIDCAT_CLI="$<TARGET_FILE:hybridcat_cli>"
                                               HYBRIDCAT_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
  add_dependencies(cli_tests hybridcat_cli)
endif()

# The transcripts in README.md and docs/ are what the tool prints today (tests/docs explains the
# markers). Under the sanitizers the same commands run in the other tests.
if(HYBRIDCAT_BUILD_TOOLS AND NOT HYBRIDCAT_SANITIZE)
  add_test(NAME docs_transcripts_are_current
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_transcripts.sh $<TARGET_FILE:hybridcat_cli>)
  set_tests_properties(docs_transcripts_are_current PROPERTIES TIMEOUT 600)
  # ... and the check fails on a transcript that the tool does not print.
  add_test(NAME docs_transcripts_check_refuses_a_stale_one
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_transcripts.sh $<TARGET_FILE:hybridcat_cli>
                   ${CMAKE_CURRENT_SOURCE_DIR}/docs/stale_transcript.md)
  set_tests_properties(docs_transcripts_check_refuses_a_stale_one PROPERTIES
    PASS_REGULAR_EXPRESSION "transcripts: 1 checked, 1 failing")
endif()

# `hybridcat train` with its defaults must rewrite the shipped models byte for byte. Too slow to
# be worth running under the sanitizers, which check the same code in the other tests.
if(HYBRIDCAT_BUILD_TOOLS AND NOT HYBRIDCAT_SANITIZE)
  add_test(NAME shipped_models_are_reproducible
           COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:hybridcat_cli>
                   -DMODELS=${PROJECT_SOURCE_DIR}/models
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/retrained_models
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_shipped_models.cmake)
endif()


# The server as people and robots use it, in Python: the example robot client against a real
# `hybridcat serve` (the same decisions as `hybridcat sort --stream`, and 20 kill -9s losing no
# acknowledged step), and the page in a real headless Chromium through Selenium.
option(HYBRIDCAT_REQUIRE_BROWSER_TESTS "fail to configure when the browser test cannot run" OFF)
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  set(_server_env "HYBRIDCAT=$<TARGET_FILE:hybridcat_cli>")
  add_test(NAME server_robot_client
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/server/robot_client_test.py)
  set_tests_properties(server_robot_client PROPERTIES ENVIRONMENT "${_server_env}" TIMEOUT 600
                       LABELS python)
  find_program(HYBRIDCAT_CHROMIUM chromium)
  find_program(HYBRIDCAT_CHROMEDRIVER chromedriver)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import selenium"
                  RESULT_VARIABLE _no_selenium OUTPUT_QUIET ERROR_QUIET)
  if(HYBRIDCAT_CHROMIUM AND HYBRIDCAT_CHROMEDRIVER AND _no_selenium EQUAL 0)
    add_test(NAME server_page_in_chromium
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/server/browser_test.py)
    set_tests_properties(server_page_in_chromium PROPERTIES
      ENVIRONMENT "${_server_env};CHROMIUM=${HYBRIDCAT_CHROMIUM};CHROMEDRIVER=${HYBRIDCAT_CHROMEDRIVER}"
      TIMEOUT 600 LABELS "python;browser" RUN_SERIAL TRUE)
  elseif(HYBRIDCAT_REQUIRE_BROWSER_TESTS)
    message(FATAL_ERROR "the browser test needs chromium, chromedriver and python3-selenium "
                        "(for ${Python3_EXECUTABLE})")
  else()
    message(STATUS "hybridcat: no chromium, chromedriver or selenium: the browser test is left out")
  endif()
elseif(HYBRIDCAT_REQUIRE_BROWSER_TESTS)
  message(FATAL_ERROR "the server's tests need python3")
endif()
