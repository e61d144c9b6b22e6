add_library(hybridcat
  core/error.cpp
  core/rng.cpp
  eval/episode.cpp
  eval/membership.cpp
  eval/run_record.cpp
  eval/sort_experiment.cpp
  eval/sorting_scenario.cpp
  eval/statistics.cpp
  eval/sweep.cpp
  eval/wcst_agents.cpp
  eval/wcst_cards.cpp
  eval/wcst_protocol.cpp
  eval/wcst_scoring.cpp
  eval/wcst_test.cpp
  io/knowledge_json.cpp
  io/knowledge_store.cpp
  io/stream_csv.cpp
  knowledge/action_set.cpp
  knowledge/category.cpp
  knowledge/decision.cpp
  knowledge/experience.cpp
  knowledge/interval.cpp
  knowledge/learner.cpp
  knowledge/learner_options.cpp
  knowledge/learner_reward.cpp
  knowledge/learner_state.cpp
  knowledge/name_rules.cpp
  knowledge/schema.cpp
  knowledge/similarity.cpp
  knowledge/weights.cpp
)
add_library(hybridcat::hybridcat ALIAS hybridcat)
target_compile_features(hybridcat PUBLIC cxx_std_20)
target_sources(hybridcat PUBLIC
  FILE_SET HEADERS
  BASE_DIRS ${PROJECT_SOURCE_DIR}/include
  FILES
    ${PROJECT_SOURCE_DIR}/include/hybridcat/hybridcat.h
    ${PROJECT_SOURCE_DIR}/include/hybridcat/core/error.h
    ${PROJECT_SOURCE_DIR}/include/hybridcat/core/result.h
    ${PROJECT_SOURCE_DIR}/include/hybridcat/core/rng.h
    ${PROJECT_SOURCE_DIR}/include/hybridcat/eval/episode.h
    ${PROJECT_SOURCE_DIR}/include/hybridcat/eval/membership.h
    ${PROJECT_SOURCE_DIR}/include/hybridcat/eval/object_stream.h
    ${PROJECT_SOURCE_DIR}/include/hybridcat/eval/run_record.h
    ${PROJECT_SOURCE_DIR}/include/hybridcat/eval/sort_experiment.h
    ${PROJECT_SOURCE_DIR}/include/hybridcat/eval/sorting_scenario.h
    ${PROJECT_SOURCE_DIR}/include/hybridcat/eval/statistics.h
    ${PROJECT_SOURCE_DIR}/include/hybridcat/eval/sweep.h
    ${PROJECT_SOURCE_DIR}/include/hybridcat/eval/wcst_agents.h
    ${PROJECT_SOURCE_DIR}/include/hybridcat/eval/wcst_cards.h
    ${PROJECT_SOURCE_DIR}/include/hybridcat/eval/wcst_protocol.h
    ${PROJECT_SOURCE_DIR}/include/hybridcat/eval/wcst_scoring.h
    ${PROJECT_SOURCE_DIR}/include/hybridcat/eval/wcst_test.h
    ${PROJECT_SOURCE_DIR}/include/hybridcat/io/knowledge_json.h
    ${PROJECT_SOURCE_DIR}/include/hybridcat/io/knowledge_store.h
    ${PROJECT_SOURCE_DIR}/include/hybridcat/io/stream_csv.h
    ${PROJECT_SOURCE_DIR}/include/hybridcat/knowledge/action_set.h
    ${PROJECT_SOURCE_DIR}/include/hybridcat/knowledge/category.h
    ${PROJECT_SOURCE_DIR}/include/hybridcat/knowledge/decision.h
    ${PROJECT_SOURCE_DIR}/include/hybridcat/knowledge/experience.h
    ${PROJECT_SOURCE_DIR}/include/hybridcat/knowledge/interval.h
    ${PROJECT_SOURCE_DIR}/include/hybridcat/knowledge/learner.h
    ${PROJECT_SOURCE_DIR}/include/hybridcat/knowledge/learner_options.h
    ${PROJECT_SOURCE_DIR}/include/hybridcat/knowledge/learner_state.h
    ${PROJECT_SOURCE_DIR}/include/hybridcat/knowledge/schema.h
    ${PROJECT_SOURCE_DIR}/include/hybridcat/knowledge/similarity.h
    ${PROJECT_SOURCE_DIR}/include/hybridcat/knowledge/weights.h
)
target_include_directories(hybridcat PUBLIC
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(hybridcat PROPERTIES VERSION ${PROJECT_VERSION} EXPORT_NAME hybridcat)
find_package(Threads REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(SQLite3 REQUIRED)
target_link_libraries(hybridcat PUBLIC Threads::Threads nlohmann_json::nlohmann_json
                               PRIVATE SQLite::SQLite3)
hybridcat_set_warnings(hybridcat)
