# One library per stage of the data's journey; dependencies point one way:
# core <- deck/model <- solver <- app. (The deck's keyword handlers build model entities.)
# Sources are globbed per folder so that adding a concept's .cpp needs no edit here.
file(GLOB core_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
file(GLOB deck_sources CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/deck/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/deck/keywords/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/model/*.cpp)

add_library(pdamp_core STATIC ${core_sources})
target_include_directories(pdamp_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pdamp_core PUBLIC Eigen3::Eigen PRIVATE pdamp_warnings)

add_library(pdamp_deck STATIC ${deck_sources})
target_link_libraries(pdamp_deck PUBLIC pdamp_core PRIVATE pdamp_warnings)

file(GLOB solver_sources CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/contact/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/contact/laws/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/solver/*.cpp)
add_library(pdamp_solver STATIC ${solver_sources})
target_link_libraries(pdamp_solver PUBLIC pdamp_deck PRIVATE pdamp_warnings)

# The writers see the solver through read-only views; VTK stays private to them.
file(GLOB io_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp)
add_library(pdamp_io STATIC ${io_sources})
target_link_libraries(pdamp_io PUBLIC pdamp_solver
                      PRIVATE pdamp_warnings VTK::CommonCore VTK::CommonDataModel VTK::IOXML HDF5::HDF5)

# Post-processing of a run's outputs (FRF, ring-down): signals in, damping numbers out.
file(GLOB post_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/post/*.cpp)
add_library(pdamp_post STATIC ${post_sources})
target_link_libraries(pdamp_post PUBLIC pdamp_core PRIVATE pdamp_warnings)

file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
add_executable(pdamp ${app_sources})
target_compile_definitions(pdamp PRIVATE PDAMP_VERSION="${PROJECT_VERSION}")
target_link_libraries(pdamp PRIVATE pdamp_io pdamp_post pdamp_viz pdamp_warnings Threads::Threads)
# `pdamp batch` shares its rows among MPI ranks when built with MPI.
if(PDAMP_MPI AND MPI_CXX_FOUND)
  target_link_libraries(pdamp PRIVATE MPI::MPI_CXX)
  target_compile_definitions(pdamp PRIVATE PDAMP_HAVE_MPI=1)
endif()
set_target_properties(pdamp PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
