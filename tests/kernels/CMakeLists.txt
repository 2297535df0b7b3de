# kernels/: the batched kernels give the engine's scalar answers, deterministically, for every
# vector ISA the CPU supports; the batch views' checks; the choice of the ISA; the uniform
# sampler's default proposal and guard. All with bench/support (its workloads and ISA sweep).
foreach(_tie_kernel_test test_kernels_inclusion test_kernels_sampler test_kernels_membership
        test_kernels_determinism test_kernels_batch test_kernels_sampler_options test_kernels_isa
        test_kernels_uniform_sampler)
  tie_add_test(${_tie_kernel_test})
  target_link_libraries(${_tie_kernel_test} PRIVATE tie::kernels tie_bench_support)
endforeach()

# The batched kernels make no heap allocation per call (docs/api.md): malloc calls counted.
tie_add_test(test_kernels_allocation)
target_link_libraries(test_kernels_allocation PRIVATE tie::kernels tie_bench_support)
