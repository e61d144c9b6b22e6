# Builds against an installed hybridcat, as a user's project would.
cmake_minimum_required(VERSION 3.25)
project(hybridcat_consumer LANGUAGES CXX)

find_package(hybridcat 0.1 CONFIG REQUIRED)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE hybridcat::hybridcat)

add_executable(learner_only learner_only.cpp)
target_link_libraries(learner_only PRIVATE hybridcat::knowledge)
