# hw: the hardware link (issue 17): wire protocol and CRC, sequence tracking, transmission
# mapping, UDP endpoints, fault injection, telemetry. No MuJoCo, no controller.
hector_add_library(hw
  SOURCES crc32.cc protocol.cc link_stats.cc udp_link.cc fault_injector.cc transmission.cc
          telemetry.cc
  DEPS hector_common hector_robot)
