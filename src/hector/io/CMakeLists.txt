# io: YAML config archives (reader, writer, --set overrides, key listing), CSV and JSON logs,
# child processes (gnuplot, ffmpeg).
# The archives are templates in headers; config structs include only hector/common/visit.h.
hector_add_library(io
  SOURCES yaml_util.cc override.cc key_list.cc csv_log.cc json_writer.cc subprocess.cc
  DEPS hector_common yaml-cpp Eigen3::Eigen)
