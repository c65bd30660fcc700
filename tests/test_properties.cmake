# Test properties by test name, applied by ctest after gtest_discover_tests has defined the tests
# (tests/CMakeLists.txt lists this file last in TEST_INCLUDE_FILES and sets
# dkgrasp_test_lists to the names of the discovered-test lists).
#
# Every test gets one OpenMP thread: `ctest -j2` runs two tests side by side on the two cores,
# and their OpenMP threads would otherwise fight over them (busy-waiting, the slowest thread
# holding up each parallel loop). The tests that are about threads set their count themselves
# (omp_set_num_threads overrides the variable).
#
# `slow`: fits of real meshes at high levels and other tests that take minutes under the
# sanitizers. The plain suite runs them; the sanitizer suite (scripts/sanitize.sh) skips them
# with `-LE slow`, because what they exercise under ASan is the same code the quick tests run
# on small meshes (docs/robustness.md lists each and what still covers it there).
set(dkgrasp_slow_tests
  "^AreaEqualization\\.BringsTheDinoChartCloseToEquiarealWithoutInvertingATriangle$"
  "^FoldRepair\\.UntanglingClearsTheFoldsOfTheDinosLegs$"
  "^Meshes/RealMeshFit\\.HasNoFoldedNodeAndSmallMeanDistance/dino( |$)"
  "^RealMeshFit\\.DinoLegsAreReachedAtLevelFour$"
  "^RealMeshFit\\.DinoLegsAreReachedAtLevelFiveAndItsErrorFallsWithTheLevel$"
  "^RealMeshFit\\.ThinProtrusionsAreReachedThroughTheAreaCorrectedChart$"
  "^RealMeshFit\\.ClosedBunnyScanFitsThroughItsDecimatedChart$"
  "^QuadricDecimation\\.ClosedBunnyStaysGenusZeroAndNearTheScan$"
  "^RealMeshFit\\.ErrorFallsAsTheLevelRises$"
  "^Meshes/SurfaceRho\\."
  "^GripperAnalysis\\.NoTopTenGraspOfTheCupPutsAFingerOrThePalmIntoIt$"
  "^GripperAnalysis\\.MetresAndMillimetresGiveTheSamePosesScaledAndAutoGuessesBoth$"
)
# `RUN_SERIAL`: tests that time themselves, fill memory or drive a browser, so that under
# `ctest -j` they do not run beside another test.
set(dkgrasp_serial_tests
  "^BadInputLargeTest\\."
  "^ReportBrowserTest\\."
)

foreach(list IN LISTS dkgrasp_test_lists)
  foreach(test IN LISTS ${list})
    set_tests_properties("${test}" PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=passive")
    foreach(pattern IN LISTS dkgrasp_slow_tests)
      if(test MATCHES "${pattern}")
        set_tests_properties("${test}" PROPERTIES LABELS slow)
      endif()
    endforeach()
    foreach(pattern IN LISTS dkgrasp_serial_tests)
      if(test MATCHES "${pattern}")
        set_tests_properties("${test}" PROPERTIES RUN_SERIAL TRUE)
      endif()
    endforeach()
  endforeach()
endforeach()
