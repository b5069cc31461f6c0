# Tests. C++ tests drive the core and the filters directly; the rendering test compares with
# Testing/Baseline/*.png; command-line tests run bin/aqmesh; the plugin test runs pvbatch.
set(AQM_DATA_DIR "${PROJECT_SOURCE_DIR}/Data")
set(AQM_BASELINE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/Baseline")
set(AQM_TEST_OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}/Temporary")
file(MAKE_DIRECTORY "${AQM_TEST_OUTPUT_DIR}")

function(aqm_add_cxx_test name)
  cmake_parse_arguments(arg "" "TIMEOUT" "ARGS;LIBS" ${ARGN})
  add_executable(${name} Cxx/${name}.cxx)
  target_link_libraries(${name} PRIVATE AQM::Filters VTK::CommonCore VTK::CommonDataModel VTK::IOXML ${arg_LIBS})
  target_include_directories(${name} PRIVATE "${PROJECT_SOURCE_DIR}/Filters" "${PROJECT_SOURCE_DIR}/Data" "${CMAKE_CURRENT_SOURCE_DIR}/Cxx")
  add_test(NAME ${name} COMMAND ${name} ${arg_ARGS})
  if (NOT arg_TIMEOUT)
    set(arg_TIMEOUT 120)
  endif ()
  set_tests_properties(${name} PROPERTIES TIMEOUT ${arg_TIMEOUT} LABELS "cxx")
endfunction()

aqm_add_cxx_test(TestMetric)
aqm_add_cxx_test(TestSpatialSearch)
aqm_add_cxx_test(TestDomain)
aqm_add_cxx_test(TestCurvatureLimit ARGS "${AQM_DATA_DIR}")
aqm_add_cxx_test(TestCrossField ARGS "${AQM_DATA_DIR}")
aqm_add_cxx_test(TestMetricTurn)
aqm_add_cxx_test(TestPhaseLattice)
aqm_add_cxx_test(TestScatteredMetric)
aqm_add_cxx_test(TestPackingCases ARGS "${AQM_DATA_DIR}")
aqm_add_cxx_test(TestPackingBadInput)
add_test(NAME TestMesherBadInput COMMAND TestPackingBadInput mesher)
set_tests_properties(TestMesherBadInput PROPERTIES TIMEOUT 120 LABELS "cxx")
aqm_add_cxx_test(TestPackingDeterminism ARGS "${AQM_DATA_DIR}")
# The suite's longest (63 s alone on these 2-core machines; 93 to 108 s in earlier sessions): run
# as two tests, the bundled cases (28 s) and the rest (35 s), which ctest can run side by side.
aqm_add_cxx_test(TestQuadMesher ARGS "${AQM_DATA_DIR}" cases TIMEOUT 300)
add_test(NAME TestQuadMesherSettings COMMAND TestQuadMesher "${AQM_DATA_DIR}" settings)
set_tests_properties(TestQuadMesherSettings PROPERTIES TIMEOUT 300 LABELS "cxx")
aqm_add_cxx_test(TestRandomInputs TIMEOUT 300)
aqm_add_cxx_test(TestFuzzInputs ARGS "${AQM_DATA_DIR}" TIMEOUT 300)
aqm_add_cxx_test(TestTriangulation)
aqm_add_cxx_test(TestLeftoverRecut)
aqm_add_cxx_test(TestDefectRepair ARGS "${AQM_DATA_DIR}")
aqm_add_cxx_test(TestPoorQuadRotation)
aqm_add_cxx_test(TestAlignmentRepair ARGS "${AQM_DATA_DIR}")
aqm_add_cxx_test(TestAlignmentPolish ARGS "${AQM_DATA_DIR}")
aqm_add_cxx_test(TestMeshQuality)
aqm_add_cxx_test(TestQuadraticCells ARGS "${AQM_DATA_DIR}" TIMEOUT 300)
aqm_add_cxx_test(TestRegions ARGS "${AQM_DATA_DIR}" TIMEOUT 300)
aqm_add_cxx_test(TestPeriodic ARGS "${AQM_DATA_DIR}" TIMEOUT 300)
aqm_add_cxx_test(TestMetricTensor ARGS "${AQM_DATA_DIR}")
aqm_add_cxx_test(TestHessianMetric ARGS "${AQM_DATA_DIR}")
aqm_add_cxx_test(TestProgressAbort ARGS "${AQM_DATA_DIR}")
aqm_add_cxx_test(TestGmshWriter ARGS "${AQM_TEST_OUTPUT_DIR}")
aqm_add_cxx_test(TestPackingImage
  ARGS "${AQM_DATA_DIR}" "${AQM_BASELINE_DIR}" "${AQM_TEST_OUTPUT_DIR}"
  LIBS aqmRender VTK::RenderingCore VTK::IOImage VTK::ImagingCore)
set_tests_properties(TestPackingImage PROPERTIES LABELS "cxx;image")
aqm_add_cxx_test(TestMeshImages
  ARGS "${AQM_DATA_DIR}" "${AQM_BASELINE_DIR}" "${AQM_TEST_OUTPUT_DIR}"
  LIBS aqmRender VTK::RenderingCore VTK::IOImage VTK::ImagingCore)
set_tests_properties(TestMeshImages PROPERTIES LABELS "cxx;image")

# Command line: usage, a real run with --stats, bad input and bad options.
set(_aqmesh "$<TARGET_FILE:aqmesh>")
add_test(NAME CLI.Version COMMAND ${_aqmesh} --version)
set_tests_properties(CLI.Version PROPERTIES
  PASS_REGULAR_EXPRESSION "^aqmesh ${PROJECT_VERSION} \\(VTK [0-9]+\\.[0-9]+\\.[0-9]+")
add_test(NAME CLI.Help COMMAND ${_aqmesh} --help)
set_tests_properties(CLI.Help PROPERTIES PASS_REGULAR_EXPRESSION "--tensors NAME.*Exit codes")
add_test(NAME CLI.Stats COMMAND ${_aqmesh} "${AQM_DATA_DIR}/rect30.vtp" --packed
  "${AQM_TEST_OUTPUT_DIR}/cli_rect30.vtp" --tensors Metric --stats --threads 2)
set_tests_properties(CLI.Stats PROPERTIES
  PASS_REGULAR_EXPRESSION "\"Nodes\": [0-9]+.*\"MissingCorners\": 0.*\"Threads\": 2")
add_test(NAME CLI.MissingArray COMMAND ${_aqmesh} "${AQM_DATA_DIR}/rect30.vtp" --packed
  "${AQM_TEST_OUTPUT_DIR}/cli_bad.vtp" --tensors NoSuchArray)
set_tests_properties(CLI.MissingArray PROPERTIES WILL_FAIL ON)
add_test(NAME CLI.MissingArrayMessage COMMAND ${_aqmesh} "${AQM_DATA_DIR}/rect30.vtp" --packed
  "${AQM_TEST_OUTPUT_DIR}/cli_bad.vtp" --tensors NoSuchArray)
# Each message once, prefixed: neither VTK's logger (its coloured "ERR|" and "WARN|" lines) nor the
# pipeline executive's "Algorithm ... returned failure" error repeats it.
set(_aqm_vtk_noise "ERR\\||WARN\\||ERROR: In|returned failure")
set_tests_properties(CLI.MissingArrayMessage PROPERTIES
  PASS_REGULAR_EXPRESSION "aqmesh: the input has no point array named 'NoSuchArray'"
  FAIL_REGULAR_EXPRESSION "${_aqm_vtk_noise}")
# A truncated input file (the XML text's first 800 bytes): the reader's error once, prefixed.
file(READ "${AQM_DATA_DIR}/rect30.vtp" _aqm_head LIMIT 800)
file(WRITE "${AQM_TEST_OUTPUT_DIR}/truncated.vtp" "${_aqm_head}")
add_test(NAME CLI.TruncatedInputMessage COMMAND ${_aqmesh} "${AQM_TEST_OUTPUT_DIR}/truncated.vtp"
  --packed "${AQM_TEST_OUTPUT_DIR}/cli_truncated.vtp")
set_tests_properties(CLI.TruncatedInputMessage PROPERTIES
  PASS_REGULAR_EXPRESSION "aqmesh: Error parsing XML"
  FAIL_REGULAR_EXPRESSION "${_aqm_vtk_noise}")
# A failed run with --progress: no progress after the error (the executive reports 100% even
# then), and the message once.
add_test(NAME CLI.ProgressOnError COMMAND ${_aqmesh} "${AQM_DATA_DIR}/cylinder_layer.vtp"
  "${AQM_TEST_OUTPUT_DIR}/cli_progress_error.vtu" --tensors Metric --sagitta-ratio 0 --progress)
set_tests_properties(CLI.ProgressOnError PROPERTIES
  PASS_REGULAR_EXPRESSION "aqmesh: Checking the mesh 90%\naqmesh: the mesh failed the validity check"
  FAIL_REGULAR_EXPRESSION "100%;${_aqm_vtk_noise}")
# Quads folded at a curved wall with a limit along it twice as lax as the default (sagitta ratio
# 1; at the default 0.5 this input meshes validly with packing seed 1): meshed again at half, a
# warning.
add_test(NAME CLI.CurvatureRetry COMMAND ${_aqmesh} "${AQM_DATA_DIR}/oblique_star_aspect40.vtp"
  "${AQM_TEST_OUTPUT_DIR}/cli_retry.vtu" --tensors Metric --sagitta-ratio 1 --stats)
set_tests_properties(CLI.CurvatureRetry PROPERTIES PASS_REGULAR_EXPRESSION
  "aqmesh: warning: with BoundarySagittaRatio 1 quads folded at the boundary.*at 0.5 instead")
# The same input's metric turns too fast for its cells (aqmMetricTurn.h): each warning on its own
# line, prefixed (the sagitta ratio 1 for the second line, the retry's).
add_test(NAME CLI.MetricTurnWarning COMMAND ${_aqmesh} "${AQM_DATA_DIR}/oblique_star_aspect40.vtp"
  "${AQM_TEST_OUTPUT_DIR}/cli_turn.vtu" --tensors Metric --sagitta-ratio 1)
set_tests_properties(CLI.MetricTurnWarning PROPERTIES PASS_REGULAR_EXPRESSION
  "aqmesh: warning: the metric's long side turns by more than 0.2 radians over one cell's length on 79% of the area[^\n]*\naqmesh: warning: with BoundarySagittaRatio 1"
  FAIL_REGULAR_EXPRESSION "${_aqm_vtk_noise}")
# A metric from a solution's Hessian (vtkHessianMetric), on the bundled front: the complexity asked
# (to the gradation's 1e-4), about that many quads, a valid mesh, no VTK noise.
add_test(NAME CLI.Hessian COMMAND ${_aqmesh} "${AQM_DATA_DIR}/front_solution.vtp"
  "${AQM_TEST_OUTPUT_DIR}/cli_front.vtu" --hessian u --elements 800 --stats)
set_tests_properties(CLI.Hessian PROPERTIES PASS_REGULAR_EXPRESSION
  "\\{\"HessianMetric\": \\{\"TargetElements\": 800, \"Complexity\": (799\\.9[0-9]*|800(\\.0[0-9]*)?),.*\"TargetReached\": true,.*\"Quads\": ([6-9][0-9][0-9]|1000), \"Triangles\": 0,.* elements, 0 not strictly convex, 0 non-manifold edges, 0 misoriented edges, 0 boundary nodes off the input boundary, 0 missing corners"
  FAIL_REGULAR_EXPRESSION "${_aqm_vtk_noise}")
# Two fields (the crossing fronts u and v): both counted, the complexity asked, a valid mesh.
add_test(NAME CLI.HessianTwoFields COMMAND ${_aqmesh} "${AQM_DATA_DIR}/front_solution.vtp"
  "${AQM_TEST_OUTPUT_DIR}/cli_fronts.vtu" --hessian u,v --elements 800 --stats)
set_tests_properties(CLI.HessianTwoFields PROPERTIES PASS_REGULAR_EXPRESSION
  "\\{\"HessianMetric\": \\{\"TargetElements\": 800, \"Complexity\": (799\\.9[0-9]*|800(\\.0[0-9]*)?),.*\"Fields\": 2, \"ConstantFields\": 0, \"LinearFields\": 0,.*\"TargetReached\": true,.*\"Quads\": ([6-9][0-9][0-9]|1000), \"Triangles\": 0,.* elements, 0 not strictly convex, 0 non-manifold edges, 0 misoriented edges, 0 boundary nodes off the input boundary, 0 missing corners"
  FAIL_REGULAR_EXPRESSION "${_aqm_vtk_noise}")
# The metric's stages in the progress (--progress, not a terminal: a line per stage), then the
# mesher's.
add_test(NAME CLI.HessianProgress COMMAND ${_aqmesh} "${AQM_DATA_DIR}/front_solution.vtp"
  "${AQM_TEST_OUTPUT_DIR}/cli_fronts_progress.vtu" --hessian u,v --elements 300 --progress)
set_tests_properties(CLI.HessianProgress PROPERTIES PASS_REGULAR_EXPRESSION
  "aqmesh: Fitting the solution's Hessians [0-9]+%\naqmesh: Intersecting the fields' Hessians [0-9]+%\n.*aqmesh: Grading the metric's sizes [0-9]+%\n.*aqmesh: Packing rectangular cells"
  FAIL_REGULAR_EXPRESSION "${_aqm_vtk_noise}")
add_test(NAME CLI.HessianListSyntax COMMAND ${_aqmesh} "${AQM_DATA_DIR}/front_solution.vtp"
  "${AQM_TEST_OUTPUT_DIR}/cli_front_bad.vtu" --hessian u,,v)
set_tests_properties(CLI.HessianListSyntax PROPERTIES PASS_REGULAR_EXPRESSION
  "aqmesh: --hessian needs array names separated by single commas")
add_test(NAME CLI.HessianMissingArray COMMAND ${_aqmesh} "${AQM_DATA_DIR}/front_solution.vtp"
  "${AQM_TEST_OUTPUT_DIR}/cli_front_bad.vtu" --hessian NoSuch)
set_tests_properties(CLI.HessianMissingArray PROPERTIES
  PASS_REGULAR_EXPRESSION "aqmesh: the input has no point array named 'NoSuch' \\(solution\\)"
  FAIL_REGULAR_EXPRESSION "${_aqm_vtk_noise}")
add_test(NAME CLI.HessianOptionAlone COMMAND ${_aqmesh} "${AQM_DATA_DIR}/front_solution.vtp"
  "${AQM_TEST_OUTPUT_DIR}/cli_front_bad.vtu" --elements 500)
set_tests_properties(CLI.HessianOptionAlone PROPERTIES PASS_REGULAR_EXPRESSION
  "aqmesh: --elements, --error-norm, --min-size, --max-size, --max-aspect and --gradation need --hessian")
add_test(NAME CLI.HessianExit COMMAND ${_aqmesh} "${AQM_DATA_DIR}/front_solution.vtp"
  "${AQM_TEST_OUTPUT_DIR}/cli_front_bad.vtu" --hessian u --tensors u)
set_tests_properties(CLI.HessianExit PROPERTIES
  PASS_REGULAR_EXPRESSION "aqmesh: --hessian excludes --tensors and --direction")
add_test(NAME CLI.HessianExcludesSize COMMAND ${_aqmesh} "${AQM_DATA_DIR}/front_solution.vtp"
  "${AQM_TEST_OUTPUT_DIR}/cli_front_bad.vtu" --hessian u --size 0.1)
set_tests_properties(CLI.HessianExcludesSize PROPERTIES
  PASS_REGULAR_EXPRESSION "aqmesh: --hessian excludes --size, --aspect and --angle")
# The retry's exit code: 0 (a pass regular expression would replace ctest's exit-code check).
add_test(NAME CLI.CurvatureRetryExit COMMAND ${_aqmesh}
  "${AQM_DATA_DIR}/oblique_star_aspect40.vtp" "${AQM_TEST_OUTPUT_DIR}/cli_retry2.vtu" --tensors Metric
  --sagitta-ratio 1)
# The default limit's own retry: with packing seed 3 the same input folds at 0.5 and is meshed at
# 0.25 (seed 2 did before right-angled corners were limited where a layer wraps around them).
add_test(NAME CLI.CurvatureRetryDefault COMMAND ${_aqmesh}
  "${AQM_DATA_DIR}/oblique_star_aspect40.vtp" "${AQM_TEST_OUTPUT_DIR}/cli_retry3.vtu" --tensors Metric
  --seed 3)
set_tests_properties(CLI.CurvatureRetryDefault PROPERTIES PASS_REGULAR_EXPRESSION
  "aqmesh: warning: with BoundarySagittaRatio 0.5 quads folded at the boundary.*at 0.25 instead")
add_test(NAME CLI.MissingFile COMMAND ${_aqmesh} "${AQM_DATA_DIR}/no_such_file.vtp" --packed
  "${AQM_TEST_OUTPUT_DIR}/cli_bad.vtp")
set_tests_properties(CLI.MissingFile PROPERTIES WILL_FAIL ON)
add_test(NAME CLI.NaNOption COMMAND ${_aqmesh} "${AQM_DATA_DIR}/rect30.vtp" out.vtu --feature-angle nan)
set_tests_properties(CLI.NaNOption PROPERTIES WILL_FAIL ON)
add_test(NAME CLI.NaNOptionMessage COMMAND ${_aqmesh} "${AQM_DATA_DIR}/rect30.vtp" out.vtu --feature-angle nan)
set_tests_properties(CLI.NaNOptionMessage PROPERTIES
  PASS_REGULAR_EXPRESSION "aqmesh: --feature-angle needs a number in \\[0, 180\\]")
add_test(NAME CLI.BadOption COMMAND ${_aqmesh} "${AQM_DATA_DIR}/rect30.vtp" --packed out.vtp --frobnicate)
set_tests_properties(CLI.BadOption PROPERTIES WILL_FAIL ON)
# Other input formats: the Figure 11 case (closed loops) as .vtu and as legacy .vtk.
add_executable(ConvertCase Cxx/ConvertCase.cxx)
target_link_libraries(ConvertCase PRIVATE VTK::IOXML VTK::IOLegacy VTK::FiltersCore VTK::CommonDataModel)
add_test(NAME CLI.ConvertInputs COMMAND ConvertCase "${AQM_DATA_DIR}/holes_reentrant.vtp"
  "${AQM_TEST_OUTPUT_DIR}/holes.vtu" "${AQM_TEST_OUTPUT_DIR}/holes.vtk")
set_tests_properties(CLI.ConvertInputs PROPERTIES FIXTURES_SETUP aqm_converted)
foreach (ext vtu vtk)
  add_test(NAME CLI.Read.${ext} COMMAND ${_aqmesh} "${AQM_TEST_OUTPUT_DIR}/holes.${ext}" --packed
    "${AQM_TEST_OUTPUT_DIR}/cli_holes_${ext}.vtp" --direction X2 --size BaseSize --aspect AspectRatio --stats)
  set_tests_properties(CLI.Read.${ext} PROPERTIES FIXTURES_REQUIRED aqm_converted
    PASS_REGULAR_EXPRESSION "\"Corners\": 10, .*\"MissingCorners\": 0")
endforeach ()

# The mesh: written as .vtu with its quality and validity in --stats.
add_test(NAME CLI.Mesh COMMAND ${_aqmesh} "${AQM_DATA_DIR}/fig10_disk.vtp" "${AQM_TEST_OUTPUT_DIR}/cli_fig10.vtu"
  --packed "${AQM_TEST_OUTPUT_DIR}/cli_fig10_packed.vtp" --direction X2 --size BaseSize --aspect AspectRatio --stats)
set_tests_properties(CLI.Mesh PROPERTIES
  PASS_REGULAR_EXPRESSION "\"Mesh\": {\"Quads\": [1-9][0-9]+, \"Triangles\": 0,.* elements, 0 not strictly convex, 0 non-manifold edges, 0 misoriented edges, 0 boundary nodes off the input boundary, 0 missing corners"
  FAIL_REGULAR_EXPRESSION "aqmesh: Packing")
# Progress on stderr with --progress (a line per stage and per tenth when not on a terminal); none
# by default off a terminal (CLI.Mesh).
add_test(NAME CLI.Progress COMMAND ${_aqmesh} "${AQM_DATA_DIR}/rect30.vtp"
  "${AQM_TEST_OUTPUT_DIR}/cli_progress.vtu" --tensors Metric --progress)
set_tests_properties(CLI.Progress PROPERTIES PASS_REGULAR_EXPRESSION
  "aqmesh: Packing rectangular cells [0-9]+%\n.*aqmesh: Smoothing the quads [0-9]+%\n.*aqmesh: Measuring the mesh and building the outputs 100%\n")
# On a terminal (a pseudo-terminal from script(1), of bsdutils, which Debian always has): progress
# by default, one line rewritten in place (carriage return, ESC [K), never a line per stage, and
# cleared at the end.
find_program(AQM_SCRIPT script)
if (AQM_SCRIPT)
  string(ASCII 27 _aqm_esc)
  add_test(NAME CLI.ProgressTerminal COMMAND "${AQM_SCRIPT}" -qec
    "$<TARGET_FILE:aqmesh> ${AQM_DATA_DIR}/rect30.vtp ${AQM_TEST_OUTPUT_DIR}/cli_progress_tty.vtu --tensors Metric"
    /dev/null)
  set_tests_properties(CLI.ProgressTerminal PROPERTIES
    PASS_REGULAR_EXPRESSION "\r${_aqm_esc}\\[Kaqmesh: Packing rectangular cells [0-9]+%.*\r${_aqm_esc}\\[Kaqmesh: Measuring the mesh and building the outputs 100%\r${_aqm_esc}\\[K"
    FAIL_REGULAR_EXPRESSION "[0-9]%\r?\n")
endif ()
add_test(NAME CLI.MeshLegacy COMMAND ${_aqmesh} "${AQM_DATA_DIR}/rect30.vtp" "${AQM_TEST_OUTPUT_DIR}/cli_rect30.vtk"
  --tensors Metric --mode quad-dominant --stats)
set_tests_properties(CLI.MeshLegacy PROPERTIES PASS_REGULAR_EXPRESSION "\"Triangles\": [0-9]+")
add_test(NAME CLI.BadMode COMMAND ${_aqmesh} "${AQM_DATA_DIR}/rect30.vtp" out.vtu --mode hexes)
set_tests_properties(CLI.BadMode PROPERTIES WILL_FAIL ON)
# The conversion options: all of them in one valid run, and rejected values and uses.
add_test(NAME CLI.ConversionOptions COMMAND ${_aqmesh} "${AQM_DATA_DIR}/rect30.vtp"
  "${AQM_TEST_OUTPUT_DIR}/cli_rect30_options.vtu" --tensors Metric --score paper --augment 2
  --valence-cost 1 --no-recut --no-defect-repair --no-length-repair --alignment 0 --smoothing 2
  --no-slide --stats)
set_tests_properties(CLI.ConversionOptions PROPERTIES
  PASS_REGULAR_EXPRESSION "\"Triangles\": 0,.* elements, 0 not strictly convex, 0 non-manifold edges")
add_test(NAME CLI.BadAugment COMMAND ${_aqmesh} "${AQM_DATA_DIR}/rect30.vtp" out.vtu --augment 21)
set_tests_properties(CLI.BadAugment PROPERTIES
  PASS_REGULAR_EXPRESSION "--augment needs an integer in \\[0, 20\\]")
add_test(NAME CLI.BadValenceCost COMMAND ${_aqmesh} "${AQM_DATA_DIR}/rect30.vtp" out.vtu
  --valence-cost -1)
set_tests_properties(CLI.BadValenceCost PROPERTIES
  PASS_REGULAR_EXPRESSION "--valence-cost needs a number in \\[0, 10\\]")
add_test(NAME CLI.BadScore COMMAND ${_aqmesh} "${AQM_DATA_DIR}/rect30.vtp" out.vtu --score best)
set_tests_properties(CLI.BadScore PROPERTIES WILL_FAIL ON)
add_test(NAME CLI.AlignmentNeedsMesh COMMAND ${_aqmesh} "${AQM_DATA_DIR}/rect30.vtp" --packed
  out.vtp --alignment 3)
set_tests_properties(CLI.AlignmentNeedsMesh PROPERTIES
  PASS_REGULAR_EXPRESSION "need an OUTPUT mesh file")
# The global solve's band repair (GlobalAlignmentOptions::RepairBand): on this input every round
# lets too many edges leave the band, with the boundary sliding and fixed; the repair keeps one.
add_test(NAME CLI.GlobalBandRepair COMMAND ${_aqmesh} "${AQM_DATA_DIR}/wavy_annulus_layer.vtp"
  "${AQM_TEST_OUTPUT_DIR}/cli_wavy_annulus.vtu" --tensors Metric --stats)
set_tests_properties(CLI.GlobalBandRepair PROPERTIES
  PASS_REGULAR_EXPRESSION " elements, 0 not strictly convex, 0 non-manifold edges, 0 misoriented edges, 0 boundary nodes off the input boundary, 0 missing corners.*\"RoundKept\": [1-9]")
# The edge rotation at poor quads (RotatePoorQuads): on this input one quad is below a metric
# scaled Jacobian of 0.3 after the smoothing; a rotation takes it above (in the first attempt, at
# the default limit along curved walls), and --no-rotate leaves it.
add_test(NAME CLI.PoorQuadRotation COMMAND ${_aqmesh} "${AQM_DATA_DIR}/wavy_annulus_turning.vtp"
  "${AQM_TEST_OUTPUT_DIR}/cli_wavy_turning.vtu" --tensors Metric --stats)
set_tests_properties(CLI.PoorQuadRotation PROPERTIES
  PASS_REGULAR_EXPRESSION "\"SagittaRatio\": 0\\.5}.*\"MetricJacobianMin\": 0\\.[3-9].* elements, 0 not strictly convex, 0 non-manifold edges, 0 misoriented edges, 0 boundary nodes off the input boundary, 0 missing corners.*\"Rotations\": [1-9]")
add_test(NAME CLI.PoorQuadRotationOff COMMAND ${_aqmesh}
  "${AQM_DATA_DIR}/wavy_annulus_turning.vtp" "${AQM_TEST_OUTPUT_DIR}/cli_wavy_turning_off.vtu"
  --tensors Metric --stats --no-rotate)
set_tests_properties(CLI.PoorQuadRotationOff PROPERTIES
  PASS_REGULAR_EXPRESSION "\"MetricJacobianMin\": 0\\.[0-2].* elements, 0 not strictly convex, 0 non-manifold edges, 0 misoriented edges, 0 boundary nodes off the input boundary, 0 missing corners.*\"Rotations\": 0,")
add_test(NAME CLI.RecutNeedsMesh COMMAND ${_aqmesh} "${AQM_DATA_DIR}/rect30.vtp" --packed
  out.vtp --no-recut)
set_tests_properties(CLI.RecutNeedsMesh PROPERTIES
  PASS_REGULAR_EXPRESSION "--no-recut, .*need an OUTPUT mesh file")
# Second-order quads are made in the all-quad mode only, and only for a mesh file.
add_test(NAME CLI.CellsNeedAllQuad COMMAND ${_aqmesh} "${AQM_DATA_DIR}/rect30.vtp"
  "${AQM_TEST_OUTPUT_DIR}/cli_cells.vtu" --mode triangles --cells quad9)
set_tests_properties(CLI.CellsNeedAllQuad PROPERTIES
  PASS_REGULAR_EXPRESSION "--cells quad8 and quad9 need an OUTPUT mesh file and the all-quad")
add_test(NAME CLI.CellsNeedMesh COMMAND ${_aqmesh} "${AQM_DATA_DIR}/rect30.vtp" --packed
  "${AQM_TEST_OUTPUT_DIR}/cli_cells.vtp" --cells quad8)
set_tests_properties(CLI.CellsNeedMesh PROPERTIES
  PASS_REGULAR_EXPRESSION "--cells quad8 and quad9 need an OUTPUT mesh file")
# Regions: they need a mesh; a missing region array is an error naming it, once.
add_test(NAME CLI.RegionsNeedMesh COMMAND ${_aqmesh} "${AQM_DATA_DIR}/materials.vtp" --packed
  "${AQM_TEST_OUTPUT_DIR}/cli_regions.vtp" --regions Region)
set_tests_properties(CLI.RegionsNeedMesh PROPERTIES
  PASS_REGULAR_EXPRESSION "--regions needs an OUTPUT mesh file")
add_test(NAME CLI.MissingRegionArray COMMAND ${_aqmesh} "${AQM_DATA_DIR}/materials.vtp"
  "${AQM_TEST_OUTPUT_DIR}/cli_no_regions.vtu" --regions Nope)
set_tests_properties(CLI.MissingRegionArray PROPERTIES
  PASS_REGULAR_EXPRESSION "aqmesh: the input has no cell array .Nope. [(]the regions[)]"
  FAIL_REGULAR_EXPRESSION "${_aqm_vtk_noise}")
add_test(NAME CLI.PeriodicBadTranslation COMMAND ${_aqmesh} "${AQM_DATA_DIR}/periodic_channel.vtp"
  "${AQM_TEST_OUTPUT_DIR}/cli_periodic_bad.vtu" --periodic 100)
set_tests_properties(CLI.PeriodicBadTranslation PROPERTIES
  PASS_REGULAR_EXPRESSION "--periodic needs a translation DX,DY")
add_test(NAME CLI.PeriodicBadRotation COMMAND ${_aqmesh} "${AQM_DATA_DIR}/periodic_sector.vtp"
  "${AQM_TEST_OUTPUT_DIR}/cli_periodic_bad_rotation.vtu" --periodic-rotation 0,0)
set_tests_properties(CLI.PeriodicBadRotation PROPERTIES
  PASS_REGULAR_EXPRESSION "--periodic-rotation needs CX,CY,DEG")
add_test(NAME CLI.PeriodicNoMatch COMMAND ${_aqmesh} "${AQM_DATA_DIR}/periodic_channel.vtp"
  "${AQM_TEST_OUTPUT_DIR}/cli_periodic_none.vtu" --direction X2 --size BaseSize
  --aspect AspectRatio --periodic 50,0)
set_tests_properties(CLI.PeriodicNoMatch PROPERTIES
  PASS_REGULAR_EXPRESSION "aqmesh: no boundary curve is another moved by the periodic translation [(]50, 0[)]"
  FAIL_REGULAR_EXPRESSION "${_aqm_vtk_noise}")

# Gmsh reads our .msh back: one aqmesh run writes .msh and .vtu, Debian's gmsh reads the .msh
# (gmsh -check, and a rewrite with -0) without error, with the .vtu's node, quad and boundary-edge
# counts (Python/CheckGmshReadBack.py). gmsh is a test-only dependency: nothing links it.
# The interpreter of the Python-driven tests below: Debian's, the one that sees the VTK's
# vtkmodules (see the top-level CMakeLists).
if (NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif ()
find_package(Python3 COMPONENTS Interpreter)
find_program(AQM_GMSH_EXECUTABLE NAMES gmsh DOC "Gmsh, to read the written .msh files back (tests only)")
if (AQM_GMSH_EXECUTABLE)
  if (Python3_Interpreter_FOUND)
    # One read-back test: NAME, the bundled INPUT, the output directory DIR, then aqmesh's options.
    function(aqm_gmsh_readback name input dir)
      add_test(NAME ${name} COMMAND "${Python3_EXECUTABLE}"
        "${CMAKE_CURRENT_SOURCE_DIR}/Python/CheckGmshReadBack.py" "${AQM_GMSH_EXECUTABLE}"
        ${_aqmesh} "${AQM_DATA_DIR}/${input}" "${dir}" --direction X2 --size BaseSize
        --aspect AspectRatio ${ARGN})
      set_tests_properties(${name} PROPERTIES TIMEOUT 120 LABELS "gmsh"
        FAIL_REGULAR_EXPRESSION "FAIL:;Traceback")
    endfunction()
    aqm_gmsh_readback(CLI.GmshReadBack holes_reentrant.vtp "${AQM_TEST_OUTPUT_DIR}")
    # The same with 9-node quads (3-node boundary lines), in a directory of its own.
    aqm_gmsh_readback(CLI.GmshReadBackQuad9 holes_reentrant.vtp "${AQM_TEST_OUTPUT_DIR}/quad9"
      --cells quad9)
    # Regions: a surface and a group per region, the interfaces as curves; linear and 9-node.
    aqm_gmsh_readback(CLI.GmshReadBackRegions materials.vtp "${AQM_TEST_OUTPUT_DIR}/regions"
      --regions Region)
    aqm_gmsh_readback(CLI.GmshReadBackRegionsQuad9 materials.vtp
      "${AQM_TEST_OUTPUT_DIR}/regions_quad9" --regions Region --cells quad9)
    # Periodic boundaries: the $Periodic section, kept by gmsh; linear and 9-node.
    aqm_gmsh_readback(CLI.GmshReadBackPeriodic periodic_channel.vtp
      "${AQM_TEST_OUTPUT_DIR}/periodic" --periodic 100,0)
    aqm_gmsh_readback(CLI.GmshReadBackPeriodicQuad9 periodic_channel.vtp
      "${AQM_TEST_OUTPUT_DIR}/periodic_quad9" --periodic 100,0 --cells quad9)
    # Periodic both ways: the corners' links to the one master corner.
    aqm_gmsh_readback(CLI.GmshReadBackPeriodic2 rect30.vtp "${AQM_TEST_OUTPUT_DIR}/periodic2"
      --periodic 120,0 --periodic 0,80)
    # Periodic by a rotation: the links' affine matrices rotations by 45 degrees.
    aqm_gmsh_readback(CLI.GmshReadBackPeriodicRotation periodic_sector.vtp
      "${AQM_TEST_OUTPUT_DIR}/periodic_rotation" --periodic-rotation 0,0,45)
  endif ()
endif ()

# The requested ellipses as a picture: needs an X server (the suite runs under xvfb-run).
add_test(NAME CLI.PngMetric COMMAND ${CMAKE_COMMAND} -DAQMESH=${_aqmesh}
  -DINPUT=${AQM_DATA_DIR}/fig11_domain.vtp -DMESH=${AQM_TEST_OUTPUT_DIR}/cli_fig11.vtu
  -DPNG=${AQM_TEST_OUTPUT_DIR}/cli_fig11_metric.png -P "${CMAKE_CURRENT_SOURCE_DIR}/CheckPngWritten.cmake")
add_test(NAME CLI.PngMetricNeedsMesh COMMAND ${_aqmesh} "${AQM_DATA_DIR}/fig11_domain.vtp"
  --packed "${AQM_TEST_OUTPUT_DIR}/cli_fig11.vtp" --png-metric "${AQM_TEST_OUTPUT_DIR}/none.png")
set_tests_properties(CLI.PngMetricNeedsMesh PROPERTIES
  PASS_REGULAR_EXPRESSION "--png-metric needs an OUTPUT mesh file")

# Random command lines (Python/FuzzCommandLine.py): exit codes 0, 1 or 2, a message, no file left.
if (Python3_Interpreter_FOUND)
  add_test(NAME CLI.Fuzz COMMAND "${Python3_EXECUTABLE}"
    "${CMAKE_CURRENT_SOURCE_DIR}/Python/FuzzCommandLine.py" ${_aqmesh} "${AQM_DATA_DIR}"
    "${AQM_TEST_OUTPUT_DIR}/fuzz_cli" 100 1)
  set_tests_properties(CLI.Fuzz PROPERTIES TIMEOUT 300 LABELS "cli" FAIL_REGULAR_EXPRESSION "FAIL:;Traceback")
endif ()

# Examples/quality_breakdown.py agrees with aqmesh --stats on rect30 (Python/CheckQualityBreakdown.py).
if (Python3_Interpreter_FOUND)
  add_test(NAME CLI.QualityBreakdown COMMAND "${Python3_EXECUTABLE}"
    "${CMAKE_CURRENT_SOURCE_DIR}/Python/CheckQualityBreakdown.py" ${_aqmesh} "${AQM_DATA_DIR}"
    "${AQM_TEST_OUTPUT_DIR}")
  set_tests_properties(CLI.QualityBreakdown PROPERTIES TIMEOUT 120 LABELS "cli"
    FAIL_REGULAR_EXPRESSION "FAIL:;Traceback")
endif ()

# No half-written output after an error: the script runs a failing command and checks no file exists.
add_test(NAME CLI.NoPartialOutput COMMAND ${CMAKE_COMMAND}
  -DAQMESH=${_aqmesh} -DINPUT=${AQM_DATA_DIR}/rect30.vtp -DOUT=${AQM_TEST_OUTPUT_DIR}/cli_none.vtp
  -P "${CMAKE_CURRENT_SOURCE_DIR}/CheckNoPartialOutput.cmake")

if (TARGET AQM::aqmPython)
  # PYTHONPATH: the package aqm, and the VTK's vtkmodules when the interpreter does not see them by
  # itself (AQM_VTK_PYTHONPATH, empty for Debian's VTKs under /usr; see the top-level CMakeLists).
  set(_aqm_vtk_pythonpath "")
  if (AQM_VTK_PYTHONPATH)
    set(_aqm_vtk_pythonpath ":${AQM_VTK_PYTHONPATH}")
  endif ()
  add_test(NAME TestPython COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestPython.py"
    "${AQM_DATA_DIR}")
  set_tests_properties(TestPython PROPERTIES TIMEOUT 120 LABELS "python"
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${AQM_PYTHON_DESTINATION}${_aqm_vtk_pythonpath}"
    FAIL_REGULAR_EXPRESSION "FAIL:;Traceback")
endif ()

# The plugin's XML: menu category, documentation and group of every property, filtered array lists.
find_package(Python3 COMPONENTS Interpreter)
if (Python3_Interpreter_FOUND)
  add_test(NAME TestPluginXML COMMAND "${Python3_EXECUTABLE}"
    "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestPluginXML.py" "${PROJECT_SOURCE_DIR}/Plugin")
  set_tests_properties(TestPluginXML PROPERTIES TIMEOUT 60 LABELS "python;plugin"
    FAIL_REGULAR_EXPRESSION "FAIL:;Traceback")
endif ()

if (AQM_USE_PARAVIEW AND TARGET AnisotropicQuadMesher)
  find_program(AQM_PVBATCH_EXECUTABLE NAMES pvbatch DOC "ParaView's pvbatch")
  if (AQM_PVBATCH_EXECUTABLE)
    # --no-mpi: Debian's pvbatch is MPI-enabled; --dr: ignore the user's settings. No rendering, so
    # no X server is needed.
    add_test(NAME TestPlugin
      COMMAND "${AQM_PVBATCH_EXECUTABLE}" --no-mpi --dr
              "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestPlugin.py"
              "$<TARGET_FILE:AnisotropicQuadMesher>" "${AQM_DATA_DIR}/fig10_disk.vtp")
    set_tests_properties(TestPlugin PROPERTIES
      TIMEOUT 300 LABELS "python;plugin"
      FAIL_REGULAR_EXPRESSION "FAIL:;ERR\\|;Traceback")
    # The user's pipeline (Examples/paraview_pipeline.py) with a rendered image: needs an X server.
    add_test(NAME TestPluginPipeline
      COMMAND "${AQM_PVBATCH_EXECUTABLE}" --no-mpi --dr
              "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestPluginPipeline.py"
              "$<TARGET_FILE:AnisotropicQuadMesher>" "${AQM_DATA_DIR}/fig10_disk.vtp"
              "${AQM_BASELINE_DIR}" "${AQM_TEST_OUTPUT_DIR}")
    set_tests_properties(TestPluginPipeline PROPERTIES
      TIMEOUT 300 LABELS "python;plugin;image"
      FAIL_REGULAR_EXPRESSION "FAIL:;ERR\\|;Traceback")
  endif ()
endif ()

# Install rules: install into a prefix in the build tree (Install.Prefix, which also resolves every
# installed binary's dependencies through its RPATH), then use it from there: a downstream CMake
# project (Testing/Downstream: find_package(AnisotropicQuadMesher), link AQM::Filters, mesh a
# case), the command line, the Python package and the ParaView plugin. All without
# LD_LIBRARY_PATH. Install.Prefix is their fixture: `ctest -L install` or `-R Install.Downstream`
# runs it first.
set(AQM_INSTALL_TEST_DIR "${AQM_TEST_OUTPUT_DIR}/install")
set(AQM_INSTALL_TEST_PREFIX "${AQM_INSTALL_TEST_DIR}/prefix")
set(_aqm_install_driver "${CMAKE_CURRENT_SOURCE_DIR}/InstallDownstream.cmake")
add_test(NAME Install.Prefix COMMAND "${CMAKE_COMMAND}"
  -DSTEP=install "-DPREFIX=${AQM_INSTALL_TEST_PREFIX}" "-DBUILD_DIR=${CMAKE_BINARY_DIR}" "-DCONFIG=$<CONFIG>"
  -P "${_aqm_install_driver}")
set_tests_properties(Install.Prefix PROPERTIES TIMEOUT 60 LABELS "install"
  FIXTURES_SETUP aqm_installed)

set(_aqm_downstream_paraview)
if (AQM_USE_PARAVIEW)
  set(_aqm_downstream_paraview "-DParaView_DIR=${ParaView_DIR}")
endif ()
add_test(NAME Install.Downstream COMMAND "${CMAKE_COMMAND}"
  -DSTEP=downstream "-DPREFIX=${AQM_INSTALL_TEST_PREFIX}" "-DCONFIG=$<CONFIG>"
  "-DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/Downstream" "-DDOWNSTREAM_DIR=${AQM_INSTALL_TEST_DIR}/downstream"
  "-DDATA=${AQM_DATA_DIR}/fig10_disk.vtp"
  "-DGENERATOR=${CMAKE_GENERATOR}" "-DCMAKE_MAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}"
  "-DCMAKE_C_COMPILER=${CMAKE_C_COMPILER}" "-DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}"
  "-DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE}" "-DUSE_PARAVIEW=${AQM_USE_PARAVIEW}"
  "-DVTK_DIR=${VTK_DIR}" "-DEigen3_DIR=${Eigen3_DIR}" ${_aqm_downstream_paraview}
  -P "${_aqm_install_driver}")
set_tests_properties(Install.Downstream PROPERTIES TIMEOUT 240 LABELS "install"
  FIXTURES_REQUIRED aqm_installed
  PASS_REGULAR_EXPRESSION "aqm_downstream: all checks passed")

add_test(NAME Install.CLI COMMAND "${CMAKE_COMMAND}" -E env --unset=LD_LIBRARY_PATH
  "${AQM_INSTALL_TEST_PREFIX}/${CMAKE_INSTALL_BINDIR}/aqmesh" --help)
set_tests_properties(Install.CLI PROPERTIES TIMEOUT 60 LABELS "install"
  FIXTURES_REQUIRED aqm_installed
  PASS_REGULAR_EXPRESSION "--tensors NAME.*Exit codes")

if (TARGET AQM::aqmPython)
  # The installed package, then the module test against it.
  set(_aqm_installed_pythonpath "${AQM_INSTALL_TEST_PREFIX}/${AQM_PYTHON_DESTINATION}")
  add_test(NAME Install.Python COMMAND "${CMAKE_COMMAND}" -E env --unset=LD_LIBRARY_PATH
    "PYTHONPATH=${_aqm_installed_pythonpath}${_aqm_vtk_pythonpath}"
    "${Python3_EXECUTABLE}" -c "import os, sys, aqm; where = os.path.realpath(aqm.__file__); \
ok = where.startswith(os.path.realpath(sys.argv[1]) + os.sep); aqm.vtkAnisotropicQuadMesher(); \
print(('ok:   ' if ok else 'FAIL: ') + 'aqm imported from ' + where); sys.exit(0 if ok else 1)"
    "${_aqm_installed_pythonpath}")
  set_tests_properties(Install.Python PROPERTIES TIMEOUT 60 LABELS "install;python"
    FIXTURES_REQUIRED aqm_installed FAIL_REGULAR_EXPRESSION "FAIL:;Traceback")
  add_test(NAME Install.PythonMesh COMMAND "${CMAKE_COMMAND}" -E env --unset=LD_LIBRARY_PATH
    "PYTHONPATH=${_aqm_installed_pythonpath}${_aqm_vtk_pythonpath}"
    "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestPython.py" "${AQM_DATA_DIR}")
  set_tests_properties(Install.PythonMesh PROPERTIES TIMEOUT 120 LABELS "install;python"
    FIXTURES_REQUIRED aqm_installed FAIL_REGULAR_EXPRESSION "FAIL:;Traceback")
endif ()

if (AQM_USE_PARAVIEW AND TARGET AnisotropicQuadMesher AND AQM_PVBATCH_EXECUTABLE)
  # ParaView finds the installed plugin by itself, two ways: PV_PLUGIN_PATH (the plugin's folder)
  # and PV_PLUGIN_CONFIG_FILE (the installed plugin list); the script does not load it.
  set(_aqm_installed_plugins "${AQM_INSTALL_TEST_PREFIX}/${AQM_PLUGIN_DESTINATION}")
  foreach (_how IN ITEMS "PluginPath;PV_PLUGIN_PATH=${_aqm_installed_plugins}/AnisotropicQuadMesher"
      "PluginConfigFile;PV_PLUGIN_CONFIG_FILE=${_aqm_installed_plugins}/${AQM_PLUGINS_FILE_NAME}")
    list(GET _how 0 _name)
    list(GET _how 1 _env)
    add_test(NAME Install.${_name} COMMAND "${CMAKE_COMMAND}" -E env --unset=LD_LIBRARY_PATH
      --unset=PV_PLUGIN_PATH --unset=PV_PLUGIN_CONFIG_FILE "${_env}"
      "${AQM_PVBATCH_EXECUTABLE}" --no-mpi --dr "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestInstalledPlugin.py"
      "${AQM_INSTALL_TEST_PREFIX}" "${AQM_DATA_DIR}/fig10_disk.vtp")
    set_tests_properties(Install.${_name} PROPERTIES TIMEOUT 120 LABELS "install;plugin"
      FIXTURES_REQUIRED aqm_installed FAIL_REGULAR_EXPRESSION "FAIL:;ERR\\|;Traceback")
  endforeach ()
endif ()

# Sanitizer builds (scripts/sanitize.sh) run three to five times slower: every test's own timeout is
# scaled (TestQuadMesher's 300 s ran out under AddressSanitizer once the repair of the lattice's
# defects ran in it).
set(AQM_TEST_TIMEOUT_SCALE 1 CACHE STRING "Factor on every test's own timeout")
if (AQM_TEST_TIMEOUT_SCALE GREATER 1)
  get_property(_aqm_tests DIRECTORY PROPERTY TESTS)
  foreach (_aqm_test IN LISTS _aqm_tests)
    get_test_property(${_aqm_test} TIMEOUT _aqm_timeout)
    if (_aqm_timeout)
      math(EXPR _aqm_timeout "${_aqm_timeout} * ${AQM_TEST_TIMEOUT_SCALE}")
      set_tests_properties(${_aqm_test} PROPERTIES TIMEOUT ${_aqm_timeout})
    endif ()
  endforeach ()
endif ()
