find_package(Threads REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs ml videoio)

# The modules, from the bottom up. A module sees what it depends on and, through them, what
# they depend on: each names only its nearest dependencies. docs/architecture.md says what each
# owns and must not include; tests/architecture proves that the build refuses a wrong-way
# include.

# Value types every module shares: errors and results, random numbers, the schema of features,
# the action set, and the object stream.
hybridcat_add_module(core
  SOURCES
    core/action_set.cpp core/content_hash.cpp core/error.cpp core/format.cpp core/name_rules.cpp core/provenance.cpp
    core/rng.cpp core/schema.cpp)
target_include_directories(hybridcat_core PUBLIC $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>)

# The paper's symbolic knowledge: categories, interval vectors, experiences, similarity,
# weights and the learner.
hybridcat_add_module(knowledge DEPENDS core
  SOURCES
    knowledge/category.cpp
    knowledge/decision.cpp
    knowledge/experience.cpp
    knowledge/interval.cpp
    knowledge/learner.cpp
    knowledge/learner_options.cpp
    knowledge/learner_change_evidence.cpp
    knowledge/learner_hypotheses.cpp
    knowledge/learner_decay.cpp
    knowledge/learner_grades.cpp
    knowledge/learner_lapses.cpp
    knowledge/learner_reward.cpp
    knowledge/learner_state.cpp
    knowledge/similarity.cpp
    knowledge/weights.cpp
    knowledge/task_transfer.cpp
    knowledge/widen_state.cpp)

# The subsymbolic classifiers: an RPROP multilayer perceptron and its input scaler.
hybridcat_add_module(learning DEPENDS core
  SOURCES learning/mlp_classifier.cpp learning/scaler.cpp learning/novelty_model.cpp
  PUBLIC_LIBS opencv_core opencv_ml)

# What render and vision share about OpenCV's colour conversions (header only).
hybridcat_add_module(imaging INTERFACE DEPENDS core PUBLIC_LIBS opencv_core opencv_imgproc)

# Synthetic photographs of the sorting scenario's objects and the colour classes' names.
hybridcat_add_module(render DEPENDS imaging
  SOURCES render/color_classes.cpp render/color_names.cpp render/dataset.cpp render/scene.cpp
          render/table_scene.cpp
  PUBLIC_LIBS opencv_core opencv_imgproc opencv_imgcodecs)

# Perception: segmentation, the paper's colour and shape features, the shipped networks.
hybridcat_add_module(vision DEPENDS imaging learning
  SOURCES
    vision/background_model.cpp
    vision/debug_figures.cpp
    vision/feature_extractor.cpp
    vision/image_input.cpp
    vision/percept_json.cpp
    vision/perception.cpp
    vision/scene_segmentation.cpp
    vision/segmentation.cpp
    ${CMAKE_CURRENT_BINARY_DIR}/shipped_models.cpp
  PUBLIC_LIBS opencv_core opencv_imgproc opencv_imgcodecs nlohmann_json::nlohmann_json)

# File formats: the knowledge JSON, the SQLite knowledge store, stream and label CSV files.
hybridcat_add_module(io DEPENDS knowledge
  SOURCES io/graph_drawing.cpp io/knowledge_dot.cpp io/knowledge_json.cpp io/knowledge_store.cpp io/knowledge_tables.cpp io/labels_csv.cpp io/writer_lock.cpp io/provenance_json.cpp
          io/stream_csv.cpp
  PUBLIC_LIBS nlohmann_json::nlohmann_json
  PRIVATE_LIBS SQLite::SQLite3)

# The experiments: stream runs and their records, the sorting scenario, the card test, the
# perception's training and evaluation, and the baselines.
hybridcat_add_module(eval DEPENDS io render vision
  SOURCES
    eval/builtin_tasks.cpp
    eval/membership.cpp
    eval/records_json.cpp
    eval/reward_noise.cpp
    eval/run_record.cpp
    eval/statistics.cpp
    eval/stream_run.cpp
    eval/baselines/linucb.cpp
    eval/perception/confusion_matrix.cpp
    eval/perception/cross_validation.cpp
    eval/perception/evaluation.cpp
    eval/perception/evaluation_json.cpp
    eval/perception/open_set.cpp
    eval/perception/scene_evaluation.cpp
    eval/perception/feature_neighbours.cpp
    eval/perception/training.cpp
    eval/sorting/experiment.cpp
    eval/sorting/image_objects.cpp
    eval/sorting/rule_change.cpp
    eval/sorting/scenario.cpp
    eval/sorting/summary_json.cpp
    eval/sorting/sweep.cpp
    eval/sorting/task_family.cpp
    eval/sorting/transfer.cpp
    eval/wcst/agents.cpp
    eval/wcst/card_test.cpp
    eval/wcst/card_test_json.cpp
    eval/wcst/cards.cpp
    eval/wcst/protocol.cpp
    eval/wcst/scoring.cpp
  PUBLIC_LIBS Threads::Threads)

