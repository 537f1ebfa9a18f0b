# Widget tests (offscreen) and viewport tests (under Xvfb: Qt3D needs a real X server).
add_executable(telar_viewport_tests TestMain.cpp ViewportTests.cpp)
target_link_libraries(telar_viewport_tests PRIVATE telar_desktop GTest::gtest)
telar_target_defaults(telar_viewport_tests)
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
    add_test(NAME viewport.handbuilt
             COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x800x24" $<TARGET_FILE:telar_viewport_tests>)
    set_tests_properties(viewport.handbuilt PROPERTIES LABELS "app;xvfb" TIMEOUT 120
                         ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
endif()
