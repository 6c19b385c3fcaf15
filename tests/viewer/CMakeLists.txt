# Offscreen rendering and video, on a virtual X display: every test case runs under
# tools/with_xvfb.sh (xvfb-run -a), as in CI, and fails without a display or ffmpeg.
hector_add_test(viewer_test SOURCES video_recorder_test.cc run_video_test.cc
                DEPS hector_viewer hector_sim LABELS sim
                RUN_UNDER ${HECTOR_SOURCE_DIR}/tools/with_xvfb.sh)
# hector_render_frame: snapshots of the repository's models, bad input, no display
add_test(NAME render_frame_test
         COMMAND ${HECTOR_SOURCE_DIR}/tools/with_xvfb.sh
                 ${HECTOR_SOURCE_DIR}/tests/viewer/render_frame_test.sh
                 $<TARGET_FILE:hector_render_frame> ${HECTOR_SOURCE_DIR})
set_tests_properties(render_frame_test PROPERTIES LABELS sim RESOURCE_LOCK display TIMEOUT 120)
# the overlays: geoms on an abstract mjvScene and the frame filled from a closed loop (no GL)
hector_add_test(overlays_test SOURCES overlays_test.cc overlay_source_test.cc
                DEPS hector_viewer hector_sim LABELS sim)
# keyboard map and gamepad mapping, fed key codes and gamepad states (no display)
hector_add_test(operator_input_test SOURCES operator_input_test.cc
                DEPS hector_viewer_input LABELS unit)
# hector view in a real X server: screenshot with the robot drawn, clean exit, bad input, no display
add_test(NAME viewer_window_test
         COMMAND ${HECTOR_SOURCE_DIR}/tools/with_xvfb.sh
                 ${HECTOR_SOURCE_DIR}/tests/viewer/viewer_window_test.sh
                 $<TARGET_FILE:hector> ${HECTOR_SOURCE_DIR})
set_tests_properties(viewer_window_test PROPERTIES LABELS sim RESOURCE_LOCK display TIMEOUT 120)
# `hector run --video` / `hector suite --video`: frames and duration (ffprobe), exit 2 without
# a display or with a bad frame rate
add_test(NAME video_cli_test
         COMMAND ${HECTOR_SOURCE_DIR}/tools/with_xvfb.sh
                 ${HECTOR_SOURCE_DIR}/tests/viewer/video_cli_test.sh
                 $<TARGET_FILE:hector> ${HECTOR_SOURCE_DIR})
set_tests_properties(video_cli_test PROPERTIES LABELS sim RESOURCE_LOCK display TIMEOUT 300)
