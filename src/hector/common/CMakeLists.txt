hector_add_library(common SOURCES error.cc rotation.cc DEPS Eigen3::Eigen)