# The supervisor session: one step as one unit (present, answer, commit), undo, and the sources
# objects come from (files, a watched folder, a camera, a CSV stream, typed lines).
hybridcat_add_module(session DEPENDS io vision
  SOURCES
    session/color_corrections.cpp
    session/describe.cpp
    session/feedback.cpp
    session/image_perceiver.cpp
    session/object_source.cpp
    session/session.cpp
  PRIVATE_LIBS opencv_videoio)

# The supervisor on the web: the session as a JSON API, and its page and API over HTTP.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CPPHTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)
set(_web_files index.html app.js style.css)
foreach(_file IN LISTS _web_files)
  set(_path ${CMAKE_CURRENT_SOURCE_DIR}/server/web/${_file})
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_path})
  string(MAKE_C_IDENTIFIER ${_file} _name)
  file(READ ${_path} HYBRIDCAT_WEB_${_name})
endforeach()
configure_file(${PROJECT_SOURCE_DIR}/cmake/web_assets.cpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp @ONLY)
hybridcat_add_module(server DEPENDS session
  SOURCES
    server/event_hub.cpp
    server/folder_feeder.cpp
    server/http_server.cpp
    server/supervisor_api.cpp
    ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp
  PRIVATE_LIBS PkgConfig::CPPHTTPLIB)
target_include_directories(hybridcat_server PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/server)

# hybridcat::hybridcat: every module and the umbrella header hybridcat/hybridcat.h.
set(_umbrella_root ${PROJECT_BINARY_DIR}/module_include/umbrella)
file(MAKE_DIRECTORY ${_umbrella_root}/hybridcat)
if(NOT EXISTS ${_umbrella_root}/hybridcat/hybridcat.h)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/include/hybridcat/hybridcat.h
       ${_umbrella_root}/hybridcat/hybridcat.h SYMBOLIC)
endif()
add_library(hybridcat INTERFACE)
add_library(hybridcat::hybridcat ALIAS hybridcat)
target_include_directories(hybridcat INTERFACE
  $<BUILD_INTERFACE:${_umbrella_root}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
get_property(_modules GLOBAL PROPERTY HYBRIDCAT_MODULES)
foreach(_module IN LISTS _modules)
  target_link_libraries(hybridcat INTERFACE hybridcat::${_module})
endforeach()
set_target_properties(hybridcat PROPERTIES EXPORT_NAME hybridcat)

hybridcat_write_module_graph(${PROJECT_BINARY_DIR}/architecture/modules.dot)
find_program(HYBRIDCAT_DOT dot)
if(HYBRIDCAT_DOT)
  add_custom_target(architecture_figure
    COMMAND ${CMAKE_COMMAND} -E copy ${PROJECT_BINARY_DIR}/architecture/modules.dot
            ${PROJECT_SOURCE_DIR}/docs/images/modules.dot
    COMMAND ${HYBRIDCAT_DOT} -Tsvg ${PROJECT_SOURCE_DIR}/docs/images/modules.dot
            -o ${PROJECT_SOURCE_DIR}/docs/images/modules.svg
    COMMENT "Drawing docs/images/modules.svg from the modules' declared dependencies")
endif()

# The shipped MLP models (models/*.yml, written by `hybridcat train`) are compiled into the
# library, so perception works without locating data files at run time. Each is split into raw
# string literals of at most 60,000 characters: compilers need not take a longer literal (clang
# warns), and the color model with its novelty model is about 120,000.
set(_hybridcat_models color_mlp shape_mlp)
foreach(_model IN LISTS _hybridcat_models)
  set(_path ${PROJECT_SOURCE_DIR}/models/${_model}.yml)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_path})
  set(_text "")
  if(EXISTS ${_path})
    file(READ ${_path} _text)
  endif()
  string(LENGTH "${_text}" _length)
  set(_chunks "")
  set(_at 0)
  while(_at LESS _length)
    string(SUBSTRING "${_text}" ${_at} 60000 _chunk)
    string(APPEND _chunks "      R\"hybridcat_model(${_chunk})hybridcat_model\",\n")
    math(EXPR _at "${_at} + 60000")
  endwhile()
  set(HYBRIDCAT_MODEL_${_model} "${_chunks}")
endforeach()
configure_file(${PROJECT_SOURCE_DIR}/cmake/shipped_models.cpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/shipped_models.cpp @ONLY)
