plumb_test(desktop_ray_scene_test unit SOURCES RaySceneTest.cpp LIBS plumb_desktop)
plumb_test(desktop_louvain_test unit SOURCES LouvainTest.cpp LIBS plumb_desktop)
plumb_test(desktop_pack_test unit SOURCES PackRoundTripTest.cpp LIBS plumb_desktop)
plumb_test(desktop_prepare_two_rooms_test unit SOURCES PrepareTwoRoomsTest.cpp SitePreparerTest.cpp LIBS plumb_desktop)
plumb_test(desktop_import_test integration SOURCES ImportTest.cpp LIBS plumb_desktop)
plumb_test(desktop_prepare_shared_test integration SOURCES PrepareSharedModelsTest.cpp LIBS plumb_desktop)
plumb_test(desktop_synth_test unit SOURCES synth/BuildingSynthTest.cpp synth/SynthWritersTest.cpp LIBS plumb_desktop)
plumb_test(desktop_prepare_synth_test integration SOURCES PrepareSynthTest.cpp LIBS plumb_desktop)
plumb_test(desktop_sim_test unit SOURCES sim/LongThrowModelTest.cpp sim/SweepTrajectoryTest.cpp
  sim/StandingPlaceTest.cpp
  LIBS plumb_desktop)
plumb_test(desktop_deviation_test unit SOURCES DeviationCloudCompareTest.cpp LIBS plumb_desktop)
plumb_test(desktop_closest_triangles_test unit SOURCES ClosestTrianglesTest.cpp LIBS plumb_desktop)
plumb_test(desktop_marker_view_test unit SOURCES MarkerViewTest.cpp LIBS plumb_desktop)
# Files that lie (issue: hardening): part of the fault-injection suite, ctest -L fault.
plumb_test(desktop_pack_lies_test fault SOURCES PackLiesTest.cpp LIBS plumb_desktop)
