# kernels/: the batched kernels give the engine's scalar answers, deterministically; the batch
# views' checks.
foreach(_tie_kernel_test test_kernels_inclusion test_kernels_sampler test_kernels_membership
        test_kernels_determinism test_kernels_batch test_kernels_sampler_options)
  tie_add_test(${_tie_kernel_test})
  target_link_libraries(${_tie_kernel_test} PRIVATE tie::kernels)
endforeach()
# Those on the realistic vertex workloads of bench/support.
target_link_libraries(test_kernels_inclusion PRIVATE tie_bench_support)
target_link_libraries(test_kernels_determinism PRIVATE tie_bench_support)
target_link_libraries(test_kernels_sampler_options PRIVATE tie_bench_support)

# The batched kernels make no heap allocation per call (docs/api.md): malloc calls counted.
tie_add_test(test_kernels_allocation)
target_link_libraries(test_kernels_allocation PRIVATE tie::kernels tie_bench_support)
