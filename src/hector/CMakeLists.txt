# Modules in dependency order. model qp mpc gait control estimation robot never link MuJoCo.
hector_add_existing_subdirs(common model qp robot io mpc gait control estimation sim hw
                            scenario viewer app)
