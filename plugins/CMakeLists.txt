# Every folder under scenes/ and forces/ with a CMakeLists.txt is one plugin.
foreach(kind scenes forces)
    file(GLOB dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/${kind}/*)
    foreach(dir ${dirs})
        if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
            add_subdirectory(${dir})
        endif()
    endforeach()
endforeach()
