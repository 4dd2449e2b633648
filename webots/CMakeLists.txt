# webots/: everything Webots. controller/ (with include/ and python/) is the library a Webots
# controller links or imports (C libController, the C++ classes, the Python `controller`
# package); channel/ is the region both sides share; host/ is the episode's side that runs a
# controller process and serves its channel (robot side: the "webots" robot program);
# importer/ reads a Webots world file into a scenario.
ab_subdirectories(controller host importer)
