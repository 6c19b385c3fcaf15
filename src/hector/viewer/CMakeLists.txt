# Rendering: offscreen video/snapshots (video_recorder), GLFW viewer. Links MuJoCo and GLFW
# (the only module besides sim/ that includes mujoco.h). Off with -DHECTOR_BUILD_VIEWER=OFF.
# hector_viewer_input: the keyboard map and the gamepad mapping (operator_input.h), pure code
# without GLFW or MuJoCo, built always: `hector drive` uses the key map without the viewer.
hector_add_library(viewer_input SOURCES operator_input.cc
                   DEPS hector_common hector_io hector_control)
if(HECTOR_BUILD_VIEWER)
  find_package(glfw3 REQUIRED)
  hector_add_library(viewer SOURCES video_recorder.cc overlays.cc overlay_source.cc run_video.cc
                     DEPS hector_common hector_io hector_scenario mujoco::mujoco glfw)
  # the interactive window of `hector view` (camera, mouse, keys, gamepad, text panel)
  target_sources(hector_viewer PRIVATE viewer_window.cc)
  target_link_libraries(hector_viewer PUBLIC hector_viewer_input)

  # hector_render_frame MODEL.xml OUT.png [--key stand]: PNG snapshot of a model (xvfb-run -a)
  add_executable(hector_render_frame render_frame.cc)
  target_link_libraries(hector_render_frame PRIVATE hector_viewer hector_sim CLI11::CLI11)
  target_include_directories(hector_render_frame PRIVATE ${HECTOR_SOURCE_DIR}/src)
  hector_target_defaults(hector_render_frame)
  set_target_properties(hector_render_frame PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endif()
