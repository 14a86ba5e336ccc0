# The alpha-beta model of the paper's cluster against hand-computed predictions.
add_test(NAME python.cluster_model
  COMMAND /usr/bin/python3 -B -m unittest -v test_cluster_model
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python.cluster_model PROPERTIES LABELS python TIMEOUT 60)
# The study's goals table: the codecs auto ran, counted from the frame CSVs (matplotlib's Agg).
add_test(NAME python.paper_figures
  COMMAND /usr/bin/python3 -B -m unittest -v test_paper_figures
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python.paper_figures PROPERTIES LABELS python TIMEOUT 60)
