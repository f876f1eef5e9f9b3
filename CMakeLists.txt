cmake_minimum_required(VERSION 3.25)
project(CrashSpeed VERSION 0.1.0
        DESCRIPTION "Vehicle speed reconstruction for road traffic accidents"
        HOMEPAGE_URL "https://crashspeed.invalid"
        LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(CRASHSPEED_BUILD_GUI "Build the Qt Widgets application" ON)
option(CRASHSPEED_BUILD_TESTS "Build the test suite" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Test)
if(CRASHSPEED_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Gui Widgets Charts PrintSupport LinguistTools)
endif()
qt_standard_project_setup()

include(cmake/Warnings.cmake)
include(cmake/GitVersion.cmake)

add_subdirectory(core)
# Case files (QtCore), formulas typeset from LaTeX (QtGui) and the report
# (QtGui, which typesets its formulas): used by the GUI and the CLI.
add_subdirectory(ui/casefile)
add_subdirectory(ui/typeset)
add_subdirectory(ui/report)
if(CRASHSPEED_BUILD_GUI)
  add_subdirectory(ui)
  add_subdirectory(translations)
endif()
add_subdirectory(app)
add_subdirectory(resources)
include(cmake/Packaging.cmake)

if(CRASHSPEED_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
