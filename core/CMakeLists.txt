add_subdirectory(physics)
if(NOT TELAR_PHYSICS_ONLY AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/telar_core.cmake)
    include(${CMAKE_CURRENT_SOURCE_DIR}/telar_core.cmake)
endif()
