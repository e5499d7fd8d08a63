# find_package(MuJoCo MODULE REQUIRED): MuJoCo, the independent engine the comparison tests
# (tests/mujoco_*_test) and the benchmarks (bench/) check our kernels against. Only those call
# it: the generator and the runtime never need MuJoCo.
#
# Debian's own CMake config of libmujoco-dev is broken (it lists a missing libqhull_r include
# folder), hence this module, which finds the header and the library directly. It sets
#   MUJOCO_INCLUDE_DIR  the folder holding mujoco/mujoco.h (include it as SYSTEM)
#   MUJOCO_LIBRARY      the library
#   MuJoCo_FOUND
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
find_library(MUJOCO_LIBRARY mujoco)

include(FindPackageHandleStandardArgs)
string(CONCAT reason "install libmujoco-dev (scripts/bootstrap.sh does), or build without what needs it: "
                     "-DMECHGEN_BUILD_TESTS=OFF -DMECHGEN_BUILD_BENCHMARKS=OFF")
find_package_handle_standard_args(MuJoCo REQUIRED_VARS MUJOCO_LIBRARY MUJOCO_INCLUDE_DIR
                                  REASON_FAILURE_MESSAGE "${reason}")
unset(reason)
mark_as_advanced(MUJOCO_INCLUDE_DIR MUJOCO_LIBRARY)
