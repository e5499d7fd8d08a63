# Test suites. Each test executable is one file named by what it proves.
find_package(GTest REQUIRED)
include(GoogleTest)

# ---- runtime tests -----------------------------------------------------------------------

# The paper's numeric cases, invariants, and the hot paths under Eigen's allocation guard: linked
# against the checked twin of the runtime (EIGEN_RUNTIME_NO_MALLOC armed, see runtime/).
add_executable(runtime_dynamics_test runtime_dynamics_test.cpp)
target_link_libraries(runtime_dynamics_test PRIVATE mechgen_runtime_checked nlohmann_json::nlohmann_json
                      GTest::gtest_main)
target_compile_definitions(runtime_dynamics_test PRIVATE
                           MECHGEN_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
target_link_libraries(runtime_dynamics_test PRIVATE mechgen_warnings)
gtest_discover_tests(runtime_dynamics_test)

# MuJoCo as an independent engine: MUJOCO_INCLUDE_DIR and MUJOCO_LIBRARY (cmake/FindMuJoCo.cmake,
# which finds the header and the library directly: Debian's own CMake config of it is broken).
find_package(MuJoCo MODULE REQUIRED)
add_executable(mujoco_rr_test mujoco_rr_test.cpp)
target_include_directories(mujoco_rr_test SYSTEM PRIVATE ${MUJOCO_INCLUDE_DIR})
target_link_libraries(mujoco_rr_test PRIVATE mechgen_builtin ${MUJOCO_LIBRARY} GTest::gtest_main)
target_link_libraries(mujoco_rr_test PRIVATE mechgen_warnings)
gtest_discover_tests(mujoco_rr_test)
add_executable(mujoco_delta_test mujoco_delta_test.cpp)
target_include_directories(mujoco_delta_test SYSTEM PRIVATE ${MUJOCO_INCLUDE_DIR})
target_link_libraries(mujoco_delta_test PRIVATE mechgen_builtin ${MUJOCO_LIBRARY} GTest::gtest_main)
target_link_libraries(mujoco_delta_test PRIVATE mechgen_warnings)
gtest_discover_tests(mujoco_delta_test)

# The spatial arm (full inertia tensors, the forearm's turned) against MuJoCo, the same way.
add_executable(mujoco_spatial_arm_test mujoco_spatial_arm_test.cpp)
target_include_directories(mujoco_spatial_arm_test SYSTEM PRIVATE ${MUJOCO_INCLUDE_DIR})
target_link_libraries(mujoco_spatial_arm_test PRIVATE mechgen_builtin ${MUJOCO_LIBRARY} GTest::gtest_main)
target_link_libraries(mujoco_spatial_arm_test PRIVATE mechgen_warnings)
gtest_discover_tests(mujoco_spatial_arm_test)

# mechsim as users call it: the built binary, its stdout, stderr and exit code (and the message
# text it prints, tools/message_text).
add_executable(mechsim_cli_test mechsim_cli_test.cpp)
target_link_libraries(mechsim_cli_test PRIVATE mechgen_tools nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(mechsim_cli_test PRIVATE MECHSIM_PATH="$<TARGET_FILE:mechsim>")
target_link_libraries(mechsim_cli_test PRIVATE mechgen_warnings)
add_dependencies(mechsim_cli_test mechsim)
gtest_discover_tests(mechsim_cli_test)

# mechsim given a description's path: generated, compiled into a module, cached, loaded (each
# test with a cache folder of its own; most compile a small description once or twice).
add_executable(compiled_description_test compiled_description_test.cpp)
target_link_libraries(compiled_description_test PRIVATE mechgen_tools nlohmann_json::nlohmann_json GTest::gtest_main
                      mechgen_warnings)
target_compile_definitions(compiled_description_test PRIVATE MECHSIM_PATH="$<TARGET_FILE:mechsim>"
                           MECHGEN_PATH="$<TARGET_FILE:mechgen>" MECHGEN_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                           MECHGEN_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
                           MECHGEN_TEST_CXX="${CMAKE_CXX_COMPILER}")
add_dependencies(compiled_description_test mechsim mechgen)
gtest_discover_tests(compiled_description_test PROPERTIES TIMEOUT 600)

# ---- generator tests (filled by the lead) ------------------------------------------------


# Generator tests link the GiNaC program's library and read the project's descriptions.
#   mechgen_generator_test(name [TEST_PREFIX prefix])   prefix: put before every test's name
function(mechgen_generator_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "TEST_PREFIX" "")
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE mechgen_core GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE MECHGEN_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                             MECHGEN_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  target_link_libraries(${name} PRIVATE mechgen_warnings)
  gtest_discover_tests(${name} TEST_PREFIX "${arg_TEST_PREFIX}")
endfunction()

# The paper's equations as corrected (docs/method.md §4, §6), exactly, from the generator's derivation.
mechgen_generator_test(exam_paper_rr)
mechgen_generator_test(exam_paper_rr_masses)
mechgen_generator_test(exam_paper_five_bar)
mechgen_generator_test(exam_paper_balancing)
mechgen_generator_test(recursive_dynamics_test)
mechgen_generator_test(spatial_derivation_test)
# Springs: the forces: section, their forces against their energy's gradient, balancing with them.
mechgen_generator_test(springs_test)

# Every committed kernel and derivation report equals a fresh generation (generated/ is never
# stale), and two generations in separate processes are byte-identical.
foreach(name IN LISTS MECHGEN_KERNELS)
  set(desc ${CMAKE_SOURCE_DIR}/mechanisms/${MECHGEN_KERNEL_${name}_DESCRIPTION}.yaml)
  add_test(NAME generated_is_fresh.${name}
           COMMAND mechgen ${desc} -o ${CMAKE_SOURCE_DIR}/generated ${MECHGEN_KERNEL_${name}_REPORT} --check
                   ${MECHGEN_KERNEL_${name}_OPTIONS})
  add_test(NAME generation_is_deterministic.${name}
           COMMAND ${CMAKE_COMMAND} -DMECHGEN=$<TARGET_FILE:mechgen> -DDESCRIPTION=${desc}
                   "-DOPTIONS=${MECHGEN_KERNEL_${name}_OPTIONS}"
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/determinism/${name}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_determinism.cmake)
endforeach()
# Folded numbers in a spatial chain: sums that GiNaC writes in either sign as its order falls
# (tests/data/spatial/chain_4_folded.yaml). Six processes: the old nesting gave three outputs in
# four runs.
add_test(NAME generation_is_deterministic.spatial_chain_4_folded
         COMMAND ${CMAKE_COMMAND} -DMECHGEN=$<TARGET_FILE:mechgen>
                 -DDESCRIPTION=${CMAKE_CURRENT_SOURCE_DIR}/data/spatial/chain_4_folded.yaml
                 -DOPTIONS=--fold-parameters -DRUNS=6 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/determinism/chain_4_folded
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_determinism.cmake)

# Text from a description made safe for emitted C++ (generator/c_text.hpp), and the whole path:
# a summary and a file name built to inject code, emitted, must compile as the plain kernels do.
mechgen_generator_test(c_text_test)
add_test(NAME emitted_text_cannot_inject_code
         COMMAND ${CMAKE_COMMAND} -DMECHGEN=$<TARGET_FILE:mechgen> -DCXX=${CMAKE_CXX_COMPILER}
                 -DSOURCE=${CMAKE_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/emitted_text
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_emitted_text.cmake)

# The derivation report (mechgen --report): the paper's quantities in its LaTeX, deterministic.
mechgen_generator_test(report_test)

# Every committed report converted as a reader converts it (pandoc to PDF on A4 with 2 cm margins,
# and to HTML with MathJax): no LaTeX error, no line past the margin, no raw LaTeX in the HTML.
# One test per report, so that they run in parallel; pandoc and TeX Live come from the bootstrap
# (without them the tests fail, saying so, rather than pass unchecked).
find_program(MECHGEN_PANDOC pandoc)
find_program(MECHGEN_PDFLATEX pdflatex)
foreach(name IN LISTS MECHGEN_MECHANISMS)
  add_test(NAME report_pdf.${name}
           COMMAND ${CMAKE_COMMAND} -DPANDOC=${MECHGEN_PANDOC} -DPDFLATEX=${MECHGEN_PDFLATEX}
                   -DREPORT=${CMAKE_SOURCE_DIR}/generated/${name}.md
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/report_pdf/${name}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_report_pdf.cmake)
  set_tests_properties(report_pdf.${name} PROPERTIES LABELS report_pdf TIMEOUT 120)
endforeach()

# The derived model needs no description: kernels and report from it alone, byte-identical.
mechgen_generator_test(model_value_test)

# Descriptions: the good case, the expression parser, and the catalogue of bad files (each
# with its expected first error line in its first line).
mechgen_generator_test(load_description_test)

# mechgen's output set, written whole or not at all (write_files and its temporaries): the library
# here, the command line in mechgen_output_test; both named write_files.* for ctest -R.
mechgen_generator_test(write_files_test TEST_PREFIX write_files.)
add_executable(mechgen_output_test mechgen_output_test.cpp)
target_link_libraries(mechgen_output_test PRIVATE GTest::gtest_main)
target_compile_definitions(mechgen_output_test PRIVATE MECHGEN_PATH="$<TARGET_FILE:mechgen>"
                           MECHGEN_SOURCE_DIR="${CMAKE_SOURCE_DIR}" MECHGEN_CXX="${CMAKE_CXX_COMPILER}")
target_link_libraries(mechgen_output_test PRIVATE mechgen_warnings)
add_dependencies(mechgen_output_test mechgen)
gtest_discover_tests(mechgen_output_test TEST_PREFIX write_files.)

# The generator's own algebra, apart from any mechanism: the expression graph and its emitted
# statements (cse.hpp), the trigonometric identities (trig.hpp), the nested form (nesting.hpp)
# and the shared wrapper (shared_expressions.hpp). exam_ cases worked out by hand, check_ cases
# on pseudo-random expressions from a fixed seed (algebra_support.hpp).
mechgen_generator_test(cse_test)
mechgen_generator_test(trig_test)
mechgen_generator_test(nesting_test)
mechgen_generator_test(shared_expressions_test)
# The guards on a generation's work: the expansion estimate and the progress line.
mechgen_generator_test(bounds_test)

# ---- assembly (runtime/assembly) ----------------------------------------------------------

# Closing five_bar's loops: positions, rates, accelerations; errors; no allocation
# (linked against the checked runtime, like runtime_dynamics_test).
add_executable(assembly_test assembly_test.cpp)
target_link_libraries(assembly_test PRIVATE mechgen_runtime_checked nlohmann_json::nlohmann_json
                      GTest::gtest_main)
target_compile_definitions(assembly_test PRIVATE MECHGEN_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
target_link_libraries(assembly_test PRIVATE mechgen_warnings)
gtest_discover_tests(assembly_test)

# Assembly that keeps its mode (continuation): a Grashof four-bar and a slider-crank all round
# against their closed forms, refusals across singular postures and out of reach. The two
# mechanisms are test-only kernels (tests/data/assembly/), not built-ins: no generated/ copy.
mechgen_add_model(mechgen_test_model_four_bar data/assembly/four_bar.yaml
                  OPTIONS --templates ${PROJECT_SOURCE_DIR}/templates)
mechgen_add_model(mechgen_test_model_slider_crank data/assembly/slider_crank.yaml
                  OPTIONS --templates ${PROJECT_SOURCE_DIR}/templates)
add_executable(assembly_mode_test assembly_mode_test.cpp)
target_link_libraries(assembly_mode_test PRIVATE mechgen_runtime_checked mechgen_test_model_four_bar
                      mechgen_test_model_slider_crank GTest::gtest_main)
target_link_libraries(assembly_mode_test PRIVATE mechgen_warnings)
gtest_discover_tests(assembly_mode_test)

# Each loop keeps its own mode (runtime/assembly: one sign per block of A_free): an opposed twin
# slider-crank whose two loops change mode at once (one sign for the whole of A_free would not
# see it); the Delta and a planar 3-RRR assembled far from their guesses over their workspaces,
# against closed forms, and a request beyond a singular posture refused where the path met it.
mechgen_add_model(mechgen_test_model_boxer_twin data/assembly/boxer_twin.yaml
                  OPTIONS --templates ${PROJECT_SOURCE_DIR}/templates)
mechgen_add_model(mechgen_test_model_three_rrr data/assembly/three_rrr.yaml
                  OPTIONS --templates ${PROJECT_SOURCE_DIR}/templates)
add_executable(loop_modes_test loop_modes_test.cpp)
target_link_libraries(loop_modes_test PRIVATE mechgen_builtin mechgen_test_model_boxer_twin
                      mechgen_test_model_three_rrr GTest::gtest_main)
target_link_libraries(loop_modes_test PRIVATE mechgen_warnings)
gtest_discover_tests(loop_modes_test)

# A simulation stopped where a loop changes mode: the twin slider-crank turning freely reaches
# the crossing of its branches; the run stops there (SingularPosture, mechsim's singular-posture
# summary) at the time energy conservation gives, instead of going on in the other mode.
add_executable(mode_change_stop_test mode_change_stop_test.cpp)
target_link_libraries(mode_change_stop_test PRIVATE mechgen_tools mechgen_test_model_boxer_twin
                      GTest::gtest_main)
target_link_libraries(mode_change_stop_test PRIVATE mechgen_warnings)
gtest_discover_tests(mode_change_stop_test)

# ---- five_bar dynamics (runtime/dynamics) -------------------------------------------------

# The five_bar's kernels against its kinematics (docs/method.md §4.2) and its inverse dynamics against the open
# tree with Lagrange multipliers (hand-written rr leg terms), with and without an effector mass.
add_executable(five_bar_dynamics_test five_bar_dynamics_test.cpp)
target_link_libraries(five_bar_dynamics_test PRIVATE mechgen_builtin nlohmann_json::nlohmann_json
                      GTest::gtest_main)
target_compile_definitions(five_bar_dynamics_test PRIVATE
                           MECHGEN_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
target_link_libraries(five_bar_dynamics_test PRIVATE mechgen_warnings)
gtest_discover_tests(five_bar_dynamics_test)

# The Delta robot (delta, delta_balanced) against routes computed in the test from its
# description: closed-form inverse kinematics and Newton-Euler inverse dynamics (1e-10 relative),
# energy in free motion (RK4), and static balancing of the legs (g# = the platform's weight).
add_executable(delta_dynamics_test delta_dynamics_test.cpp)
target_link_libraries(delta_dynamics_test PRIVATE mechgen_builtin GTest::gtest_main)
target_link_libraries(delta_dynamics_test PRIVATE mechgen_warnings)
gtest_discover_tests(delta_dynamics_test)

# The five_bar released under gravity, ours against MuJoCo (a connect equality closes its loop).
add_executable(mujoco_five_bar_test mujoco_five_bar_test.cpp)
target_include_directories(mujoco_five_bar_test SYSTEM PRIVATE ${MUJOCO_INCLUDE_DIR})
target_link_libraries(mujoco_five_bar_test PRIVATE mechgen_builtin ${MUJOCO_LIBRARY} GTest::gtest_main)
target_link_libraries(mujoco_five_bar_test PRIVATE mechgen_warnings)
gtest_discover_tests(mujoco_five_bar_test)

# ---- mechsim on closed chains -------------------------------------------------------------

# The closed-chain CLI tests check mechsim's answers against the kernels (A q'' + b = 0).
target_link_libraries(mechsim_cli_test PRIVATE mechgen_builtin)

# ---- balancing at run time ---------------------------------------------------------------
add_executable(balancing_test balancing_test.cpp)
target_link_libraries(balancing_test PRIVATE mechgen_builtin GTest::gtest_main)
target_link_libraries(balancing_test PRIVATE mechgen_warnings)
gtest_discover_tests(balancing_test)

# ---- reliability: bad descriptions through the whole pipeline ------------------------------
# `mechgen FILE -o DIR` on every file of the catalogue (tests/data/bad/: found by the loader;
# tests/data/bad_model/: found only by the derivation and the balancing), on a file of zero bytes
# and on a missing file: exit 1, the expected first line on stderr (FILE as passed), and DIR
# untouched (see check_bad_description.cmake).
file(GLOB MECHGEN_BAD_FILES CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     ${CMAKE_CURRENT_SOURCE_DIR}/data/bad/*.yaml ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_model/*.yaml)
foreach(rel IN LISTS MECHGEN_BAD_FILES)
  get_filename_component(folder ${rel} DIRECTORY)
  get_filename_component(folder ${folder} NAME)
  get_filename_component(stem ${rel} NAME_WE)
  add_test(NAME pipeline_${folder}.${stem}
           COMMAND ${CMAKE_COMMAND} -DMECHGEN=$<TARGET_FILE:mechgen> -DFILE=${rel}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/pipeline/${folder}/${stem}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_bad_description.cmake
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()
# With --report: no report either, for the errors the derivation and the balancing find (the
# last steps before writing) and for one the loader finds.
file(GLOB MECHGEN_BAD_MODEL_FILES CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_model/*.yaml)
foreach(rel IN LISTS MECHGEN_BAD_MODEL_FILES ITEMS data/bad/balance_empty.yaml)
  get_filename_component(folder ${rel} DIRECTORY)
  get_filename_component(folder ${folder} NAME)
  get_filename_component(stem ${rel} NAME_WE)
  add_test(NAME pipeline_report.${folder}.${stem}
           COMMAND ${CMAKE_COMMAND} -DMECHGEN=$<TARGET_FILE:mechgen> -DFILE=${rel} -DREPORT=ON
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/pipeline_report/${folder}/${stem}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_bad_description.cmake
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/pipeline)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/pipeline/zero_bytes.yaml "")
add_test(NAME pipeline_special.zero_bytes
         COMMAND ${CMAKE_COMMAND} -DMECHGEN=$<TARGET_FILE:mechgen> -DFILE=zero_bytes.yaml
                 "-DEXPECT=1:1: error: file is empty: expected a mechanism description"
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/pipeline/special/zero_bytes
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_bad_description.cmake
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/pipeline)
add_test(NAME pipeline_special.missing_file
         COMMAND ${CMAKE_COMMAND} -DMECHGEN=$<TARGET_FILE:mechgen> -DFILE=no_such_description.yaml
                 "-DEXPECT=error: cannot open the file: No such file or directory"
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/pipeline/special/missing_file
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_bad_description.cmake
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/pipeline)
add_test(NAME pipeline_special.directory
         COMMAND ${CMAKE_COMMAND} -DMECHGEN=$<TARGET_FILE:mechgen> -DFILE=.
                 "-DEXPECT=error: cannot read the file: it is a directory"
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/pipeline/special/directory
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_bad_description.cmake
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/pipeline)
# --name goes through the check of `mechanism:`: a keyword is named one, mechgen's prefix and the
# emitted code's names are refused, and an empty name is not ignored.
foreach(case IN ITEMS "keyword|class|'class' is a C++ keyword and cannot name a mechanism"
                      "reserved|mg_x|'mg_x' is reserved: names starting with 'mg_' belong to mechgen"
                      "emitted|Kernels|'Kernels' is a name of the emitted code (struct Kernels in the mechanism's namespace) and cannot name a mechanism"
                      "empty||'' is not a valid mechanism name (letters, digits and '_', not starting with a digit)")
  string(REPLACE "|" ";" case "${case}")
  list(GET case 0 label)
  list(GET case 1 name)
  list(GET case 2 message)
  add_test(NAME pipeline_special.name_${label}
           COMMAND ${CMAKE_COMMAND} -DMECHGEN=$<TARGET_FILE:mechgen> -DFILE=mechanisms/rr.yaml
                   "-DNAME=${name}" "-DEXPECT=error: --name: ${message}"
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/pipeline/special/name_${label}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_bad_description.cmake
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
endforeach()
# Files that are not regular: reading /dev/zero never ends, opening a FIFO waits for a writer.
# The FIFO is made at test time (a fixture); a broken check fails by the timeout, not by hanging.
add_test(NAME pipeline_special.dev_zero
         COMMAND ${CMAKE_COMMAND} -DMECHGEN=$<TARGET_FILE:mechgen> -DFILE=/dev/zero
                 "-DEXPECT=error: cannot read the file: it is not a regular file (it is a character device)"
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/pipeline/special/dev_zero
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_bad_description.cmake
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/pipeline)
add_test(NAME pipeline_special.make_fifo
         COMMAND sh -c "rm -f fifo.yaml && mkfifo fifo.yaml"
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/pipeline)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/pipeline/include_fifo.yaml
     "mechanism: m\nparts:\n  arm: {include: fifo.yaml}\nsubsystems:\n  leg: {part: arm}\n")
add_test(NAME pipeline_special.fifo
         COMMAND ${CMAKE_COMMAND} -DMECHGEN=$<TARGET_FILE:mechgen> -DFILE=fifo.yaml
                 "-DEXPECT=error: cannot read the file: it is not a regular file (it is a FIFO)"
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/pipeline/special/fifo
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_bad_description.cmake
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/pipeline)
add_test(NAME pipeline_special.include_fifo
         COMMAND ${CMAKE_COMMAND} -DMECHGEN=$<TARGET_FILE:mechgen> -DFILE=include_fifo.yaml
                 "-DEXPECT=3:18: error: include 'fifo.yaml' is not a regular file (it is a FIFO)"
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/pipeline/special/include_fifo
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_bad_description.cmake
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/pipeline)
set_tests_properties(pipeline_special.make_fifo PROPERTIES FIXTURES_SETUP pipeline_fifo)
set_tests_properties(pipeline_special.dev_zero pipeline_special.fifo pipeline_special.include_fifo
                     PROPERTIES TIMEOUT 60)
set_tests_properties(pipeline_special.fifo pipeline_special.include_fifo
                     PROPERTIES FIXTURES_REQUIRED pipeline_fifo)

# ---- reliability: the fuzzers' regression inputs --------------------------------------------
# Every input kept in fuzz/regressions/ (what libFuzzer found once, and fixed; see scripts/fuzz.sh)
# through the loader and the parser as built here: it loads or is a positioned DescriptionError,
# as fuzz/fuzz_targets.hpp judges it for the harnesses. fuzz/found/ (found, not yet fixed) is
# not replayed.
add_executable(fuzz_replay fuzz_replay.cpp)
target_include_directories(fuzz_replay PRIVATE ${CMAKE_SOURCE_DIR}/fuzz)
target_link_libraries(fuzz_replay PRIVATE mechgen_core)
target_link_libraries(fuzz_replay PRIVATE mechgen_warnings)
foreach(harness description expression)
  add_test(NAME fuzz_replay.${harness}
           COMMAND fuzz_replay ${harness} ${CMAKE_SOURCE_DIR}/fuzz/regressions/${harness}
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(fuzz_replay.${harness} PROPERTIES TIMEOUT 300)
endforeach()

# ---- simulation and control (runtime/simulation, runtime/control, runtime/trajectory) -----

# The controllers at one state: the paper's law (docs/method.md §5), the model-based laws' identities;
# linked against the checked runtime (no allocation in compute()).
add_executable(control_test control_test.cpp)
target_link_libraries(control_test PRIVATE mechgen_runtime_checked GTest::gtest_main)
target_link_libraries(control_test PRIVATE mechgen_warnings)
gtest_discover_tests(control_test)

# Free motion conserves energy, loops stay closed, and the controllers track (closed loop); the
# checked runtime, so that a closed-loop run is shown not to allocate.
add_executable(simulation_test simulation_test.cpp)
target_link_libraries(simulation_test PRIVATE mechgen_runtime_checked GTest::gtest_main)
target_link_libraries(simulation_test PRIVATE mechgen_warnings)
gtest_discover_tests(simulation_test)
# The spring-held arm at run time: statics and free motion against hand formulas, balancing.
add_executable(spring_runtime_test spring_runtime_test.cpp)
target_link_libraries(spring_runtime_test PRIVATE mechgen_runtime_checked GTest::gtest_main)
target_link_libraries(spring_runtime_test PRIVATE mechgen_warnings)
gtest_discover_tests(spring_runtime_test)

# ---- the adaptive-balancing study (tools/study, runtime/tracking) ---------------------------

# g# = 0 for the re-balanced five-bar at rest, the sliding condition outside the boundary layer
# with +-20 % mass errors, and the study's three cases (shortened) with the payload step.
add_executable(study_test study_test.cpp)
target_link_libraries(study_test PRIVATE mechgen_tools GTest::gtest_main)
target_link_libraries(study_test PRIVATE mechgen_warnings)
gtest_discover_tests(study_test)

# What a run writes: no command through gnuplot from a file name or label, whole files or none,
# no write through a planted symlink (tools/tracking_plot, tools/tracking_csv, tools/atomic_file).
add_executable(tracking_output_test tracking_output_test.cpp)
target_link_libraries(tracking_output_test PRIVATE mechgen_tools GTest::gtest_main)
target_link_libraries(tracking_output_test PRIVATE mechgen_warnings)
gtest_discover_tests(tracking_output_test)

# ---- long run ----------------------------------------------------------------------------
add_executable(long_run_test long_run_test.cpp)
target_link_libraries(long_run_test PRIVATE mechgen_tools GTest::gtest_main)
target_link_libraries(long_run_test PRIVATE mechgen_warnings)
gtest_discover_tests(long_run_test PROPERTIES TIMEOUT 600)

# ---- singular postures -------------------------------------------------------------------
add_executable(singularity_test singularity_test.cpp)
target_link_libraries(singularity_test PRIVATE mechgen_builtin GTest::gtest_main)
target_link_libraries(singularity_test PRIVATE mechgen_warnings)
gtest_discover_tests(singularity_test)

# ---- task-space trajectories (runtime/trajectory PointPath) --------------------------------

# rr's tip on a circle and a line through inverse kinematics (positions to 1e-12, analytic rates
# against finite differences), the five-bar's closed chain, computed-torque tracking of the tip
# circle to 1e-8 m, and the errors (dimension mismatch, unknown point, unreachable circle).
add_executable(trajectory_test trajectory_test.cpp)
target_link_libraries(trajectory_test PRIVATE mechgen_builtin GTest::gtest_main)
target_link_libraries(trajectory_test PRIVATE mechgen_warnings)
gtest_discover_tests(trajectory_test)

# mechsim's --trajectory specifications (tools/trajectory_spec): good specs give the trajectory
# parameters (defaults resolved from the model), bad ones the exact message.
add_executable(trajectory_spec_test trajectory_spec_test.cpp)
target_link_libraries(trajectory_spec_test PRIVATE mechgen_tools GTest::gtest_main)
target_link_libraries(trajectory_spec_test PRIVATE mechgen_warnings)
gtest_discover_tests(trajectory_spec_test)

# mechsim's stop policy (tools/singular_stop): a singular posture, told by the runtime's type
# (runtime::SingularPosture) or by A°'s conditioning at the last sample, stops a run; nothing else.
add_executable(singular_stop_test singular_stop_test.cpp)
target_link_libraries(singular_stop_test PRIVATE mechgen_tools GTest::gtest_main)
target_link_libraries(singular_stop_test PRIVATE mechgen_warnings)
gtest_discover_tests(singular_stop_test)

add_executable(fixed_dynamics_test fixed_dynamics_test.cpp)
target_link_libraries(fixed_dynamics_test PRIVATE mechgen_builtin GTest::gtest_main)
target_link_libraries(fixed_dynamics_test PRIVATE mechgen_warnings)
gtest_discover_tests(fixed_dynamics_test)

# Every built-in kernel writes every entry of its outputs, and the kernels that compute one output agree.
add_executable(kernel_contract_test kernel_contract_test.cpp)
target_link_libraries(kernel_contract_test PRIVATE mechgen_builtin GTest::gtest_main)
target_link_libraries(kernel_contract_test PRIVATE mechgen_warnings)
gtest_discover_tests(kernel_contract_test)

add_executable(regressor_test regressor_test.cpp)
target_link_libraries(regressor_test PRIVATE mechgen_builtin GTest::gtest_main)
target_link_libraries(regressor_test PRIVATE mechgen_warnings)
gtest_discover_tests(regressor_test)

# ---- the installed package (cmake/, examples/) ----------------------------------------------

# `cmake --install` into a prefix under the build folder, then examples/three_link_balanced built
# against that prefix alone and run: its sliding-mode tracking error within the boundary layer's
# bound, the generator rerun after an edit of the description and not otherwise. The same
# compiler, build type and flags as this build (so it also runs in the sanitized suite, whose
# instrumented runtime library needs the sanitizer flags in the example's link too).
set(MECHGEN_OUTSIDE_ARGS -DGENERATOR=${CMAKE_GENERATOR} -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DBUILD_TYPE=${CMAKE_BUILD_TYPE} "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}" "-DLINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}")
add_test(NAME install_example.three_link_balanced
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/install_example ${MECHGEN_OUTSIDE_ARGS}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_install_example.cmake)
# The "Add your own mechanism" walk-through, its commands and files read from docs/runtime.md.
add_test(NAME install_walkthrough.docs
         COMMAND ${CMAKE_COMMAND} -DPAGE=${CMAKE_SOURCE_DIR}/docs/runtime.md -DBUILD_DIR=${CMAKE_BINARY_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/walkthrough ${MECHGEN_OUTSIDE_ARGS}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_walkthrough.cmake)
# The closed-chain walk-through (a four-bar crank-rocker), read from docs/closed_chain.md.
add_test(NAME closed_chain_walkthrough.docs
         COMMAND ${CMAKE_COMMAND} -DPAGE=${CMAKE_SOURCE_DIR}/docs/closed_chain.md -DBUILD_DIR=${CMAKE_BINARY_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/closed_chain_walkthrough ${MECHGEN_OUTSIDE_ARGS}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_walkthrough.cmake)
# All three install from this build folder (cmake --install writes its install_manifest.txt
# here): one at a time. Each builds a small project of its own: seconds in Release, install_example
# about a minute in the sanitized build (Debug).
set_tests_properties(install_example.three_link_balanced install_walkthrough.docs
                     closed_chain_walkthrough.docs PROPERTIES
                     LABELS install RESOURCE_LOCK mechgen_install TIMEOUT 900)

# Every relative link of README.md and docs/*.md reaches an existing file (and heading).
add_test(NAME docs_links COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
                                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_doc_links.cmake)

# ---- balancing on the unbalanced plant (issue: checks that cannot fail) ---------------------

# The balanced descriptions' unbalanced plants (--no-balance: counter-mass positions are plain
# parameters) with the balancing solution put in: g# = 0, v# = 0 and rr's M# constant, evaluated,
# against the reference case BAL. rr_counter_masses is a test-only kernel set (no generated/ copy);
# the five-bar's plant is the built-in five_bar_counter_masses.
mechgen_add_model(mechgen_test_model_rr_counter_masses ${PROJECT_SOURCE_DIR}/mechanisms/rr_balanced.yaml
                  NAME rr_counter_masses OPTIONS --templates ${PROJECT_SOURCE_DIR}/templates --no-balance)
add_executable(balanced_plant_test balanced_plant_test.cpp)
target_link_libraries(balanced_plant_test PRIVATE mechgen_builtin mechgen_test_model_rr_counter_masses
                      nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(balanced_plant_test PRIVATE MECHGEN_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
target_link_libraries(balanced_plant_test PRIVATE mechgen_warnings)
gtest_discover_tests(balanced_plant_test)

# The statistics mechsim simulate and mechgen_study print, against the CSV each wrote, and the
# study's claim (tests/summary_statistics_test.cpp).
add_executable(summary_statistics_test summary_statistics_test.cpp)
target_link_libraries(summary_statistics_test PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(summary_statistics_test PRIVATE MECHSIM_PATH="$<TARGET_FILE:mechsim>"
                           MECHGEN_STUDY_PATH="$<TARGET_FILE:mechgen_study>")
target_link_libraries(summary_statistics_test PRIVATE mechgen_warnings)
add_dependencies(summary_statistics_test mechsim mechgen_study)
gtest_discover_tests(summary_statistics_test)

# ---- mechgen --check on stale files ---------------------------------------------------------
# The check generated_is_fresh.* runs, shown to fail: a changed byte, a missing file and a stale
# report each exit 1 naming the file (check_stale.cmake).
add_test(NAME generated_is_fresh.check_finds_stale_files
         COMMAND ${CMAKE_COMMAND} -DMECHGEN=$<TARGET_FILE:mechgen> -DDESCRIPTION=${CMAKE_SOURCE_DIR}/mechanisms/rr.yaml
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/check_stale -P ${CMAKE_CURRENT_SOURCE_DIR}/check_stale.cmake)

# ---- mechsim simulate's options ---------------------------------------------------------------
# Each option's documented effect (docs/cli.md), against closed forms of the control laws, the
# quintic's polynomial and the CSV rows; --plot with and without gnuplot on PATH.
add_executable(mechsim_options_test mechsim_options_test.cpp)
target_link_libraries(mechsim_options_test PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(mechsim_options_test PRIVATE MECHSIM_PATH="$<TARGET_FILE:mechsim>")
target_link_libraries(mechsim_options_test PRIVATE mechgen_warnings)
add_dependencies(mechsim_options_test mechsim)
gtest_discover_tests(mechsim_options_test)
# The README's showcase simulate command, read from the README and run as printed.
add_test(NAME readme_showcase.simulate
         COMMAND ${CMAKE_COMMAND} -DREADME=${CMAKE_SOURCE_DIR}/README.md -DBUILD_DIR=${CMAKE_BINARY_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/readme_showcase -P ${CMAKE_CURRENT_SOURCE_DIR}/check_readme_showcase.cmake)

# The velocity terms that do no work (invisible to energy conservation) against hand formulas.
mechgen_generator_test(work_free_terms_test)
target_link_libraries(work_free_terms_test PRIVATE Eigen3::Eigen)
# A coordinate's unit, read from the kinematics (generator/coordinate_units.hpp).
mechgen_generator_test(coordinate_units_test)

# ---- constraint forces (runtime/reactions.hpp, mechsim eval's reactions) ---------------------
# A loop closed by free-form constraint rows (tests/data/reactions/): test-only kernels.
mechgen_add_model(mechgen_test_model_four_bar_free_form data/reactions/four_bar_free_form.yaml
                  OPTIONS --templates ${PROJECT_SOURCE_DIR}/templates)
# mechsim simulate's ReactionLog and the units, compiled here against the checked runtime (the
# log's add() must not allocate).
add_executable(reactions_test reactions_test.cpp ${PROJECT_SOURCE_DIR}/tools/reaction_log.cpp
                              ${PROJECT_SOURCE_DIR}/tools/reaction_units.cpp)
target_link_libraries(reactions_test PRIVATE mechgen_runtime_checked mechgen_test_model_four_bar
                      mechgen_test_model_slider_crank mechgen_test_model_four_bar_free_form
                      nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(reactions_test PRIVATE MECHSIM_PATH="$<TARGET_FILE:mechsim>")
target_link_libraries(reactions_test PRIVATE mechgen_warnings)
add_dependencies(reactions_test mechsim)
gtest_discover_tests(reactions_test)

# The regressor is opt-in: rr generated in-process with and without --regressor, and a kernel set
# of rr made without it (rr_plain, test-only) checked at compile time.
mechgen_add_model(mechgen_test_model_rr_plain ${PROJECT_SOURCE_DIR}/mechanisms/rr.yaml
                  NAME rr_plain OPTIONS --templates ${PROJECT_SOURCE_DIR}/templates)
mechgen_generator_test(regressor_option_test)
target_link_libraries(regressor_option_test PRIVATE mechgen_test_model_rr_plain)
