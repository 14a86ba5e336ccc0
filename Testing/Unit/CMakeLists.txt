set(unit_tests
  TestActivePixels
  TestBlend
  TestCompressionChoice
  TestGeometry
  TestMessageCompression
  TestSLICPlan
  TestSchedule
  TestVisibilityOrder
)
foreach(test IN LISTS unit_tests)
  add_executable(${test} ${test}.cxx)
  target_link_libraries(${test} PRIVATE slic_testing GTest::gtest_main)
  add_test(NAME unit.${test} COMMAND ${test})
  set_tests_properties(unit.${test} PROPERTIES LABELS unit TIMEOUT 900)
endforeach()
