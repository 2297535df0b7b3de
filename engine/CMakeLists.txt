# engine: systems, problem files, ellipsoids, the reachability library and the scalar reference
# Algorithms 1 and 2. Depends on nothing of ours.
tie_add_library(engine
  src/linear_system.cpp
  src/zero_order_hold.cpp
  src/problem.cpp
  src/problem_file.cpp
  src/problem_checks.cpp
  src/problem_workspace3d.cpp
  src/input_reporter.cpp
  src/yaml_reader.cpp
  src/yaml_document.cpp
  src/ellipsoid.cpp
  src/reach_set.cpp
  src/reach_library.cpp
  src/reach_limits.cpp
  src/ellipsoid_recursion.cpp
  src/random_stream.cpp
  src/ball_sampler.cpp
  src/time_informed_sampler.cpp
  src/vertex_inclusion.cpp
  src/exact_reach.cpp
  src/text_file.cpp
  src/instrumented_threads.cpp
  src/ellipsoid_fusion.cpp
  src/pair_proposals.cpp
  src/uniform_time_informed_sampler.cpp
  src/parallel_jobs.cpp
  src/limits.cpp
  src/plan_config.cpp
  src/zoh_steering.cpp
  src/steering_lp.cpp
  src/reach_screen.cpp
  src/norm_cone.cpp
)
# CLP is private: no CLP header is reachable from tie's public headers (the LP lives behind
# ZohSteering's pointer to its implementation).
target_link_libraries(tie_engine PUBLIC Eigen3::Eigen PRIVATE TBB::tbb yaml-cpp PkgConfig::CLP)
# No implicit FMA contraction, here and in everything that includes our headers (PUBLIC): the
# batched kernels reproduce the engine's samples bit for bit, which needs a * b + c to round the
# same way in both, whatever the optimisation level or instrumentation (GCC contracts by default
# in C++, and where it does depends on -O and -fsanitize). Inline functions of these headers are
# compiled into every consumer, and the linker keeps one copy of each: all copies must round
# alike. The kernels write the FMAs they want explicitly (kernels/src/simd.hpp, madd).
target_compile_options(tie_engine PUBLIC -ffp-contract=off)
# Eigen's object layout and heap alignment depend on the vector ISA it is compiled for. Debian's
# OMPL and FCL are built for baseline x86-64 (16-byte alignment) and take Eigen types across their
# APIs, so everything that links with us must agree on 16 bytes, whatever -march says (else:
# mismatched struct layouts and frees of differently aligned blocks). Vector code still uses the
# host's ISA, with unaligned loads.
target_compile_definitions(tie_engine PUBLIC EIGEN_MAX_ALIGN_BYTES=16 EIGEN_MAX_STATIC_ALIGN_BYTES=16)
# Eigen's heap allocator still follows the ISA: built for AVX it over-aligns every block by hand
# (the original pointer stored in front of it), built for SSE it calls malloc/free directly, and
# the two free each other's blocks wrongly (seen: a baseline-ISA program linking our installed
# libraries aborts with "double free or corruption" on a vector the library allocated). 16 bytes
# is all EIGEN_MAX_ALIGN_BYTES=16 asks of the heap and what 64-bit glibc's malloc gives, so every
# ISA, Debian's OMPL and FCL included, uses plain malloc/free.
if(CMAKE_SIZEOF_VOID_P EQUAL 8 AND CMAKE_SYSTEM_NAME STREQUAL "Linux")
  target_compile_definitions(tie_engine PUBLIC EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()
# With 16-byte alignment, Eigen vectorises small coefficient-based products only on the part of
# the destination that happens to be 32/64-byte aligned (unaligned head and tail scalar, the
# middle with FMA): the same product rounds differently depending on where the heap put it, so a
# fused proposal computed in another thread or run differed in the last bit (seen: batched vs
# scalar samplers at loose T). Without unaligned vectorisation the result depends on the values
# only.
target_compile_definitions(tie_engine PUBLIC EIGEN_UNALIGNED_VECTORIZE=0)
