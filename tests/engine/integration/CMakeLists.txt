# Whole-chain tests across the desktop and headset engines, with generated ground truth.
plumb_test(engine_simulate_register_test integration SOURCES SimulateRegisterTest.cpp LIBS plumb_desktop)
plumb_test(engine_deviation_review_test integration SOURCES DeviationReviewTest.cpp LIBS plumb_desktop)
plumb_test(engine_moved_wall_test integration SOURCES MovedWallTest.cpp LIBS plumb_desktop)
plumb_test(engine_expected_pose_test integration SOURCES ExpectedPoseTest.cpp LIBS plumb_desktop)
plumb_test(engine_walk_simulation_test integration SOURCES WalkSimulationTest.cpp LIBS plumb_desktop)
plumb_test(engine_walk_registration_test integration SOURCES WalkRegistrationTest.cpp LIBS plumb_desktop)
plumb_test(engine_walk_review_test integration SOURCES WalkReviewTest.cpp LIBS plumb_desktop)
