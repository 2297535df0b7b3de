# adapters/ompl/: TimeInformedSST on a user's own OMPL control problem.
tie_add_test(test_ompl_adapters)
target_link_libraries(test_ompl_adapters PRIVATE tie::ompl)
