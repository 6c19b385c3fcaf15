# hw: the hardware link (issue 17): wire protocol and CRC, sequence tracking, transmission
# mapping, UDP endpoints, fault injection, telemetry. No MuJoCo, no controller.
hector_add_library(hw
  SOURCES crc32.cc protocol.cc link_stats.cc udp_link.cc fault_injector.cc transmission.cc
          telemetry.cc
  DEPS hector_common hector_robot)

# the robot side's safety layer, the controller side's real-time loop driver and the robot
# as the controller sees it over the link (h17-proc); no MuJoCo
hector_add_library(hw_robot
  SOURCES robot_safety.cc rt_loop.cc udp_robot.cc
  DEPS hector_hw)
# the simulated robot behind the link and the fault-injection soak (MuJoCo plant, scenario)
hector_add_library(hw_sim
  SOURCES robot_server.cc soak.cc
  DEPS hector_hw_robot hector_scenario)
