# Probe images: the product's own code on the board build, for the host to measure on the
# emulated engine (host_sim/emulated/); they are not downloaded to the cell. Apart from the
# three images in build/m68k/firmware/, in build/m68k/firmware/probes/.
mitpar_add_image(decision_probe SOURCES decision_probe.cpp LIBS mitpar_learner)
