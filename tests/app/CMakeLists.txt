# Widget tests (offscreen platform) and viewport tests (under Xvfb: Qt3D needs a real X
# server and renders with Mesa llvmpipe; it fails on the offscreen platform).
find_package(Qt6 REQUIRED COMPONENTS Gui Widgets Test)

add_executable(telar_app_tests TestMain.cpp ParamFormTests.cpp DocumentTests.cpp
                               MainWindowTests.cpp)
target_link_libraries(telar_app_tests PRIVATE telar_desktop GTest::gtest Qt6::Test)
telar_target_defaults(telar_app_tests)
gtest_discover_tests(telar_app_tests DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS app
               ENVIRONMENT "QT_QPA_PLATFORM=offscreen;ASAN_OPTIONS=detect_leaks=0")

# The timeline, recordings, exports and translations (offscreen: nothing is rendered).
add_executable(telar_timeline_tests TestMain.cpp TimelineTests.cpp)
target_link_libraries(telar_timeline_tests PRIVATE telar_desktop GTest::gtest)
target_compile_definitions(telar_timeline_tests PRIVATE TELAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
telar_target_defaults(telar_timeline_tests)
gtest_discover_tests(telar_timeline_tests DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS app TIMEOUT 300
               ENVIRONMENT "QT_QPA_PLATFORM=offscreen;ASAN_OPTIONS=detect_leaks=0")

add_executable(telar_viewport_tests TestMain.cpp ViewportTests.cpp)
target_link_libraries(telar_viewport_tests PRIVATE telar_desktop GTest::gtest)
telar_target_defaults(telar_viewport_tests)

# The real window under Xvfb, driven with QTest (issue 17): textures, toggles, undo from
# the docks, startup errors, layout and language, exports; and the soak test, which plays
# every scene for TELAR_SOAK_SECONDS (15 s each by default; set it to minutes by hand), and
# the drop scene's long runs (DropSoak).
add_executable(telar_window_tests TestMain.cpp WindowTests.cpp SoakTests.cpp)
target_link_libraries(telar_window_tests PRIVATE telar_desktop GTest::gtest Qt6::Test)
target_compile_definitions(telar_window_tests PRIVATE TELAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
telar_target_defaults(telar_window_tests)

# Issue 17 from outside (the real telar started with a broken FILE, the window driven with
# QTest): only what the window offered before the fix too, so that each test can be shown
# failing on the code before it.
add_executable(telar_newuser_tests TestMain.cpp NewUserTests.cpp)
target_link_libraries(telar_newuser_tests PRIVATE telar_desktop GTest::gtest Qt6::Test)
target_compile_definitions(telar_newuser_tests PRIVATE TELAR_BINARY="$<TARGET_FILE:telar>")
add_dependencies(telar_newuser_tests telar)
telar_target_defaults(telar_newuser_tests)

# Checks a capture: the fraction of pixels off the sky gradient, and that two captures differ.
add_executable(telar_capture_check CaptureCheck.cpp)
target_link_libraries(telar_capture_check PRIVATE telar_core Qt6::Gui)
telar_target_defaults(telar_capture_check)

find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
    set(XVFB ${XVFB_RUN} -a -s "-screen 0 1280x800x24")
    add_test(NAME viewport.handbuilt COMMAND ${XVFB} $<TARGET_FILE:telar_viewport_tests>)
    set_tests_properties(viewport.handbuilt PROPERTIES LABELS "app;xvfb" TIMEOUT 120
                         ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
    add_test(NAME window.tests COMMAND ${XVFB} $<TARGET_FILE:telar_window_tests>
                                       --gtest_filter=-EveryScene/SoakTest.*:DropSoak.*)
    set_tests_properties(window.tests PROPERTIES LABELS "app;xvfb" TIMEOUT 300
                         ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
    add_test(NAME window.newuser COMMAND ${XVFB} $<TARGET_FILE:telar_newuser_tests>)
    # Alone: its recording test bounds the window's stalls (400 ms), which a soak test on the
    # other core must not eat into.
    set_tests_properties(window.newuser PROPERTIES LABELS "app;xvfb" TIMEOUT 300 RUN_SERIAL ON
                         ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
    add_test(NAME window.soak COMMAND ${XVFB} $<TARGET_FILE:telar_window_tests>
                                      --gtest_filter=EveryScene/SoakTest.*)
    set_tests_properties(window.soak PROPERTIES LABELS "app;xvfb;soak" TIMEOUT 600
                         ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
    # Issue 17 point 1: the drop scene past t = 72 s (or 110 s of wall time), with no keys
    # and with one R; alone with ctest -L soak-drop. TELAR_SOAK_DROP_WALL and
    # TELAR_SOAK_DROP_SIMULATED run it longer (raise TIMEOUT with ctest --timeout).
    foreach(variant NoKeys OneR)
        add_test(NAME window.soak.drop.${variant} COMMAND ${XVFB} $<TARGET_FILE:telar_window_tests>
                                                          --gtest_filter=DropSoak.${variant})
        set_tests_properties(window.soak.drop.${variant} PROPERTIES
            LABELS "app;xvfb;soak;soak-drop" TIMEOUT 150
            ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
    endforeach()
    # A texture that cannot be drawn is bad input for a batch capture: exit 2, one line. It
    # is refused before any window opens, so no X server is needed: under xvfb-run the
    # exit code was once xvfb-run's own 5 ("problem while cleaning up temporary directory",
    # with other X tests running beside it), not Telar's.
    add_test(NAME telar.grab.badtexture
             COMMAND ${CMAKE_COMMAND} -DEXPECTED=2
                     "-DCOMMAND=$<TARGET_FILE:telar>;--scene;flag;--set;scene.texture=/nonexistent/flag.png;--grab;${CMAKE_CURRENT_BINARY_DIR}/badtexture.png;--after;0.1"
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/ExpectExit.cmake)
    set_tests_properties(telar.grab.badtexture PROPERTIES LABELS "app" TIMEOUT 120
                         ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0;QT_QPA_PLATFORM=offscreen")
    set(capture_dir ${CMAKE_CURRENT_BINARY_DIR}/captures)
    file(MAKE_DIRECTORY ${capture_dir})
    foreach(scene flag flags drop curtain theatre strips)
        foreach(t 0.5 3)
            add_test(NAME viewport.grab.${scene}.${t}
                     COMMAND ${XVFB} $<TARGET_FILE:telar> --scene ${scene}
                             --grab ${capture_dir}/${scene}-${t}.png --after ${t} --size 640x400)
            set_tests_properties(viewport.grab.${scene}.${t} PROPERTIES
                LABELS "app;xvfb" TIMEOUT 180 FIXTURES_SETUP grab.${scene}.${t}
                ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
        endforeach()
        add_test(NAME viewport.grab.${scene}.empty
                 COMMAND ${XVFB} $<TARGET_FILE:telar> --scene ${scene} --hide-cloths
                         --grab ${capture_dir}/${scene}-empty.png --after 0.5 --size 640x400)
        set_tests_properties(viewport.grab.${scene}.empty PROPERTIES
            LABELS "app;xvfb" TIMEOUT 180 FIXTURES_SETUP grab.${scene}.empty
            ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
        add_test(NAME viewport.capture.${scene}
                 COMMAND $<TARGET_FILE:telar_capture_check> --scene ${scene}
                         ${capture_dir}/${scene}-0.5.png ${capture_dir}/${scene}-3.png
                         ${capture_dir}/${scene}-empty.png)
        set_tests_properties(viewport.capture.${scene} PROPERTIES LABELS "app;xvfb"
            FIXTURES_REQUIRED "grab.${scene}.0.5;grab.${scene}.3;grab.${scene}.empty"
            ENVIRONMENT "QT_QPA_PLATFORM=offscreen;ASAN_OPTIONS=detect_leaks=0")
    endforeach()
endif()

# Recordings: telar-cli records a flag run; telar shows it at a time (--play --at --grab) and
# exports PNG/MP4 (telar-cli export runs `telar --export` under the hood).
if(XVFB_RUN AND TARGET telar-cli)
    set(rec_dir ${CMAKE_CURRENT_BINARY_DIR}/recordings)
    file(MAKE_DIRECTORY ${rec_dir})
    add_test(NAME recording.clean COMMAND ${CMAKE_COMMAND} -E rm -rf ${rec_dir}/export-png
                                          ${rec_dir}/export.mp4)
    set_tests_properties(recording.clean PROPERTIES LABELS "app;xvfb" FIXTURES_SETUP recclean)
    add_test(NAME recording.record
             COMMAND $<TARGET_FILE:telar-cli> run flag --duration 1 --fps 10
                     --record ${rec_dir}/flag.telarrec)
    set_tests_properties(recording.record PROPERTIES LABELS "app;xvfb" FIXTURES_SETUP flagrec
                         FIXTURES_REQUIRED recclean)
    foreach(t 0.1 0.8)
        add_test(NAME recording.play.grab.${t}
                 COMMAND ${XVFB} $<TARGET_FILE:telar> --play ${rec_dir}/flag.telarrec --at ${t}
                         --grab ${rec_dir}/flag-${t}.png --size 640x400)
        set_tests_properties(recording.play.grab.${t} PROPERTIES LABELS "app;xvfb" TIMEOUT 180
            FIXTURES_REQUIRED flagrec FIXTURES_SETUP flaggrab.${t}
            ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
    endforeach()
    add_test(NAME recording.play.capture
             COMMAND $<TARGET_FILE:telar_capture_check> --scene flag ${rec_dir}/flag-0.1.png
                     ${rec_dir}/flag-0.8.png)
    set_tests_properties(recording.play.capture PROPERTIES LABELS "app;xvfb"
        FIXTURES_REQUIRED "flaggrab.0.1;flaggrab.0.8" ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
    foreach(fmt png mp4)
        set(out ${rec_dir}/export-${fmt})
        if(fmt STREQUAL mp4)
            set(out ${rec_dir}/export.mp4)
        endif()
        add_test(NAME recording.export.${fmt}
                 COMMAND ${CMAKE_COMMAND} -E env --unset=QT_QPA_PLATFORM
                         ${XVFB} $<TARGET_FILE:telar-cli> export ${rec_dir}/flag.telarrec
                         --format ${fmt} -o ${out} --size 320x200)
        set_tests_properties(recording.export.${fmt} PROPERTIES LABELS "app;xvfb" TIMEOUT 300
            FIXTURES_REQUIRED flagrec ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
    endforeach()
    set_tests_properties(recording.export.png PROPERTIES FIXTURES_SETUP pngexport)
    add_test(NAME recording.export.png.files
             COMMAND ${CMAKE_COMMAND} -DDIR=${rec_dir}/export-png -DCOUNT=11
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/CountFiles.cmake)
    set_tests_properties(recording.export.png.files PROPERTIES LABELS "app;xvfb"
                         FIXTURES_REQUIRED pngexport)
endif()

# Bad command lines exit 2 with a one-line message.
set(bad_args_1 --size 12)
set(bad_args_2 --after 1)
set(bad_args_3 --grab)
set(bad_args_4 --bogus)
set(bad_args_5 --scene no-such-scene --grab bad.png)
set(bad_args_6 no-such-file.telar --grab bad.png)
# Bounded work: 1e9 physics steps are refused at once, not run (the TIMEOUT catches a run).
set(bad_args_7 --scene flag --set simulation.dt=1e-6 --grab bad.png --after 1000)
set(bad_match_7 "--after 1000: .* physics steps")
# A simulation switch that is neither on nor off is named (cloth contact, issue 15).
set(bad_args_8 --scene flag --set simulation.selfCollision=maybe)
set(bad_match_8 "simulation.selfCollision: .maybe. is not true or false")
foreach(i RANGE 1 8)
    string(REPLACE ";" " " label "${bad_args_${i}}")
    add_test(NAME "telar.badargs.${label}"
             COMMAND ${CMAKE_COMMAND} -DEXPECTED=2 "-DCOMMAND=$<TARGET_FILE:telar>;${bad_args_${i}}"
                     "-DMATCH=${bad_match_${i}}" -P ${CMAKE_CURRENT_SOURCE_DIR}/ExpectExit.cmake)
    set_tests_properties("telar.badargs.${label}" PROPERTIES LABELS app TIMEOUT 60
                         ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endforeach()
