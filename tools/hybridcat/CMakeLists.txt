find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)

add_executable(hybridcat_cli
  main.cpp
  cli_support.cpp
  cmd_kb.cpp
  cmd_params.cpp
  cmd_render.cpp
  cmd_train.cpp
  cmd_classify.cpp
  cmd_perception_eval.cpp
  cmd_scene_eval.cpp
  perception_flags.cpp
  model_adaptation.cpp
  percept_output.cpp
  cmd_replay.cpp
  cmd_serve.cpp
  cmd_session.cpp
  cmd_sort.cpp
  cmd_stream.cpp
  cmd_sweep.cpp
  cmd_transfer.cpp
  cmd_wcst.cpp
  gnuplot.cpp
  learner_flags.cpp
  scenario_flags.cpp
  shell.cpp
  store_flags.cpp
  sweep_plot.cpp
  text_table.cpp
  wcst_plot.cpp)
set_target_properties(hybridcat_cli PROPERTIES OUTPUT_NAME hybridcat)
target_link_libraries(hybridcat_cli PRIVATE hybridcat::hybridcat CLI11::CLI11
                                            nlohmann_json::nlohmann_json opencv_videoio)
hybridcat_set_warnings(hybridcat_cli)
install(TARGETS hybridcat_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
