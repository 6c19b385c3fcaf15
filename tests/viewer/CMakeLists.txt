# Offscreen rendering and video. The rendering tests rerun themselves under `xvfb-run -a`
# when there is no DISPLAY, and skip without Xvfb or ffmpeg.
if(TARGET hector_viewer AND TARGET hector_sim)
  hector_add_test(viewer_test SOURCES video_recorder_test.cc
                  DEPS hector_viewer hector_sim LABELS sim)
endif()
