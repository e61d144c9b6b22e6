add_library(hybridcat
  core/error.cpp
  core/rng.cpp
  eval/confusion_matrix.cpp
  eval/episode.cpp
  eval/feature_neighbours.cpp
  eval/image_objects.cpp
  eval/membership.cpp
  eval/labels_csv.cpp
  eval/linucb.cpp
  eval/perception_cross_validation.cpp
  eval/perception_eval.cpp
  eval/perception_training.cpp
  eval/rule_change.cpp
  eval/run_record.cpp
  eval/sort_experiment.cpp
  eval/sorting_scenario.cpp
  eval/statistics.cpp
  eval/sweep.cpp
  eval/task_family.cpp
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
  learning/mlp_classifier.cpp
  learning/scaler.cpp
  render/color_classes.cpp
  render/color_names.cpp
  render/dataset.cpp
  render/scene.cpp
  vision/background_model.cpp
  vision/debug_figures.cpp
  vision/feature_extractor.cpp
  vision/image_input.cpp
  vision/perception.cpp
  vision/segmentation.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/shipped_models.cpp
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
    ${PROJECT_SOURCE_DIR}/include/hybridcat/eval/confusion_matrix.h
    ${PROJECT_SOURCE_DIR}/include/hybridcat/eval/episode.h
    ${PROJECT_SOURCE_DIR}/include/hybridcat/eval/feature_neighbours.h
    ${PROJECT_SOURCE_DIR}/include/hybridcat/eval/image_objects.h
    ${PROJECT_SOURCE_DIR}/include/hybridcat/eval/membership.h
    ${PROJECT_SOURCE_DIR}/include/hybridcat/eval/object_stream.h
    ${PROJECT_SOURCE_DIR}/include/hybridcat/eval/labels_csv.h
    ${PROJECT_SOURCE_DIR}/include/hybridcat/eval/linucb.h
    ${PROJECT_SOURCE_DIR}/include/hybridcat/eval/perception_cross_validation.h
    ${PROJECT_SOURCE_DIR}/include/hybridcat/eval/perception_eval.h
    ${PROJECT_SOURCE_DIR}/include/hybridcat/eval/perception_training.h
    ${PROJECT_SOURCE_DIR}/include/hybridcat/eval/rule_change.h
    ${PROJECT_SOURCE_DIR}/include/hybridcat/eval/run_record.h
    ${PROJECT_SOURCE_DIR}/include/hybridcat/eval/sort_experiment.h
    ${PROJECT_SOURCE_DIR}/include/hybridcat/eval/sorting_scenario.h
    ${PROJECT_SOURCE_DIR}/include/hybridcat/eval/statistics.h
    ${PROJECT_SOURCE_DIR}/include/hybridcat/eval/sweep.h
    ${PROJECT_SOURCE_DIR}/include/hybridcat/eval/task_family.h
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
    ${PROJECT_SOURCE_DIR}/include/hybridcat/learning/mlp_classifier.h
    ${PROJECT_SOURCE_DIR}/include/hybridcat/learning/scaler.h
    ${PROJECT_SOURCE_DIR}/include/hybridcat/render/color_classes.h
    ${PROJECT_SOURCE_DIR}/include/hybridcat/render/color_names.h
    ${PROJECT_SOURCE_DIR}/include/hybridcat/render/dataset.h
    ${PROJECT_SOURCE_DIR}/include/hybridcat/render/scene.h
    ${PROJECT_SOURCE_DIR}/include/hybridcat/vision/debug_figures.h
    ${PROJECT_SOURCE_DIR}/include/hybridcat/vision/feature_extractor.h
    ${PROJECT_SOURCE_DIR}/include/hybridcat/vision/image_input.h
    ${PROJECT_SOURCE_DIR}/include/hybridcat/vision/perception.h
    ${PROJECT_SOURCE_DIR}/include/hybridcat/vision/segmentation.h
)
target_include_directories(hybridcat PUBLIC
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(hybridcat PROPERTIES VERSION ${PROJECT_VERSION} EXPORT_NAME hybridcat)
find_package(Threads REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs ml videoio)
target_link_libraries(hybridcat PUBLIC Threads::Threads nlohmann_json::nlohmann_json
                                       opencv_core opencv_imgproc opencv_imgcodecs opencv_ml
                                       opencv_videoio
                               PRIVATE SQLite::SQLite3)

# The shipped MLP models (models/*.yml, written by `hybridcat train`) are compiled into the
# library, so perception works without locating data files at run time.
set(_hybridcat_models color_mlp shape_mlp)
foreach(_model IN LISTS _hybridcat_models)
  set(_path ${PROJECT_SOURCE_DIR}/models/${_model}.yml)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_path})
  if(EXISTS ${_path})
    file(READ ${_path} HYBRIDCAT_MODEL_${_model})
  else()
    set(HYBRIDCAT_MODEL_${_model} "")
  endif()
endforeach()
configure_file(${PROJECT_SOURCE_DIR}/cmake/shipped_models.cpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/shipped_models.cpp @ONLY)
hybridcat_set_warnings(hybridcat)
